"""reports/figures/power_of_two.png: against m ÷ 2^k (N = 2^k + m; 1 is 2^(k+1), the perfect
tree as deep), one line per k: the right spine's thin-box metric, and what a ray pays, box
tests per ray and trace time relative to 2^(k+1) (with the table's intervals)."""
from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from analysis.figures import style
from analysis.stats import MORE
from analysis.tables.power_of_two import THIN_ASPECT

NAME = "power_of_two"


def _along(t: pd.DataFrame, k: int) -> pd.DataFrame:
    """The rows of k with 0 < m <= 2^k, 2^(k+1) with ratios of 1 (itself)."""
    sub = t[(t["k"] == k) & (t["m"] > 0)].sort_values("m").copy()
    end = sub["m"] == 1 << k
    for col in ("box_ratio", "box_ratio_lo", "box_ratio_hi", "trace_ratio", "trace_ratio_lo",
                "trace_ratio_hi"):
        sub.loc[end, col] = 1.0
    return sub


def figure(t: pd.DataFrame) -> Figure:
    """t: tables.power_of_two.table()."""
    fig, axes = style.new(ncols=3, width=12.0, height=4.2)
    panels = (("right_spine_aspect", "area-weighted aspect of the right spine"),
              ("box_ratio", "box tests per ray ÷ 2^(k+1)'s"),
              ("trace_ratio", "trace time ÷ 2^(k+1)'s"))
    axes[0].axhline(THIN_ASPECT, color="grey", linewidth=0.9, linestyle="--",
                    label=f"thin: aspect > {THIN_ASPECT:g}")
    for ax in axes[1:]:
        ax.axhline(1.0, color="grey", linewidth=0.9, linestyle=":")
        ax.axhline(MORE, color="grey", linewidth=0.9, linestyle="--",
                   label=f"margin: > {MORE:g}")
    for i, k in enumerate(sorted(set(t["k"]))):
        sub = _along(t, int(k))
        if sub.empty:
            continue
        x = sub["m_fraction"]
        for ax, (col, _) in zip(axes, panels):
            err = None
            if col != "right_spine_aspect":
                err = np.vstack([sub[col] - sub[f"{col}_lo"],
                                 sub[f"{col}_hi"] - sub[col]]).clip(min=0)
            ax.errorbar(x, sub[col], yerr=err, marker=style.marker(i), color=style.colour(i),
                        label=f"k = {int(k)}")
            picked = sub[sub["judged"]]
            ax.plot(picked["m_fraction"], picked[col], linestyle="none", marker="o",
                    markersize=10, markerfacecolor="none", color=style.colour(i),
                    label="judged for (g)" if i == 0 else None)
    for ax, (_, label) in zip(axes, panels):
        ax.set_xscale("log", base=2)
        ax.set_xlabel("m ÷ 2^k  (N = 2^k + m)")
        ax.set_ylabel(label)
        ax.legend()
    axes[2].set_yscale("log")
    axes[0].set_title("Thin boxes on the right")
    axes[1].set_title("Box tests a ray makes")
    level = t["ratio_level"].iloc[0] if len(t) else float("nan")
    axes[2].set_title(f"Trace time, {100 * level:.4g}% intervals")
    return fig
