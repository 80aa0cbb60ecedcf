"""Claims about tracing: (d) the box test is the bottleneck, (e) Williams beats Smits, (f) a
non-recursive traversal is faster, (g) N far from a power of two."""
from __future__ import annotations

import numpy as np

from analysis import stats
from analysis.claims.claim import (HYPOTHESES, NAN, Claim, Frames, by_n, compare, missing,
                                   per_n_ratios, range_text, split_text, untested)
from analysis.tables.power_of_two import kind
from analysis.tables.slab_micro import per_test
from analysis.util import fmt

HIT_RATE = 50  # the micro-benchmark's hit rate used for (d), or the nearest measured


def _counts(frames: Frames) -> str:
    df = frames.get("homework_table")
    if df is None:
        return ""
    t = df[df["family"] == "BM_Trace"]
    r = t[t["n"] == t["n"].max()].iloc[0]
    return (f" At N = {fmt.count(r.n)} a ray makes {fmt.sig(r.box_tests_per_ray)} box tests and "
            f"{fmt.sig(r.sphere_tests_per_ray)} sphere tests.")


def claim_d(frames: Frames) -> Claim:
    exps = ("slab_test",)
    if frames.get("slab_test") is None:
        return untested("d", exps, "Not tested: slab_test was not run." + _counts(frames))
    micro = per_test(frames["slab_test"])
    micro = micro[micro["slab"] == "williams"]
    rates = sorted(set(micro["hit_rate"]))
    rate = min(rates, key=lambda h: (abs(h - HIT_RATE), h))
    per = micro.loc[micro["hit_rate"] == rate, "seconds_per_test"]
    trace = by_n(frames, "slab_test", "BM_Trace", slab="williams")
    n = int(trace["n"].max())
    at = trace[trace["n"] == n]
    tests, rays = float(at["box_tests_per_ray"].median()), float(at["rays"].median())
    sphere = float(at["sphere_tests_per_ray"].median()) if "sphere_tests_per_ray" in at else NAN
    share = stats.ratio_ci(per * tests * rays, at["seconds"])
    verdict = stats.verdict(share.lo, share.hi, ">", 0.5)
    conclusion = {
        stats.SUPPORTED: "more than half: the box test is the bottleneck",
        stats.REFUTED: "less than half: memory traffic, traversal and the sphere tests take "
                       "the larger part",
        stats.UNCLEAR: "its interval includes one half",
    }[verdict]
    sentence = (f"At N = {fmt.count(n)} a ray makes {fmt.sig(tests)} box tests and "
                f"{fmt.sig(sphere)} sphere tests; at the micro-benchmark's "
                f"{fmt.seconds(stats.median(per))} per test ({fmt.number(rate)}% hits) the box tests "
                f"come to {fmt.percent_ci(share.value, share.lo, share.hi)} of the trace time, "
                f"{conclusion}. The batch's tests are independent and in cache, so this is the "
                f"arithmetic's share, a lower bound on its cost in place.")
    return Claim("d", HYPOTHESES["d"], verdict, f"box-test share of trace, N = {fmt.count(n)}",
                 share.value, share.lo, share.hi, sentence, exps, unit="share")


def claim_e(frames: Frames) -> Claim:
    c = compare(frames, "e", "slab_test", "BM_Trace", "slab", "smits", "williams", ">")
    if isinstance(c, Claim):
        return c
    r = c.ratio
    sentence = (f"In place, Smits's branchy test traces in {fmt.ratio_ci(r.value, r.lo, r.hi)} "
                f"the time of Williams's at N = {fmt.count(c.n)} ({range_text(c.results)}); "
                f"{split_text(c.results, 'Williams is faster')}.")
    micro = per_test(frames["slab_test"])
    ms, mw = micro[micro["slab"] == "smits"], micro[micro["slab"] == "williams"]
    if not ms.empty and not mw.empty:
        m = stats.ratio_ci(ms["seconds_per_test"], mw["seconds_per_test"])
        sentence += (f" Over the micro-benchmark's batches (all hit rates) Smits takes "
                     f"{fmt.ratio_ci(m.value, m.lo, m.hi)} the time per test.")
    return Claim("e", HYPOTHESES["e"], c.verdict, f"smits ÷ williams trace, N = {fmt.count(c.n)}",
                 r.value, r.lo, r.hi, sentence, ("slab_test",))


