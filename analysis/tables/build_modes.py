"""reports/tables/build_modes.md: the build in fresh memory with huge pages (cold), fresh memory
with 4 KiB pages (cold4k) and reused buffers (warm); the share of a cold build spent meeting new
memory (page faults) is 1 - warm / cold."""
from __future__ import annotations

import pandas as pd

from analysis import stats
from analysis.util import fmt

NAME = "build_modes"
MODES = ("cold", "cold4k", "warm")


def table(df: pd.DataFrame) -> pd.DataFrame:
    """One row per N and mode: median and interval; for cold modes the fault share and interval."""
    build = df[df["family"] == "BM_Build"]
    rows = []
    for n, g in build.groupby("n", sort=True):
        warm = g.loc[g["mode"] == "warm", "seconds"]
        for mode in [m for m in MODES if m in set(g["mode"])]:
            s = g.loc[g["mode"] == mode, "seconds"]
            e = stats.median_ci(s)
            row = {"n": int(n), "mode": mode, "median": e.value, "lo": e.lo, "hi": e.hi,
                   "fault_share": float("nan"), "share_lo": float("nan"),
                   "share_hi": float("nan")}
            if mode != "warm" and not warm.empty:
                r = stats.ratio_ci(warm, s)
                row.update(fault_share=1 - r.value, share_lo=1 - r.hi, share_hi=1 - r.lo)
            rows.append(row)
    return pd.DataFrame(rows)


def markdown(t: pd.DataFrame) -> str:
    modes = [m for m in MODES if m in set(t["mode"])]
    cold = [m for m in modes if m != "warm"]
    header = ["N"] + [f"{m} build" for m in modes] + [f"page-fault share ({m})" for m in cold]
    rows = []
    for n, g in t.groupby("n", sort=True):
        by = {r.mode: r for r in g.itertuples()}
        row = [fmt.count(n)]
        row += [fmt.seconds_ci(by[m].median, by[m].lo, by[m].hi) if m in by else "–" for m in modes]
        row += [fmt.percent_ci(by[m].fault_share, by[m].share_lo, by[m].share_hi)
                if m in by else "–" for m in cold]
        rows.append(row)
    return fmt.markdown_table(header, rows)
