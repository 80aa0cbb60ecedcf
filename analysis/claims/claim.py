"""The homework's claims as hypotheses. Each is a function from our results' DataFrames to a
Claim: a verdict (supported / refuted / equivalent within the margin / inconclusive / not
tested yet) against the claim's practical margin, an effect with its interval, and one sentence
generated from those numbers. A claim judged over a family of k comparisons (one per N, say)
computes every interval at the Bonferroni level 1 - 0.05/k and says so."""
from __future__ import annotations

from dataclasses import dataclass

import pandas as pd

from analysis import stats
from analysis.util import fmt

Frames = dict[str, pd.DataFrame]
Result = tuple[int, stats.Estimate, str]


@dataclass(frozen=True)
class Claim:
    key: str
    hypothesis: str
    verdict: str
    effect: str          # what the number measures
    value: float
    lo: float
    hi: float
    sentence: str
    experiments: tuple[str, ...]
    unit: str = "ratio"  # or "share"
    margin: str = ""     # the effects the claim predicts, with their numbers
    level: float = stats.LEVEL  # of the interval shown (Bonferroni for a family)

    def effect_text(self) -> str:
        if pd.isna(self.value):
            return "–"
        if self.unit == "share":
            return fmt.percent_ci(self.value, self.lo, self.hi)
        return fmt.ratio_ci(self.value, self.lo, self.hi)


HYPOTHESES = {
    "a": "Preprocessing dominates the running time.",
    "b": "Partitioning is much faster than sorting the array at each stage.",
    "c": "8 is the best insertion-sort breakpoint.",
    "d": "The bounding-box intersection test is the bottleneck.",
    "e": "The branch-minimised box test (Williams) beats a branchy one (Smits), but not by "
         "enough to get excited about.",
    "f": "A non-recursive traversal is faster than the recursive one.",
    "g": "N far from a power of two gives long thin boxes that catch rays.",
    "h": "Longest-axis cuts improve the trace somewhat but make the total slightly worse.",
    "i": "For realistic ray tracing a better structure pays off many times over.",
    "j": "The build's expected running time is O(N lg N).",
    "k": "1,000,000 spheres would have thrashed in 128 MB of main memory.",
    "l": "With one sample per pixel, a lot of preprocessing is not all that useful.",
}
NAN = float("nan")


def level_text(level: float) -> str:
    """'95%', '98.75%'."""
    return f"{100 * level:.4g}%"


def family_text(k: int) -> str:
    """How the intervals of a family of k comparisons were taken, for a sentence."""
    if k <= 1:
        return f"{level_text(stats.LEVEL)} intervals"
    return f"{level_text(stats.bonferroni(k))} intervals, Bonferroni over {k} comparisons"


def untested(key: str, experiments: tuple[str, ...], why: str) -> Claim:
    return Claim(key, HYPOTHESES[key], stats.UNTESTED, "–", NAN, NAN, NAN, why, experiments)


def missing(frames: Frames, key: str, experiments: tuple[str, ...]) -> Claim | None:
    """A 'not tested yet' claim naming the experiments not run, or None when all ran."""
    absent = [e for e in experiments if frames.get(e) is None]
    if not absent:
        return None
    return untested(key, experiments, f"Not tested: {', '.join(absent)} was not run.")


def common_ns(variant: pd.DataFrame, baseline: pd.DataFrame) -> list[int]:
    return sorted(int(n) for n in set(variant["n"]) & set(baseline["n"]))


def per_n_ratios(variant: pd.DataFrame, baseline: pd.DataFrame, claimed: stats.Claimed,
                 level: float | None = None) -> list[Result]:
    """For each N both have: the time ratio variant / baseline and its verdict, at `level`
    (default: Bonferroni over the N compared)."""
    ns = common_ns(variant, baseline)
    level = stats.bonferroni(max(1, len(ns))) if level is None else level
    out = []
    for n in ns:
        r = stats.ratio_ci(variant.loc[variant["n"] == n, "seconds"],
                           baseline.loc[baseline["n"] == n, "seconds"], level)
        out.append((n, r, stats.verdict(r.lo, r.hi, claimed)))
    return out


