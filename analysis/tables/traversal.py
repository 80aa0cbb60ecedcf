"""reports/tables/traversal.md: trace time of the homework tree by each traversal, relative to
the homework's recursive one."""
from __future__ import annotations

import pandas as pd

from analysis import stats
from analysis.tables import relative

NAME = "traversal"
BASELINE = "recursive"


def table(df: pd.DataFrame) -> pd.DataFrame:
    return stats.relative(df[df["family"] == "BM_Trace"], ["n"], "traversal", BASELINE)


def markdown(t: pd.DataFrame) -> str:
    return relative.markdown(t, ["n"], "traversal", BASELINE)
