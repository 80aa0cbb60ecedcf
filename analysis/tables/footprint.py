"""reports/tables/footprint.md: bvhlab-render's peak resident memory per N (whole runs under
/usr/bin/time): the whole process, the part that grows with N (the peak above the smallest N's
runs, paired per process) as a ratio to the homework machine's 128 MiB, and per sphere."""
from __future__ import annotations

import math

import pandas as pd

from analysis import stats
from analysis.claims.footprint import MEMORY, MIB, growing, peaks
from analysis.util import fmt

NAME = "footprint"
WELL = 0.1


def _well(e: stats.Estimate) -> bool:
    return bool(e.value > 0 and (1 - WELL) * e.value <= e.lo and e.hi <= (1 + WELL) * e.value)


def table(df: pd.DataFrame) -> pd.DataFrame:
    """One row per N: whole (bytes) [95% CI], grown (bytes above the smallest N) [95% CI], the
    grown ÷ 128 MiB and bytes per sphere (NaN at the smallest N, and where the grown memory is
    not measured to within ±WELL of itself: the noise of a few pages over a few spheres)."""
    p = peaks(df)
    first = min(p)
    rows = []
    for n in sorted(p):
        whole = stats.median_ci(p[n])
        grown = growing(p, n) if n != first else stats.Estimate(math.nan, math.nan, math.nan)
        rows.append({"n": n, "whole": whole.value, "whole_lo": whole.lo, "whole_hi": whole.hi,
                     "grown": grown.value, "grown_lo": grown.lo, "grown_hi": grown.hi,
                     "share": grown.value / MEMORY, "share_lo": grown.lo / MEMORY,
                     "share_hi": grown.hi / MEMORY,
                     "per_sphere": grown.value / n if _well(grown) else math.nan})
    return pd.DataFrame(rows)


def _mib(x: float, lo: float, hi: float) -> str:
    if math.isnan(x):
        return "–"
    return f"{fmt.sig(x / MIB)} [{fmt.sig(lo / MIB)}, {fmt.sig(hi / MIB)}]"


def markdown(t: pd.DataFrame) -> str:
    header = ["N", "whole process (MiB)", "grown with N (MiB)", "grown ÷ 128 MiB",
              "grown per sphere (B)"]
    rows = [[fmt.count(r.n), _mib(r.whole, r.whole_lo, r.whole_hi),
             _mib(r.grown, r.grown_lo, r.grown_hi), fmt.ratio_ci(r.share, r.share_lo, r.share_hi),
             fmt.sig(r.per_sphere)] for r in t.itertuples()]
    first = fmt.count(t["n"].min()) if len(t) else "–"
    return fmt.markdown_table(header, rows) + (
        f"\nGrown with N: the peak above the N = {first} runs, paired per process. MiB = 2^20 "
        "bytes.\n")
