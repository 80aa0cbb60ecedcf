"""reports/tables/power_of_two.md: the homework tree at N = 2^k, 2^k + 1 and 1.5 * 2^k: SAH
cost, thin boxes overall and on the right spine, box tests per ray and trace time."""
from __future__ import annotations

import pandas as pd

from analysis import stats
from analysis.util import fmt

NAME = "power_of_two"
COUNTERS = ("sah_cost", "box_tests_per_ray", "thin_fraction", "area_weighted_aspect",
            "right_spine_aspect", "right_spine_length")


def kind(n: int) -> str:
    """'2^k', '2^k+1', '1.5*2^k' or 'other'."""
    if n & (n - 1) == 0:
        return "2^k"
    if (n - 1) & (n - 2) == 0:
        return "2^k+1"
    if n % 3 == 0 and (n // 3) & (n // 3 - 1) == 0:
        return "1.5*2^k"
    return "other"


def table(df: pd.DataFrame) -> pd.DataFrame:
    rows = []
    trace = df[df["family"] == "BM_Trace"]
    for n, g in trace.groupby("n", sort=True):
        e = stats.median_ci(g["seconds"])
        row = {"n": int(n), "kind": kind(int(n)), "trace": e.value, "trace_lo": e.lo,
               "trace_hi": e.hi}
        for c in COUNTERS:
            row[c] = float(g[c].median()) if c in g else float("nan")
        rows.append(row)
    return pd.DataFrame(rows)


def markdown(t: pd.DataFrame) -> str:
    header = ["N", "kind", "SAH cost", "box tests / ray", "thin boxes", "area-weighted aspect",
              "right spine aspect", "right spine length", "trace"]
    rows = [[fmt.count(r.n), r.kind.replace("*", "·"), fmt.sig(r.sah_cost, 4),
             fmt.sig(r.box_tests_per_ray, 4), fmt.percent(r.thin_fraction),
             fmt.sig(r.area_weighted_aspect), fmt.sig(r.right_spine_aspect),
             "–" if pd.isna(r.right_spine_length) else str(int(r.right_spine_length)),
             fmt.seconds_ci(r.trace, r.trace_lo, r.trace_hi)] for r in t.itertuples()]
    return fmt.markdown_table(header, rows, align="ll" + "r" * 7)
