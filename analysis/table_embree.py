"""reports/tables/embree.md: each bvhlab configuration against Embree 3, as ratios with 95%
intervals. Build: ÷ Embree's medium-quality build; trace: ÷ Embree's fastest mode at that N
(rtcIntersect1 or rtcIntersect16, whichever has the smaller median), with the image agreement.
With modern_trees results, its builders (build + collapse to 8-wide) and its fastest tree's
trace join at the N both runs have: another run of the same machine, one thread each."""
from __future__ import annotations

import numpy as np
import pandas as pd

from analysis import fmt, goals, stats

NAME = "embree"
BASE_BUILD = "embree_medium"
MODERN = "modern_trees"
BEST_QUALITY = "sah_sweep"


def _sel(df: pd.DataFrame, family: str, **where: object) -> pd.DataFrame:
    df = df[df["family"] == family]
    for k, v in where.items():
        df = df[df[k] == v]
    return df


def _row(what: str, n: int, config: str, source: str, v: pd.Series, base: pd.Series,
         base_name: str, agreement: float = np.nan, extra: pd.Series | None = None) -> dict:
    m = stats.median_ci(v if extra is None else v.to_numpy() + np.median(extra))
    if extra is None:
        r = stats.ratio_ci(v, base)
    else:
        r = stats.ratio_of_sums_ci(v, extra, base, np.zeros(len(base)))
    return {"what": what, "n": int(n), "config": config, "source": source, "median": m.value,
            "lo": m.lo, "hi": m.hi, "base": base_name, "ratio": r.value, "ratio_lo": r.lo,
            "ratio_hi": r.hi, "agreement": agreement}


def fastest_embree(embree: pd.DataFrame, n: int) -> tuple[str, pd.Series]:
    tr = _sel(embree, "BM_Trace", n=n)
    tr = tr[tr["builder"].str.startswith("embree")]
    mode = tr.groupby("traversal")["seconds"].median().idxmin()
    return str(mode), tr.loc[tr["traversal"] == mode, "seconds"]


def _build_rows(embree: pd.DataFrame, modern: pd.DataFrame | None, n: int) -> list[dict]:
    base = _sel(embree, "BM_Build", builder=BASE_BUILD, n=n)["seconds"]
    rows = []
    for builder in sorted(set(_sel(embree, "BM_Build", n=n)["builder"]) - {BASE_BUILD}):
        v = _sel(embree, "BM_Build", builder=builder, n=n)["seconds"]
        rows.append(_row("build", n, builder, NAME, v, base, BASE_BUILD))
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
    med = tr.groupby(["builder", "traversal"])["seconds"].median()
    b, t = med.idxmin()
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
              "÷ Embree [95% CI]", "image agreement"]
    rows = [[fmt.count(r.n), r.what, r.config, r.source, fmt.seconds_ci(r.median, r.lo, r.hi),
             r.base, fmt.ratio_ci(r.ratio, r.ratio_lo, r.ratio_hi),
             fmt.percent(r.agreement, 5)] for r in t.itertuples()]
    return fmt.markdown_table(header, rows, align="llll" + "rlrr")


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


def goals_of(t: pd.DataFrame) -> list[goals.Goal]:
    """The issue-5 goals against Embree, from table(): from rows of Embree's own run where it
    has them (the goals ask for both side by side in one run), else from modern_trees'."""
    out = []
    same_run = lambda s: s[s["source"] == NAME] if (s["source"] == NAME).any() else s  # noqa: E731
    bvh = lambda s: same_run(s[~s["config"].str.startswith("embree")])  # noqa: E731
    for n in (10**6, 10**7):
        rows = bvh(t[(t["what"] == "trace") & (t["n"] == n)])
        note = "" if not rows.empty else _largest(t, "trace", bvh)
        if not rows.empty and (rows["source"] != NAME).all():
            note = f"From {MODERN}.json, another run than Embree's."
        out.append(goals.check(f"bvhlab's fastest trace <= 0.8x Embree's fastest single-thread "
                               f"trace at N = {fmt.count(n)}", _est(rows), 0.8, note=note))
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
    out.append(goals.check(f"best-quality builder ({BEST_QUALITY}) <= 1.0x Embree's build time "
                           "at N = 1,000,000", _est(rows), 1.0, note=note.strip()))
    return out
