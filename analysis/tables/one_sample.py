"""reports/tables/one_sample.md: at one sample per pixel, each better tree against the homework
tree at each scene family's largest N: its cold build ÷ the homework's, its build + one image
÷ the homework's (at the Bonferroni level over every row) and its break-even k* with Fieller's
interval (at the same level). From the rows of break_even.table(): each tree at its fastest
traversal."""
from __future__ import annotations

import math

import pandas as pd

from analysis import stats
from analysis.tables import break_even as tb
from analysis.util import fmt

NAME = "one_sample"
# x's build + one image ÷ the homework tree's, not below 1/1.02: x is not faster by the margin.
CLAIMED = stats.Claimed(1 / stats.FASTER, math.inf, stats.band(),
                        f"a better tree's build + 1 image ÷ the homework tree's > "
                        f"1/{stats.FASTER:g} = {1 / stats.FASTER:.3f} (none faster by the margin) "
                        "in every scene family, at its largest N")


def _series(df: pd.DataFrame, scene: str, n: int, builder: str,
            traversal: str) -> tuple[pd.Series, pd.Series]:
    at = df[(df["scene"] == scene) & (df["n"] == n) & (df["builder"] == builder)]
    build = at.loc[at["family"] == "BM_Build", "seconds"]
    trace = at[(at["family"] == "BM_Trace") & (at["traversal"] == traversal)]["seconds"]
    return build, trace


def table(df: pd.DataFrame, scene_families: tuple[str, ...],
          not_sought: tuple[str, ...] = ()) -> pd.DataFrame:
    """df: scene_families (or break_even.from_modern_trees) rows; the builders `not_sought` (the
    P-k-d tree's, made to save memory, not to trace faster) are not among the better trees."""
    be = tb.table(df[~df["builder"].isin(not_sought)], scene_families)
    at_largest = tb.largest(be)
    k = sum(len(at) for at in at_largest.values())
    level = stats.bonferroni(max(1, k))
    rows = []
    for scene, at in at_largest.items():
        n = int(at["n"].iloc[0])
        base = be[(be["scene"] == scene) & (be["n"] == n) & (be["builder"] == tb.BASELINE)].iloc[0]
        bh, th = _series(df, scene, n, tb.BASELINE, base.traversal)
        for r in at.itertuples():
            bx, tx = _series(df, scene, n, r.builder, r.traversal)
            total = stats.ratio_of_sums_ci(bx, tx, bh, th, level=level)
            build = stats.ratio_ci(bx, bh, level)
            ks = tb.k_star_ci(bx, tx, bh, th, level)
            rows.append({"scene": scene, "n": n, "builder": r.builder, "traversal": r.traversal,
                         "build_ratio": build.value, "build_ratio_lo": build.lo,
                         "build_ratio_hi": build.hi, "total": total.value,
                         "total_lo": total.lo, "total_hi": total.hi, "k_star": ks.value,
                         "k_star_lo": ks.lo, "k_star_hi": ks.hi, "level": level,
                         "verdict": stats.verdict(total.lo, total.hi, CLAIMED)})
    return pd.DataFrame(rows)


def words(r) -> str:
    """What one row says of the homework tree at one sample per pixel."""
    lo, hi = CLAIMED.band
    if r.total_hi < CLAIMED.low:
        return "beats it at the first image"
    if r.total_lo > hi:
        return "slower in total"
    if lo <= r.total_lo and r.total_hi <= hi:
        return f"no difference beyond ±{fmt.percent(stats.EQUIVALENCE, 2)}"
    if r.total_lo > CLAIMED.low:
        return "not faster by the margin"
    return "the interval cannot tell"


def markdown(t: pd.DataFrame) -> str:
    level = f"{100 * t['level'].iloc[0]:.4g}%" if len(t) else "95%"
    header = ["family", "N", "builder", "traversal", f"build ÷ {tb.BASELINE}",
              f"build + 1 image ÷ {tb.BASELINE} [{level}]", f"k* (spp) [{level}]", "at 1 spp"]
    rows = [[r.scene, fmt.count(r.n), r.builder, r.traversal,
             fmt.ratio_ci(r.build_ratio, r.build_ratio_lo, r.build_ratio_hi),
             fmt.ratio_ci(r.total, r.total_lo, r.total_hi), tb.k_ci_text(r), words(r)]
            for r in t.itertuples()]
    return fmt.markdown_table(header, rows, align="llllrrrl")
