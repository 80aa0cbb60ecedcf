"""reports/tables/partition_vs_sort.md: build time of the homework tree by quickselect (the
homework's), std::nth_element, std::sort of every subarray, and one sort per axis up front."""
from __future__ import annotations

import pandas as pd

from analysis import stats
from analysis.tables import relative

NAME = "partition_vs_sort"
BASELINE = "homework"


def table(df: pd.DataFrame) -> pd.DataFrame:
    return stats.relative(df[df["family"] == "BM_Build"], ["n"], "builder", BASELINE)


def markdown(t: pd.DataFrame) -> str:
    return relative.markdown(t, ["n"], "builder", BASELINE)
