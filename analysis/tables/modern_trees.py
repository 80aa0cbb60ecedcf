"""reports/tables/modern_trees.md: today's trees beside the homework's: build, collapse to
8-wide nodes and trace per builder and traversal (medians, 95% intervals), with each tree's
quality: SAH cost, EPO, nodes, leaves, depth, bytes per sphere (the tree's, and its whole
structure's with the spheres), box tests per ray. And
whether SAH cost and EPO rank the trees as their measured trace times do (Spearman)."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy import stats as sps

from analysis import stats
from analysis.util import fmt

NAME = "modern_trees"
BASELINE = "homework"
QUALITY = ("sah_cost", "epo", "epo_stderr", "nodes", "leaves", "depth", "bytes_per_sphere",
           "structure_bytes_per_sphere", "box_tests_per_ray")


def _ci(prefix: str, x: pd.Series) -> dict:
    if x.empty:
        return {prefix: np.nan, f"{prefix}_lo": np.nan, f"{prefix}_hi": np.nan}
    e = stats.median_ci(x)
    return {prefix: e.value, f"{prefix}_lo": e.lo, f"{prefix}_hi": e.hi}


def table(df: pd.DataFrame) -> pd.DataFrame:
    """One row per N, builder and traversal: build, collapse (for wide traversals), trace, and
    the trace's ratio to the homework tree's recursive traversal at that N."""
    rows = []
    for n in sorted(set(df["n"].dropna())):
        at = df[df["n"] == n]
        trace = at[at["family"] == "BM_Trace"]
        base = trace[(trace["builder"] == BASELINE) & (trace["traversal"] == "recursive")]
        for (builder, trav), g in sorted(trace.groupby(["builder", "traversal"])):
            build = at[(at["family"] == "BM_Build") & (at["builder"] == builder)]
            coll = at[(at["family"] == "BM_Collapse") & (at["builder"] == builder)]
            wide = str(trav).startswith("wide")
            row = {"n": int(n), "builder": builder, "traversal": trav,
                   "leaf": int(build["leaf"].iloc[0]) if "leaf" in build and len(build) else 1,
                   **_ci("build", build["seconds"]),
                   **_ci("collapse", coll["seconds"] if wide else coll["seconds"].iloc[0:0]),
                   **_ci("trace", g["seconds"])}
            r = stats.ratio_ci(g["seconds"], base["seconds"]) if len(base) else None
            row.update(ratio=r.value if r else np.nan, ratio_lo=r.lo if r else np.nan,
                       ratio_hi=r.hi if r else np.nan)
            for q in QUALITY:
                row[q] = float(g[q].median()) if q in g else np.nan
            rows.append(row)
    return pd.DataFrame(rows)


def markdown(t: pd.DataFrame) -> str:
    header = ["N", "builder", "leaf ≤", "traversal", "build", "collapse", "trace",
              f"trace ÷ {BASELINE} recursive", "SAH cost", "EPO", "nodes", "leaves", "depth",
              "bytes / sphere", "with spheres", "box tests / ray"]
    rows = [[fmt.count(r.n), r.builder, str(r.leaf), r.traversal,
             fmt.seconds_ci(r.build, r.build_lo, r.build_hi),
             fmt.seconds_ci(r.collapse, r.collapse_lo, r.collapse_hi),
             fmt.seconds_ci(r.trace, r.trace_lo, r.trace_hi),
             fmt.ratio_ci(r.ratio, r.ratio_lo, r.ratio_hi), fmt.sig(r.sah_cost, 4),
             "–" if np.isnan(r.epo) else f"{fmt.sig(r.epo, 3)} ± {fmt.sig(r.epo_stderr, 1)}",
             fmt.count(r.nodes),
             fmt.count(r.leaves), fmt.number(r.depth), fmt.sig(r.bytes_per_sphere),
             fmt.sig(r.structure_bytes_per_sphere), fmt.sig(r.box_tests_per_ray)]
            for r in t.itertuples()]
    return fmt.markdown_table(header, rows, align="llll" + "r" * 12)


def trees(t: pd.DataFrame) -> pd.DataFrame:
    """At the largest N, each tree (builder) with boxes, so an SAH cost, at its fastest
    traversal, fastest first."""
    at = t[(t["n"] == t["n"].max()) & t["sah_cost"].notna()]
    best = at.loc[at.groupby("builder")["trace"].idxmin()]
    return best.sort_values("trace").reset_index(drop=True)


def _pearson(a: np.ndarray, b: np.ndarray, axis: int = -1) -> np.ndarray:
    a = a - a.mean(axis=axis, keepdims=True)
    b = b - b.mean(axis=axis, keepdims=True)
    return (a * b).sum(axis=axis) / np.sqrt((a * a).sum(axis=axis) * (b * b).sum(axis=axis))


def exact_p(x: pd.Series, y: pd.Series) -> tuple[float, float]:
    """Spearman's ρ and its exact two-sided permutation p-value (scipy's permutation test over
    every pairing, so only for the few points there are)."""
    rx, ry = np.asarray(pd.Series(x).rank()), np.asarray(pd.Series(y).rank())
    result = sps.permutation_test((rx, ry), _pearson, permutation_type="pairings",
                                  n_resamples=np.inf, alternative="two-sided", vectorized=True)
    return float(result.statistic), float(result.pvalue)


def smallest_p(points: int) -> float:
    return 2.0 / float(np.prod(range(1, points + 1)))


@dataclass(frozen=True)
class Ranking:
    n: int
    points: int
    sah_rho: float
    sah_p: float
    epo_rho: float
    epo_p: float
    order: list[str]


def ranking(t: pd.DataFrame) -> Ranking:
    """Spearman's rank correlation of SAH cost and of EPO with the trace time over the trees
    (each at its fastest traversal) at the largest N."""
    b = trees(t)
    rho = {}
    for q in ("sah_cost", "epo"):
        if len(b) < 3 or b[q].nunique() < 2:
            rho[q] = (np.nan, np.nan)
        else:
            rho[q] = exact_p(b[q], b["trace"])
    return Ranking(int(b["n"].iloc[0]), len(b), *rho["sah_cost"], *rho["epo"],
                   [f"{r.builder} ({r.traversal})" for r in b.itertuples()])


def verdict(t: pd.DataFrame) -> str:
    r = ranking(t)
    b = trees(t)
    words = []
    for name, rho, p in (("SAH cost", r.sah_rho, r.sah_p), ("EPO", r.epo_rho, r.epo_p)):
        if np.isnan(rho):
            words.append(f"{name}: cannot be ranked ({r.points} trees)")
            continue
        agree = "the same order" if rho == 1 else "the opposite order" if rho == -1 else \
            "a similar order" if rho > 0.5 else "a different order"
        words.append(f"{name} ranks them in {agree} (Spearman ρ = {rho:.2f}, exact p = {p:.3f})")
    fastest, slowest = b.iloc[0], b.iloc[-1]
    return (f"At N = {fmt.count(r.n)}, fastest first: {', '.join(r.order)}; "
            f"{fastest.builder} traces in {fmt.ratio_ci(fastest.ratio, fastest.ratio_lo, fastest.ratio_hi)} "
            f"the time of the homework tree's recursive traversal, and {slowest.builder} in "
            f"{fmt.ratio(slowest.ratio)}. {'; '.join(words)}. With {r.points} trees ρ takes few values and the "
            f"smallest possible p is {smallest_p(r.points):.3f}: read it as the order, not as a "
            "test. Each tree is at its fastest traversal, and the homework tree has only binary "
            "ones, so its trace time mixes tree and traversal.")
