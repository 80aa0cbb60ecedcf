"""analysis.stats.family: a family pools its comparisons' variance only when nothing speaks
against it, and the pooled interval is the one-way ANOVA's."""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import stats as sps

from analysis.stats import by_process, family
from analysis.stats.process_level import ratio

BASE = [[1.0], [1.0], [1.0]]


def _comparison(log_ratios: list[float]) -> family.Paired:
    variant = by_process([[math.exp(d)] for d in log_ratios])
    return family.paired_ratio(variant, by_process(BASE))


# Per-process log ratios of three comparisons: alike spreads, no process moving them together.
ALIKE = [[0.10, 0.12, 0.08], [0.21, 0.18, 0.20], [-0.05, -0.02, -0.04]]


def test_alike_comparisons_pool_their_variance_as_one_way_anova():
    items = [_comparison(d) for d in ALIKE]
    assert family.pools(items)
    got = family.results(items, 0.99)
    logs = np.array(ALIKE)
    df = logs.size - len(logs)
    s = math.sqrt(((logs - logs.mean(axis=1, keepdims=True)) ** 2).sum() / df)
    for row, r in zip(logs, got):
        half = sps.t.ppf(0.995, df) * s / math.sqrt(row.size)
        assert r.estimate.value == pytest.approx(math.exp(row.mean()))
        assert (r.estimate.lo, r.estimate.hi) == (pytest.approx(math.exp(row.mean() - half)),
                                                  pytest.approx(math.exp(row.mean() + half)))
        assert "pooled over 3 comparisons (df 6)" in r.method


def test_pooling_narrows_what_each_comparison_alone_cannot_decide():
    items = [_comparison(d) for d in ALIKE]
    own = [p.own(0.99).estimate for p in items]
    pooled = family.estimates(items, 0.99)
    assert all(p.hi / p.lo < o.hi / o.lo for p, o in zip(pooled, own))


def test_unlike_variances_keep_their_own_intervals():
    unlike = [[0.10, 0.1001, 0.0999], [0.2, 0.5, -0.1], [0.0, 0.0002, -0.0001]]
    items = [_comparison(d) for d in unlike]
    assert family.pooling_checks(items)["bartlett"] < family.ALPHA
    assert not family.pools(items)
    assert family.results(items) == [p.own(0.95) for p in items]


def test_a_process_that_moves_every_comparison_together_keeps_their_own_intervals():
    shift = [0.0, 0.3, -0.3]  # one process's layout favours the variant at every N
    noise = [[0.001, -0.002, 0.001], [0.0, 0.001, -0.001], [-0.001, 0.0, 0.002]]
    together = [[m + s + e for s, e in zip(shift, row)]
                for m, row in zip((0.1, 0.2, 0.0), noise)]
    items = [_comparison(d) for d in together]
    assert family.pooling_checks(items)["process"] < family.ALPHA
    assert not family.pools(items)


def test_unpaired_and_exact_comparisons_keep_their_own_results():
    unpaired = family.paired_ratio(by_process([[1.1]], "a"), by_process([[1.0]], "b"))
    exact = _comparison([0.3, 0.3, 0.3])
    items = [_comparison(d) for d in ALIKE] + [unpaired, exact]
    got = family.results(items)
    assert got[3].method == ratio(by_process([[1.1]], "a"), by_process([[1.0]], "b")).method
    assert got[3].estimate.value == pytest.approx(1.1) and math.isnan(got[3].estimate.lo)
    assert got[4].estimate.lo == got[4].estimate.hi == pytest.approx(math.exp(0.3))
    assert "pooled over 3 comparisons" in got[0].method


def test_one_comparison_is_its_own():
    items = [_comparison(ALIKE[0])]
    assert not family.pools(items)
    assert family.results(items) == [items[0].own(0.95)]


def test_a_combined_statistic_pools_like_a_ratio():
    a = [by_process([[math.exp(d)] for d in row]) for row in ALIKE]
    b = by_process(BASE)
    items = [family.paired_combined([x, b], lambda p, q: p / q) for x in a]
    ratios = [_comparison(row) for row in ALIKE]
    assert family.estimates(items) == family.estimates(ratios)
