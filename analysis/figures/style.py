"""One style for every figure: Agg backend, sizes, colours, markers."""
from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
from matplotlib.figure import Figure  # noqa: E402

COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2",
           "#7f7f7f", "#bcbd22", "#17becf"]
MARKERS = ["o", "s", "^", "D", "v", "P", "X", "*", "<", ">"]
DPI = 120
RC = {
    "figure.figsize": (7.0, 4.2),
    "figure.dpi": DPI,
    "savefig.dpi": DPI,
    # Fixed SVG ids, so an unchanged figure is an unchanged file.
    "svg.hashsalt": "bvhlab",
    "font.size": 9.5,
    "axes.titlesize": 10.5,
    "axes.labelsize": 9.5,
    "legend.fontsize": 8.5,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "grid.linewidth": 0.6,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "lines.linewidth": 1.5,
    "lines.markersize": 5,
    "errorbar.capsize": 2.5,
    "axes.prop_cycle": matplotlib.cycler(color=COLOURS),
}
matplotlib.rcParams.update(RC)


def colour(i: int) -> str:
    return COLOURS[i % len(COLOURS)]


def marker(i: int) -> str:
    return MARKERS[i % len(MARKERS)]


def new(ncols: int = 1, nrows: int = 1, width: float | None = None,
        height: float | None = None) -> tuple[Figure, list]:
    """A figure in the house style and its axes as a flat list."""
    w = width if width is not None else (7.0 if ncols == 1 else 3.6 * ncols)
    h = height if height is not None else 4.2 * nrows
    fig = Figure(figsize=(w, h), dpi=DPI)
    axes = fig.subplots(nrows, ncols, squeeze=False)
    flat = [ax for row in axes for ax in row]
    for ax in flat:
        _style_axes(ax)
    return fig, flat


def _style_axes(ax) -> None:
    ax.grid(True, which="major", alpha=0.3, linewidth=0.6)
    ax.grid(True, which="minor", alpha=0.12, linewidth=0.4)
    for side in ("top", "right"):
        ax.spines[side].set_visible(False)


def label_log_minor(ax, axis: str = "y") -> None:
    """Labels the minor ticks of a log axis that spans few decades (20, 30, 50 ...)."""
    from matplotlib.ticker import LogFormatter
    target = ax.yaxis if axis == "y" else ax.xaxis
    target.set_minor_formatter(LogFormatter(labelOnlyBase=False, minor_thresholds=(2, 0.5)))



def ratio_against_n(ax) -> None:
    """Log N across, a log ratio up with its ticks as 0.8×, 1×, 2× (minor ones too)."""
    from matplotlib.ticker import FuncFormatter
    ax.set_xscale("log")
    ax.set_yscale("log")
    times = FuncFormatter(lambda v, _: f"{v:g}×")
    ax.yaxis.set_major_formatter(times)
    ax.yaxis.set_minor_formatter(times)
    ax.set_xlabel("spheres N")
