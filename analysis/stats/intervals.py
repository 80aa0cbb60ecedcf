"""Point estimates with 95% intervals from repetitions: the median with its distribution-free
order-statistic (binomial) interval, and ratios and sums of medians with a percentile bootstrap
(scipy.stats.bootstrap). Every bootstrap starts from the same seed, so results are reproducible
whatever order they are asked in."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Iterable, Sequence

import numpy as np
import pandas as pd
from scipy import stats as sps

SEED = 12345
RESAMPLES = 2000
LEVEL = 0.95


@dataclass(frozen=True)
class Estimate:
    """A point estimate with its confidence interval."""
    value: float
    lo: float
    hi: float


def _array(x: Iterable[float]) -> np.ndarray:
    a = np.asarray(list(x) if not isinstance(x, (np.ndarray, pd.Series)) else x, dtype=float)
    if a.size == 0:
        raise ValueError("no samples")
    return a


def median(x: Iterable[float]) -> float:
    return float(np.median(_array(x)))


def median_ci(x: Iterable[float], level: float = LEVEL) -> Estimate:
    """The median and the order-statistic interval [x(k), x(n+1-k)] whose binomial coverage is at
    least `level`; with too few repetitions for that (n < 6 at 95%), their whole range."""
    a = np.sort(_array(x))
    k = max(1, int(sps.binom.ppf((1.0 - level) / 2.0, a.size, 0.5)))
    return Estimate(float(np.median(a)), float(a[k - 1]), float(a[a.size - k]))


def _bootstrap(samples: Sequence[np.ndarray], statistic: Callable[..., np.ndarray],
               level: float) -> tuple[float, float]:
    """Percentile interval of statistic(*samples, axis=-1), each sample resampled on its own.
    A sample of one observation is held fixed (scipy resamples only samples of two or more)."""
    varying = [i for i, s in enumerate(samples) if s.size > 1]
    if not varying:
        value = float(statistic(*samples, axis=-1))
        return value, value

    def with_fixed(*resampled: np.ndarray, axis: int = -1) -> np.ndarray:
        full = list(samples)
        for i, s in zip(varying, resampled):
            full[i] = s
        return statistic(*full, axis=axis)

    result = sps.bootstrap([samples[i] for i in varying], with_fixed, n_resamples=RESAMPLES,
                           vectorized=True, axis=-1, confidence_level=level, method="percentile",
                           random_state=np.random.Generator(np.random.PCG64(SEED)))
    return float(result.confidence_interval.low), float(result.confidence_interval.high)


def _median_of(a: np.ndarray, axis: int) -> np.ndarray:
    return np.median(a, axis=axis)


def ratio_ci(variant: Iterable[float], baseline: Iterable[float], level: float = LEVEL) -> Estimate:
    """median(variant) / median(baseline), with a bootstrap interval (each resampled apart)."""
    v, b = _array(variant), _array(baseline)
    lo, hi = _bootstrap([v, b], lambda x, y, axis: _median_of(x, axis) / _median_of(y, axis), level)
    return Estimate(float(np.median(v) / np.median(b)), lo, hi)


def mean_ratio_ci(strata: Sequence[tuple[Iterable[float], Iterable[float]]],
                  level: float = LEVEL) -> Estimate:
    """The mean over strata (e.g. N) of median(variant) / median(baseline), with a bootstrap
    interval that resamples within each stratum."""
    samples = [_array(s) for pair in strata for s in pair]

    def mean_ratio(*xs: np.ndarray, axis: int) -> np.ndarray:
        ratios = [_median_of(xs[i], axis) / _median_of(xs[i + 1], axis) for i in range(0, len(xs), 2)]
        return np.mean(ratios, axis=0)

    lo, hi = _bootstrap(samples, mean_ratio, level)
    return Estimate(float(mean_ratio(*samples, axis=-1)), lo, hi)


def weighted_sum_ci(a: Iterable[float], b: Iterable[float], weight: float = 1.0,
                    level: float = LEVEL) -> Estimate:
    """median(a) + weight · median(b), with a bootstrap interval."""
    x, y = _array(a), _array(b)
    lo, hi = _bootstrap([x, y], lambda p, q, axis: _median_of(p, axis) + weight * _median_of(q, axis),
                        level)
    return Estimate(float(np.median(x) + weight * np.median(y)), lo, hi)


def sum_ci(a: Iterable[float], b: Iterable[float], level: float = LEVEL) -> Estimate:
    """median(a) + median(b), with a bootstrap interval."""
    return weighted_sum_ci(a, b, 1.0, level)


def ratio_of_sums_ci(va: Iterable[float], vb: Iterable[float], ba: Iterable[float],
                     bb: Iterable[float], level: float = LEVEL) -> Estimate:
    """(median(va) + median(vb)) / (median(ba) + median(bb)): e.g. a variant's build + trace
    over the baseline's, with a bootstrap interval."""
    xs = [_array(x) for x in (va, vb, ba, bb)]

    def ratio(p: np.ndarray, q: np.ndarray, r: np.ndarray, s: np.ndarray, axis: int) -> np.ndarray:
        return (_median_of(p, axis) + _median_of(q, axis)) / (_median_of(r, axis) + _median_of(s, axis))

    lo, hi = _bootstrap(xs, ratio, level)
    return Estimate(float(ratio(*xs, axis=-1)), lo, hi)


def speedup(variant: Iterable[float], baseline: Iterable[float]) -> Estimate:
    """How many times faster the variant is than the baseline: the inverse time ratio."""
    r = ratio_ci(variant, baseline)
    return Estimate(1.0 / r.value, 1.0 / r.hi, 1.0 / r.lo)
