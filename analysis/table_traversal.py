"""reports/tables/traversal.md: trace time of the homework tree by each traversal, relative to
the homework's recursive one."""
from __future__ import annotations

import pandas as pd

from analysis import compare, stats

NAME = "traversal"
BASELINE = "recursive"
ORDER = ["recursive", "stack", "ordered_axis", "ordered_entry"]


def table(df: pd.DataFrame) -> pd.DataFrame:
    return stats.relative(df[df["family"] == "BM_Trace"], ["n"], "traversal", BASELINE)


def markdown(t: pd.DataFrame) -> str:
    return compare.markdown(t, ["n"], "traversal", BASELINE)
