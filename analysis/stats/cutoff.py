"""The insertion-sort cutoff from insertion_cutoff's builds, process by process.

choose_cutoff, on a sweep: the cutoff of lowest score, the score being each N's process-level
build times (geometric mean of per-process medians) divided by that N's fastest and averaged
over N. Beside it, every cutoff not distinguishable from it: the interval of the mean over N of
the ratio of build times (per process, t on the logs; a bootstrap over processes where the
cutoffs were not all run by the same processes) includes 1, at the Bonferroni level
1 - 0.05/k for the k other cutoffs. The p-values (of the same paired t-test) are reported with
Holm's correction.

The sweep's winner is the best of many noisy estimates, so its lead is biased upwards (the
winner's curse). confirm_cutoff tests it on a second run that did not choose it: the winner's
build time over the default's, adopted only when the whole interval is beyond the margin.
versus compares one cutoff with every other, chosen by nothing, for claim (c).
"""
from __future__ import annotations

import numpy as np
import pandas as pd

from analysis.stats.hypothesis_tests import ALPHA, holm
from analysis.stats.intervals import LEVEL, Estimate, bonferroni, median
from analysis.stats.process_level import Result, combined
from analysis.stats.verdicts import FASTER, band

DEFAULT = 8  # the homework's breakpoint
Samples = dict[tuple[int, int], pd.Series]

METHOD = ("lowest mean over N of the build time / the fastest cutoff's at that N (geometric "
          "means of per-process medians); indistinguishable: the interval of the mean over N "
          "of the ratio of build times, over processes, includes 1 at the Bonferroni level "
          f"1 - {1 - LEVEL:.2f}/k for k other cutoffs; p of the paired t-test on its logs, Holm")
CONFIRM_METHOD = (f"on the confirmation run: the winner's build time ÷ {DEFAULT}'s, mean over N "
                  f"of the ratio, {LEVEL:.0%} t interval over processes; adopted only when the "
                  f"whole interval is below 1/{FASTER:g}; equivalent to the best: the interval "
                  f"of cutoff ÷ best inside [1/{FASTER:g}, {FASTER:g}] at the Bonferroni level "
                  f"over the other cutoffs")


def number(x: float) -> float | None:
    """A number for tuned.json, whose readers take strict JSON: NaN becomes null."""
    return None if x != x else float(x)


def _mean_ratio(*xs: np.ndarray) -> np.ndarray:
    return np.mean([xs[i] / xs[i + 1] for i in range(0, len(xs), 2)], axis=0)


def samples_of(df: pd.DataFrame) -> tuple[Samples, list[int], list[int]]:
    """The BM_Build rows by (cutoff, N), the N and the cutoffs; ValueError when some cutoff
    lacks some N."""
    build = df[df["family"] == "BM_Build"] if "family" in df else df
    if build.empty:
        raise ValueError("no BM_Build rows")
    samples = {(int(c), int(n)): g["seconds"] for (c, n), g in build.groupby(["cutoff", "n"])}
    ns = sorted({n for _, n in samples})
    cutoffs = sorted({c for c, _ in samples})
    if len(samples) != len(ns) * len(cutoffs):
        raise ValueError("not every cutoff was measured at every N")
    return samples, ns, cutoffs


def mean_ratio(samples: Samples, ns: list[int], variant: int, baseline: int,
               level: float = LEVEL) -> Result:
    """The mean over N of build(variant) / build(baseline), with its process-level interval."""
    return combined([s for n in ns for s in (samples[variant, n], samples[baseline, n])],
                    _mean_ratio, level)


def scores(samples: Samples, ns: list[int], cutoffs: list[int]) -> pd.Series:
    """Each cutoff's mean over N of its build time ÷ the fastest cutoff's at that N."""
    medians = pd.DataFrame({c: [median(samples[c, n]) for n in ns] for c in cutoffs}, index=ns)
    return medians.div(medians.min(axis=1), axis=0).mean(axis=0)


def lowest(score: pd.Series) -> int:
    return int(min(score.index, key=lambda c: (score[c], c)))


