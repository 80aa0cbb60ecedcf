"""reports/figures/slab_insitu.png: trace time with each slab test in the traversal, against N,
and relative to the Williams test."""
from __future__ import annotations

import pandas as pd
from matplotlib.figure import Figure

from analysis import compare, style
from analysis.table_slab_insitu import BASELINE
from analysis.table_slab_micro import ORDER

NAME = "slab_insitu"


def figure(t: pd.DataFrame) -> Figure:
    """t: table_slab_insitu.table()."""
    order = [s for s in ORDER if s in set(t["slab"])] + sorted(set(t["slab"]) - set(ORDER))
    fig, (left, right) = style.new(ncols=2, width=10.0, height=4.2)
    compare.absolute_panel(left, t, "n", "slab", scale=1e3, order=order, offset=0.02)
    left.set_yscale("log")
    style.label_log_minor(left)
    compare.x_axis(left, t, "n", "slab", "spheres N", order=order)
    left.set_ylabel("trace time of the image (ms)")
    left.set_title("Slab tests in situ")
    left.legend()
    compare.ratio_panel(right, t, "n", "slab", BASELINE, order=order, offset=0.02)
    compare.x_axis(right, t, "n", "slab", "spheres N", order=order)
    right.set_ylabel(f"trace time ÷ {BASELINE}")
    right.set_title(f"Relative to {BASELINE}")
    right.legend()
    return fig
