"""reports/figures/secondary.png: the diffuse secondary rays, one panel a query: each
configuration's trace time ÷ Embree's fastest at that N (one thread, the goal's spp), with 95%
intervals, against N; Embree's own lines dotted, the goal dashed."""
from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from analysis.figures import style
from analysis.tables.secondary import EMBREE, GOAL_EMBREE, GOAL_SPP, QUERIES

NAME = "secondary"


def _panel(ax, t: pd.DataFrame, query: str) -> None:
    sub = t[(t["query"] == query) & (t["threads"] == 1)]
    spp = GOAL_SPP if (sub["spp"] == GOAL_SPP).any() else int(sub["spp"].min())
    sub = sub[(sub["spp"] == spp) & (sub["config"] != sub["embree"])]
    configs = sorted(set(sub["config"]), key=lambda c: (c.startswith(EMBREE), c))
    ax.axhline(1.0, color="grey", linewidth=0.9, linestyle=":")
    ax.axhline(GOAL_EMBREE, color="black", linewidth=0.9, linestyle="--",
               label=f"goal {GOAL_EMBREE}×")
    for i, config in enumerate(configs):
        s = sub[sub["config"] == config].sort_values("n")
        # No bar where one process is all an interval has (NaN).
        err = np.nan_to_num(np.vstack([s["ratio"] - s["ratio_lo"],
                                       s["ratio_hi"] - s["ratio"]])).clip(min=0)
        x = s["n"] * (1 + 0.04 * (i - len(configs) / 2))
        ax.errorbar(x, s["ratio"], yerr=err, marker=style.marker(i), color=style.colour(i),
                    linestyle=":" if config.startswith(EMBREE) else "-", label=config)
    style.ratio_against_n(ax)
    ax.set_title(f"{QUERIES[query]}, {spp} rays a hit pixel, one thread")


def figure(t: pd.DataFrame) -> Figure:
    """t: table_secondary.table()."""
    fig, axes = style.new(ncols=len(QUERIES), width=11.0, height=6.2)
    for ax, query in zip(axes, QUERIES):
        _panel(ax, t, query)
    axes[0].set_ylabel("trace time ÷ Embree's fastest at that N")
    # One legend for both panels, below them: the same configurations in each.
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=3, fontsize=7, frameon=False)
    fig.subplots_adjust(bottom=0.24)
    return fig
