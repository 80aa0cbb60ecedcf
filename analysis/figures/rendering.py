"""reports/figures/rendering.png: the realistic render, one panel a scene family at its largest
N: each tree's cold build, primary image and diffuse rays stacked (each part's own estimate),
and the render total's estimate with its 95% interval (per process, so its centre may sit a
little off the stack's end)."""
from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from analysis.figures import style

NAME = "rendering"
PARTS = (("build", "cold build"), ("trace", "primary image"), ("secondary", "diffuse rays"))


def _panel(ax, at: pd.DataFrame) -> None:
    at = at.iloc[::-1]  # the homework tree on top
    y = np.arange(len(at))
    left = np.zeros(len(at))
    for i, (column, label) in enumerate(PARTS):
        ax.barh(y, at[column], left=left, color=style.colour(i), label=label, height=0.6)
        left = left + at[column].to_numpy()
    err = np.nan_to_num(np.vstack([at["total"] - at["total_lo"],
                                   at["total_hi"] - at["total"]])).clip(min=0)
    ax.errorbar(at["total"], y, xerr=err, fmt="none", color="black", linewidth=1)
    ax.set_yticks(y, [f"{b}\n{t}" for b, t in zip(at["builder"], at["traversal"])], fontsize=7)
    ax.set_xlabel("seconds")


def figure(t: pd.DataFrame) -> Figure:
    """t: tables.rendering.table()."""
    scenes = list(dict.fromkeys(t["scene"]))
    fig, axes = style.new(ncols=max(1, len(scenes)), width=3.4 * max(1, len(scenes)),
                          height=3.8)
    for ax, scene in zip(axes, scenes):
        at = t[t["scene"] == scene]
        at = at[at["n"] == at["n"].max()]
        _panel(ax, at)
        spp = int(at["spp"].iloc[0])
        ax.set_title(f"{scene}, N = {int(at['n'].iloc[0]):,}, {spp} spp", fontsize=9)
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=len(PARTS), fontsize=8, frameon=False)
    fig.subplots_adjust(bottom=0.25, wspace=0.6)
    return fig
