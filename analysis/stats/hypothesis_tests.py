"""Tests between process-level samples, and Holm's correction for many of them (statsmodels).

The p-value is that of the test behind ratio_ci, so a table's p and interval always agree: the
paired t-test on log(median_v) - log(median_b) over the processes the samples share, else
Welch's t-test on their log per-process medians. NaN where the test cannot be made (a single
process on a side)."""
from __future__ import annotations

from typing import Sequence

import pandas as pd
from statsmodels.stats.multitest import multipletests

from analysis.stats.process_level import ratio

ALPHA = 0.05


def ratio_p(variant: pd.Series, baseline: pd.Series) -> float:
    """Two-sided p-value of 'variant and baseline take the same time', over processes."""
    return ratio(variant, baseline).p


def holm(pvalues: Sequence[float]) -> list[float]:
    """Holm-Bonferroni adjusted p-values, in the order given; a NaN p stays NaN and the others
    are adjusted among themselves."""
    known = [i for i, p in enumerate(pvalues) if p == p]
    out = [float("nan")] * len(pvalues)
    if known:
        adjusted = multipletests([pvalues[i] for i in known], alpha=ALPHA, method="holm")[1]
        for i, p in zip(known, adjusted):
            out[i] = float(p)
    return out
