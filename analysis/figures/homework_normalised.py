"""reports/figures/homework_normalised.png: each machine's times divided by its own N = 1 row,
so the growth with N compares across machines thirty years apart."""
from __future__ import annotations

import pandas as pd
from matplotlib.figure import Figure

from analysis.figures import style

NAME = "homework_normalised"


def normalise(t: pd.DataFrame) -> pd.DataFrame:
    """t: table_homework.table() -> machine, n, build_rel, trace_rel (machines lacking N = 1
    are left out)."""
    rows = []
    for machine, sub in t.groupby("machine", sort=False):
        one = sub[sub["n"] == 1]
        if one.empty:
            continue
        b0, t0 = float(one["build_seconds"].iloc[0]), float(one["trace_seconds"].iloc[0])
        for r in sub.sort_values("n").itertuples():
            rows.append({"machine": machine, "n": int(r.n), "build_rel": r.build_seconds / b0,
                         "trace_rel": r.trace_seconds / t0})
    return pd.DataFrame(rows, columns=["machine", "n", "build_rel", "trace_rel"])


def figure(t: pd.DataFrame) -> Figure:
    norm = normalise(t)
    fig, axes = style.new(ncols=2, width=9.0, height=4.2)
    for ax, col, what in ((axes[0], "build_rel", "preprocessing"),
                          (axes[1], "trace_rel", "ray tracing")):
        for i, (machine, sub) in enumerate(norm.groupby("machine", sort=False)):
            ax.plot(sub["n"], sub[col], marker=style.marker(i), color=style.colour(i),
                    label=machine)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("spheres N")
        ax.set_ylabel("time / time at N = 1")
        ax.set_title(f"{what}, each machine against its own N = 1")
        ax.legend(loc="upper left")
    return fig
