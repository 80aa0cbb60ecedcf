"""Claim (j): "expected running time O(N lg N)" for the build.

Judged on the cold builds of homework_table (warm builds reported beside them, not judged), one
observation per process and N (its median), at N >= N_FIT_MIN:

- the trend: F = the factor by which t / (N lg2 N) changes per tenfold N (growth.per_decade), with
  its 95% interval over processes. N lg N predicts 1; a linear build about 0.85 on these N; N^1.5
  about 2.6. Margin: F inside (1/PER_DECADE, PER_DECADE), half the way (on a log scale) from N lg N
  to a linear build, so the test also rules out a build linear in N;
- the shape: the fit t = a·N lg2 N + b·N (WLS, weights 1/t²) within ±BAND of every median at
  N >= N_FIT_MIN. The homework's own preprocessing column, which it called O(N lg N), departs
  from its own such fit by under 10%; a larger departure at some N is a step the model misses.

supported: F's interval inside the margin and the fit within the band at every N; refuted: F's
interval wholly outside the margin (faster or slower growth than N lg N); inconclusive otherwise,
or with fewer than MIN_NS values of N at or above N_FIT_MIN (a shape needs three).

Below N_FIT_MIN the arrays (about 40 bytes a sphere) fit the first-level data cache: a different
constant per operation, which says nothing about growth; those N are shown, not judged."""
from __future__ import annotations

import math

import pandas as pd

from analysis import stats
from analysis.claims.claim import HYPOTHESES, Claim, Frames, missing, untested
from analysis.load import homework
from analysis.stats import growth
from analysis.util import fmt

KEY = "j"
EXPERIMENT = "homework_table"
N_FIT_MIN = 10_000
PER_DECADE = 1.1
BAND = 0.15
MIN_NS = 3
JUDGED = "cold"
CLAIMED = stats.Claimed(1 / PER_DECADE, PER_DECADE, None,
                        f"t ÷ (N lg N) changes by less than {PER_DECADE:g}× per tenfold N "
                        f"(factor in ({1 / PER_DECADE:.3f}, {PER_DECADE:g})) at N >= "
                        f"{N_FIT_MIN:,}, and t = a·N lg N + b·N fits within ±{BAND:.0%} there")


def samples(df: pd.DataFrame, mode: str) -> growth.Samples:
    """The homework builder's builds in `mode`, N -> repetitions (indexed by process)."""
    b = df[(df["family"] == "BM_Build") & (df["mode"] == mode)]
    if "builder" in b:
        b = b[b["builder"] == "homework"]
    return {int(n): g["seconds"] for n, g in b.groupby("n")}


def fit_range(s: growth.Samples) -> list[int]:
    return [n for n in sorted(s) if n >= N_FIT_MIN]


def within_band(ratio: float) -> bool:
    return not math.isnan(ratio) and 1 / (1 + BAND) <= ratio <= 1 + BAND


def homework_departure() -> float:
    """The largest |t / fit − 1| of the homework's own preprocessing column over N >= 1,000
    (one value per N, so the fit is the plain weighted least squares)."""
    t = homework.table()
    t = t[t["n"] >= 1000]
    s = {int(r.n): stats.by_process([[r.build_seconds]]) for r in t.itertuples()}
    fit = growth.nlogn_fit(s)
    return max(abs(r - 1) for r in fit.ratios.values())


def _exp(p: float) -> str:
    return "–" if math.isnan(p) else f"{p:.2f}"


def _conclusion(verdict: str, f: stats.Estimate, shape_ok: bool, k: int) -> str:
    if k < MIN_NS:
        return (f"{k} N at or above {fmt.count(N_FIT_MIN)} are too few to judge (a shape "
                f"needs {MIN_NS})")
    if verdict == stats.SUPPORTED:
        return "the build grows as N lg N"
    if verdict == stats.REFUTED:
        return ("the build grows faster than N lg N" if f.lo >= PER_DECADE
                else "the build grows slower than N lg N")
    if not math.isnan(f.lo) and CLAIMED.low < f.lo and f.hi < CLAIMED.high and not shape_ok:
        return "the trend is N lg N's but the fit misses a step, so the shape is not"
    return "the interval cannot tell N lg N from the growth laws beside it"


def _p_text(p: float) -> str:
    text = fmt.p_value(p)
    return f"p {text}" if text.startswith("<") else f"p = {text}"


