"""reports/figures/slab_insitu.png: trace time with each slab test in the traversal, against N,
and relative to the Williams test."""
from __future__ import annotations

import pandas as pd
from matplotlib.figure import Figure

from analysis import compare
from analysis.table_slab_insitu import BASELINE
from analysis.table_slab_micro import ORDER

NAME = "slab_insitu"


def figure(t: pd.DataFrame) -> Figure:
    """t: table_slab_insitu.table()."""
    return compare.trace_variants_figure(t, "slab", ORDER, BASELINE, "Slab tests in situ")
