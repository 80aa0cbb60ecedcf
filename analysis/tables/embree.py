"""reports/tables/embree.md: each bvhlab configuration against Embree 3, as ratios with 95%
intervals. Build: ÷ Embree's medium-quality build; trace: ÷ Embree's fastest mode at that N
(rtcIntersect1 or rtcIntersect16, whichever has the smaller median), with the image agreement.
With modern_trees results, its builders (build + collapse to 8-wide) and its fastest tree's
trace join at the N both runs have: another run of the same machine, one thread each."""
from __future__ import annotations

import numpy as np
import pandas as pd

from analysis import stats
from analysis.stats import goals
from analysis.util import fmt

NAME = "embree"
BASE_BUILD = "embree_medium"
MODERN = "modern_trees"
# The best-quality builder at speed: the exact sweep's splits but at the largest nodes, binned;
# the goal's note gives every builder's SAH beside it, the exact sweep's too.
BEST_QUALITY = "sah_hybrid"
BEST_QUALITY_IS = "the exact sweep's splits but at its largest nodes"


def _sel(df: pd.DataFrame, family: str, **where: object) -> pd.DataFrame:
    df = df[df["family"] == family]
    for k, v in where.items():
        df = df[df[k] == v]
    return df


def _row(what: str, n: int, config: str, source: str, v: pd.Series, base: pd.Series,
         base_name: str, agreement: float = np.nan, extra: pd.Series | None = None,
         sah: float = np.nan) -> dict:
    m = stats.median_ci(v) if extra is None else stats.sum_ci(v, extra)
    if extra is None:
        r = stats.ratio_ci(v, base)
    else:
        r = stats.ratio_of_sums_ci(v, extra, base)
    return {"what": what, "n": int(n), "config": config, "source": source, "median": m.value,
            "lo": m.lo, "hi": m.hi, "base": base_name, "ratio": r.value, "ratio_lo": r.lo,
            "ratio_hi": r.hi, "agreement": agreement, "sah": sah}


def fastest_embree(embree: pd.DataFrame, n: int) -> tuple[str, pd.Series]:
    tr = _sel(embree, "BM_Trace", n=n)
    tr = tr[tr["builder"].str.startswith("embree")]
    med = {t: stats.median(g["seconds"]) for t, g in tr.groupby("traversal")}
    mode = min(med, key=lambda t: (med[t], t))
    return str(mode), tr.loc[tr["traversal"] == mode, "seconds"]


def _sah(g: pd.DataFrame) -> float:
    """The tree's SAH in Embree's cost model (bvh/wide/quality.h), where the run measured it."""
    return float(g["embree_sah"].median()) if "embree_sah" in g and g["embree_sah"].notna().any() \
        else np.nan


def _build_rows(embree: pd.DataFrame, modern: pd.DataFrame | None, n: int) -> list[dict]:
    base_rows = _sel(embree, "BM_Build", builder=BASE_BUILD, n=n)
    if base_rows.empty:  # builds are timed only up to some N
        return []
    base = base_rows["seconds"]
    rows = [_row("build", n, BASE_BUILD, NAME, base, base, BASE_BUILD, sah=_sah(base_rows))]
    for builder in sorted(set(_sel(embree, "BM_Build", n=n)["builder"]) - {BASE_BUILD}):
        g = _sel(embree, "BM_Build", builder=builder, n=n)
        rows.append(_row("build", n, builder, NAME, g["seconds"], base, BASE_BUILD, sah=_sah(g)))
    if modern is not None:
        for builder in sorted(set(_sel(modern, "BM_Build", n=n)["builder"]) - {"homework"}):
            v = _sel(modern, "BM_Build", builder=builder, n=n)["seconds"]
            c = _sel(modern, "BM_Collapse", builder=builder, n=n)["seconds"]
            label = f"{builder} + collapse" if not c.empty else builder
            rows.append(_row("build", n, label, MODERN, v, base, BASE_BUILD,
                             extra=c if not c.empty else None))
    return rows