def _beyond(cold: growth.Samples, warm: growth.Samples, fit: growth.NLogNFit) -> str:
    """What the largest N show of memory: their t / fit, and cold over warm."""
    big = [n for n in sorted(cold) if n >= 1_000_000]
    if not big:
        return ""
    parts = " and ".join(f"{fmt.ratio(fit.ratios[n])} at N = {fmt.count(n)}" for n in big)
    inside = all(within_band(fit.ratios[n]) for n in big)
    text = (f" Memory at the largest N: the cold build is {parts} of the fit, "
            + ("within the band: the arrays outgrowing the caches move the constant, not the "
               "growth" if inside else "outside the band: a step the model misses"))
    n = big[-1]
    if n in warm:
        r = stats.ratio_ci(cold[n], warm[n])
        cost = ("not distinguishable from none" if r.lo <= 1 <= r.hi else
                f"{fmt.percent(r.value - 1, 2)} of the warm time" if r.lo > 1 else
                "negative (the cold build is the faster)")
        text += (f"; fresh memory against reused (cold ÷ warm) "
                 f"{fmt.ratio_ci(r.value, r.lo, r.hi)} at N = {fmt.count(n)}: the page faults' "
                 f"cost is {cost}")
    return text + "."


def _below(cold: growth.Samples, first: int) -> str:
    """The N below the fit, as the time per N lg N relative to the first N fitted."""
    small = [n for n in sorted(cold) if 2 <= n < first]
    if not small:
        return ""
    per = {n: stats.median(cold[n]) / float(growth.nlogn(n)) for n in [*small, first]}
    n = small[-1]
    return (f" Below {fmt.count(first)} (not judged): at N = {fmt.count(n)} the time per N lg N "
            f"is {fmt.ratio(per[n] / per[first])} that at {fmt.count(first)}, arrays that fit "
            "the first-level cache.")


def claim_j(frames: Frames) -> Claim:
    exps = (EXPERIMENT,)
    if (c := missing(frames, KEY, exps)):
        return c
    cold = samples(frames[EXPERIMENT], JUDGED)
    ns = fit_range(cold)
    if len(ns) < 2:
        return untested(KEY, exps, f"Not tested: {EXPERIMENT} has {len(ns)} N at or above "
                                   f"{fmt.count(N_FIT_MIN)} with cold builds.")
    f = growth.per_decade({n: cold[n] for n in ns}).estimate
    fit = growth.nlogn_fit(cold, over=ns)
    worst = max(ns, key=lambda n: abs(fit.ratios[n] - 1))
    shape_ok = all(within_band(fit.ratios[n]) for n in ns)
    verdict = stats.verdict(f.lo, f.hi, CLAIMED)
    if len(ns) < MIN_NS or (verdict == stats.SUPPORTED and not shape_ok):
        verdict = stats.INCONCLUSIVE
    q = growth.nlogn_slope(ns)
    p = [q + math.log10(x) for x in (f.value, f.lo, f.hi)] if not math.isnan(f.lo) else \
        [q + math.log10(f.value), math.nan, math.nan]
    band = (f"stays within ±{BAND:.0%} at every N >= {fmt.count(N_FIT_MIN)}" if shape_ok else
            f"leaves the ±{BAND:.0%} band")
    warm = samples(frames[EXPERIMENT], "warm")
    warm_ns = fit_range(warm)
    warm_text = ""
    if len(warm_ns) >= 2:
        w = growth.per_decade({n: warm[n] for n in warm_ns}).estimate
        warm_text = f" Warm builds: {fmt.ratio_ci(w.value, w.lo, w.hi)} per tenfold N."
    sentence = (
        f"Cold builds at N = {fmt.count(ns[0])} to {fmt.count(ns[-1])}: the time per N lg N "
        f"changes by {fmt.ratio_ci(f.value, f.lo, f.hi)} per tenfold N (95% over processes; N lg N "
        f"predicts 1×, a linear build {fmt.ratio(growth.linear_per_decade(ns))}); as a power law, "
        f"N^{_exp(p[0])} [{_exp(p[1])}, {_exp(p[2])}] where N lg N itself is "
        f"N^{_exp(q)} on these N: {_conclusion(verdict, f, shape_ok, len(ns))}. The fit "
        f"t = a·N lg N + b·N (weights 1/t²) {band} (its largest departure "
        f"{fmt.ratio(fit.ratios[worst])} at N = {fmt.count(worst)}; the homework's own column "
        f"departs from such a fit by at most {fmt.percent(homework_departure(), 2)}); its N lg N "
        f"term against t = b·N alone: F test {_p_text(fit.f_p)}."
        f"{_beyond(cold, warm, fit)}{_below(cold, ns[0])}{warm_text}")
    return Claim(KEY, HYPOTHESES[KEY], verdict,
                 f"t ÷ (N lg N) per tenfold N, cold, N = {fmt.count(ns[0])}–{fmt.count(ns[-1])}",
                 f.value, f.lo, f.hi, sentence, exps, margin=CLAIMED.text)
