"""The homework's claims as hypotheses. Each is a function from our results' DataFrames to a
Claim: a verdict (supported / refuted / not distinguishable / not tested yet), an effect with
its 95% interval, and one sentence generated from those numbers."""
from __future__ import annotations

from dataclasses import dataclass

import pandas as pd

from analysis import stats
from analysis.util import fmt

Frames = dict[str, pd.DataFrame]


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
    "e": "The branch-minimised box test (Williams) beats a branchy one (Smits).",
    "f": "A non-recursive traversal is faster than the recursive one.",
    "g": "N far from a power of two gives long thin boxes that catch rays.",
    "h": "Longest-axis cuts trace faster but lose on total time.",
    "i": "For realistic ray tracing a better structure pays off.",
}
NAN = float("nan")


def untested(key: str, experiments: tuple[str, ...], why: str) -> Claim:
    return Claim(key, HYPOTHESES[key], stats.UNTESTED, "–", NAN, NAN, NAN, why, experiments)


def missing(frames: Frames, key: str, experiments: tuple[str, ...]) -> Claim | None:
    """A 'not tested yet' claim naming the experiments not run, or None when all ran."""
    absent = [e for e in experiments if frames.get(e) is None]
    if not absent:
        return None
    return untested(key, experiments, f"Not tested: {', '.join(absent)} was not run.")


def per_n_ratios(variant: pd.DataFrame, baseline: pd.DataFrame,
                 predicted: str) -> list[tuple[int, stats.Estimate, str]]:
    """For each N both have: the time ratio variant / baseline, and its verdict."""
    out = []
    for n in sorted(set(variant["n"]) & set(baseline["n"])):
        r = stats.ratio_ci(variant.loc[variant["n"] == n, "seconds"],
                           baseline.loc[baseline["n"] == n, "seconds"])
        out.append((int(n), r, stats.verdict(r.lo, r.hi, predicted)))
    return out


@dataclass(frozen=True)
class Comparison:
    """A variant's time over a baseline's at every N both have: per-N ratios and verdicts, their
    combined verdict, and the largest N's ratio (the one a claim reports)."""
    results: list[tuple[int, stats.Estimate, str]]
    verdict: str
    n: int
    ratio: stats.Estimate


def compare(frames: Frames, key: str, experiment: str, family: str, field: str, variant: str,
            baseline: str, predicted: str) -> Comparison | Claim:
    """`variant` against `baseline` (values of `field`) in one experiment's `family` rows, or
    the 'not tested' claim saying what is missing."""
    exps = (experiment,)
    if (absent := missing(frames, key, exps)):
        return absent
    rows = {name: by_n(frames, experiment, family, **{field: name}) for name in (variant, baseline)}
    for name, df in rows.items():
        if df.empty:
            return untested(key, exps, f"Not tested: {experiment} has no {name} rows.")
    res = per_n_ratios(rows[variant], rows[baseline], predicted)
    if not res:
        return untested(key, exps, f"Not tested: no N has both {variant} and {baseline}.")
    n, r, _ = res[-1]
    return Comparison(res, stats.combine(v for _, _, v in res), n, r)


def ns_where(results: list[tuple[int, stats.Estimate, str]], verdict: str) -> list[int]:
    return [n for n, _, v in results if v == verdict]


def n_list(ns: list[int]) -> str:
    return ", ".join(fmt.count(n) for n in ns)


def range_text(results: list[tuple[int, stats.Estimate, str]]) -> str:
    """'from 0.5× (N = 10) to 0.9× (N = 1,000)' over the per-N ratios."""
    if len(results) == 1:
        return "the only N measured"
    lo = min(results, key=lambda r: r[1].value)
    hi = max(results, key=lambda r: r[1].value)
    return (f"from {fmt.ratio(lo[1].value)} (N = {fmt.count(lo[0])}) to "
            f"{fmt.ratio(hi[1].value)} (N = {fmt.count(hi[0])})")


def split_text(results: list[tuple[int, stats.Estimate, str]], agree: str) -> str:
    """Which N agree with the claim, which contradict it, which cannot tell."""
    parts = []
    for verdict, word in ((stats.SUPPORTED, agree), (stats.REFUTED, "the opposite holds"),
                          (stats.UNCLEAR, "the intervals include no difference")):
        ns = ns_where(results, verdict)
        if ns:
            parts.append(f"{word} at N = {n_list(ns)}")
    return "; ".join(parts)


def by_n(frames: Frames, experiment: str, family: str, **where: object) -> pd.DataFrame:
    df = frames[experiment]
    df = df[df["family"] == family]
    for key, value in where.items():
        df = df[df[key] == value]
    return df
