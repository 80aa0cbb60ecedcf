"""reports/figures/traversal.png: trace time by traversal against N, and relative to the
homework's recursive traversal."""
from __future__ import annotations

import pandas as pd
from matplotlib.figure import Figure

from analysis import compare, style
from analysis.table_traversal import BASELINE, ORDER

NAME = "traversal"


def figure(t: pd.DataFrame) -> Figure:
    """t: table_traversal.table()."""
    order = [s for s in ORDER if s in set(t["traversal"])] + \
        sorted(set(t["traversal"]) - set(ORDER))
    fig, (left, right) = style.new(ncols=2, width=10.0, height=4.2)
    compare.absolute_panel(left, t, "n", "traversal", order=order, offset=0.02, scale=1e3)
    left.set_yscale("log")
    style.label_log_minor(left)
    compare.x_axis(left, t, "n", "traversal", "spheres N", order=order)
    left.set_ylabel("trace time of the image (ms)")
    left.set_title("Traversals")
    left.legend()
    compare.ratio_panel(right, t, "n", "traversal", BASELINE, order=order, offset=0.02)
    compare.x_axis(right, t, "n", "traversal", "spheres N", order=order)
    right.set_ylabel(f"trace time ÷ {BASELINE}")
    right.set_title(f"Relative to {BASELINE}")
    right.legend()
    return fig
