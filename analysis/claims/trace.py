"""Claims about tracing: (d) the box test is the bottleneck, (e) Williams beats Smits by a
little, (f) a non-recursive traversal is faster. (g), N far from a power of two, is
analysis.claims.thin_boxes's."""
from __future__ import annotations

from analysis import stats
from analysis.load.homework import at_homework_image
from analysis.claims import margins
from analysis.claims.claim import (HYPOTHESES, Claim, Frames, Result, by_n, common_ns, compare,
                                   family_text, missing, n_list, per_n_ratios, range_text,
                                   split_text, untested)
from analysis.tables.slab_micro import per_test
from analysis.util import fmt

TWICE = "BM_BoxTestTwice"  # recursive/williams with the box test evaluated twice at every box
ONCE = {"builder": "homework", "traversal": "recursive", "slab": "williams"}


def _counts(frames: Frames) -> str:
    df = frames.get("homework_table")
    if df is None:
        return ""
    t = at_homework_image(df[df["family"] == "BM_Trace"])
    r = t[t["n"] == t["n"].max()].iloc[0]
    return (f" At N = {fmt.count(r.n)} a ray makes {fmt.sig(r.box_tests_per_ray)} box tests and "
            f"{fmt.sig(r.sphere_tests_per_ray)} sphere tests.")


def box_test_shares(frames: Frames) -> tuple[list[Result], float]:
    """Per N: the box test's share of the trace, (T_twice − T_once) / T_once, from the paired
    ratio T_twice / T_once over processes, with its verdict; at the Bonferroni level over N."""
    twice = by_n(frames, "slab_test", TWICE, **ONCE)
    once = by_n(frames, "slab_test", "BM_Trace", **ONCE)
    ns = common_ns(twice, once) if not twice.empty else []
    level = stats.bonferroni(max(1, len(ns)))
    out = []
    for n in ns:
        r = stats.ratio_ci(twice.loc[twice["n"] == n, "seconds"],
                           once.loc[once["n"] == n, "seconds"], level)
        share = stats.Estimate(r.value - 1, r.lo - 1, r.hi - 1)
        out.append((n, share, stats.verdict(share.lo, share.hi, margins.D)))
    return out, level


def claim_d(frames: Frames) -> Claim:
    exps = ("slab_test",)
    if frames.get("slab_test") is None:
        return untested("d", exps, "Not tested: slab_test was not run." + _counts(frames))
    res, level = box_test_shares(frames)
    if not res:
        return untested("d", exps, f"Not tested: slab_test has no {TWICE} rows beside its "
                                   "recursive/williams traces (measured before the in-situ "
                                   "ablation existed); a share from the micro-benchmark's cost "
                                   "per test is no bound and decides nothing." + _counts(frames))
    verdict = stats.every(v for _, _, v in res)
    n, share, _ = res[-1]
    at = by_n(frames, "slab_test", "BM_Trace", **ONCE)
    at = at[at["n"] == n]
    conclusion = {
        stats.SUPPORTED: "more than half at every N: the box test is the bottleneck",
        stats.REFUTED: "at most half at some N: there the rest of the traversal, its memory "
                       "traffic and the sphere tests take the larger part",
        stats.INCONCLUSIVE: "not every N is decided" if len(res) > 1
        else "the interval includes one half",
    }[verdict]
    detail = f" ({split_text(res, 'more than half', margins.D)})" \
        if len({v for _, _, v in res}) > 1 else ""
    spread = "" if len(res) == 1 else (
        f"from {fmt.percent(min(e.value for _, e, _ in res))} to "
        f"{fmt.percent(max(e.value for _, e, _ in res))} over N; ")
    sentence = (f"In situ, the recursive traversal with the Williams box test evaluated twice at "
                f"every box traces the same image; the box test's share of the trace, (T_twice − "
                f"T_once) ÷ T_once paired by process, is "
                f"{fmt.percent_ci(share.value, share.lo, share.hi)} at N = {fmt.count(n)} "
                f"({spread}{family_text(len(res))}): {conclusion}{detail}. A ray makes "
                f"{fmt.sig(float(at['box_tests_per_ray'].median()))} box tests there. The second "
                f"evaluation reads its box from L1, so the extra time is the test's arithmetic in "
                f"place, without the node's load, plus one function call per box: GCC does not "
                f"inline the box test in this traversal. The micro-benchmark's time per test is "
                f"context only: out of the traversal it bounds nothing.")
    return Claim("d", HYPOTHESES["d"], verdict, f"box-test share of the trace, N = {fmt.count(n)}",
                 share.value, share.lo, share.hi, sentence, exps, unit="share",
                 margin=margins.D.text, level=level)


