"""reports/figures/build_modes.png: build time per sphere in each memory mode, and the share of
the cold builds spent on page faults (1 - warm / cold), against N."""
from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from analysis.figures import style
from analysis.tables.build_modes import MODES

NAME = "build_modes"


def figure(t: pd.DataFrame) -> Figure:
    """t: table_build_modes.table()."""
    fig, (left, right) = style.new(ncols=2, width=9.5, height=4.2)
    for i, mode in enumerate(m for m in MODES if m in set(t["mode"])):
        sub = t[t["mode"] == mode].sort_values("n")
        per = 1e9 / sub["n"]
        err = np.vstack([(sub["median"] - sub["lo"]) * per, (sub["hi"] - sub["median"]) * per])
        left.errorbar(sub["n"], sub["median"] * per, yerr=err, marker=style.marker(i),
                      color=style.colour(i), label=mode)
        if mode != "warm" and sub["fault_share"].notna().any():
            s = sub.dropna(subset=["fault_share"])
            err = np.vstack([s["fault_share"] - s["share_lo"], s["share_hi"] - s["fault_share"]])
            right.errorbar(s["n"], 100 * s["fault_share"], yerr=100 * err.clip(min=0),
                           marker=style.marker(i), color=style.colour(i), label=mode)
    left.set_xscale("log")
    left.set_yscale("log")
    style.label_log_minor(left)
    left.set_xlabel("spheres N")
    left.set_ylabel("build time per sphere (ns)")
    left.set_title("Build time by memory mode")
    left.legend()
    right.set_xscale("log")
    right.axhline(0, color="grey", linewidth=0.8)
    right.set_xlabel("spheres N")
    right.set_ylabel("page-fault share of the build (%)")
    right.set_title("1 − warm / cold")
    if right.get_legend_handles_labels()[0]:
        right.legend()
    return fig
