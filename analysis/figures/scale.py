"""reports/figures/scale.png: each structure's whole-process peak against N, measured (medians,
95% intervals) and along its line peak = c + s·N out to where it meets this machine's memory,
or to the most spheres the tool takes (dashed: an extrapolation), beside the homework's 128 MiB
and its 500,000 spheres."""
from __future__ import annotations

import math

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from analysis import stats
from analysis.claims.footprint import MEMORY, peaks
from analysis.figures import style
from analysis.tables.scale import HOMEWORK_N

NAME = "scale"
GIB = 2.0 ** 30


def figure(df: pd.DataFrame, t: pd.DataFrame, memory_bytes: float) -> Figure:
    """df: scale.json's frame; t: tables.scale.table() of it."""
    fig, (ax,) = style.new()
    for i, r in enumerate(t.itertuples()):
        p = peaks(df[df["builder"] == r.builder])
        ns = sorted(p)
        est = [stats.median_ci(p[n]) for n in ns]
        y = np.array([e.value for e in est]) / GIB
        err = np.vstack([[e.value - e.lo for e in est], [e.hi - e.value for e in est]]) / GIB
        ax.errorbar(ns, y, yerr=np.nan_to_num(err).clip(min=0), marker=style.marker(i),
                    color=style.colour(i), linestyle="none",
                    label=f"{r.builder}: {r.slope:.3g} B a sphere")
        if not math.isnan(r.largest) and r.slope > 0:
            line = np.geomspace(ns[0], r.largest, 50)
            ax.plot(line, (r.fixed + r.slope * line) / GIB, color=style.colour(i),
                    linestyle="--", linewidth=1.0)
    if not math.isnan(memory_bytes):
        ax.axhline(memory_bytes / GIB, color="black", linewidth=1.0,
                   label=f"this machine's memory, {memory_bytes / GIB:.3g} GiB")
    ax.axhline(MEMORY / GIB, color="grey", linewidth=1.0, label="128 MiB (the homework's machine)")
    ax.axvline(HOMEWORK_N, color="grey", linestyle=":", linewidth=0.8,
               label=f"N = {HOMEWORK_N:,} (the homework's largest)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("spheres N")
    ax.set_ylabel("peak resident memory (GiB)")
    ax.set_title("How far each structure scales (dashed: extrapolated)")
    ax.legend(fontsize=7)
    return fig
