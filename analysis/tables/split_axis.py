"""reports/tables/split_axis.md: the homework's cycling split axes against cutting each node
along its longest extent: cold build, trace, their total, and the tree's SAH cost and box tests
per ray; ratios to the cycling tree with 95% intervals."""
from __future__ import annotations

import pandas as pd

from analysis import stats
from analysis.util import fmt

NAME = "split_axis"
BASELINE = "homework"
BUILD_MODE = "cold"


def _parts(df: pd.DataFrame, builder: str, n: int) -> tuple[pd.Series, pd.Series, pd.DataFrame]:
    b = df[(df["family"] == "BM_Build") & (df["builder"] == builder) & (df["n"] == n)]
    if "mode" in b:
        b = b[b["mode"] == BUILD_MODE]
    t = df[(df["family"] == "BM_Trace") & (df["builder"] == builder) & (df["n"] == n)]
    return b["seconds"], t["seconds"], t


def table(df: pd.DataFrame) -> pd.DataFrame:
    rows = []
    builders = sorted(set(df["builder"]), key=lambda b: (b != BASELINE, b))
    for n in sorted(set(df["n"])):
        hb, ht, _ = _parts(df, BASELINE, n)
        for builder in builders:
            b, t, trace_rows = _parts(df, builder, n)
            if b.empty or t.empty:
                continue
            eb, et = stats.median_ci(b), stats.median_ci(t)
            tot = stats.sum_ci(b, t)
            row = {"n": int(n), "builder": builder, "build": eb.value, "build_lo": eb.lo,
                   "build_hi": eb.hi, "trace": et.value, "trace_lo": et.lo, "trace_hi": et.hi,
                   "total": tot.value, "total_lo": tot.lo, "total_hi": tot.hi}
            for counter in ("sah_cost", "box_tests_per_ray"):
                row[counter] = float(trace_rows[counter].median()) if counter in trace_rows \
                    else float("nan")
            for what, v, base in (("build", b, hb), ("trace", t, ht)):
                r = stats.ratio_ci(v, base)
                row.update({f"{what}_ratio": r.value, f"{what}_ratio_lo": r.lo,
                            f"{what}_ratio_hi": r.hi})
            r = stats.ratio_of_sums_ci(b, t, hb, ht)
            row.update(total_ratio=r.value, total_ratio_lo=r.lo, total_ratio_hi=r.hi)
            rows.append(row)
    return pd.DataFrame(rows)


def markdown(t: pd.DataFrame) -> str:
    header = ["N", "split", "build (cold)", "trace", "build + trace", f"build ÷ {BASELINE}",
              f"trace ÷ {BASELINE}", f"total ÷ {BASELINE}", "SAH cost", "box tests / ray"]
    rows = []
    for r in t.itertuples():
        base = r.builder == BASELINE
        rows.append([
            fmt.count(r.n), r.builder, fmt.seconds_ci(r.build, r.build_lo, r.build_hi),
            fmt.seconds_ci(r.trace, r.trace_lo, r.trace_hi),
            fmt.seconds_ci(r.total, r.total_lo, r.total_hi),
            "1" if base else fmt.ratio_ci(r.build_ratio, r.build_ratio_lo, r.build_ratio_hi),
            "1" if base else fmt.ratio_ci(r.trace_ratio, r.trace_ratio_lo, r.trace_ratio_hi),
            "1" if base else fmt.ratio_ci(r.total_ratio, r.total_ratio_lo, r.total_ratio_hi),
            fmt.sig(r.sah_cost, 4), fmt.sig(r.box_tests_per_ray, 4)])
    return fmt.markdown_table(header, rows, align="ll" + "r" * 8)
