"""reports/figures/insertion_cutoff.png: build time against the insertion-sort breakpoint,
relative to the homework's 8, one line per N with 95% intervals; quickselect alone dashed."""
from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.figure import Figure
from matplotlib.ticker import FixedLocator, NullFormatter, ScalarFormatter

from analysis.figures import style
from analysis.util import fmt
from analysis.tables.insertion_cutoff import BASELINE

NAME = "insertion_cutoff"


def figure(t: pd.DataFrame, tuned: int | None = None) -> Figure:
    """t: table_insertion_cutoff.table(); tuned: the chosen cutoff, marked if given."""
    fig, (ax,) = style.new(width=7.5, height=4.6)
    ax.axhline(1.0, color="grey", linewidth=0.9, linestyle=":")
    for j, (what, ls) in enumerate((("build", "-"), ("quickselect alone", "--"))):
        for i, (n, sub) in enumerate(t[t["what"] == what].groupby("n", sort=True)):
            sub = sub.sort_values("cutoff")
            err = np.vstack([sub["ratio"] - sub["ratio_lo"], sub["ratio_hi"] - sub["ratio"]])
            ax.errorbar(sub["cutoff"] * (1 + 0.03 * (i + 3 * j)), sub["ratio"],
                        yerr=err.clip(min=0), color=style.colour(i), linestyle=ls,
                        marker=style.marker(i), fillstyle="full" if j == 0 else "none",
                        label=f"{what}, N = {fmt.count(n)}")
    if tuned is not None:
        ax.axvline(tuned, color="black", linewidth=1.0, linestyle="-.",
                   label=f"tuned cutoff = {tuned}")
    ax.set_xscale("log", base=2)
    cutoffs = sorted(set(t["cutoff"]))
    ax.xaxis.set_major_locator(FixedLocator(cutoffs))
    ax.xaxis.set_major_formatter(ScalarFormatter())
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.set_xlabel("insertion-sort breakpoint (subarray size)")
    ax.set_ylabel(f"time ÷ time at breakpoint {BASELINE}")
    ax.set_title("Insertion-sort breakpoint: medians and 95% intervals")
    ax.legend(fontsize=7.5)
    return fig
