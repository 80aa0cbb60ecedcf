"""Statistics from repetitions: medians, bootstrap intervals, Mann-Whitney U, ratios against a
named baseline, and verdicts. Every bootstrap starts from the same seed, so results are
reproducible whatever order they are asked in."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable, Sequence

import numpy as np
import pandas as pd
from scipy import stats as sps

SEED = 12345
RESAMPLES = 2000
LEVEL = 0.95
ALPHA = 0.05
SUPPORTED, REFUTED, UNCLEAR, UNTESTED = ("supported", "refuted", "not distinguishable",
                                         "not tested yet")


@dataclass(frozen=True)
class Estimate:
    """A point estimate with its confidence interval."""
    value: float
    lo: float
    hi: float


def _rng() -> np.random.Generator:
    return np.random.Generator(np.random.PCG64(SEED))


def _array(x: Iterable[float]) -> np.ndarray:
    a = np.asarray(list(x) if not isinstance(x, (np.ndarray, pd.Series)) else x, dtype=float)
    if a.size == 0:
        raise ValueError("no samples")
    return a


def median(x: Iterable[float]) -> float:
    return float(np.median(_array(x)))


def bootstrap_medians(x: Iterable[float], rng: np.random.Generator,
                      resamples: int = RESAMPLES) -> np.ndarray:
    a = _array(x)
    idx = rng.integers(0, a.size, size=(resamples, a.size))
    return np.median(a[idx], axis=1)


def _interval(samples: np.ndarray, level: float) -> tuple[float, float]:
    tail = (1.0 - level) / 2.0 * 100.0
    lo, hi = np.percentile(samples, [tail, 100.0 - tail])
    return float(lo), float(hi)


def median_ci(x: Iterable[float], level: float = LEVEL) -> Estimate:
    """The median and a percentile bootstrap interval of it."""
    a = _array(x)
    lo, hi = _interval(bootstrap_medians(a, _rng()), level)
    return Estimate(float(np.median(a)), lo, hi)


def ratio_ci(variant: Iterable[float], baseline: Iterable[float],
             level: float = LEVEL) -> Estimate:
    """median(variant) / median(baseline), with a bootstrap interval (each resampled apart)."""
    v, b = _array(variant), _array(baseline)
    rng = _rng()
    ratios = bootstrap_medians(v, rng) / bootstrap_medians(b, rng)
    lo, hi = _interval(ratios, level)
    return Estimate(float(np.median(v) / np.median(b)), lo, hi)


def mean_ratio_ci(strata: Sequence[tuple[Iterable[float], Iterable[float]]],
                  level: float = LEVEL) -> Estimate:
    """The mean over strata (e.g. N) of median(variant) / median(baseline), with a bootstrap
    interval that resamples within each stratum."""
    rng = _rng()
    point, boot = [], []
    for variant, baseline in strata:
        v, b = _array(variant), _array(baseline)
        point.append(np.median(v) / np.median(b))
        boot.append(bootstrap_medians(v, rng) / bootstrap_medians(b, rng))
    lo, hi = _interval(np.mean(boot, axis=0), level)
    return Estimate(float(np.mean(point)), lo, hi)


def sum_ci(a: Iterable[float], b: Iterable[float], level: float = LEVEL) -> Estimate:
    """median(a) + median(b), with a bootstrap interval."""
    x, y = _array(a), _array(b)
    rng = _rng()
    lo, hi = _interval(bootstrap_medians(x, rng) + bootstrap_medians(y, rng), level)
    return Estimate(float(np.median(x) + np.median(y)), lo, hi)


def ratio_of_sums_ci(va: Iterable[float], vb: Iterable[float], ba: Iterable[float],
                     bb: Iterable[float], level: float = LEVEL) -> Estimate:
    """(median(va) + median(vb)) / (median(ba) + median(bb)): e.g. a variant's build + trace
    over the baseline's, with a bootstrap interval."""
    xs = [_array(x) for x in (va, vb, ba, bb)]
    rng = _rng()
    boot = [bootstrap_medians(x, rng) for x in xs]
    lo, hi = _interval((boot[0] + boot[1]) / (boot[2] + boot[3]), level)
    m = [float(np.median(x)) for x in xs]
    return Estimate((m[0] + m[1]) / (m[2] + m[3]), lo, hi)


def mann_whitney(a: Iterable[float], b: Iterable[float]) -> float:
    """Two-sided p-value of the Mann-Whitney U test; 1 when the samples cannot differ."""
    x, y = _array(a), _array(b)
    if np.all(x == x[0]) and np.all(y == x[0]):
        return 1.0
    p = float(sps.mannwhitneyu(x, y, alternative="two-sided").pvalue)
    return 1.0 if np.isnan(p) else p


def holm(pvalues: Sequence[float]) -> list[float]:
    """Holm-Bonferroni adjusted p-values, in the order given."""
    m = len(pvalues)
    order = sorted(range(m), key=lambda i: pvalues[i])
    adjusted = [0.0] * m
    running = 0.0
    for rank, i in enumerate(order):
        running = max(running, min(1.0, (m - rank) * pvalues[i]))
        adjusted[i] = running
    return adjusted


def relative(df: pd.DataFrame, by: list[str], variant: str, baseline: object,
             value: str = "seconds") -> pd.DataFrame:
    """For each group of `by` and each value of column `variant`: the median of `value` with its
    interval, and its ratio to the baseline's median (interval, Mann-Whitney p)."""
    rows = []
    groups = df.groupby(by if len(by) > 1 else by[0], sort=True) if by else [((), df)]
    for key, group in groups:
        key = key if isinstance(key, tuple) else (key,)
        base = group.loc[group[variant] == baseline, value]
        for name, sub in group.groupby(variant, sort=True):
            m = median_ci(sub[value])
            row = dict(zip(by, key))
            row.update({variant: name, "median": m.value, "lo": m.lo, "hi": m.hi,
                        "reps": int(sub[value].size)})
            if base.empty:
                row.update(ratio=np.nan, ratio_lo=np.nan, ratio_hi=np.nan, p=np.nan)
            else:
                r = ratio_ci(sub[value], base)
                row.update(ratio=r.value, ratio_lo=r.lo, ratio_hi=r.hi,
                           p=mann_whitney(sub[value], base))
            rows.append(row)
    return pd.DataFrame(rows)


def speedup(variant: Iterable[float], baseline: Iterable[float]) -> Estimate:
    """How many times faster the variant is than the baseline: the inverse time ratio."""
    r = ratio_ci(variant, baseline)
    return Estimate(1.0 / r.value, 1.0 / r.hi, 1.0 / r.lo)


def verdict(lo: float, hi: float, predicted: str, threshold: float = 1.0) -> str:
    """Given an effect's interval and the side of `threshold` a claim predicts ('<' or '>'):
    supported if the whole interval is on that side, refuted if on the other, else unclear."""
    if predicted not in ("<", ">"):
        raise ValueError("predicted must be '<' or '>'")
    below, above = hi < threshold, lo > threshold
    if predicted == "<":
        return SUPPORTED if below else REFUTED if above else UNCLEAR
    return SUPPORTED if above else REFUTED if below else UNCLEAR


def combine(verdicts: Iterable[str]) -> str:
    """One verdict for several conditions: unanimous, or else not distinguishable."""
    vs = list(verdicts)
    if not vs:
        return UNTESTED
    return vs[0] if all(v == vs[0] for v in vs) else UNCLEAR
