"""Claims about the build: (a) preprocessing dominates, (b) partitioning beats sorting, (c) the
breakpoint of 8, (h) longest-axis cuts."""
from __future__ import annotations

from analysis import stats
from analysis.claims.claim import (HYPOTHESES, Claim, Frames, by_n, compare, missing,
                                   per_n_ratios, range_text, split_text, untested)
from analysis.stats.cutoff import choose_cutoff
from analysis.util import fmt


def _share(r: float) -> float:
    return r / (1.0 + r)


HOMEWORK_MAX_N = 500_000  # the largest row the homework ran: its claim is about its own table


def claim_a(frames: Frames) -> Claim:
    """Judged over the homework's own rows (N <= 500,000); larger N is reported beside it."""
    exps = ("homework_table",)
    if (c := missing(frames, "a", exps)):
        return c
    build = by_n(frames, "homework_table", "BM_Build", mode="cold")
    trace = by_n(frames, "homework_table", "BM_Trace")
    every = per_n_ratios(build, trace, ">")
    res = [x for x in every if x[0] <= HOMEWORK_MAX_N]
    if not res:
        return untested("a", exps, "Not tested: no N of the homework's range has both a cold "
                                   "build and a trace.")
    verdict = stats.combine(v for _, _, v in res)
    n, r, _ = res[-1]
    conclusion = {
        stats.SUPPORTED: "preprocessing dominates at every N the homework ran",
        stats.REFUTED: "ray tracing dominates at every N the homework ran, as its own numbers "
                       "already showed",
        stats.UNCLEAR: "neither part dominates at every N the homework ran",
    }[verdict]
    beyond = [x for x in every if x[0] > HOMEWORK_MAX_N]
    beyond_text = "".join(
        f"; beyond its range the build is {fmt.percent_ci(_share(b.value), _share(b.lo), _share(b.hi))}"
        f" at N = {fmt.count(bn)}" for bn, b, _ in beyond[-1:])
    sentence = (f"Over the homework's rows (N = 1 to {fmt.count(HOMEWORK_MAX_N)}) the cold build is "
                f"at most {fmt.percent(max(_share(x[1].value) for x in res))} of build + trace "
                f"({fmt.percent_ci(_share(r.value), _share(r.lo), _share(r.hi))} at N = "
                f"{fmt.count(n)}): {conclusion}{beyond_text}; {split_text(every, 'the build takes longer')}.")
    return Claim("a", HYPOTHESES["a"], verdict, f"build share of build + trace, N = {fmt.count(n)}",
                 _share(r.value), _share(r.lo), _share(r.hi), sentence, exps, unit="share")


def claim_b(frames: Frames) -> Claim:
    c = compare(frames, "b", "partition_vs_sort", "BM_Build", "builder", "sort", "homework", ">")
    if isinstance(c, Claim):
        return c
    r = c.ratio
    sentence = (f"Sorting every subarray takes {fmt.ratio_ci(r.value, r.lo, r.hi)} the time of "
                f"the homework's quickselect at N = {fmt.count(c.n)} ({range_text(c.results)}); "
                f"{split_text(c.results, 'partitioning is faster')}.")
    base = by_n(frames, "partition_vs_sort", "BM_Build", builder="homework")
    presort = by_n(frames, "partition_vs_sort", "BM_Build", builder="presort")
    if not presort.empty:
        p = per_n_ratios(presort, base, ">")[-1]
        sentence += (f" Sorting once per axis up front takes "
                     f"{fmt.ratio_ci(p[1].value, p[1].lo, p[1].hi)} at N = {fmt.count(p[0])}.")
    if c.verdict == stats.SUPPORTED and r.lo < 1.5:
        sentence += " Faster, though under 1.5× is not what \"much\" suggests."
    return Claim("b", HYPOTHESES["b"], c.verdict, f"sort ÷ quickselect build, N = {fmt.count(c.n)}",
                 r.value, r.lo, r.hi, sentence, ("partition_vs_sort",))