def both(first: str, second: str) -> str:
    """A claim of two parts: both must hold (stats.every)."""
    return stats.every([first, second])


@dataclass(frozen=True)
class Comparison:
    """A variant's time over a baseline's at every N both have: per-N ratios and verdicts at
    the Bonferroni level, their combined verdict, and the largest N's ratio (the one a claim
    reports)."""
    results: list[Result]
    verdict: str
    n: int
    ratio: stats.Estimate
    level: float


def compare(frames: Frames, key: str, experiment: str, family: str, field: str, variant: str,
            baseline: str, claimed: stats.Claimed) -> Comparison | Claim:
    """`variant` against `baseline` (values of `field`) in one experiment's `family` rows, or
    the 'not tested' claim saying what is missing."""
    exps = (experiment,)
    if (absent := missing(frames, key, exps)):
        return absent
    rows = {name: by_n(frames, experiment, family, **{field: name}) for name in (variant, baseline)}
    for name, df in rows.items():
        if df.empty:
            return untested(key, exps, f"Not tested: {experiment} has no {name} rows.")
    res = per_n_ratios(rows[variant], rows[baseline], claimed)
    if not res:
        return untested(key, exps, f"Not tested: no N has both {variant} and {baseline}.")
    n, r, _ = res[-1]
    return Comparison(res, stats.every(v for _, _, v in res), n, r, stats.bonferroni(len(res)))


def ns_where(results: list[Result], verdict: str) -> list[int]:
    return [n for n, _, v in results if v == verdict]


def n_list(ns: list[int]) -> str:
    return ", ".join(fmt.count(n) for n in ns)


def range_text(results: list[Result]) -> str:
    """'from 0.5× (N = 10) to 0.9× (N = 1,000)' over the per-N ratios."""
    if len(results) == 1:
        return "the only N measured"
    lo = min(results, key=lambda r: r[1].value)
    hi = max(results, key=lambda r: r[1].value)
    return (f"from {fmt.ratio(lo[1].value)} (N = {fmt.count(lo[0])}) to "
            f"{fmt.ratio(hi[1].value)} (N = {fmt.count(hi[0])})")


def how_refuted(e: stats.Estimate, claimed: stats.Claimed) -> str:
    """Why an interval outside the claimed range refutes it: the opposite effect, an effect
    larger than a small one claimed, or one short of the margin."""
    b = claimed.band
    if b is not None and ((claimed.low >= 1 and e.hi < b[0])
                          or (claimed.high <= 1 and e.lo > b[1])):
        return "the opposite holds"
    if e.lo >= claimed.high and claimed.high > 1:
        return f"the effect exceeds the claimed {fmt.ratio(claimed.high)}"
    return "the effect falls short of the margin"


def split_text(results: list[Result], agree: str, claimed: stats.Claimed) -> str:
    """Which N agree with the claim, which refute it (and how), which are equivalent, which
    cannot tell."""
    groups: dict[str, list[int]] = {}
    for n, e, v in results:
        word = {stats.SUPPORTED: agree,
                stats.EQUIVALENT: f"no difference beyond ±{fmt.percent(stats.EQUIVALENCE, 2)}",
                stats.INCONCLUSIVE: "the interval cannot tell"}.get(v) or how_refuted(e, claimed)
        groups.setdefault(word, []).append(n)
    return "; ".join(f"{word} at N = {n_list(ns)}" for word, ns in groups.items())


def by_n(frames: Frames, experiment: str, family: str, **where: object) -> pd.DataFrame:
    df = frames[experiment]
    df = df[df["family"] == family]
    for key, value in where.items():
        df = df[df[key] == value]
    return df
