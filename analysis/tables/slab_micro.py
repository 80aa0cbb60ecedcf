"""reports/tables/slab_micro.md: time per ray-box test of each slab test over a fixed batch of
ray-box pairs, at each hit rate, relative to Williams et al.'s branch-minimised test."""
from __future__ import annotations

import pandas as pd

from analysis import stats
from analysis.tables import relative
from analysis.util import fmt

NAME = "slab_micro"
BASELINE = "williams"


def per_test(df: pd.DataFrame) -> pd.DataFrame:
    """BM_SlabBatch rows with seconds_per_test = seconds per iteration / pairs in the batch."""
    rows = df[df["family"] == "BM_SlabBatch"]
    return rows.assign(seconds_per_test=rows["seconds"] / rows["pairs"])


def table(df: pd.DataFrame) -> pd.DataFrame:
    return stats.relative(per_test(df), ["hit_rate"], "slab", BASELINE, value="seconds_per_test")


def markdown(t: pd.DataFrame) -> str:
    return relative.markdown(t, ["hit_rate"], "slab", BASELINE, value_label="per test [95% CI]",
                            by_fmt={"hit_rate": lambda h: f"{fmt.number(h)}%"})
