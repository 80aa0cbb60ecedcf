"""reports/tables/break_even.md: per scene family, each builder's cold build B (everything from
the spheres' boxes to the traceable structure) and one 512x512 image of primary rays T (1 spp)
at its fastest traversal; the break-even k* = (B_x − B_homework) / (T_homework − T_x) images
after which builder x has paid for its build, with Fieller's interval; and the modelled total
B + k·T for k samples per pixel (k images of primary rays cost k times one).

Each tree at its fastest traversal mixes the tree with the way it is traced (the homework tree
one ray at a time, the others by packets). reports/tables/break_even_same_traversal.md takes
that apart: every tree at one traversal, against the homework tree laid out as a BVH
(homework_bvh: the same tree and images, traced by every BVH traversal)."""
from __future__ import annotations

import math

import pandas as pd

from analysis import stats
from analysis.load.registries import ordered
from analysis.util import fmt

NAME = "break_even"
SAME_TRAVERSAL_NAME = "break_even_same_traversal"
BASELINE = "homework"
SAME_TRAVERSAL_BASELINE = "homework_bvh"
# The homework's tree, however laid out: never the better structure sought.
HOMEWORK_TREES = (BASELINE, SAME_TRAVERSAL_BASELINE)
SPP = (1, 4, 16, 64)


def _fastest(trace: pd.DataFrame) -> tuple[str, pd.Series]:
    med = {t: stats.median(g["seconds"]) for t, g in trace.groupby("traversal")}
    trav = str(min(med, key=lambda t: (med[t], t)))
    return trav, trace.loc[trace["traversal"] == trav, "seconds"]


def _trace_at(trace: pd.DataFrame, traversal: str | None) -> tuple[str, pd.Series] | None:
    """A builder's trace: at its fastest traversal, or at `traversal` (None without it)."""
    if traversal is None:
        return _fastest(trace)
    at = trace.loc[trace["traversal"] == traversal, "seconds"]
    return (traversal, at) if len(at) else None


def families(df: pd.DataFrame, registry: tuple[str, ...]) -> list[str]:
    """The scene families present, in registry order."""
    return ordered(df["scene"], registry)


def table(df: pd.DataFrame, scene_families: tuple[str, ...], level: float = stats.LEVEL,
          traversal: str | None = None) -> pd.DataFrame:
    """scene_families: the registry, for the order of the rows; level: of the trace ratio's and
    k*'s intervals (a claim over many rows asks for its Bonferroni level), the others are at
    95%. traversal: every tree at that traversal against homework_bvh, instead of each at its
    fastest against the homework tree."""
    base_name = BASELINE if traversal is None else SAME_TRAVERSAL_BASELINE
    rows = []
    for scene in families(df, scene_families):
        for n in sorted(set(df.loc[df["scene"] == scene, "n"])):
            at = df[(df["scene"] == scene) & (df["n"] == n)]
            build = {b: g["seconds"] for b, g in at[at["family"] == "BM_Build"].groupby("builder")}
            trace = {b: x for b, g in at[at["family"] == "BM_Trace"].groupby("builder")
                     if (x := _trace_at(g, traversal)) is not None}
            if base_name not in build or base_name not in trace:
                continue
            bh, th = build[base_name], trace[base_name][1]
            builders = sorted(set(build) & set(trace), key=lambda b: (b != base_name, b))
            for builder in builders:
                b, (trav, t) = build[builder], trace[builder]
                eb, et, r = stats.median_ci(b), stats.median_ci(t), stats.ratio_ci(t, th, level)
                ks = stats.Estimate(math.nan, math.nan, math.nan) if builder == base_name \
                    else k_star_ci(b, t, bh, th, level)
                row = {"scene": scene, "n": int(n), "builder": builder, "traversal": trav,
                       "baseline": base_name,
                       "build": eb.value, "build_lo": eb.lo, "build_hi": eb.hi,
                       "trace": et.value, "trace_lo": et.lo, "trace_hi": et.hi,
                       "trace_ratio": r.value, "trace_ratio_lo": r.lo, "trace_ratio_hi": r.hi,
                       "k_star": ks.value, "k_star_lo": ks.lo, "k_star_hi": ks.hi}
                for k in SPP:
                    e = stats.weighted_sum_ci(b, t, k)
                    row.update({f"total_{k}": e.value, f"total_{k}_lo": e.lo,
                                f"total_{k}_hi": e.hi})
                rows.append(row)
    return pd.DataFrame(rows)


