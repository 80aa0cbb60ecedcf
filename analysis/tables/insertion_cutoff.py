"""reports/tables/insertion_cutoff.md: build time for each insertion-sort breakpoint, and
quickselect alone on random keys, relative to the homework's breakpoint of 8."""
from __future__ import annotations

import pandas as pd

from analysis import stats
from analysis.tables import relative

NAME = "insertion_cutoff"
BASELINE = 8
WHAT = {"BM_Build": "build", "BM_Select": "quickselect alone"}


def table(df: pd.DataFrame) -> pd.DataFrame:
    rows = df[df["family"].isin(list(WHAT))].assign(what=lambda d: d["family"].map(WHAT))
    return stats.relative(rows, ["what", "n"], "cutoff", BASELINE)


def markdown(t: pd.DataFrame) -> str:
    return relative.markdown(t, ["what", "n"], "cutoff", BASELINE)
