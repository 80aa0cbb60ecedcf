"""Panels shared by the figures that compare variants against a named baseline: the absolute
value and the ratio to the baseline, against N or another x."""
from __future__ import annotations

from typing import Callable

import numpy as np
import pandas as pd

from analysis.figures import style
from analysis.util import fmt


def _positions(rel: pd.DataFrame, x: str, names: list, i: int, sub: pd.DataFrame,
               offset: float) -> object:
    """Where variant i's points go: at their x (spread by `offset`), or at slot i when every
    point shares one x, so a single N becomes a categorical axis of the variants."""
    if rel[x].nunique() == 1:
        return np.full(len(sub), float(i))
    return sub[x] * (1 + offset * (i - len(names) / 2)) if offset else sub[x]


def absolute_panel(ax, rel: pd.DataFrame, x: str, variant: str, scale: float = 1.0,
                   per_x: bool = False, order: list | None = None, offset: float = 0.0) -> None:
    """Medians with intervals against x, one line per variant; scaled, or per unit of x."""
    names = order or sorted(set(rel[variant]), key=str)
    for i, name in enumerate(names):
        sub = rel[rel[variant] == name].sort_values(x)
        if sub.empty:
            continue
        f = scale / sub[x] if per_x else scale
        err = np.vstack([(sub["median"] - sub["lo"]) * f, (sub["hi"] - sub["median"]) * f])
        ax.errorbar(_positions(rel, x, names, i, sub, offset), sub["median"] * f,
                    yerr=err.clip(min=0), marker=style.marker(i), color=style.colour(i),
                    label=str(name))


def ratio_panel(ax, rel: pd.DataFrame, x: str, variant: str, baseline: object,
                order: list | None = None, offset: float = 0.0) -> None:
    """Ratio to the baseline with intervals against x, one line per variant (baseline as 1)."""
    names = order or sorted(set(rel[variant]), key=str)
    ax.axhline(1.0, color="grey", linewidth=0.9, linestyle=":")
    for i, name in enumerate(names):
        if name == baseline:
            continue
        sub = rel[rel[variant] == name].sort_values(x)
        if sub.empty:
            continue
        err = np.vstack([sub["ratio"] - sub["ratio_lo"], sub["ratio_hi"] - sub["ratio"]])
        ax.errorbar(_positions(rel, x, names, i, sub, offset), sub["ratio"],
                    yerr=err.clip(min=0), marker=style.marker(i), color=style.colour(i),
                    label=f"{name} ÷ {baseline}")


def x_axis(ax, rel: pd.DataFrame, x: str, variant: str, label: str, log: bool = True,
           order: list | None = None, x_text: Callable[[object], str] = fmt.count) -> None:
    """Labels the x axis: log (or linear) in x, or the variants' names when x is one value."""
    if rel[x].nunique() == 1:
        names = order or sorted(set(rel[variant]), key=str)
        ax.set_xticks(range(len(names)), [str(n) for n in names], rotation=20)
        ax.set_xlim(-0.5, len(names) - 0.5)
        ax.set_xlabel(f"{variant.replace('_', ' ')} ({label} = {x_text(rel[x].iloc[0])})")
        return
    if log:
        ax.set_xscale("log")
    ax.set_xlabel(label)


def trace_variants_figure(t: pd.DataFrame, variant: str, known: list, baseline: object,
                          title: str):
    """Trace time of each variant against N (log) beside its ratio to the baseline: the figure
    of every experiment that compares variants of one trace."""
    order = [v for v in known if v in set(t[variant])] + sorted(set(t[variant]) - set(known))
    fig, (left, right) = style.new(ncols=2, width=10.0, height=4.2)
    absolute_panel(left, t, "n", variant, scale=1e3, order=order, offset=0.02)
    left.set_yscale("log")
    style.label_log_minor(left)
    x_axis(left, t, "n", variant, "spheres N", order=order)
    left.set_ylabel("trace time of the image (ms)")
    left.set_title(title)
    left.legend()
    ratio_panel(right, t, "n", variant, baseline, order=order, offset=0.02)
    x_axis(right, t, "n", variant, "spheres N", order=order)
    right.set_ylabel(f"trace time ÷ {baseline}")
    right.set_title(f"Relative to {baseline}")
    right.legend()
    return fig
