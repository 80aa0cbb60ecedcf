"""reports/figures/partition_vs_sort.png: build time per sphere by partitioning method, and each
method's time relative to the homework's quickselect, against N."""
from __future__ import annotations

import pandas as pd
from matplotlib.figure import Figure

from analysis.figures import panels, style
from analysis.load.registries import ordered
from analysis.tables.partition_vs_sort import BASELINE

NAME = "partition_vs_sort"


def figure(t: pd.DataFrame, builders: tuple[str, ...]) -> Figure:
    """t: tables.partition_vs_sort.table(); builders: the registry, for the order of the lines."""
    order = ordered(t["builder"], builders)
    fig, (left, right) = style.new(ncols=2, width=10.0, height=4.2)
    panels.absolute_panel(left, t, "n", "builder", scale=1e9, per_x=True, order=order)
    panels.x_axis(left, t, "n", "builder", "spheres N", order=order)
    left.set_ylabel("build time per sphere (ns)")
    left.set_title("Warm build of the same tree")
    left.legend()
    panels.ratio_panel(right, t, "n", "builder", BASELINE, order=order)
    panels.x_axis(right, t, "n", "builder", "spheres N", order=order)
    right.set_ylabel(f"build time ÷ {BASELINE} (quickselect)")
    right.set_title("Relative to the homework's partitioning")
    right.legend()
    return fig
