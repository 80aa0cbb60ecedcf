"""Claims about the build: (a) preprocessing dominates, (b) partitioning beats sorting, (h)
longest-axis cuts. (c), the breakpoint of 8, is analysis.claims.cutoff's."""
from __future__ import annotations

import math

import pandas as pd

from analysis import stats
from analysis.load.homework import IMAGE
from analysis.claims import margins
from analysis.claims.claim import (HYPOTHESES, NAN, Claim, Frames, Result, both, by_n, compare,
                                   family_text, missing, n_list, per_n_ratios, range_text,
                                   split_text, untested)
from analysis.tables import build_share as bs
from analysis.tables.homework import BUILD_MODE
from analysis.util import fmt


def _share_text(r: stats.Estimate) -> str:
    return fmt.percent_ci(bs.share(r.value), bs.share(r.lo), bs.share(r.hi))


def _elsewhere(df: pd.DataFrame, verdict: str) -> str:
    """(a) under every other image size and cold build measured: where its verdict differs."""
    t = bs.table(df, margins.A)
    others = t[~((t["image"] == IMAGE) & (t["mode"] == BUILD_MODE))]
    if others.empty:
        return ""
    where = [f"{r.image}×{r.image}, {r.mode} ({fmt.percent_ci(r.share, r.share_lo, r.share_hi)} "
             f"at N = {fmt.count(r.n)}, judged up to there)" for r in others.itertuples()]
    changed = [f"{w}: {r.verdict}" for w, r in zip(where, others.itertuples())
               if r.verdict != verdict]
    if not changed:
        return (f" The verdict is the same for every other image size and cold build measured: "
                f"{'; '.join(where)}.")
    return f" The verdict changes for {'; '.join(changed)}."


def claim_a(frames: Frames) -> Claim:
    """Judged at the homework table's image size with the cold (huge-page) build over the
    homework's own rows (N <= 500,000); larger N, the other image sizes and the 4 KiB-page
    cold build are reported beside it (tables.build_share)."""
    exps = ("homework_table",)
    if (c := missing(frames, "a", exps)):
        return c
    df = frames["homework_table"]
    res = bs.per_n(df, IMAGE, BUILD_MODE, margins.A)
    if not res:
        return untested("a", exps, "Not tested: no N of the homework's range has both a cold "
                                   "build and a trace.")
    verdict = stats.every(v for _, _, v in res)
    level = stats.bonferroni(len(res))
    n, r, _ = res[-1]
    conclusion = {
        stats.SUPPORTED: "preprocessing dominates at every N the homework ran",
        stats.REFUTED: "preprocessing fails to dominate at some N the homework ran",
        stats.EQUIVALENT: "build and trace take the same time, within the margin, at every N "
                          "the homework ran",
        stats.INCONCLUSIVE: "not every N the homework ran is decided",
    }[verdict]
    beyond = bs.per_n(df, IMAGE, BUILD_MODE, margins.A, (bs.HOMEWORK_MAX_N + 1, 2**63),
                      stats.LEVEL)
    beyond_text = "".join(f"; beyond its range the build is {_share_text(b)} at N = "
                          f"{fmt.count(bn)} (95%, not judged)" for bn, b, _ in beyond[-1:])
    sentence = (f"Over the homework's rows (N = 1 to {fmt.count(bs.HOMEWORK_MAX_N)}), tracing "
                f"{IMAGE}×{IMAGE} with the cold build, the build is at most "
                f"{fmt.percent(max(bs.share(x[1].value) for x in res))} of build + trace "
                f"({_share_text(r)} at N = {fmt.count(n)}; {family_text(len(res))}): "
                f"{conclusion}{beyond_text}; {split_text(res, 'the build dominates', margins.A)}."
                f"{_elsewhere(df, verdict)}")
    return Claim("a", HYPOTHESES["a"], verdict, f"build share of build + trace, N = {fmt.count(n)}",
                 bs.share(r.value), bs.share(r.lo), bs.share(r.hi), sentence, exps, unit="share",
                 margin=margins.A.text, level=level)


def claim_b(frames: Frames) -> Claim:
    c = compare(frames, "b", "partition_vs_sort", "BM_Build", "builder", "sort", "homework",
                margins.B)
    if isinstance(c, Claim):
        return c
    r = c.ratio
    sentence = (f"Sorting every subarray takes {fmt.ratio_ci(r.value, r.lo, r.hi)} the time of "
                f"the homework's quickselect at N = {fmt.count(c.n)} ({range_text(c.results)}; "
                f"{family_text(len(c.results))}); "
                f"{split_text(c.results, 'partitioning is at least 1.5× faster', margins.B)}.")
    base = by_n(frames, "partition_vs_sort", "BM_Build", builder="homework")
    presort = by_n(frames, "partition_vs_sort", "BM_Build", builder="presort")
    if not presort.empty:
        p = per_n_ratios(presort, base, margins.B)[-1]
        sentence += (f" Sorting once per axis up front takes "
                     f"{fmt.ratio_ci(p[1].value, p[1].lo, p[1].hi)} at N = {fmt.count(p[0])}.")
    return Claim("b", HYPOTHESES["b"], c.verdict,
                 f"sort ÷ quickselect build, N = {fmt.count(c.n)}", r.value, r.lo, r.hi, sentence, ("partition_vs_sort",), margin=margins.B.text,
                 level=c.level)