def same_traversals(df: pd.DataFrame) -> list[str]:
    """The traversals homework_bvh was traced by, in the order first measured."""
    at = df[(df["family"] == "BM_Trace") & (df["builder"] == SAME_TRAVERSAL_BASELINE)]
    return list(dict.fromkeys(at["traversal"].astype(str)))


def k_text(k: float) -> str:
    if math.isnan(k):
        return "–"
    if math.isinf(k):
        return "never"
    return "0 (builds faster too)" if k == 0 else fmt.sig(k)


def k_ci_text(r) -> str:
    """k* with its interval: unbounded where the trace saving is not distinguishable from none."""
    if math.isinf(r.k_star) or (r.k_star == 0 and r.k_star_hi == 0):
        return k_text(r.k_star)
    if math.isnan(r.k_star_lo):
        return f"{k_text(r.k_star)} [unbounded]"
    return f"{k_text(r.k_star)} [{fmt.sig(r.k_star_lo)}, {fmt.sig(r.k_star_hi)}]"


def markdown(t: pd.DataFrame) -> str:
    base_name = str(t["baseline"].iloc[0]) if len(t) else BASELINE
    header = ["family", "N", "builder", "traversal", "build B (cold)", "trace T (1 spp)",
              f"T ÷ {base_name}", "break-even k* (spp)"] + [f"B + {k}·T" for k in SPP]
    rows = []
    for r in t.itertuples():
        d = r._asdict()
        base = r.builder == r.baseline
        rows.append([r.scene, fmt.count(r.n), r.builder, r.traversal,
                     fmt.seconds_ci(r.build, r.build_lo, r.build_hi),
                     fmt.seconds_ci(r.trace, r.trace_lo, r.trace_hi),
                     "1" if base else fmt.ratio_ci(r.trace_ratio, r.trace_ratio_lo, r.trace_ratio_hi),
                     "baseline" if base else k_ci_text(r)]
                    + [fmt.seconds_ci(d[f"total_{k}"], d[f"total_{k}_lo"], d[f"total_{k}_hi"])
                       for k in SPP])
    return fmt.markdown_table(header, rows, align="llll" + "r" * (4 + len(SPP)))


def is_homework_tree(builder: str) -> bool:
    """The homework tree, as its own layout, as a BVH, or that BVH collapsed ("X + collapse")."""
    return builder.split(" + ")[0] in HOMEWORK_TREES


def largest(t: pd.DataFrame) -> dict[str, pd.DataFrame]:
    """Each family's better builders (not the homework tree in either layout) at its largest N."""
    out = {}
    for scene in dict.fromkeys(t["scene"]):
        at = t[t["scene"] == scene]
        at = at[(at["n"] == at["n"].max()) & ~at["builder"].map(is_homework_tree)]
        if not at.empty:
            out[scene] = at
    return out


def faster(r) -> bool:
    """x traces distinguishably faster than the homework tree."""
    return bool(r.trace_ratio_hi < 1)


def when(r) -> str:
    """'pays off at k >= 13 spp', 'from the first image', or why never."""
    ratio = fmt.ratio_ci(r.trace_ratio, r.trace_ratio_lo, r.trace_ratio_hi)
    if math.isinf(r.k_star) or not faster(r):
        return f"{r.builder} never (trace {ratio})"
    if r.k_star <= 1:
        return f"{r.builder} from the first image (trace {ratio})"
    return f"{r.builder} at k >= {fmt.sig(r.k_star, 2)} spp (trace {ratio})"