def claim_c(frames: Frames) -> Claim:
    exps = ("insertion_cutoff",)
    if (c := missing(frames, "c", exps)):
        return c
    build = frames["insertion_cutoff"]
    build = build[build["family"] == "BM_Build"]
    if 8 not in set(build["cutoff"]):
        return Claim("c", HYPOTHESES["c"], stats.UNTESTED, "–", float("nan"), float("nan"),
                     float("nan"), "Not tested: breakpoint 8 was not measured.", exps)
    choice = choose_cutoff(build)
    best, same = choice["cutoff"], choice["indistinguishable"]
    ns = ", ".join(fmt.count(n) for n in choice["n"])
    if best == 8:
        value = lo = hi = 1.0
        verdict = stats.SUPPORTED if same == [8] else stats.UNCLEAR
        head = f"Breakpoint 8 is the fastest (mean over N = {ns})"
    else:
        e = next(e for e in choice["evidence"] if e["cutoff"] == 8)
        value, (lo, hi) = e["ratio"], e["ratio_ci"]
        verdict = stats.UNCLEAR if 8 in same else stats.REFUTED
        head = (f"The fastest breakpoint is {best}; 8 takes {fmt.ratio_ci(value, lo, hi)} its "
                f"build time (mean over N = {ns}, Holm-corrected p = {fmt.p_value(e['p_holm'])})")
    others = [c for c in same if c != best]
    tail = (f"breakpoints {', '.join(map(str, others))} are not distinguishable from {best}"
            if others else f"every other breakpoint is distinguishably slower than {best}")
    size = ""
    if best != 8 and abs(value - 1) < 0.05:
        size = f" The difference, {fmt.percent(abs(value - 1))}, is small in practice."
    return Claim("c", HYPOTHESES["c"], verdict, f"build at 8 ÷ build at {best}", value, lo, hi,
                 f"{head}; {tail}.{size}", exps)


def claim_h(frames: Frames) -> Claim:
    exps = ("split_axis",)
    if (c := missing(frames, "h", exps)):
        return c
    df = frames["split_axis"]
    hb = by_n(frames, "split_axis", "BM_Build", builder="homework", mode="cold")
    lb = by_n(frames, "split_axis", "BM_Build", builder="longest_axis", mode="cold")
    ht = by_n(frames, "split_axis", "BM_Trace", builder="homework")
    lt = by_n(frames, "split_axis", "BM_Trace", builder="longest_axis")
    trace = per_n_ratios(lt, ht, "<")
    totals = []
    for n in sorted(set(df["n"])):
        parts = [x.loc[x["n"] == n, "seconds"] for x in (lb, lt, hb, ht)]
        if all(len(p) for p in parts):
            r = stats.ratio_of_sums_ci(*parts)
            totals.append((int(n), r, stats.verdict(r.lo, r.hi, ">")))
    if not trace or not totals:
        return untested("h", exps, "Not tested: no N has cold builds and traces of both trees.")
    v_trace = stats.combine(v for _, _, v in trace)
    v_total = stats.combine(v for _, _, v in totals)
    if stats.REFUTED in (v_trace, v_total):
        verdict = stats.REFUTED
    elif v_trace == v_total == stats.SUPPORTED:
        verdict = stats.SUPPORTED
    else:
        verdict = stats.UNCLEAR
    n, t, _ = trace[-1]
    _, tot, _ = totals[-1]
    sentence = (f"Longest-axis cuts trace in {fmt.ratio_ci(t.value, t.lo, t.hi)} the time of "
                f"cycling axes at N = {fmt.count(n)} ({split_text(trace, 'faster')}), and build "
                f"+ trace takes {fmt.ratio_ci(tot.value, tot.lo, tot.hi)} "
                f"({split_text(totals, 'slower in total')}).")
    return Claim("h", HYPOTHESES["h"], verdict, f"total time ratio, N = {fmt.count(n)}",
                 tot.value, tot.lo, tot.hi, sentence, exps)
