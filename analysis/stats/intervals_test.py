"""analysis.stats intervals: process-level estimates, and nothing from pooled repetitions."""
from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest
from scipy import stats as sps

from analysis import stats
from analysis.stats import by_process

SAME = [[1.0] * 50, [1.0] * 50]


def test_pooled_samples_raise_type_error():
    with pytest.raises(TypeError, match="process"):
        stats.median_ci([1.0, 2.0, 3.0])
    with pytest.raises(TypeError, match="process"):
        stats.median_ci(np.array([1.0, 2.0]))
    with pytest.raises(TypeError, match="lost"):
        stats.median_ci(pd.Series([1.0, 2.0]))  # a RangeIndex: which process is unknown
    with pytest.raises(TypeError, match="lost"):
        stats.ratio_ci(by_process(SAME), by_process(SAME).reset_index(drop=True))
    with pytest.raises(TypeError):
        stats.sum_ci(by_process(SAME), by_process(SAME).to_numpy())
    with pytest.raises(ValueError):
        stats.median_ci(by_process([[1.0, 0.0]]))  # logs need positive values


def test_one_benchmark_is_the_t_interval_of_log_process_medians():
    x = by_process([[1.0, 1.1, 5.0], [2.0, 2.0, 2.2], [4.0, 4.0, 4.0]])
    e = stats.median_ci(x)
    logs = np.log([1.1, 2.0, 4.0])  # each process's median, never a pooled one
    lo, hi = sps.t.interval(0.95, 2, loc=logs.mean(), scale=sps.sem(logs))
    assert e.value == pytest.approx(math.exp(logs.mean()))
    assert (e.lo, e.hi) == (pytest.approx(math.exp(lo)), pytest.approx(math.exp(hi)))
    assert stats.median(x) == e.value


def test_processes_that_disagree_widen_the_interval_whatever_their_repetitions():
    agree = stats.median_ci(by_process([[1.0] * 100, [1.0] * 100, [1.0] * 100]))
    disagree = stats.median_ci(by_process([[1.0] * 100, [1.2] * 100, [0.9] * 100]))
    assert agree.lo == agree.hi == 1.0
    assert disagree.hi / disagree.lo > 1.5  # 100 identical repetitions each do not narrow it
    more_reps = stats.median_ci(by_process([[1.0] * 1000, [1.2] * 1000, [0.9] * 1000]))
    assert (more_reps.lo, more_reps.hi) == pytest.approx((disagree.lo, disagree.hi))


def test_one_process_decides_nothing():
    e = stats.median_ci(by_process([[3.0, 1.0, 2.0]]))
    assert e.value == 2.0 and math.isnan(e.lo) and math.isnan(e.hi)
    r = stats.ratio_ci(by_process([[2.0]]), by_process([[1.0]]))
    assert r.value == 2.0 and math.isnan(r.lo)
    s = stats.sum_ci(by_process([[1.0, 2.0]]), by_process([[3.0]]))
    assert s.value == pytest.approx(4.5) and math.isnan(s.hi)


def test_shared_processes_are_paired():
    base = by_process([[1.0], [2.0], [4.0]], file="a")
    faster = by_process([[0.9], [1.8], [3.6]], file="a")  # 10% less in every process
    r = stats.ratio_ci(faster, base)
    assert (r.value, r.lo, r.hi) == pytest.approx((0.9, 0.9, 0.9))
    welch = stats.ratio_ci(by_process([[0.9], [1.8], [3.6]], file="b"), base)  # another file
    assert welch.value == pytest.approx(0.9) and welch.lo < 0.5 and welch.hi > 1.5
    s = stats.speedup(faster, base)
    assert s.value == pytest.approx(1 / 0.9) and s.lo == pytest.approx(1 / 0.9)


def test_unpaired_ratio_is_welch_on_log_medians():
    v = by_process([[1.0], [1.2], [1.1], [1.3]], file="v")
    b = by_process([[2.0], [2.5], [2.2]], file="b")
    x, y = np.log([1.0, 1.2, 1.1, 1.3]), np.log([2.0, 2.5, 2.2])
    p = sps.ttest_ind(x, y, equal_var=False).pvalue
    r = stats.ratio_ci(v, b)
    assert r.value == pytest.approx(math.exp(x.mean() - y.mean()))
    assert stats.ratio_p(v, b) == pytest.approx(p)
    assert r.hi < 1  # clearly faster: p is small, the interval excludes 1
    assert stats.ratio_ci(v, b, level=1 - p).hi == pytest.approx(1.0)  # interval and p agree


