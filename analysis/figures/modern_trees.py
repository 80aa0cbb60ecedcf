"""reports/figures/modern_trees.png: today's trees beside the homework's: build (+ collapse)
time per sphere against N, trace time at the largest N by builder and traversal, and SAH cost
and EPO against the trace time of each tree at its fastest traversal."""
from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from analysis.figures import style
from analysis.util import fmt
from analysis.tables.modern_trees import BASELINE, trees

NAME = "modern_trees"


def _builders(t: pd.DataFrame) -> list[str]:
    return sorted(set(t["builder"]), key=lambda b: (b != BASELINE, b))


def _build(ax, t: pd.DataFrame) -> None:
    for i, b in enumerate(_builders(t)):
        s = t[t["builder"] == b].groupby("n").first().reset_index()
        total = s["build"] + s["collapse"].fillna(0)
        ax.plot(s["n"], s["build"] / s["n"] * 1e9, marker=style.marker(i), color=style.colour(i),
                label=f"{b}: build")
        if s["collapse"].notna().any():
            ax.plot(s["n"], total / s["n"] * 1e9, marker=style.marker(i), color=style.colour(i),
                    linestyle="--", label=f"{b}: + collapse")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("spheres N")
    ax.set_ylabel("ns per sphere")
    ax.set_title("Build")
    ax.legend(fontsize=7)


def _trace(ax, t: pd.DataFrame) -> None:
    at = t[t["n"] == t["n"].max()]
    travs = sorted(set(at["traversal"]))
    builders = _builders(at)
    width = 0.8 / len(travs)
    for j, trav in enumerate(travs):
        s = at[at["traversal"] == trav].set_index("builder").reindex(builders)
        err = np.vstack([s["trace"] - s["trace_lo"], s["trace_hi"] - s["trace"]]) * 1e3
        ax.bar(np.arange(len(builders)) + (j - (len(travs) - 1) / 2) * width, s["trace"] * 1e3,
               width, yerr=np.nan_to_num(err).clip(min=0), color=style.colour(j), label=trav)
    ax.set_xticks(range(len(builders)), builders, rotation=15)
    ax.set_ylabel("trace time of the image (ms)")
    ax.set_title(f"Trace, N = {fmt.count(at['n'].iloc[0])}")
    ax.set_ylim(0, float(at["trace_hi"].max()) * 1e3 * 1.35)
    ax.legend(fontsize=7, ncol=3, loc="upper center")


def _quality(ax, t: pd.DataFrame) -> None:
    b = trees(t)
    base = b[b["builder"] == BASELINE]
    ref = base.iloc[0] if len(base) else b.iloc[-1]
    for i, (q, label) in enumerate((("sah_cost", "SAH cost"), ("epo", "EPO"))):
        ax.plot(b["trace"] * 1e3, b[q] / ref[q], marker=style.marker(i), color=style.colour(i),
                linestyle="none", markersize=7, label=f"{label} ÷ {ref.builder}'s")
    for r in b.itertuples():
        ax.annotate(r.builder, (r.trace * 1e3, r.epo / ref.epo), fontsize=7,
                    textcoords="offset points", xytext=(4, 4))
    ax.set_xlabel("trace time at the fastest traversal (ms)")
    ax.set_ylabel("quality metric ÷ the homework tree's")
    ax.set_title(f"Do SAH and EPO rank the trees? N = {fmt.count(b['n'].iloc[0])}")
    ax.legend(fontsize=7)


def figure(t: pd.DataFrame) -> Figure:
    """t: table_modern_trees.table()."""
    fig, (a, b, c) = style.new(ncols=3, width=14.0, height=4.6)
    _build(a, t)
    _trace(b, t)
    _quality(c, t)
    return fig
