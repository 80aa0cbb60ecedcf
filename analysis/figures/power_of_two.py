"""reports/figures/power_of_two.png: SAH cost, box tests per ray and trace time against N, with
N = 2^k, 2^k + 1 and 1.5 * 2^k marked apart."""
from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from analysis.figures import style

NAME = "power_of_two"
KINDS = (("2^k", "o", "$2^k$"), ("2^k+1", "^", "$2^k+1$"), ("1.5*2^k", "s", r"$1.5\cdot 2^k$"),
         ("other", "x", "other N"))


def figure(t: pd.DataFrame) -> Figure:
    """t: table_power_of_two.table()."""
    fig, axes = style.new(ncols=3, width=12.0, height=4.0)
    panels = (("sah_cost", "SAH cost (expected tests per ray)", 1.0),
              ("box_tests_per_ray", "box tests per ray (measured)", 1.0),
              ("trace", "trace time of the image (ms)", 1e3))
    t = t.sort_values("n")
    for ax, (col, label, scale) in zip(axes, panels):
        ax.plot(t["n"], t[col] * scale, color="lightgrey", linewidth=1.0, zorder=1)
        for i, (k, mk, text) in enumerate(KINDS):
            sub = t[t["kind"] == k]
            if sub.empty:
                continue
            err = None
            if col == "trace":
                err = np.vstack([sub["trace"] - sub["trace_lo"],
                                 sub["trace_hi"] - sub["trace"]]).clip(min=0) * scale
            ax.errorbar(sub["n"], sub[col] * scale, yerr=err, linestyle="none", marker=mk,
                        color=style.colour(i), label=text, zorder=2)
        ax.set_xscale("log", base=2)
        ax.set_xlabel("spheres N")
        ax.set_ylabel(label)
        ax.legend()
    axes[0].set_title("Tree quality")
    axes[1].set_title("What a ray pays")
    axes[2].set_title("Medians, 95% intervals")
    return fig
