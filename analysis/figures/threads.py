"""reports/figures/threads.png: speedup over one thread of each build, trace and secondary-trace
configuration, with 95% bootstrap intervals, against N; the ideal and the speed goal dashed."""
from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from analysis.figures import style
from analysis.tables.threads import GOAL

NAME = "threads"


def figure(t: pd.DataFrame) -> Figure:
    """t: table_threads.table()."""
    fig, (ax,) = style.new(width=7.0, height=4.4)
    multi = t[t["threads"] > 1]
    top = int(multi["threads"].max()) if len(multi) else 2
    ax.axhline(top, color="grey", linewidth=0.9, linestyle=":", label=f"ideal on {top}")
    ax.axhline(GOAL, color="black", linewidth=0.9, linestyle="--", label=f"goal {GOAL}× on 2")
    ax.axhline(1.0, color="grey", linewidth=0.6)
    i = 0
    for (what, config, threads), s in sorted(multi.groupby(["what", "config", "threads"])):
        s = s.sort_values("n")
        err = np.vstack([s["speedup"] - s["speedup_lo"], s["speedup_hi"] - s["speedup"]])
        ax.errorbar(s["n"] * (1 + 0.03 * (i - 1)), s["speedup"], yerr=err.clip(min=0),
                    marker=style.marker(i), color=style.colour(i),
                    label=f"{what} {config}, {threads} threads")
        i += 1
    if multi["n"].nunique() <= 1 and len(multi):
        n = multi["n"].iloc[0]
        ax.set_xlim(n / 3, n * 3)
    ax.set_xscale("log")
    ax.set_ylim(0, top * 1.15)
    ax.set_xlabel("spheres N")
    ax.set_ylabel("speedup over one thread")
    ax.set_title("Every core: builds (warm), images and their diffuse rays")
    ax.legend()
    return fig
