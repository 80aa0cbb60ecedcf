"""reports/tables/pkd.md: the balanced P-k-d tree (Wald et al. 2015: the spheres as its nodes, no
boxes) against the fastest explicit BVH, each traced a ray at a time, at every N of
modern_trees: the trace time and its ratio, and each whole structure's bytes a sphere (nodes,
ids and the spheres the traversal reads) and their ratio; with the goals set for it at 10^6."""
from __future__ import annotations

import pandas as pd

from analysis import stats
from analysis.stats import goals
from analysis.util import fmt

NAME = "pkd"
GOAL_N = 10**6
TRACE_GOAL = 1.5      # its single ray at most this many times the fastest BVH's
STRUCTURE_GOAL = 0.6  # its whole structure at most this share of that BVH's


def _single_rays(df: pd.DataFrame) -> pd.DataFrame:
    trace = df[df["family"] == "BM_Trace"]
    if "rays_per_packet" not in trace:
        return trace.iloc[0:0]
    return trace[trace["rays_per_packet"] == 1]


def _fastest(rows: pd.DataFrame) -> tuple[tuple, pd.DataFrame] | None:
    """The tree and traversal (builder, traversal and, where named, leaf size) with the lowest
    median trace, and its rows."""
    keys = ["builder", "traversal", *(["leaf"] if "leaf" in rows else [])]
    groups = {key: g for key, g in rows.fillna({"leaf": 0}).groupby(keys)}
    if not groups:
        return None
    key = min(groups, key=lambda k: stats.median_ci(groups[k]["seconds"]).value)
    return key, groups[key]


def table(df: pd.DataFrame, bvh_builders: tuple[str, ...],
          pkd_builders: tuple[str, ...]) -> pd.DataFrame:
    """One row per N, P-k-d builder and single-ray traversal, against the fastest single-ray
    BVH (builder and traversal) picked by median at that N from the same run."""
    rows = []
    single = _single_rays(df)
    for n in sorted(set(single["n"].dropna())):
        at = single[single["n"] == n]
        best = _fastest(at[at["builder"].isin(bvh_builders)])
        if best is None:
            continue
        (bvh, bvh_trav, *_), base = best
        lines = at[at["builder"].isin(pkd_builders)]
        for (builder, traversal), ours in sorted(
                lines.groupby(["builder", "traversal"]),
                key=lambda kv: (pkd_builders.index(kv[0][0]), kv[0][1])):
            m = stats.median_ci(ours["seconds"])
            b = stats.median_ci(base["seconds"])
            r = stats.ratio_ci(ours["seconds"], base["seconds"])
            size = float(ours["structure_bytes_per_sphere"].median())
            base_size = float(base["structure_bytes_per_sphere"].median())
            rows.append({"n": int(n), "builder": builder, "traversal": traversal,
                         "trace": m.value, "trace_lo": m.lo, "trace_hi": m.hi,
                         "bvh": f"{bvh} ({bvh_trav})", "bvh_trace": b.value,
                         "bvh_trace_lo": b.lo, "bvh_trace_hi": b.hi,
                         "ratio": r.value, "ratio_lo": r.lo, "ratio_hi": r.hi,
                         "bytes": size, "bvh_bytes": base_size, "bytes_ratio": size / base_size})
    return pd.DataFrame(rows)


def markdown(t: pd.DataFrame) -> str:
    header = ["N", "P-k-d tree", "single ray", "its trace", "fastest BVH, single ray",
              "its trace", "trace ÷ BVH's", "bytes / sphere", "BVH's bytes / sphere",
              "bytes ÷ BVH's"]
    rows = [[fmt.count(r.n), r.builder, r.traversal,
             fmt.seconds_ci(r.trace, r.trace_lo, r.trace_hi), r.bvh,
             fmt.seconds_ci(r.bvh_trace, r.bvh_trace_lo, r.bvh_trace_hi),
             fmt.ratio_ci(r.ratio, r.ratio_lo, r.ratio_hi), fmt.sig(r.bytes), fmt.sig(r.bvh_bytes),
             fmt.ratio(r.bytes_ratio)] for r in t.itertuples()]
    return fmt.markdown_table(header, rows, align="lllrlrrrrr")


def goals_of(t: pd.DataFrame) -> list[goals.Goal]:
    """At N = 10^6, for the homework's axes (the first P-k-d builder, table()'s first rows) at its
    fastest single-ray traversal there (by median, as the BVH's is picked): the trace within
    TRACE_GOAL of the fastest BVH's single ray while the structure takes at most STRUCTURE_GOAL of
    that BVH's. The structure's share is a size, not a measurement with an interval: it decides
    alone, and a trace met with the structure missed is missed."""
    text = (f"P-k-d single ray <= {TRACE_GOAL}x the fastest BVH's single ray at N = "
            f"{fmt.count(GOAL_N)}, its structure <= {STRUCTURE_GOAL}x that BVH's")
    rows = t[t["n"] == GOAL_N] if len(t) else t
    if rows.empty:
        return [goals.check(text, None, TRACE_GOAL)]
    rows = rows[rows["builder"] == rows["builder"].iloc[0]]
    r = rows.loc[rows["trace"].idxmin()]
    note = (f"{r.builder} ({r.traversal}) against {r.bvh}; structure {fmt.sig(r.bytes)} against "
            f"{fmt.sig(r.bvh_bytes)} bytes a sphere, {fmt.ratio(r.bytes_ratio)}.")
    g = goals.check(text, stats.Estimate(r.ratio, r.ratio_lo, r.ratio_hi), TRACE_GOAL, note=note)
    if r.bytes_ratio > STRUCTURE_GOAL:
        return [goals.Goal(g.text, goals.MISSED, g.value, g.lo, g.hi, g.note)]
    return [g]


def verdict(t: pd.DataFrame) -> str:
    if t.empty:
        return "No P-k-d tree and BVH traced a ray at a time at the same N."
    parts = [f"at N = {fmt.count(r.n)}, {r.builder} ({r.traversal}) traces in "
             f"{fmt.ratio_ci(r.ratio, r.ratio_lo, r.ratio_hi)} the time of {r.bvh} with "
             f"{fmt.ratio(r.bytes_ratio)} its bytes" for r in t.itertuples()]
    return ("A ray at a time, " + "; ".join(parts) + ". The fastest BVH is picked by its median "
            "from the same measurements the ratio comes from, which flatters it a little.")
