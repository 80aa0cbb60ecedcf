"""Claim (g): "if the number of objects is far from a power of two, there will be many long,
thin boxes on the right side of the tree ... they will 'catch' a lot of rays that miss the
contents outright".

Tested where the mechanism should be strongest, at 2^k + m with 1 << m << 2^k (m = 2^(k−8),
2^(k−4)): the right spine's area-weighted aspect must be thin (> 4, the thin-box rule of the
tree's counters), and rays must pay for it against 2^(k+1), the perfect tree of the same depth
with more spheres, which without the artefact costs a ray at least as much: box tests per ray
and trace time both more than 1.02x. The intervals of every pair 2^k + m against 2^(k+1)
(every m measured, the judged ones among them) are at the Bonferroni level over all pairs."""
from __future__ import annotations

from analysis import stats
from analysis.claims import margins
from analysis.claims.claim import HYPOTHESES, Claim, Frames, family_text, missing, untested
from analysis.tables import power_of_two as tp
from analysis.util import fmt

EXPERIMENTS = ("power_of_two",)


def conjunction(parts: list[str]) -> str:
    """One verdict for a claim that needs every part: supported when all are; refuted when one
    is, or when one excludes the effect while others cannot tell; equivalent when the parts that
    exclude it show no difference and the rest hold; else inconclusive."""
    excluded = [p for p in parts if p in (stats.REFUTED, stats.EQUIVALENT)]
    if not excluded:
        return stats.SUPPORTED if all(p == stats.SUPPORTED for p in parts) else stats.INCONCLUSIVE
    if stats.REFUTED in excluded or stats.INCONCLUSIVE in parts:
        return stats.REFUTED
    return stats.EQUIVALENT


def _name(p: tp.Pair) -> str:
    return f"N = {fmt.count(p.n)} ({tp.label(p.k, p.m)}, k = {p.k})"


def _pay_words(p: tp.Pair, v: str) -> str:
    e = p.trace
    if v == stats.SUPPORTED:
        return "slower by the margin"
    if v == stats.EQUIVALENT:
        return f"no difference beyond ±{fmt.percent(stats.EQUIVALENCE, 2)}"
    if v == stats.REFUTED:
        return "faster" if e.hi < margins.G.band[0] else "not slower by the margin"
    return "the interval cannot tell"


def _groups(ps: list[tp.Pair]) -> str:
    """Every pair's trace against 2^(k+1), grouped by what its interval says."""
    groups: dict[str, list[str]] = {}
    for p in ps:
        v = stats.verdict(p.trace.lo, p.trace.hi, margins.G)
        groups.setdefault(_pay_words(p, v), []).append(
            f"{fmt.count(p.n)} ({fmt.ratio_ci(p.trace.value, p.trace.lo, p.trace.hi)})")
    return "; ".join(f"{words} at N = {', '.join(ns)}" for words, ns in groups.items())


def _judged(p: tp.Pair, aspect: float) -> tuple[str, str]:
    """The verdict at one judged pair and its words."""
    thin = stats.SUPPORTED if aspect > margins.G_THIN else stats.REFUTED
    box = stats.verdict(p.box.lo, p.box.hi, margins.G)
    trace = stats.verdict(p.trace.lo, p.trace.hi, margins.G)
    box_text = (fmt.ratio(p.box.value) if p.box.lo == p.box.hi
                else fmt.ratio_ci(p.box.value, p.box.lo, p.box.hi))
    verdict = conjunction([thin, box, trace])
    box_why = {stats.EQUIVALENT: "rays make no more box tests than at 2^(k+1), within ±2%",
               stats.REFUTED: "rays make fewer box tests"}
    trace_why = "the trace-time interval cannot tell" if trace == stats.INCONCLUSIVE \
        else f"the trace is {_pay_words(p, trace)}"
    why = [w for v, w in ((thin, "the spine is not thin"), (box, box_why.get(box, "")),
                          (trace, trace_why))
           if v != stats.SUPPORTED and w and verdict != stats.SUPPORTED]
    words = (f"at {_name(p)} the right spine's aspect is {fmt.sig(aspect)} "
             f"({'thin' if thin == stats.SUPPORTED else 'not thin'}), a ray makes {box_text} the "
             f"box tests of 2^(k+1) and the trace takes "
             f"{fmt.ratio_ci(p.trace.value, p.trace.lo, p.trace.hi)} its time: {verdict}"
             + (f" ({'; '.join(why)})" if why else ""))
    return verdict, words


def claim_g(frames: Frames) -> Claim:
    if (c := missing(frames, "g", EXPERIMENTS)):
        return c
    df = frames["power_of_two"]
    trace = tp.trace_rows(df)
    if "right_spine_aspect" not in trace:
        return untested("g", EXPERIMENTS, "Not tested: power_of_two lacks the right-spine "
                                          "counters (measured before they existed).")
    ps = tp.pairs(df)
    judged = [p for p in ps if tp.judged(p.k, p.m)]
    if not judged:
        return untested("g", EXPERIMENTS, "Not tested: no 2^k + m with m = 2^(k−8) or 2^(k−4) "
                                          "was measured with its 2^(k+1).")
    level = stats.bonferroni(len(ps))
    verdicts, parts = [], []
    for p in judged:
        v, words = _judged(p, tp.counters_at(df, p.n)["right_spine_aspect"])
        verdicts.append(v)
        parts.append(words)
    verdict = stats.every(verdicts)
    perfect = {p.perfect: tp.counters_at(df, p.perfect)["right_spine_aspect"] for p in judged}
    shallow = [(p, tp.counters_at(df, 1 << p.k)["box_tests_per_ray"]) for p in judged]
    extra = [tp.counters_at(df, p.n)["box_tests_per_ray"] / b for p, b in shallow]
    last = judged[-1]
    sentence = (f"Judged where the long thin boxes should be, m = 2^(k−8) and 2^(k−4) "
                f"({family_text(len(ps))}: every 2^k + m against its 2^(k+1); box tests are "
                f"counts over the same rays, exact): {'; '.join(parts)}. The perfect trees' right "
                f"spines have aspect {', '.join(fmt.sig(a) for a in perfect.values())}. Against "
                f"2^k, one level shallower, the judged trees make "
                f"{', '.join(fmt.ratio(x) for x in extra)} the box tests, the cost of the extra "
                f"level that 2^(k+1) has too. Every pair's trace against 2^(k+1): "
                f"{_groups(ps)}.")
    return Claim("g", HYPOTHESES["g"], verdict,
                 f"trace ÷ 2^(k+1), N = {fmt.count(last.n)} ({tp.label(last.k, last.m)})",
                 last.trace.value, last.trace.lo, last.trace.hi, sentence, EXPERIMENTS,
                 margin=margins.G.text, level=level)
