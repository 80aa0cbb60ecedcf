"""reports/figures/split_axis.png: longest-axis cuts relative to the homework's cycling axes:
build, trace and total time ratios with 95% intervals, and the SAH cost ratio, against N."""
from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from analysis.figures import style
from analysis.tables.split_axis import BASELINE

NAME = "split_axis"


def figure(t: pd.DataFrame) -> Figure:
    """t: table_split_axis.table()."""
    fig, (ax,) = style.new(width=7.0, height=4.4)
    ax.axhline(1.0, color="grey", linewidth=0.9, linestyle=":")
    for builder in sorted(set(t["builder"]) - {BASELINE}):
        sub = t[t["builder"] == builder].sort_values("n")
        base = t[t["builder"] == BASELINE].set_index("n")["sah_cost"]
        for i, (what, label) in enumerate((("build", "build (cold)"), ("trace", "trace"),
                                           ("total", "build + trace"))):
            r, lo, hi = sub[f"{what}_ratio"], sub[f"{what}_ratio_lo"], sub[f"{what}_ratio_hi"]
            err = np.vstack([r - lo, hi - r]).clip(min=0)
            ax.errorbar(sub["n"] * (1 + 0.04 * (i - 1)), r, yerr=err, marker=style.marker(i),
                        color=style.colour(i), label=f"{builder}: {label}")
        sah = sub["sah_cost"].to_numpy() / base.reindex(sub["n"]).to_numpy()
        ax.plot(sub["n"], sah, color="black", linestyle="--", marker="x",
                label=f"{builder}: SAH cost")
    ax.set_xscale("log")
    ax.set_xlabel("spheres N")
    ax.set_ylabel(f"ratio to {BASELINE} (cycling x, y, z)")
    ax.set_title("Cutting along the longest axis")
    ax.legend()
    return fig
