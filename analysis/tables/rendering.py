"""reports/tables/rendering.md: the render the homework calls "realistic", measured per scene
family: each tree's cold build B, its primary image T (1 spp) and the diffuse secondary rays of
a render of `spp` samples a hit pixel S, every part at the tree's fastest traversal (the
homework tree its own, the BVHs 4x4 packets), with the render total B + T + S and how many
times over the homework tree's total is each tree's: against the homework tree at its own
traversal, and against it laid out as a BVH (homework_bvh) at the same traversal as the
others. S is timed on the diffuse rays of every row_stride-th row (the very rays of the whole
render there) and scaled by the whole render's ray count over theirs.

Intervals are process-level, each total and ratio computed within a process from its medians
(analysis.stats.combined), at `level` for the ratios (a claim over many rows asks for its
Bonferroni level), 95% for the others."""
from __future__ import annotations

import math

import pandas as pd

from analysis import stats
from analysis.stats.process_level import combined
from analysis.tables.break_even import BASELINE, SAME_TRAVERSAL_BASELINE, families, is_homework_tree
from analysis.util import fmt

NAME = "rendering"
FAMILY = "BM_Secondary"
BASELINES = (BASELINE, SAME_TRAVERSAL_BASELINE)


def _parts(at: pd.DataFrame) -> dict[str, tuple[str, pd.Series, pd.Series, pd.Series]]:
    """Each builder timed in all three parts: (traversal, B, T, S scaled to the whole render)."""
    out = {}
    for builder, g in at.groupby("builder"):
        b = g.loc[g["family"] == "BM_Build", "seconds"]
        t = g.loc[g["family"] == "BM_Trace", "seconds"]
        s = g[g["family"] == FAMILY]
        if b.empty or t.empty or s.empty:
            continue
        traversals = g.loc[g["family"].isin(["BM_Trace", FAMILY]), "traversal"]
        if traversals.nunique() > 1:
            raise ValueError(f"{builder}, {g['scene'].iloc[0]}, N = {g['n'].iloc[0]}: traced by "
                             f"{', '.join(sorted(set(traversals)))}; a render total adds up one "
                             "traversal's image and diffuse rays")
        scale = float(s["image_rays"].iloc[0]) / float(s["rays"].iloc[0])
        out[str(builder)] = (str(s["traversal"].iloc[0]), b, t, s["seconds"] * scale)
    return out


def _times_over(base, x, level: float) -> stats.Estimate:
    """The base tree's render total over x's, per process."""
    return combined([*base[1:], *x[1:]],
                    lambda b0, t0, s0, b1, t1, s1: (b0 + t0 + s0) / (b1 + t1 + s1),
                    level).estimate


def _ci(prefix: str, e: stats.Estimate) -> dict[str, float]:
    return {prefix: e.value, f"{prefix}_lo": e.lo, f"{prefix}_hi": e.hi}


def table(df: pd.DataFrame, scene_families: tuple[str, ...],
          level: float = stats.LEVEL) -> pd.DataFrame:
    """scene_families: the registry, for the order of the rows."""
    nan = stats.Estimate(math.nan, math.nan, math.nan)
    rows = []
    sec = df[df["family"] == FAMILY]
    for scene in families(sec, scene_families):
        for n in sorted(set(sec.loc[sec["scene"] == scene, "n"])):
            at = df[(df["scene"] == scene) & (df["n"] == n)]
            parts = _parts(at)
            s = at[at["family"] == FAMILY]
            for builder in sorted(parts, key=lambda b: (not is_homework_tree(b), b)):
                p = parts[builder]
                row = {"scene": scene, "n": int(n), "builder": builder, "traversal": p[0],
                       "spp": int(s["spp"].iloc[0]), "row_stride": int(s["row_stride"].iloc[0]),
                       **_ci("build", stats.median_ci(p[1])),
                       **_ci("trace", stats.median_ci(p[2])),
                       **_ci("secondary", stats.median_ci(p[3])),
                       **_ci("total", combined(list(p[1:]), lambda b, t, x: b + t + x).estimate)}
                for base in BASELINES:
                    e = _times_over(parts[base], p, level) if base in parts else nan
                    row.update(_ci(f"over_{base}", e))
                rows.append(row)
    return pd.DataFrame(rows)


