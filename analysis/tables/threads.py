"""reports/tables/threads.md: each build (the homework's warm, the others into fresh buffers),
trace and secondary-trace (the image's diffuse rays) configuration on 1 and more threads:
medians with 95% intervals and the speedup over one thread of the same configuration, with a
bootstrap interval; the speed goal of at least 1.8x on 2 cores for each, and the best-quality
build's time share on 2 threads."""
from __future__ import annotations

import pandas as pd

from analysis import stats
from analysis.load.names import field_text
from analysis.stats import goals
from analysis.tables.embree import BEST_QUALITY
from analysis.util import fmt

NAME = "threads"
GOAL = 1.8
BEST_QUALITY_GOAL = 0.55  # the best-quality build's time on 2 threads, a share of one thread's
WHAT = {"BM_Build": "build", "BM_Trace": "trace", "BM_Secondary": "secondary trace"}


def _config(family: str, g: pd.DataFrame) -> str:
    builder = str(g["builder"].iloc[0])
    if family == "BM_Build":
        return builder
    config = f"{builder} / {g['traversal'].iloc[0]}"
    return f"{config}, {field_text(g['spp'].iloc[0])} spp" if family == "BM_Secondary" else config


def table(df: pd.DataFrame) -> pd.DataFrame:
    rows = []
    df = df[df["family"].isin(WHAT)]
    keys = ["family", "builder", "traversal", "n"]
    order = list(WHAT)
    for _, g in sorted(df.fillna({"traversal": ""}).groupby(keys),
                       key=lambda kv: (order.index(kv[0][0]), kv[0])):
        family, n = g["family"].iloc[0], g["n"].iloc[0]
        one = g.loc[g["threads"] == 1, "seconds"]
        for threads, sub in sorted(g.groupby("threads")):
            m = stats.median_ci(sub["seconds"])
            s = stats.speedup(sub["seconds"], one) if len(one) else stats.Estimate(*[float("nan")] * 3)
            rows.append({"what": WHAT[family], "config": _config(family, g), "n": int(n),
                         "threads": int(threads), "median": m.value, "lo": m.lo, "hi": m.hi,
                         "speedup": s.value, "speedup_lo": s.lo, "speedup_hi": s.hi})
    return pd.DataFrame(rows)


def markdown(t: pd.DataFrame) -> str:
    header = ["", "configuration", "N", "threads", "median [95% CI]",
              "speedup over 1 thread [95% CI]"]
    rows = [[r.what, r.config, fmt.count(r.n), str(r.threads), fmt.seconds_ci(r.median, r.lo, r.hi),
             "1 (baseline)" if r.threads == 1 else
             fmt.ratio_ci(r.speedup, r.speedup_lo, r.speedup_hi)] for r in t.itertuples()]
    return fmt.markdown_table(header, rows, align="lllrrr")


def goals_of(t: pd.DataFrame) -> list[goals.Goal]:
    """>= 1.8x on 2 threads at the largest N measured: one line per build and per trace
    configuration."""
    out = []
    for what in WHAT.values():
        sub = t[(t["what"] == what) & (t["threads"] == 2)]
        text = f"{what} speedup >= {GOAL}x on 2 cores"
        if sub.empty:
            out.append(goals.check(text, None, GOAL, at_most=False))
            continue
        for config, g in sub.groupby("config"):
            r = g.loc[g["n"].idxmax()]
            out.append(goals.check(f"{text} ({config}, N = {fmt.count(r.n)})",
                                   stats.Estimate(r.speedup, r.speedup_lo, r.speedup_hi), GOAL,
                                   at_most=False))
    return out + [_best_quality_goal(t)]


def _best_quality_goal(t: pd.DataFrame) -> goals.Goal:
    """The best-quality build on 2 threads at most BEST_QUALITY_GOAL of its own one-thread time
    at N = 10^6: the inverse of its speedup, interval and all."""
    text = (f"{BEST_QUALITY} build on 2 threads <= {BEST_QUALITY_GOAL}x its one-thread time at "
            f"N = {fmt.count(10**6)}")
    rows = t[(t["what"] == "build") & (t["config"] == BEST_QUALITY) & (t["threads"] == 2) &
             (t["n"] == 10**6)]
    if rows.empty:
        return goals.check(text, None, BEST_QUALITY_GOAL)
    r = rows.iloc[0]
    return goals.check(text, stats.Estimate(1 / r.speedup, 1 / r.speedup_hi, 1 / r.speedup_lo),
                       BEST_QUALITY_GOAL)


def verdict(t: pd.DataFrame) -> str:
    parts = []
    for (what, config), sub in t[t["threads"] > 1].groupby(["what", "config"], sort=False):
        r = sub.sort_values("n").iloc[-1]
        parts.append(f"the {what} ({config}) runs "
                     f"{fmt.ratio_ci(r.speedup, r.speedup_lo, r.speedup_hi)} as fast on "
                     f"{r.threads} threads as on one at N = {fmt.count(r.n)} "
                     f"({fmt.percent(r.speedup / r.threads)} parallel efficiency)")
    text = "; ".join(parts)
    return (text[:1].upper() + text[1:] + ".") if parts else "No multi-thread runs."
