"""reports/figures/traversal.png: trace time by traversal against N, and relative to the
homework's recursive traversal."""
from __future__ import annotations

import pandas as pd
from matplotlib.figure import Figure

from analysis.figures import panels
from analysis.tables.traversal import BASELINE

NAME = "traversal"


def figure(t: pd.DataFrame, traversals: tuple[str, ...]) -> Figure:
    """t: tables.traversal.table(); traversals: the registry, for the order of the lines."""
    return panels.trace_variants_figure(t, "traversal", traversals, BASELINE, "Traversals")