def _h_words(results: list[Result], claimed: stats.Claimed, agree: str, low: str,
             high: str) -> str:
    """Which N agree, show no difference, cannot tell, or fall outside the claimed range (on the
    side named by `low` / `high`, or the opposite of the claim beyond the band)."""
    b = claimed.band or (NAN, NAN)
    groups: dict[str, list[int]] = {}
    for n, e, v in results:
        if v == stats.REFUTED:
            opposite = e.hi < b[0] if claimed.low >= 1 else e.lo > b[1]
            word = "the opposite holds" if opposite else low if e.hi <= claimed.low else high
        else:
            word = {stats.SUPPORTED: agree, stats.INCONCLUSIVE: "the interval cannot tell",
                    stats.EQUIVALENT: f"no difference beyond ±{fmt.percent(stats.EQUIVALENCE, 2)}"
                    }[v]
        groups.setdefault(word, []).append(n)
    return "; ".join(f"{w} at N = {n_list(ns)}" for w, ns in groups.items())


def half_width(e: stats.Estimate) -> float:
    """An interval's geometric half-width: sqrt(hi / lo) - 1 (NaN without an interval)."""
    return math.sqrt(e.hi / e.lo) - 1 if e.lo > 0 and not math.isnan(e.hi) else NAN


def _resolution(trace: list[Result], totals: list[Result], processes: int) -> str:
    """Whether the intervals are narrow enough to tell a 2% effect from none."""
    m = margins.H_RESOLUTION
    widths = {"trace": [(n, half_width(e)) for n, e, _ in trace],
              "total": [(n, half_width(e)) for n, e, _ in totals]}
    text = ", ".join(f"{what} ±{fmt.percent(max(w for _, w in ws), 2)}"
                     for what, ws in widths.items())
    coarse = sorted({n for ws in widths.values() for n, w in ws if not w < m})
    if not coarse:
        return (f" The intervals' half-widths, at most {text}, are below the "
                f"{fmt.percent(m, 2)} margin: the experiment resolves the claim.")
    return (f" The intervals' half-widths, at most {text}, are not below the "
            f"{fmt.percent(m, 2)} margin at N = {n_list(coarse)}: with {processes} processes the "
            f"experiment cannot resolve \"somewhat\" or \"slightly\" there.")


def claim_h(frames: Frames) -> Claim:
    """"Improved the ray-tracing times somewhat, but the increased preprocessing time made the
    total time slightly worse": the trace 2% to 1.5x faster and build + trace 2% to 10% slower
    (margins.H_TRACE, H_TOTAL), at every N, Bonferroni over both parts' N."""
    exps = ("split_axis",)
    if (c := missing(frames, "h", exps)):
        return c
    hb = by_n(frames, "split_axis", "BM_Build", builder="homework", mode="cold")
    lb = by_n(frames, "split_axis", "BM_Build", builder="longest_axis", mode="cold")
    ht = by_n(frames, "split_axis", "BM_Trace", builder="homework")
    lt = by_n(frames, "split_axis", "BM_Trace", builder="longest_axis")
    trace_ns = sorted(set(lt["n"]) & set(ht["n"]))
    total_ns = [int(n) for n in sorted(set(frames["split_axis"]["n"]))
                if all((x["n"] == n).any() for x in (lb, lt, hb, ht))]
    k = len(trace_ns) + len(total_ns)
    if not trace_ns or not total_ns:
        return untested("h", exps, "Not tested: no N has cold builds and traces of both trees.")
    level = stats.bonferroni(k)
    trace = per_n_ratios(lt, ht, margins.H_TRACE, level)
    totals = []
    for n in total_ns:
        r = stats.ratio_of_sums_ci(*[x.loc[x["n"] == n, "seconds"] for x in (lb, lt, hb, ht)],
                                   level=level)
        totals.append((n, r, stats.verdict(r.lo, r.hi, margins.H_TOTAL)))
    v_trace = stats.every(v for _, _, v in trace)
    v_total = stats.every(v for _, _, v in totals)
    verdict = both(v_trace, v_total)
    n, t, _ = trace[-1]
    _, tot, _ = totals[-1]
    processes = int(frames["split_axis"].index.nunique())
    trace_words = _h_words(trace, margins.H_TRACE, "faster by 2% to 1.5×, \"somewhat\"",
                           "faster by more than \"somewhat\" (1.5× or more)",
                           "not faster by the 2% margin")
    total_words = _h_words(totals, margins.H_TOTAL, "worse by 2% to 10%, \"slightly\"",
                           "not worse by the 2% margin",
                           "worse by more than \"slightly\" (10% or more)")
    sentence = (f"Longest-axis cuts trace in {fmt.ratio_ci(t.value, t.lo, t.hi)} the time of "
                f"cycling axes at N = {fmt.count(n)} ({trace_words}: {v_trace}), and build + "
                f"trace takes {fmt.ratio_ci(tot.value, tot.lo, tot.hi)} ({total_words}: "
                f"{v_total}); {family_text(k)}.{_resolution(trace, totals, processes)}")
    return Claim("h", HYPOTHESES["h"], verdict, f"total time ratio, N = {fmt.count(n)}",
                 tot.value, tot.lo, tot.hi, sentence, exps, margin=margins.H_TEXT, level=level)
