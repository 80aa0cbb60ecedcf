"""Point estimates with intervals at `level` (95% unless a claim corrects for a family), all
process-level (analysis.stats.process_level): the input samples are Series indexed by
"process", each process contributes the median of its repetitions, and the estimate is the
geometric mean over processes with Student's t interval on the logs (df = P - 1).

- median_ci: one benchmark; one process gives its median with a NaN interval.
- ratio_ci / speedup: paired t over the processes two samples share (two or more), else Welch.
- sums, ratio of sums, mean of ratios over strata: the statistic per process when all samples
  share their processes (then t on its logs); otherwise a percentile bootstrap that resamples
  processes (scipy.stats.bootstrap, fixed seed)."""
from __future__ import annotations

from typing import Sequence

import numpy as np
import pandas as pd

from analysis.stats.process_level import (LEVEL, RESAMPLES, SEED, Estimate, by_process,
                                          combined, one, ratio)

__all__ = ["LEVEL", "RESAMPLES", "SEED", "Estimate", "bonferroni", "by_process", "mean_ratio_ci",
           "median", "median_ci", "ratio_ci", "ratio_of_sums_ci", "speedup", "sum_ci",
           "weighted_sum_ci"]


def bonferroni(k: int, level: float = LEVEL) -> float:
    """The level of each of k intervals for all k to hold together at `level`: 1 - (1 - level)/k."""
    if k < 1:
        raise ValueError("a family has at least one comparison")
    return 1.0 - (1.0 - level) / k


def median(x: pd.Series) -> float:
    """The process-level central value: the geometric mean of the per-process medians."""
    return one(x).estimate.value


def median_ci(x: pd.Series, level: float = LEVEL) -> Estimate:
    """The geometric mean of the per-process medians with the t interval of their logs."""
    return one(x, level).estimate


def ratio_ci(variant: pd.Series, baseline: pd.Series, level: float = LEVEL) -> Estimate:
    """variant / baseline: paired over shared processes, else Welch (process_level.ratio)."""
    return ratio(variant, baseline, level).estimate


def speedup(variant: pd.Series, baseline: pd.Series, level: float = LEVEL) -> Estimate:
    """How many times faster the variant is than the baseline: the inverse time ratio."""
    r = ratio_ci(variant, baseline, level)
    return Estimate(1.0 / r.value, 1.0 / r.hi, 1.0 / r.lo)


def mean_ratio_ci(strata: Sequence[tuple[pd.Series, pd.Series]],
                  level: float = LEVEL) -> Estimate:
    """The mean over strata (e.g. N) of median(variant) / median(baseline): per process when
    every sample shares its processes, else by the bootstrap over processes."""
    samples = [s for pair in strata for s in pair]

    def mean_ratio(*xs: np.ndarray) -> np.ndarray:
        return np.mean([xs[i] / xs[i + 1] for i in range(0, len(xs), 2)], axis=0)

    return combined(samples, mean_ratio, level).estimate


def weighted_sum_ci(a: pd.Series, b: pd.Series, weight: float = 1.0,
                    level: float = LEVEL) -> Estimate:
    """median(a) + weight · median(b), e.g. a build and k traces of the same tree."""
    return combined([a, b], lambda p, q: p + weight * q, level).estimate


def sum_ci(a: pd.Series, b: pd.Series, level: float = LEVEL) -> Estimate:
    """median(a) + median(b)."""
    return weighted_sum_ci(a, b, 1.0, level)


def ratio_of_sums_ci(va: pd.Series, vb: pd.Series, ba: pd.Series, bb: pd.Series | None = None,
                     level: float = LEVEL) -> Estimate:
    """(median(va) + median(vb)) / (median(ba) + median(bb)): e.g. a variant's build + trace
    over the baseline's; without bb, over median(ba) alone."""
    if bb is None:
        return combined([va, vb, ba], lambda p, q, r: (p + q) / r, level).estimate
    return combined([va, vb, ba, bb], lambda p, q, r, s: (p + q) / (r + s), level).estimate