def best_modern(modern: pd.DataFrame, n: int) -> tuple[str, pd.Series] | None:
    tr = _sel(modern, "BM_Trace", n=n)
    tr = tr[tr["builder"] != "homework"]
    if tr.empty:
        return None
    med = {k: stats.median(g["seconds"]) for k, g in tr.groupby(["builder", "traversal"])}
    b, t = min(med, key=lambda k: (med[k], k))
    return f"{b} / {t}", tr.loc[(tr["builder"] == b) & (tr["traversal"] == t), "seconds"]


def _trace_rows(embree: pd.DataFrame, modern: pd.DataFrame | None, n: int) -> list[dict]:
    mode, base = fastest_embree(embree, n)
    rows = []
    tr = _sel(embree, "BM_Trace", n=n)
    for (builder, trav), g in sorted(tr.groupby(["builder", "traversal"])):
        if builder.startswith("embree") and trav == mode:
            continue
        agree = float(g["agreement"].median()) if "agreement" in g else np.nan
        rows.append(_row("trace", n, f"{builder} / {trav}", NAME, g["seconds"], base,
                         f"embree / {mode}", agree))
    if modern is not None and (best := best_modern(modern, n)) is not None:
        rows.append(_row("trace", n, f"best of {MODERN}: {best[0]}", MODERN, best[1], base,
                         f"embree / {mode}"))
    return rows


def table(embree: pd.DataFrame, modern: pd.DataFrame | None = None) -> pd.DataFrame:
    rows = []
    for n in sorted(set(embree["n"].dropna())):
        rows += _build_rows(embree, modern, int(n)) + _trace_rows(embree, modern, int(n))
    return pd.DataFrame(rows)


def markdown(t: pd.DataFrame) -> str:
    header = ["N", "", "configuration", "run", "median [95% CI]", "Embree baseline",
              "÷ Embree [95% CI]", "image agreement", "SAH, Embree's model"]
    rows = [[fmt.count(r.n), r.what, r.config, r.source, fmt.seconds_ci(r.median, r.lo, r.hi),
             r.base, "1 (baseline)" if r.config == r.base else
             fmt.ratio_ci(r.ratio, r.ratio_lo, r.ratio_hi),
             fmt.percent(r.agreement, 5), "" if np.isnan(r.sah) else f"{r.sah:.1f}"]
            for r in t.itertuples()]
    return fmt.markdown_table(header, rows, align="llll" + "rlrrr")


def _est(rows: pd.DataFrame) -> stats.Estimate | None:
    if rows.empty:
        return None
    r = rows.loc[rows["ratio"].idxmin()]
    return stats.Estimate(r.ratio, r.ratio_lo, r.ratio_hi)


def _largest(t: pd.DataFrame, what: str, pick) -> str:
    sub = t[t["what"] == what]
    n = int(sub["n"].max())
    e = _est(pick(sub[sub["n"] == n]))
    return "" if e is None else \
        f"Not in this run; at the largest N measured ({fmt.count(n)}): {fmt.ratio_ci(e.value, e.lo, e.hi)}."


TRACE_GOAL = 0.6  # bvhlab's fastest primary trace, at most this much of Embree's fastest


