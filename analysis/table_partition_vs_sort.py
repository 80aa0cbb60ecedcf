"""reports/tables/partition_vs_sort.md: build time of the homework tree by quickselect (the
homework's), std::nth_element, std::sort of every subarray, and one sort per axis up front."""
from __future__ import annotations

import pandas as pd

from analysis import compare, stats

NAME = "partition_vs_sort"
BASELINE = "homework"
ORDER = ["homework", "nth_element", "sort", "presort"]


def table(df: pd.DataFrame) -> pd.DataFrame:
    return stats.relative(df[df["family"] == "BM_Build"], ["n"], "builder", BASELINE)


def markdown(t: pd.DataFrame) -> str:
    return compare.markdown(t, ["n"], "builder", BASELINE)
