"""reports/figures/footprint.png: bvhlab-render's peak resident memory against N, the whole
process and the part that grows with N (where measured above none), beside the homework
machine's 128 MiB and claim (k)'s half of it; dotted, N = 1,000,000."""
from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from analysis.claims.footprint import AT_N, FITS, MEMORY, MIB
from analysis.figures import style

NAME = "footprint"


def figure(t: pd.DataFrame) -> Figure:
    """t: tables.footprint.table()."""
    fig, (ax,) = style.new()
    for i, (col, label) in enumerate((("whole", "whole process"), ("grown", "grown with N"))):
        # the grown part only where measured above none: a few pages of noise has no log
        s = t[t[col].notna() & (t[f"{col}_lo"].fillna(t[col]) > 0)].sort_values("n")
        if s.empty:
            continue
        err = np.vstack([s[col] - s[f"{col}_lo"], s[f"{col}_hi"] - s[col]]) / MIB
        ax.errorbar(s["n"], s[col] / MIB, yerr=np.nan_to_num(err).clip(min=0),
                    marker=style.marker(i), color=style.colour(i), label=label)
    ax.axhline(MEMORY / MIB, color="black", linewidth=1.0, label="128 MiB (the homework's machine)")
    ax.axhline(FITS * MEMORY / MIB, color="grey", linestyle="--", linewidth=1.0,
               label=f"{FITS:g} × 128 MiB")
    ax.axvline(AT_N, color="grey", linestyle=":", linewidth=0.8)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("spheres N")
    ax.set_ylabel("peak resident memory (MiB)")
    ax.set_title("bvhlab-render's footprint against 128 MiB")
    ax.legend()
    return fig