def choose_cutoff(df: pd.DataFrame) -> dict:
    """df: insertion_cutoff rows (BM_Build is used; other families are ignored), indexed by
    process as the loader gives them."""
    samples, ns, cutoffs = samples_of(df)
    score = scores(samples, ns, cutoffs)
    best = lowest(score)
    others = [c for c in cutoffs if c != best]
    level = bonferroni(len(others)) if others else LEVEL
    results = [mean_ratio(samples, ns, c, best, level) for c in others]
    adjusted = holm([r.p for r in results])
    evidence, indistinguishable = [], [best]
    for c, r, ph in zip(others, results, adjusted):
        e = r.estimate
        same = not (e.lo > 1.0 or e.hi < 1.0)  # a NaN interval distinguishes nothing
        if same:
            indistinguishable.append(c)
        evidence.append({"cutoff": c, "score": float(score[c]), "ratio": e.value,
                         "ratio_ci": [number(e.lo), number(e.hi)], "p": number(r.p),
                         "p_holm": number(ph),
                         "method": r.method, "indistinguishable": bool(same)})
    return {"cutoff": best, "indistinguishable": sorted(indistinguishable), "n": ns,
            "score": float(score[best]), "cutoffs": cutoffs, "method": METHOD,
            "alpha": ALPHA, "level": level, "evidence": evidence}


def inside_band(e: Estimate) -> bool:
    """The whole interval within the no-difference band [1/1.02, 1.02] (False for NaN)."""
    lo, hi = band()
    return bool(lo <= e.lo and e.hi <= hi)


def beats(e: Estimate) -> bool:
    """A time ratio whose whole interval is below 1/1.02: faster by more than the margin."""
    return bool(e.hi < 1.0 / FASTER)


def equivalent_to_best(samples: Samples, ns: list[int], cutoffs: list[int]) -> dict:
    """The run's lowest-scored cutoff and every cutoff equivalent to it within the margin (the
    interval of cutoff ÷ best inside the band, Bonferroni over the other cutoffs)."""
    best = lowest(scores(samples, ns, cutoffs))
    others = [c for c in cutoffs if c != best]
    level = bonferroni(len(others)) if others else LEVEL
    evidence, same = [], [best]
    for c in others:
        e = mean_ratio(samples, ns, c, best, level).estimate
        if inside_band(e):
            same.append(c)
        evidence.append({"cutoff": c, "ratio": e.value, "ratio_ci": [number(e.lo), number(e.hi)],
                         "equivalent": inside_band(e)})
    return {"best": best, "equivalent": sorted(same), "equivalent_level": level,
            "equivalent_evidence": evidence}


def confirm_cutoff(df: pd.DataFrame, winner: int, default: int = DEFAULT) -> dict:
    """The sweep's `winner` tested on a confirmation run `df` (fresh processes): the mean over N
    of build(winner) ÷ build(default) with its 95% interval, and whether to adopt the winner
    (the whole interval below 1/FASTER: faster than the default by more than the margin)."""
    samples, ns, cutoffs = samples_of(df)
    for c in (winner, default):
        if c not in cutoffs:
            raise ValueError(f"the confirmation run did not measure cutoff {c}")
    if winner == default:
        e, method = Estimate(1.0, 1.0, 1.0), "the same cutoff"
    else:
        r = mean_ratio(samples, ns, winner, default)
        e, method = r.estimate, r.method
    adopt = winner != default and beats(e)
    if winner == default:
        why = f"the sweep's winner is {default}, the default"
    elif adopt:
        why = (f"{winner} beats {default} by more than the {FASTER - 1:.0%} margin on the "
               "confirmation run")
    else:
        why = (f"on the confirmation run {winner} does not beat {default} by more than the "
               f"{FASTER - 1:.0%} margin (the interval is not wholly below {1 / FASTER:.3f})")
    return {"winner": winner, "default": default, "adopt": adopt,
            "cutoff": winner if adopt else default, "reason": why, "n": ns, "cutoffs": cutoffs,
            "ratio": e.value, "ratio_ci": [number(e.lo), number(e.hi)], "level": LEVEL,
            "method": method, **equivalent_to_best(samples, ns, cutoffs)}


def versus(df: pd.DataFrame, base: int = DEFAULT) -> tuple[list[tuple[int, Estimate]], float,
                                                             list[int]]:
    """build(base) ÷ build(c) for every other cutoff c, mean over N, each interval at the
    Bonferroni level over those comparisons; with that level and the N."""
    samples, ns, cutoffs = samples_of(df)
    if base not in cutoffs:
        raise ValueError(f"cutoff {base} was not measured")
    others = [c for c in cutoffs if c != base]
    level = bonferroni(len(others)) if others else LEVEL
    return ([(c, mean_ratio(samples, ns, base, c, level).estimate) for c in others], level, ns)
