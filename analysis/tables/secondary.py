"""reports/tables/secondary.md: the diffuse secondary rays, nearest hit and occlusion, each
configuration's trace time with its 95% interval and its ratio to Embree's fastest line at the
same N, spp, query and thread count (the line of the smaller median); the speedup of each
configuration on more threads over one; and the speed goals against Embree and on two cores."""
from __future__ import annotations

import math

import pandas as pd

from analysis import stats
from analysis.stats import goals
from analysis.load.names import field_text
from analysis.util import fmt

NAME = "secondary"
FAMILY = "BM_Secondary"
EMBREE = "embree"
GOAL_EMBREE = 0.8
GOAL_THREADS = 1.8
GOAL_SPP = 4
GOAL_N = (1_000_000, 10_000_000)
QUERIES = {"closest": "nearest hit", "any": "occlusion"}
KEYS = ["n", "spp", "query", "threads"]


def _config(r: pd.Series) -> str:
    builder, leaf, traversal = str(r["builder"]), r.get("leaf"), str(r["traversal"])
    if builder.startswith(EMBREE) or leaf is None or pd.isna(leaf):  # no leaves of bvhlab's
        return f"{builder} / {traversal}"
    leaf = field_text(leaf)
    return f"{builder} (leaf {leaf}) / {traversal}" if builder != "homework" else \
        f"homework / {traversal}"


def _fastest(g: pd.DataFrame, embree: bool) -> str | None:
    """The configuration of the smaller median among Embree's lines, or among bvhlab's."""
    sub = g[g["config"].str.startswith(EMBREE) == embree]
    if sub.empty:
        return None
    med = {c: stats.median(s["seconds"]) for c, s in sub.groupby("config")}
    return min(med, key=lambda c: (med[c], c))


def table(df: pd.DataFrame) -> pd.DataFrame:
    df = df[df["family"] == FAMILY].copy()
    df["config"] = [_config(r) for _, r in df.iterrows()]
    rows = []
    for key, g in sorted(df.groupby(KEYS), key=lambda kv: kv[0]):
        n, spp, query, threads = key
        base = _fastest(g, embree=True)
        best = _fastest(g, embree=False)
        one = df[(df["n"] == n) & (df["spp"] == spp) & (df["query"] == query) &
                 (df["threads"] == 1)]
        for config, s in sorted(g.groupby("config")):
            m = stats.median_ci(s["seconds"])
            rays = float(s["rays"].iloc[0])
            ratio = stats.ratio_ci(s["seconds"], g.loc[g["config"] == base, "seconds"]) \
                if base is not None else stats.Estimate(math.nan, math.nan, math.nan)
            single = one.loc[one["config"] == config, "seconds"]
            speed = stats.speedup(s["seconds"], single) if int(threads) > 1 and len(single) \
                else stats.Estimate(math.nan, math.nan, math.nan)
            rows.append({"n": int(n), "spp": int(spp), "query": str(query),
                         "threads": int(threads), "config": config, "rays": rays,
                         "median": m.value, "lo": m.lo, "hi": m.hi,
                         "mrays": rays / m.value / 1e6, "embree": base or "",
                         "ratio": ratio.value, "ratio_lo": ratio.lo, "ratio_hi": ratio.hi,
                         "speedup": speed.value, "speedup_lo": speed.lo, "speedup_hi": speed.hi,
                         "fastest": config == best,
                         "agreement": float(s["agreement"].iloc[0]),
                         "box_tests": float(s["box_tests_per_ray"].iloc[0])
                         if "box_tests_per_ray" in s else math.nan})
    return pd.DataFrame(rows)


ABOVE_CORES = "‡"


def _speedup_text(r) -> str:
    """× 1 thread, marked where its whole interval is above the thread count: more than the
    cores can give, so the host's speed changed between the two, and the figure says nothing."""
    text = fmt.ratio_ci(r.speedup, r.speedup_lo, r.speedup_hi)
    return f"{text} {ABOVE_CORES}" if r.speedup_lo > r.threads else text


def markdown(t: pd.DataFrame) -> str:
    header = ["N", "spp", "query", "threads", "configuration", "median [95% CI]", "Mrays/s",
              "÷ Embree's fastest [95% CI]", "× 1 thread [95% CI]", "box tests a ray",
              "agreement"]
    rows = []
    for r in t.itertuples():
        is_base = r.config == r.embree
        rows.append([fmt.count(r.n), str(r.spp), QUERIES.get(r.query, r.query), str(r.threads),
                     ("**" + r.config + "**") if r.fastest else r.config,
                     fmt.seconds_ci(r.median, r.lo, r.hi), f"{r.mrays:.2f}",
                     "1 (baseline)" if is_base else fmt.ratio_ci(r.ratio, r.ratio_lo, r.ratio_hi),
                     "" if r.threads == 1 else _speedup_text(r),
                     "" if math.isnan(r.box_tests) else f"{r.box_tests:.1f}",
                     fmt.percent(r.agreement)])
    return fmt.markdown_table(header, rows, align="rrllllrrrrr")


def goals_of(t: pd.DataFrame) -> list[goals.Goal]:
    """bvhlab's fastest ÷ Embree's fastest <= 0.8 for each query at spp 4, N = 10^6 and 10^7,
    one thread; the configuration fastest on one thread >= 1.8x on two, at the largest N (and
    its largest spp)."""
    out = []
    for n in GOAL_N:
        for query, words in QUERIES.items():
            text = (f"{words}: bvhlab's fastest <= {GOAL_EMBREE}x Embree's fastest "
                    f"(N = {fmt.count(n)}, spp {GOAL_SPP}, one thread)")
            sub = t[(t["n"] == n) & (t["spp"] == GOAL_SPP) & (t["query"] == query) &
                    (t["threads"] == 1) & t["fastest"]]
            if sub.empty:
                out.append(goals.check(text, None, GOAL_EMBREE))
                continue
            r = sub.iloc[0]
            out.append(goals.check(text, stats.Estimate(r.ratio, r.ratio_lo, r.ratio_hi),
                                   GOAL_EMBREE, note=f"({r.config} against {r.embree})"))
    for query, words in QUERIES.items():
        text = f"{words}: bvhlab's fastest on one thread >= {GOAL_THREADS}x on 2 threads"
        sub = t[(t["query"] == query) & (t["threads"] == 2)]
        row = sub.iloc[0:0]
        if len(sub):
            n = sub["n"].max()
            spp = sub.loc[sub["n"] == n, "spp"].max()
            ones = t[(t["query"] == query) & (t["threads"] == 1) & (t["n"] == n) &
                     (t["spp"] == spp) & t["fastest"]]
            row = sub[(sub["n"] == n) & (sub["spp"] == spp) &
                      sub["config"].isin(ones["config"])]
        if row.empty:
            out.append(goals.check(text, None, GOAL_THREADS, at_most=False))
            continue
        r = row.iloc[0]
        out.append(goals.check(f"{text} ({r.config}, N = {fmt.count(r.n)}, spp {r.spp})",
                               stats.Estimate(r.speedup, r.speedup_lo, r.speedup_hi),
                               GOAL_THREADS, at_most=False))
    return out
