"""reports/figures/traversal.png: trace time by traversal against N, and relative to the
homework's recursive traversal."""
from __future__ import annotations

import pandas as pd
from matplotlib.figure import Figure

from analysis import compare
from analysis.table_traversal import BASELINE, ORDER

NAME = "traversal"


def figure(t: pd.DataFrame) -> Figure:
    """t: table_traversal.table()."""
    return compare.trace_variants_figure(t, "traversal", ORDER, BASELINE, "Traversals")