def test_bonferroni_widens_the_interval():
    x = by_process([[1.0], [1.1], [0.95], [1.05]])
    assert stats.bonferroni(1) == 0.95 and stats.bonferroni(4) == pytest.approx(0.9875)
    one, four = stats.median_ci(x), stats.median_ci(x, level=stats.bonferroni(4))
    assert four.lo < one.lo < one.value < one.hi < four.hi
    with pytest.raises(ValueError):
        stats.bonferroni(0)


def test_combined_statistics_per_process_when_shared():
    a = by_process([[1.0, 1.0], [2.0, 2.0]])
    b = by_process([[10.0], [10.0]])
    s = stats.sum_ci(a, b)
    assert s.value == pytest.approx(math.sqrt(11.0 * 12.0))  # geometric mean of 11 and 12
    w = stats.weighted_sum_ci(a, b, 2.0)
    assert w.value == pytest.approx(math.sqrt(21.0 * 22.0)) and w.lo < w.value < w.hi
    m = stats.mean_ratio_ci([(by_process([[2.0], [2.0]]), by_process([[1.0], [1.0]])),
                             (by_process([[3.0], [3.0]]), by_process([[1.0], [1.0]]))])
    assert (m.value, m.lo, m.hi) == pytest.approx((2.5, 2.5, 2.5))
    r = stats.ratio_of_sums_ci(by_process([[1.0], [1.0]]), by_process([[3.0], [3.0]]),
                               by_process([[1.0], [1.0]]), by_process([[1.0], [1.0]]))
    assert (r.value, r.lo, r.hi) == pytest.approx((2.0, 2.0, 2.0))
    r = stats.ratio_of_sums_ci(by_process([[1.0], [1.0]]), by_process([[3.0], [3.0]]),
                               by_process([[2.0], [2.0]]))
    assert r.value == pytest.approx(2.0)


def test_a_process_missing_from_one_sample_is_left_out_of_the_pairing():
    a = by_process([[1.0], [2.0], [4.0]])
    b = by_process([[1.0], [2.0]])  # process x#2 lost every repetition of b
    s = stats.sum_ci(a, b)
    assert s.value == pytest.approx(math.sqrt(2.0 * 4.0)) and s.lo < s.value < s.hi
    r = stats.ratio_ci(a, b)
    assert (r.value, r.lo, r.hi) == pytest.approx((1.0, 1.0, 1.0))


def test_combined_statistics_bootstrap_over_processes_when_not_shared():
    a = by_process([[1.0], [1.2], [0.9], [1.1]], file="a")
    b = by_process([[2.0], [2.4], [1.8]], file="b")
    s = stats.sum_ci(a, b)
    assert s.lo < s.value < s.hi
    assert stats.sum_ci(a, b) == s  # seeded
    flat = stats.sum_ci(by_process([[1.0], [1.0]], file="a"), by_process([[2.0], [2.0]], file="b"))
    assert (flat.value, flat.lo, flat.hi) == pytest.approx((3.0, 3.0, 3.0))


def test_holm():
    assert stats.holm([0.01, 0.04, 0.03]) == pytest.approx([0.03, 0.06, 0.06])
    assert stats.holm([0.5]) == [0.5]
    out = stats.holm([0.01, float("nan"), 0.04])
    assert out[0] == pytest.approx(0.02) and math.isnan(out[1]) and out[2] == pytest.approx(0.04)


def test_relative_table_is_process_level():
    df = pd.DataFrame({"n": [1] * 12, "v": ["a"] * 6 + ["b"] * 6,
                       "seconds": [1.0, 1.0, 2.0, 2.0, 4.0, 4.0, 3.0, 3.0, 6.0, 6.0, 12.0, 12.0]},
                      index=pd.Index(["f#0", "f#0", "f#1", "f#1", "f#2", "f#2"] * 2,
                                     name="process"))
    t = stats.relative(df, ["n"], "v", "a")
    b = t[t["v"] == "b"].iloc[0]
    assert (b["ratio"], b["ratio_lo"], b["ratio_hi"]) == pytest.approx((3.0, 3.0, 3.0))
    assert (b["reps"], b["processes"], b["p"]) == (6, 3, 0.0)
    a = t[t["v"] == "a"].iloc[0]
    assert a["median"] == pytest.approx(2.0) and a["p"] == 1.0
