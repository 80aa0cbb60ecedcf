"""The median over strata (e.g. over k of pairs (2^k, 2^k + 1)) of a deterministic quantity: a
tree's counters, the same in every process. Not for times, whose variation between processes
needs analysis.stats.intervals."""
from __future__ import annotations

from typing import Sequence

import numpy as np
import pandas as pd
from scipy import stats as sps

from analysis.stats.process_level import LEVEL, PROCESS, Estimate


def median_over_strata(values: Sequence[float], level: float = LEVEL) -> Estimate:
    """The median and the distribution-free order-statistic interval [x(j), x(n+1-j)] whose
    binomial coverage is at least `level`; with too few strata for that, their whole range."""
    if isinstance(values, pd.Series) and PROCESS in values.index.names:
        raise TypeError("times by process need median_ci, not a median over strata")
    a = np.sort(np.asarray(values, dtype=float))
    if a.size == 0:
        raise ValueError("no strata")
    j = max(1, int(sps.binom.ppf((1.0 - level) / 2.0, a.size, 0.5)))
    return Estimate(float(np.median(a)), float(a[j - 1]), float(a[a.size - j]))
