"""reports/tables/power_of_two.md: the homework tree at N = 2^k, at 2^k + m for 0 < m < 2^k,
and at 2^(k+1): the perfect tree as deep as every 2^k + m, with more spheres. Per N: how thin
the boxes are on the right spine and overall, the SAH cost, the box tests and nodes a ray
visits, the trace time; and each 2^k + m against 2^(k+1) (box tests per ray and trace time,
intervals over processes at the level given, Bonferroni over every pair by default)."""
from __future__ import annotations

from dataclasses import dataclass

import pandas as pd

from analysis import stats
from analysis.util import fmt

NAME = "power_of_two"
COUNTERS = ("right_spine_aspect", "right_spine_length", "thin_fraction", "area_weighted_aspect",
            "sah_cost", "box_tests_per_ray", "nodes_visited_per_ray")
# A box is thin when its longest extent is over 4 times its shortest (thin_fraction's rule, in
# cpp/bvhlab/homework/quality.cpp): the threshold for the area-weighted right-spine aspect too.
THIN_ASPECT = 4.0
# The m = 2^(k - s) with 1 << m << 2^k, where the homework's long thin boxes should be: the
# right subtree then holds m spheres spread over a slab as wide as the root is deep.
MECHANISM_SHIFTS = (8, 4)


def _power(n: int) -> bool:
    return n > 0 and n & (n - 1) == 0


def bases(ns: list[int]) -> list[int]:
    """The 2^k measured with some N strictly between 2^k and 2^(k+1)."""
    have = sorted(set(ns))
    return [b for b in have if _power(b) and any(b < x < 2 * b for x in have)]


def label(k: int, m: int) -> str:
    """'2^k', '2^k + 1', '2^k + 2^(k−8)', '2^(k+1)', or '2^k + 100'."""
    if m == 0:
        return "2^k"
    if m == 1 << k:
        return "2^(k+1)"
    if m == 1:
        return "2^k + 1"
    if _power(m):
        return f"2^k + 2^(k−{k - (m.bit_length() - 1)})"
    return f"2^k + {m}"


def judged(k: int, m: int) -> bool:
    """Whether (g) is judged at 2^k + m: m = 2^(k - s) for s in MECHANISM_SHIFTS."""
    return any(k > s and m == 1 << (k - s) for s in MECHANISM_SHIFTS)


@dataclass(frozen=True)
class Pair:
    """2^k + m against 2^(k+1): box tests per ray and trace time, each as a ratio with its
    interval over processes (the counter is the same in every process: its interval is a point)."""
    k: int
    m: int
    n: int
    perfect: int
    box: stats.Estimate
    trace: stats.Estimate


def trace_rows(df: pd.DataFrame) -> pd.DataFrame:
    return df[df["family"] == "BM_Trace"]


def pair_ns(ns: list[int]) -> list[tuple[int, int, int]]:
    """(k, 2^k + m, 2^(k+1)) for every 2^k + m measured with its 2^(k+1), by k then m."""
    have = set(ns)
    return [(b.bit_length() - 1, x, 2 * b) for b in bases(ns) if 2 * b in have
            for x in sorted(have) if b < x < 2 * b]


def pairs(df: pd.DataFrame, level: float | None = None) -> list[Pair]:
    """Every pair of pair_ns, at `level` (default: Bonferroni over all of them)."""
    t = trace_rows(df)
    found = pair_ns([int(n) for n in set(t["n"])])
    level = stats.bonferroni(max(1, len(found))) if level is None else level
    out = []
    for k, n, perfect in found:
        at, base = t[t["n"] == n], t[t["n"] == perfect]
        box = stats.ratio_ci(at["box_tests_per_ray"], base["box_tests_per_ray"], level)
        trace = stats.ratio_ci(at["seconds"], base["seconds"], level)
        out.append(Pair(k, n - (1 << k), n, perfect, box, trace))
    return out


def counters_at(df: pd.DataFrame, n: int) -> dict[str, float]:
    """The tree's counters at N (the same in every process: their median)."""
    g = trace_rows(df)
    g = g[g["n"] == n]
    return {c: float(g[c].median()) if c in g else float("nan") for c in COUNTERS}


def table(df: pd.DataFrame, level: float | None = None) -> pd.DataFrame:
    """One row per N: its place (k, m = N − 2^k, m ÷ 2^k), counters, trace time (95%) and, for
    2^k + m, the ratios to 2^(k+1) at `level` (default: Bonferroni over every pair)."""
    t = trace_rows(df)
    ns = sorted(int(n) for n in set(t["n"]))
    level = stats.bonferroni(max(1, len(pair_ns(ns)))) if level is None else level
    by_n = {p.n: p for p in pairs(df, level)}
    place = {}
    for b in reversed(bases(ns)):  # 2^(k+1) is its k's end, though it may start the next
        k = b.bit_length() - 1
        place.update({x: (k, x - b) for x in ns if b <= x <= 2 * b})
    nan = float("nan")
    rows = []
    for n in ns:
        k, m = place.get(n, (n.bit_length() - 1, n - (1 << (n.bit_length() - 1))))
        e = stats.median_ci(t.loc[t["n"] == n, "seconds"])
        p = by_n.get(n)
        row = {"n": n, "k": k, "m": m, "m_fraction": m / (1 << k), "label": label(k, m),
               "judged": judged(k, m), "ratio_level": level, "trace": e.value,
               "trace_lo": e.lo, "trace_hi": e.hi, **counters_at(df, n)}
        for what in ("box", "trace"):
            r = getattr(p, what) if p else stats.Estimate(nan, nan, nan)
            row.update({f"{what}_ratio": r.value, f"{what}_ratio_lo": r.lo,
                        f"{what}_ratio_hi": r.hi})
        rows.append(row)
    return pd.DataFrame(rows)


def _ratio(value: float, lo: float, hi: float) -> str:
    if pd.isna(value):
        return ""
    return fmt.ratio(value) if lo == hi else fmt.ratio_ci(value, lo, hi)


def _count(x: float) -> str:
    return "–" if pd.isna(x) else fmt.number(x)


def markdown(t: pd.DataFrame) -> str:
    """† marks the N (g) is judged at."""
    at = f"({100 * t['ratio_level'].iloc[0]:.4g}%)" if len(t) else ""
    header = ["N", "N as", "m ÷ 2^k", "right spine aspect", "right spine length", "thin boxes",
              "area-weighted aspect", "SAH cost", "box tests / ray", "÷ 2^(k+1)",
              "nodes visited / ray", "trace (95%)", f"trace ÷ 2^(k+1) {at}"]
    rows = [[fmt.count(r.n), f"{r.label} (k = {r.k})" + (" †" if r.judged else ""),
             fmt.sig(r.m_fraction, 3) if 0 < r.m < 1 << r.k else "",
             fmt.sig(r.right_spine_aspect), _count(r.right_spine_length),
             fmt.percent(r.thin_fraction),
             fmt.sig(r.area_weighted_aspect), fmt.sig(r.sah_cost, 4),
             fmt.sig(r.box_tests_per_ray, 4),
             _ratio(r.box_ratio, r.box_ratio_lo, r.box_ratio_hi),
             fmt.sig(r.nodes_visited_per_ray, 4),
             fmt.seconds_ci(r.trace, r.trace_lo, r.trace_hi),
             _ratio(r.trace_ratio, r.trace_ratio_lo, r.trace_ratio_hi)] for r in t.itertuples()]
    return fmt.markdown_table(header, rows, align="ll" + "r" * 11)
