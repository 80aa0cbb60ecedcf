"""reports/figures/homework_loglog.png: preprocessing and ray-tracing time against N, log-log,
for the homework's machine and ours (medians with 95% intervals), and our whole-process times."""
from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from analysis.figures import style

NAME = "homework_loglog"


def _errors(sub: pd.DataFrame, col: str) -> np.ndarray | None:
    lo, hi = sub[col.replace("seconds", "lo")], sub[col.replace("seconds", "hi")]
    if lo.isna().all():
        return None
    return np.vstack([sub[col] - lo, hi - sub[col]]).clip(min=0)


def figure(t: pd.DataFrame, process: pd.DataFrame | None = None, host: str = "ours") -> Figure:
    """t: table_homework.table(); process: table_process_times.table() or None."""
    fig, (ax,) = style.new(width=7.0, height=4.6)
    for i, (machine, sub) in enumerate(t.groupby("machine", sort=False)):
        sub = sub.sort_values("n")
        for col, ls, what in (("build_seconds", "--", "preprocessing"),
                              ("trace_seconds", "-", "ray tracing")):
            ax.errorbar(sub["n"], sub[col], yerr=_errors(sub, col), color=style.colour(i),
                        linestyle=ls, marker=style.marker(i), label=f"{machine}: {what}")
    if process is not None and not process.empty:
        ax.plot(process["n"], process["wall_seconds"], linestyle="none", marker="x",
                color="black", label=f"{host}: whole process (/usr/bin/time)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("spheres N")
    ax.set_ylabel("time (s)")
    ax.set_title("The homework's table: build (preprocessing) and trace of a 512x512 image")
    ax.legend(loc="best")
    return fig