def verdict(t: pd.DataFrame) -> str:
    parts = [f"{scene}: " + ", ".join(when(r) for r in at.itertuples())
             for scene, at in largest(t).items()]
    n = fmt.count(t["n"].max())
    return (f"When a better tree pays for its build against {t['baseline'].iloc[0]}, at each "
            f"family's largest N (up to {n}): "
            + "; ".join(parts) + ". The totals are a model: k images of primary rays are taken "
            "to cost k times one; the render with diffuse rays, less coherent, is measured in "
            "the rendering table.")


def from_modern_trees(df: pd.DataFrame) -> pd.DataFrame:
    """modern_trees in this table's shape, as the uniform family. A builder with a collapse is
    two trees: "X", its build alone with the traversals of the binary tree (one ray or packets
    at a time), and "X + collapse", the build + collapse (summed repetition by repetition within
    each process) with the 8-wide traversals. The process index is kept."""
    parts = []
    for (builder, n), b in df[df["family"] == "BM_Build"].groupby(["builder", "n"]):
        at = (df["builder"] == builder) & (df["n"] == n)
        c = df[at & (df["family"] == "BM_Collapse")].sort_values(["process", "repetition"])
        t = df[at & (df["family"] == "BM_Trace")]
        wide = t["traversal"].astype(str).str.startswith("wide")
        bc = b.sort_values(["process", "repetition"]).copy()
        if len(c) == len(b) and c.index.equals(bc.index):
            bc["seconds"] = bc["seconds"].to_numpy() + c["seconds"].to_numpy()
            label = f"{builder} + collapse"
            parts += [bc.assign(builder=label), t[wide].assign(builder=label)]
        parts += [b, t[~wide]]
    return pd.concat(parts).assign(scene="uniform")


def k_star_ci(bx: pd.Series, tx: pd.Series, bh: pd.Series, th: pd.Series,
              level: float = stats.LEVEL) -> stats.Estimate:
    """k* = mean(B_x − B_h) / mean(T_h − T_x) over the processes the four samples share (each
    process's medians, paired), with Fieller's interval at `level` (t, df = P − 1), clipped at 0
    (a count of images); 0 when x builds no slower and traces faster. inf (and an interval of
    inf) when x traces distinguishably slower; a NaN interval when the trace saving is not
    distinguishable from none (the interval is unbounded) or fewer than two processes are
    shared."""
    import numpy as np
    from scipy import stats as sps

    from analysis.stats.process_level import process_medians

    m = [process_medians(s) for s in (bx, tx, bh, th)]
    common = m[0].index
    for x in m[1:]:
        common = common.intersection(x.index)
    u = m[0][common].to_numpy() - m[2][common].to_numpy()
    v = m[3][common].to_numpy() - m[1][common].to_numpy()
    if len(common) == 0:
        return stats.Estimate(math.nan, math.nan, math.nan)
    ub, vb = float(u.mean()), float(v.mean())
    point = math.inf if vb <= 0 else max(0.0, ub / vb)
    if len(common) < 2:
        return stats.Estimate(point, math.nan, math.nan)
    n = len(common)
    cov = np.cov(np.vstack([u, v]), ddof=1) / n
    t2 = float(sps.t.ppf(0.5 + level / 2, n - 1)) ** 2
    a = vb * vb - t2 * cov[1, 1]
    if a <= 0:
        return stats.Estimate(point, math.nan, math.nan)
    if vb < 0:
        return stats.Estimate(math.inf, math.inf, math.inf)
    b = ub * vb - t2 * cov[0, 1]
    c = ub * ub - t2 * cov[0, 0]
    root = math.sqrt(max(0.0, b * b - a * c))
    return stats.Estimate(point, max(0.0, (b - root) / a), max(0.0, (b + root) / a))
