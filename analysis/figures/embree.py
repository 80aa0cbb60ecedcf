"""reports/figures/embree.png: bvhlab against Embree 3 as ratios with 95% intervals, against
N: builds ÷ Embree's medium build, traces ÷ Embree's fastest mode; the goals dashed."""
from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from analysis.figures import style

NAME = "embree"
GOAL = {"build": 0.5, "trace": 0.8}


def _panel(ax, t: pd.DataFrame, what: str) -> None:
    sub = t[(t["what"] == what) & (t["config"] != t["base"])]  # the baseline is the 1x line
    configs = sorted(set(sub["config"]), key=lambda c: (c.startswith("embree"), c))
    ax.axhline(1.0, color="grey", linewidth=0.9, linestyle=":")
    ax.axhline(GOAL[what], color="black", linewidth=0.9, linestyle="--",
               label=f"goal {GOAL[what]}×")
    for i, config in enumerate(configs):
        s = sub[sub["config"] == config].sort_values("n")
        err = np.vstack([s["ratio"] - s["ratio_lo"], s["ratio_hi"] - s["ratio"]]).clip(min=0)
        x = s["n"] * (1 + 0.04 * (i - len(configs) / 2))
        ax.errorbar(x, s["ratio"], yerr=err, marker=style.marker(i), color=style.colour(i),
                    linestyle="-" if not config.startswith("embree") else ":", label=config)
    style.ratio_against_n(ax)
    ax.legend(fontsize=7)


def figure(t: pd.DataFrame) -> Figure:
    """t: table_embree.table()."""
    fig, (left, right) = style.new(ncols=2, width=11.0, height=4.6)
    _panel(left, t, "build")
    left.set_ylabel(f"build time ÷ {t.loc[t['what'] == 'build', 'base'].iloc[0]}")
    left.set_title("Build against Embree")
    _panel(right, t, "trace")
    right.set_ylabel("trace time ÷ Embree's fastest mode at that N")
    right.set_title("Trace against Embree (one thread)")
    return fig
