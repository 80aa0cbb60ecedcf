"""reports/tables/slab_insitu.md: trace time of the homework tree with each slab test in place,
relative to the Williams test the homework's own resembled."""
from __future__ import annotations

import pandas as pd

from analysis import stats
from analysis.tables import relative

NAME = "slab_insitu"
BASELINE = "williams"


def table(df: pd.DataFrame) -> pd.DataFrame:
    return stats.relative(df[df["family"] == "BM_Trace"], ["n"], "slab", BASELINE)


def markdown(t: pd.DataFrame) -> str:
    return relative.markdown(t, ["n"], "slab", BASELINE)
