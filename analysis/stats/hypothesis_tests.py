"""Tests between samples of repetitions: Mann-Whitney U (scipy) and Holm's correction for many
of them (statsmodels)."""
from __future__ import annotations

from typing import Iterable, Sequence

import numpy as np
from scipy import stats as sps
from statsmodels.stats.multitest import multipletests

ALPHA = 0.05


def mann_whitney(a: Iterable[float], b: Iterable[float]) -> float:
    """Two-sided p-value of the Mann-Whitney U test; 1 when the samples cannot differ."""
    x, y = np.asarray(list(a), dtype=float), np.asarray(list(b), dtype=float)
    if np.all(x == x[0]) and np.all(y == x[0]):
        return 1.0
    p = float(sps.mannwhitneyu(x, y, alternative="two-sided").pvalue)
    return 1.0 if np.isnan(p) else p


def holm(pvalues: Sequence[float]) -> list[float]:
    """Holm-Bonferroni adjusted p-values, in the order given."""
    if not len(pvalues):
        return []
    return [float(p) for p in multipletests(list(pvalues), alpha=ALPHA, method="holm")[1]]