def claim_e(frames: Frames) -> Claim:
    """The homework found Williams's test a little better, "not by enough to get excited
    about": supported between 1.02x and 1.2x; 1.2x or more contradicts it."""
    c = compare(frames, "e", "slab_test", "BM_Trace", "slab", "smits", "williams", margins.E)
    if isinstance(c, Claim):
        return c
    r = c.ratio
    sentence = (f"In place, Smits's branchy test traces in {fmt.ratio_ci(r.value, r.lo, r.hi)} "
                f"the time of Williams's at N = {fmt.count(c.n)} ({range_text(c.results)}; "
                f"{family_text(len(c.results))}); "
                f"{split_text(c.results, 'Williams is a little faster', margins.E)}.")
    if c.verdict == stats.REFUTED and (over := [n for n, e, _ in c.results
                                                if e.lo >= margins.E.high]):
        sentence += (f" At N = {n_list(over)} that is at least {fmt.ratio(margins.E.high)}: more "
                     "than the homework's \"not by enough to get excited about\", which this "
                     "contradicts.")
    micro = per_test(frames["slab_test"])
    rates = sorted(set(micro["hit_rate"]))
    pairs = [tuple(micro.loc[(micro["slab"] == s) & (micro["hit_rate"] == h), "seconds_per_test"]
                   for s in ("smits", "williams")) for h in rates]
    if pairs and all(len(a) and len(b) for a, b in pairs):
        m = stats.mean_ratio_ci(pairs)
        sentence += (f" Over the micro-benchmark's batches (mean over hit rates, 95%) Smits takes "
                     f"{fmt.ratio_ci(m.value, m.lo, m.hi)} the time per test.")
    return Claim("e", HYPOTHESES["e"], c.verdict, f"smits ÷ williams trace, N = {fmt.count(c.n)}",
                 r.value, r.lo, r.hi, sentence, ("slab_test",), margin=margins.E.text,
                 level=c.level)


def _non_recursive(traversals: set[str]) -> list[str]:
    return sorted(traversals - {"recursive"}, key=lambda t: (t != "stack", t))


def claim_f(frames: Frames) -> Claim:
    """Every non-recursive traversal against the recursive one at every N, Bonferroni over
    traversals x N. The homework's "could be improved by writing a non-recursive algorithm"
    holds when one of them is faster by the margin at every N."""
    exps = ("traversal",)
    if (c := missing(frames, "f", exps)):
        return c
    df = by_n(frames, "traversal", "BM_Trace")
    base = df[df["traversal"] == "recursive"]
    others = _non_recursive(set(df["traversal"]))
    if base.empty or not others:
        return untested("f", exps, "Not tested: traversal needs the recursive traversal and a "
                                   "non-recursive one.")
    rows = {t: df[df["traversal"] == t] for t in others}
    k = sum(len(common_ns(rows[t], base)) for t in others)
    if not k:
        return untested("f", exps, "Not tested: no N has a non-recursive and the recursive "
                                   "traversal.")
    level = stats.bonferroni(k)
    results = {t: per_n_ratios(rows[t], base, margins.F, level) for t in others}
    results = {t: r for t, r in results.items() if r}
    per = {t: stats.every(v for _, _, v in r) for t, r in results.items()}
    faster = [t for t, v in per.items() if v == stats.SUPPORTED]
    verdict = stats.some(per.values())
    shown = min(faster, key=lambda t: results[t][-1][1].value) if faster else next(iter(results))
    parts = []
    for t, r in results.items():
        n, e, _ = r[-1]
        detail = "" if per[t] == stats.SUPPORTED else \
            f"; {split_text(r, 'faster by the margin', margins.F)}"
        parts.append(f"{t} {fmt.ratio_ci(e.value, e.lo, e.hi)} at N = {fmt.count(n)} "
                     f"({range_text(r)}{detail}): {per[t]}")
    overall = {
        stats.SUPPORTED: f"{', '.join(faster)} {'is' if len(faster) == 1 else 'are'} faster "
                         "than the recursive traversal by the margin at every N",
        stats.REFUTED: "no non-recursive traversal is faster by the margin at every N",
        stats.EQUIVALENT: "every non-recursive traversal takes the recursive one's time, within "
                          "the margin",
        stats.INCONCLUSIVE: "no non-recursive traversal is shown faster by the margin at "
                            "every N, and not every one is ruled out",
    }[verdict]
    n, r, _ = results[shown][-1]
    sentence = (f"Trace time of each non-recursive traversal ÷ the recursive one "
                f"({family_text(k)}: traversals × N): {'; '.join(parts)}. Overall: {overall}.")
    return Claim("f", HYPOTHESES["f"], verdict, f"{shown} ÷ recursive trace, N = {fmt.count(n)}",
                 r.value, r.lo, r.hi, sentence, exps, margin=margins.F.text, level=level)
