"""reports/figures/break_even.png: per scene family at its largest N, the modelled total time
B + k·T of each builder against the samples per pixel k, the break-even points marked."""
from __future__ import annotations

import math

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from analysis.figures import style
from analysis.util import fmt
from analysis.tables.break_even import BASELINE, SPP, largest

NAME = "break_even"


def _panel(ax, t: pd.DataFrame, scene: str) -> None:
    at = t[t["scene"] == scene]
    at = at[at["n"] == at["n"].max()]
    k = np.geomspace(0.5, SPP[-1] * 2, 200)
    builders = sorted(set(at["builder"]), key=lambda b: (b != BASELINE, b))
    for i, b in enumerate(builders):
        r = at[at["builder"] == b].iloc[0]
        k_star = "" if b == BASELINE else \
            f", k* = {'never' if math.isinf(r.k_star) else fmt.sig(r.k_star, 2)}"
        ax.plot(k, r.build + k * r.trace, color=style.colour(i),
                label=f"{b} ({r.traversal}){k_star}")
        ax.plot(SPP, [r[f"total_{s}"] for s in SPP], marker=style.marker(i),
                color=style.colour(i), linestyle="none")
        if b != BASELINE and math.isfinite(r.k_star) and r.k_star >= 1:
            ax.axvline(r.k_star, color=style.colour(i), linestyle=":", linewidth=1)
            ax.annotate(f"k* = {fmt.sig(r.k_star, 2)}", (r.k_star, r.build + r.k_star * r.trace),
                        fontsize=7, textcoords="offset points", xytext=(4, -10))
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xticks(SPP, [str(s) for s in SPP])
    ax.set_xlabel("samples per pixel k (images of primary rays)")
    ax.set_ylabel("build + k · trace (s)")
    ax.set_title(f"{scene}, N = {fmt.count(at['n'].iloc[0])}")
    ax.legend(fontsize=7)


def figure(t: pd.DataFrame) -> Figure:
    """t: table_break_even.table()."""
    scenes = list(largest(t))
    cols = 2 if len(scenes) > 1 else 1
    rows = math.ceil(len(scenes) / cols)
    fig, axes = style.new(ncols=cols, nrows=rows, width=5.2 * cols, height=3.8 * rows)
    for ax, scene in zip(axes, scenes):
        _panel(ax, t, scene)
    for ax in axes[len(scenes):]:
        ax.set_visible(False)
    return fig
