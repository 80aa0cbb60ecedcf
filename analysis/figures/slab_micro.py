"""reports/figures/slab_micro.png: nanoseconds per ray-box test against the share of pairs that
hit, for each slab test, and relative to the Williams test."""
from __future__ import annotations

import pandas as pd
from matplotlib.figure import Figure

from analysis.figures import panels, style
from analysis.load.registries import ordered
from analysis.tables.slab_micro import BASELINE
from analysis.util import fmt

NAME = "slab_micro"


def figure(t: pd.DataFrame, slabs: tuple[str, ...]) -> Figure:
    """t: tables.slab_micro.table(); slabs: the registry, for the order of the lines."""
    order = ordered(t["slab"], slabs)
    fig, (left, right) = style.new(ncols=2, width=10.0, height=4.2)
    panels.absolute_panel(left, t, "hit_rate", "slab", scale=1e9, order=order, offset=0.01)
    panels.x_axis(left, t, "hit_rate", "slab", "ray-box pairs that hit (%)", log=False,
                   order=order, x_text=fmt.number)
    left.set_ylabel("time per box test (ns)")
    left.set_title("Box test over a fixed batch")
    left.set_ylim(bottom=0)
    left.legend()
    panels.ratio_panel(right, t, "hit_rate", "slab", BASELINE, order=order, offset=0.01)
    panels.x_axis(right, t, "hit_rate", "slab", "ray-box pairs that hit (%)", log=False,
                   order=order, x_text=fmt.number)
    right.set_ylabel(f"time ÷ {BASELINE}")
    right.set_title(f"Relative to {BASELINE}")
    right.legend()
    return fig
