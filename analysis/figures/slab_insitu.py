"""reports/figures/slab_insitu.png: trace time with each slab test in the traversal, against N,
and relative to the Williams test."""
from __future__ import annotations

import pandas as pd
from matplotlib.figure import Figure

from analysis.figures import panels
from analysis.tables.slab_insitu import BASELINE

NAME = "slab_insitu"


def figure(t: pd.DataFrame, slabs: tuple[str, ...]) -> Figure:
    """t: tables.slab_insitu.table(); slabs: the registry, for the order of the lines."""
    return panels.trace_variants_figure(t, "slab", slabs, BASELINE, "Slab tests in situ")
