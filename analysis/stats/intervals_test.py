"""analysis.stats: medians, bootstrap intervals, Mann-Whitney, Holm, verdicts."""
from __future__ import annotations

import numpy as np
import pytest
from scipy import stats as sps

from analysis import stats


def test_median_and_its_interval():
    e = stats.median_ci([4.0, 1.0, 2.0])
    assert e.value == 2.0
    assert (e.lo, e.hi) == (1.0, 4.0)  # with three runs the interval is their range
    x = np.arange(1.0, 101.0)
    e = stats.median_ci(x)
    assert e.lo < e.value == 50.5 < e.hi
    assert stats.median_ci(x) == e  # seeded: the same every time


def test_ratio_interval_and_speedup():
    r = stats.ratio_ci([6.0, 8.0, 5.0], [4.0, 1.0, 2.0])
    assert r.value == 3.0 and (r.lo, r.hi) == (1.25, 8.0)
    s = stats.speedup([1.0, 1.0, 1.0], [2.0, 2.0, 2.0])
    assert (s.value, s.lo, s.hi) == (2.0, 2.0, 2.0)


def test_sums_and_mean_ratio():
    assert stats.sum_ci([1.0, 2.0, 3.0], [10.0, 10.0, 10.0]).value == 12.0
    m = stats.mean_ratio_ci([([2.0, 2.0], [1.0, 1.0]), ([3.0, 3.0], [1.0, 1.0])])
    assert (m.value, m.lo, m.hi) == (2.5, 2.5, 2.5)
    r = stats.ratio_of_sums_ci([1.0], [3.0], [1.0], [1.0])
    assert r.value == 2.0


def test_mann_whitney_matches_scipy_and_handles_ties():
    a, b = [1.0, 2.0, 3.0, 4.0], [5.0, 6.0, 7.0, 8.0]
    assert stats.mann_whitney(a, b) == pytest.approx(sps.mannwhitneyu(a, b).pvalue)
    assert stats.mann_whitney([1.0, 1.0], [1.0, 1.0]) == 1.0


def test_holm():
    assert stats.holm([0.01, 0.04, 0.03]) == pytest.approx([0.03, 0.06, 0.06])
    assert stats.holm([0.5]) == [0.5]


def test_verdicts():
    assert stats.verdict(1.1, 1.3, ">") == stats.SUPPORTED
    assert stats.verdict(0.7, 0.9, ">") == stats.REFUTED
    assert stats.verdict(0.9, 1.1, ">") == stats.UNCLEAR
    assert stats.verdict(0.7, 0.9, "<") == stats.SUPPORTED
    assert stats.verdict(0.3, 0.4, ">", 0.5) == stats.REFUTED
    assert stats.combine([stats.SUPPORTED, stats.SUPPORTED]) == stats.SUPPORTED
    assert stats.combine([stats.SUPPORTED, stats.REFUTED]) == stats.UNCLEAR
    assert stats.combine([]) == stats.UNTESTED


def test_relative_table():
    import pandas as pd
    df = pd.DataFrame({"n": [1] * 6, "v": ["a"] * 3 + ["b"] * 3,
                       "seconds": [1.0, 2.0, 4.0, 5.0, 6.0, 8.0]})
    t = stats.relative(df, ["n"], "v", "a")
    b = t[t["v"] == "b"].iloc[0]
    assert (b["median"], b["ratio"], b["ratio_lo"], b["ratio_hi"]) == (6.0, 3.0, 1.25, 8.0)
    assert b["p"] == pytest.approx(0.1)