def claim_f(frames: Frames) -> Claim:
    c = compare(frames, "f", "traversal", "BM_Trace", "traversal", "stack", "recursive", "<")
    if isinstance(c, Claim):
        return c
    r = c.ratio
    df = by_n(frames, "traversal", "BM_Trace")
    at = df[df["n"] == c.n].groupby("traversal")["seconds"].median()
    sentence = (f"The explicit-stack traversal traces in {fmt.ratio_ci(r.value, r.lo, r.hi)} the "
                f"time of the recursive one at N = {fmt.count(c.n)} ({range_text(c.results)}); "
                f"{split_text(c.results, 'the stack is faster')}. Fastest there: {at.idxmin()}.")
    return Claim("f", HYPOTHESES["f"], c.verdict, f"stack ÷ recursive trace, N = {fmt.count(c.n)}",
                 r.value, r.lo, r.hi, sentence, ("traversal",))


def claim_g(frames: Frames) -> Claim:
    exps = ("power_of_two",)
    if (c := missing(frames, "g", exps)):
        return c
    t = by_n(frames, "power_of_two", "BM_Trace")
    med = t.groupby("n").median(numeric_only=True)
    pairs = [(n, n + 1) for n in med.index if kind(int(n)) == "2^k" and n + 1 in med.index]
    if len(pairs) < 2:
        return untested("g", exps, "Not tested: fewer than two (2^k, 2^k + 1) pairs measured.")
    ratio = {c: np.array([med.loc[b, c] / med.loc[a, c] for a, b in pairs])
             for c in ("box_tests_per_ray", "thin_fraction", "sah_cost")}
    box, thin = stats.median_ci(ratio["box_tests_per_ray"]), stats.median_ci(ratio["thin_fraction"])
    sah = stats.median_ci(ratio["sah_cost"])
    v_box, v_thin = (stats.verdict(e.lo, e.hi, ">") for e in (box, thin))
    verdict = stats.REFUTED if stats.REFUTED in (v_box, v_thin) else \
        stats.SUPPORTED if v_box == v_thin == stats.SUPPORTED else stats.UNCLEAR
    traces = [stats.ratio_ci(t.loc[t["n"] == b, "seconds"], t.loc[t["n"] == a, "seconds"])
              for a, b in pairs]
    slower = sum(r.lo > 1 for r in traces)
    spine = med.loc[[b for _, b in pairs], "right_spine_length"] if "right_spine_length" in med \
        else None
    sentence = (f"Over {len(pairs)} pairs (2^k, 2^k + 1), k = {int(np.log2(pairs[0][0]))} to "
                f"{int(np.log2(pairs[-1][0]))}, one sphere more gives a ray "
                f"{fmt.ratio_ci(box.value, box.lo, box.hi)} the box tests, "
                f"{fmt.ratio_ci(sah.value, sah.lo, sah.hi)} the SAH cost and "
                f"{fmt.ratio_ci(thin.value, thin.lo, thin.hi)} the share of thin boxes "
                f"(medians over k); the trace is distinguishably slower in {slower} of "
                f"{len(pairs)} pairs.")
    if spine is not None and (spine <= 1).all() and v_thin != stats.SUPPORTED:
        sentence += (" At 2^k + 1 the right subtree is a single sphere, so the extra tests come "
                     "from the extra level, not from thin boxes.")
    return Claim("g", HYPOTHESES["g"], verdict, "thin-box share, 2^k+1 ÷ 2^k", thin.value,
                 thin.lo, thin.hi, sentence, exps)