def goals_of(t: pd.DataFrame) -> list[goals.Goal]:
    """The speed goals against Embree, from table(): from rows of Embree's own run where it
    has them (the goals ask for both side by side in one run), else from modern_trees'."""
    out = []
    same_run = lambda s: s[s["source"] == NAME] if (s["source"] == NAME).any() else s  # noqa: E731
    bvh = lambda s: same_run(s[~s["config"].str.startswith("embree")])  # noqa: E731
    for n in (10**6, 10**7):
        rows = bvh(t[(t["what"] == "trace") & (t["n"] == n)])
        note = "" if not rows.empty else _largest(t, "trace", bvh)
        if not rows.empty and (rows["source"] != NAME).all():
            note = f"From {MODERN}.json, another run than Embree's."
        out.append(goals.check(f"bvhlab's fastest trace <= {TRACE_GOAL}x Embree's fastest "
                               f"single-thread trace at N = {fmt.count(n)}", _est(rows),
                               TRACE_GOAL, note=note))
    hw = lambda s: s[s["config"] == "homework"]  # noqa: E731
    rows = hw(t[(t["what"] == "build") & (t["n"] == 10**6)])
    out.append(goals.check("homework build at N = 1,000,000 <= 0.5x Embree's build", _est(rows),
                           0.5, note="" if not rows.empty else _largest(t, "build", hw)))
    best = lambda s: same_run(s[s["config"].str.startswith(BEST_QUALITY)])  # noqa: E731
    rows = best(t[(t["what"] == "build") & (t["n"] == 10**6)])
    if best(t).empty:
        note = f"Needs {BEST_QUALITY} in {NAME}.json or {MODERN}.json."
    else:
        note = "" if not rows.empty else _largest(t, "build", best)
        if not rows.empty and (rows["source"] != NAME).all():
            note += (f" {BEST_QUALITY} (build + collapse) from {MODERN}.json against Embree from "
                     f"{NAME}.json: both single-thread on this machine, but different runs.")
    out.append(_quality_goal(t, rows, note.strip()))
    return out


def _quality_goal(t: pd.DataFrame, rows: pd.DataFrame, note: str) -> goals.Goal:
    """Build time <= Embree's with an SAH (Embree's cost model) no higher than its tree's: missed
    if either fails. The note names each bvhlab builder's ratio and SAH beside Embree's."""
    text = (f"best-quality builder ({BEST_QUALITY}: {BEST_QUALITY_IS}) <= 1.0x Embree's build time "
            "at N = 1,000,000, with an SAH cost no higher than Embree's tree")
    builds = t[(t["what"] == "build") & (t["n"] == 10**6) & (t["source"] == NAME)]
    base = builds[builds["config"] == BASE_BUILD]
    est = _est(rows)
    if est is None or base.empty or rows["sah"].isna().all():
        return goals.check(text, est, 1.0, note=note)
    embree_sah = float(base["sah"].iloc[0])
    sah = float(rows.loc[rows["ratio"].idxmin(), "sah"])
    others = [f"{r.config} {fmt.ratio(r.ratio)} with SAH {r.sah:.1f}"
              for r in builds.itertuples()
              if r.config not in (BASE_BUILD, "homework") and not np.isnan(r.sah)]
    note = (f"{note} SAH in Embree's cost model: {BEST_QUALITY} {sah:.1f}, Embree {embree_sah:.1f}"
            f" ({', '.join(others)}).").strip()
    g = goals.check(text, est, 1.0, note=note)
    if sah > embree_sah:
        return goals.Goal(g.text, goals.MISSED, g.value, g.lo, g.hi, g.note)
    return g


def build_memory(embree: pd.DataFrame | None) -> str:
    """Each builder's median page faults and MiB of fresh pool pages a build repetition at the
    largest N built: whether its builds met memory kept from the builds before or fresh pages."""
    if embree is None:
        return ""
    builds = _sel(embree, "BM_Build")
    if builds.empty or "host_minor_faults" not in builds.columns:
        return ""
    n = int(builds["n"].max())
    at_n = builds[builds["n"] == n]
    fresh = "host_fresh_pages_mib" in at_n.columns
    parts = []
    for builder, g in sorted(at_n.groupby("builder")):
        text = f"{builder} {g['host_minor_faults'].median():.0f}"
        if fresh and not builder.startswith("embree"):
            text += f" ({g['host_fresh_pages_mib'].median():.0f} MiB fresh)"
        parts.append(text)
    return f"median page faults a build repetition at N = {fmt.count(n)}: " + ", ".join(parts)
