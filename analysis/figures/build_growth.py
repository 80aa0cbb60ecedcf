"""reports/figures/build_growth.png: left, the build's time per N·lg2 N against N with each
mode's fit t = a·N lg2 N + b·N; right, the residual ratio t / fit at the fitted N, with claim
(j)'s band. N below the fit range are hollow on the left: shown, not judged."""
from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from analysis.claims.scaling import BAND, N_FIT_MIN
from analysis.figures import style
from analysis.stats import growth

NAME = "build_growth"


def figure(t: pd.DataFrame) -> Figure:
    """t: tables.build_growth.table()."""
    fig, (left, right) = style.new(ncols=2, width=9.5, height=4.2)
    for i, mode in enumerate(dict.fromkeys(t["mode"])):
        sub = t[(t["mode"] == mode) & t["per_nlogn"].notna()].sort_values("n")
        c = style.colour(i)
        for fitted, face in ((True, c), (False, "white")):
            s = sub[sub["fitted"] == fitted]
            if s.empty:
                continue
            per = 1e9 / growth.nlogn(s["n"].to_numpy())
            err = np.vstack([(s["median"] - s["lo"]) * per, (s["hi"] - s["median"]) * per])
            left.errorbar(s["n"], s["median"] * per, yerr=np.nan_to_num(err), color=c,
                          marker=style.marker(i), markerfacecolor=face, linestyle="none",
                          label=mode if fitted else None)
            if fitted:
                right.plot(s["n"], s["ratio"], color=c, marker=style.marker(i), label=mode)
        a, b = float(sub["a"].iloc[0]), float(sub["b"].iloc[0])
        if np.isfinite(a):
            n = np.geomspace(N_FIT_MIN, sub["n"].max(), 200)
            fit = a + b / np.log2(n)
            keep = fit > 0
            left.plot(n[keep], 1e9 * fit[keep], color=c, linestyle="--", linewidth=1.0)
    right.axhspan(1 / (1 + BAND), 1 + BAND, color="grey", alpha=0.15,
                  label=f"±{BAND:.0%} band")
    right.axhline(1.0, color="grey", linewidth=0.8)
    for ax in (left, right):
        ax.set_xscale("log")
        ax.axvline(N_FIT_MIN, color="grey", linestyle=":", linewidth=0.8)
        ax.set_xlabel("spheres N")
    left.set_yscale("log")
    style.label_log_minor(left)
    left.set_ylabel("build time ÷ (N lg2 N) (ns)")
    left.set_title("Time per N lg N (hollow: not fitted; dashed: the fit)")
    left.legend()
    right.set_ylabel("measured ÷ fit")
    right.set_title("Residual ratio at the fitted N")
    right.legend()
    return fig