def judged(t: pd.DataFrame) -> dict[str, pd.DataFrame]:
    """Each family's better trees (not the homework tree in either layout) at the largest N
    where both baselines were rendered too; a family without such an N is left out."""
    out = {}
    for scene in dict.fromkeys(t["scene"]):
        at = t[t["scene"] == scene]
        complete = [n for n, g in at.groupby("n") if set(BASELINES) <= set(g["builder"])]
        better = at[~at["builder"].map(is_homework_tree) & at["n"].isin(complete)]
        if not better.empty:
            out[str(scene)] = better[better["n"] == better["n"].max()]
    return out


def unjudged_text(t: pd.DataFrame) -> str | None:
    """The families judged() leaves out and why, or None when it leaves none out."""
    judged_ = judged(t)
    why = []
    for scene in dict.fromkeys(t["scene"]):
        if scene in judged_:
            continue
        at = t[t["scene"] == scene]
        if not at["builder"].map(is_homework_tree).all():
            why.append(f"{scene} (no N with both baselines rendered)")
        else:
            why.append(f"{scene} (no better tree rendered)")
    return f"not judged: {', '.join(why)}" if why else None


def best_better(t: pd.DataFrame) -> dict[str, pd.Series]:
    """Each judged family's better tree of the smallest render total."""
    return {scene: at.loc[at["total"].idxmin()] for scene, at in judged(t).items()}


def markdown(t: pd.DataFrame) -> str:
    spp = int(t["spp"].iloc[0]) if len(t) else 0
    header = ["family", "N", "builder", "traversal", "build B (cold)", "primary T (1 spp)",
              f"diffuse S ({spp} spp)", "render B + T + S"] + \
             [f"{b} ÷ this" for b in BASELINES]
    rows = []
    for r in t.itertuples():
        d = r._asdict()
        over = ["1" if r.builder == b else fmt.ratio_ci(d[f"over_{b}"], d[f"over_{b}_lo"],
                                                         d[f"over_{b}_hi"]) for b in BASELINES]
        rows.append([r.scene, fmt.count(r.n), r.builder, r.traversal,
                     fmt.seconds_ci(r.build, r.build_lo, r.build_hi),
                     fmt.seconds_ci(r.trace, r.trace_lo, r.trace_hi),
                     fmt.seconds_ci(r.secondary, r.secondary_lo, r.secondary_hi),
                     fmt.seconds_ci(r.total, r.total_lo, r.total_hi)] + over)
    return fmt.markdown_table(header, rows, align="llll" + "r" * (4 + len(BASELINES)))


def over_text(r: pd.Series, base: str, interval: bool = True) -> str:
    """'homework ÷ sah_binned 3.02× [3.01, 3.03]': base's render total over r's."""
    lo, hi = (r[f"over_{base}_lo"], r[f"over_{base}_hi"]) if interval else (math.nan, math.nan)
    return f"{base} ÷ {r['builder']} {fmt.ratio_ci(r[f'over_{base}'], lo, hi)}"


def sample_text(r: pd.Series) -> str:
    return (f"the diffuse rays timed on one row in {r['row_stride']} and scaled to the whole "
            "render")


def verdict(t: pd.DataFrame) -> str:
    """How many times over the homework tree's render takes the best better tree's, per
    family."""
    if t.empty:
        return "No render with secondary rays was measured."
    parts = [f"{scene}: " + ", ".join(over_text(r, b) for b in BASELINES)
             for scene, r in best_better(t).items()]
    parts += [u] if (u := unjudged_text(t)) else []
    r0 = t.iloc[0]
    return (f"At each family's largest N with both baselines rendered, the render (cold build, "
            f"primary image, {r0['spp']} "
            "diffuse rays a hit pixel) with the homework tree over the render with the better "
            "tree of the smallest total: " + "; ".join(parts) + f" ({sample_text(r0)}).")
