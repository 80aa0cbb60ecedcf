"""analysis.stats.verdicts: the four outcomes at their boundaries, margins, and every() and some()."""
from __future__ import annotations

import math

import pytest

from analysis import stats
from analysis.stats import (EQUIVALENT, INCONCLUSIVE, REFUTED, SUPPORTED, UNTESTED, every, some,
                            verdict)

FASTER = stats.faster()  # ratio < 1/1.02
EDGE = 1 / 1.02


def test_margins_are_the_stated_numbers():
    assert FASTER.high == pytest.approx(0.98039, abs=1e-5) and FASTER.low == 0.0
    assert stats.band() == pytest.approx((1 / 1.02, 1.02))
    assert stats.faster(stats.MUCH_FASTER).high == pytest.approx(2 / 3)
    assert stats.slower(stats.MUCH_FASTER).low == 1.5
    assert "0.980" in FASTER.text


def test_supported_needs_the_whole_interval_beyond_the_threshold():
    assert verdict(0.90, 0.97, FASTER) == SUPPORTED
    assert verdict(0.90, EDGE, FASTER) == INCONCLUSIVE  # touches the threshold: not beyond it
    assert verdict(0.90, 0.99, FASTER) == INCONCLUSIVE  # faster, but maybe by less than 2%
    assert verdict(0.5, 0.9, stats.faster(stats.MUCH_FASTER)) == INCONCLUSIVE
    assert verdict(0.5, 0.6, stats.faster(stats.MUCH_FASTER)) == SUPPORTED


def test_equivalent_needs_the_whole_interval_inside_the_band():
    assert verdict(EDGE, 1.02, FASTER) == EQUIVALENT  # the band is closed
    assert verdict(0.99, 1.01, FASTER) == EQUIVALENT
    assert verdict(0.99, 1.0201, FASTER) == REFUTED  # out of the band, not faster by 2%
    assert verdict(0.979, 1.01, FASTER) == INCONCLUSIVE  # may be 2.1% faster


def test_refuted_is_the_other_side_of_the_threshold_outside_the_band():
    assert verdict(1.05, 1.10, FASTER) == REFUTED
    assert verdict(EDGE, 1.10, FASTER) == REFUTED
    assert verdict(0.8, 0.9, stats.faster(stats.MUCH_FASTER)) == REFUTED  # faster, not 1.5x
    assert verdict(1.3, 1.5, stats.between(1.02, stats.EXCITING, "")) == REFUTED  # too large
    assert verdict(1.05, 1.1, stats.between(1.02, stats.EXCITING, "")) == SUPPORTED
    assert verdict(1.1, 1.3, stats.between(1.02, stats.EXCITING, "")) == INCONCLUSIVE


def test_shares_have_no_band_and_nan_decides_nothing():
    half = stats.share_above(stats.BOTTLENECK, "share > 50%")
    assert verdict(0.6, 0.7, half) == SUPPORTED
    assert verdict(0.2, 0.5, half) == REFUTED
    assert verdict(0.4, 0.6, half) == INCONCLUSIVE
    assert verdict(math.nan, math.nan, FASTER) == INCONCLUSIVE


def test_every_is_refuted_by_any_comparison_that_excludes_the_effect():
    assert every([SUPPORTED, SUPPORTED]) == SUPPORTED
    assert every([SUPPORTED, REFUTED]) == REFUTED
    assert every([SUPPORTED, EQUIVALENT]) == REFUTED  # no effect at one N: not at every N
    assert every([INCONCLUSIVE, REFUTED]) == REFUTED
    assert every([INCONCLUSIVE, EQUIVALENT]) == REFUTED
    assert every([SUPPORTED, INCONCLUSIVE]) == INCONCLUSIVE
    assert every([REFUTED, EQUIVALENT]) == REFUTED
    assert every([EQUIVALENT, EQUIVALENT]) == EQUIVALENT
    assert every([]) == UNTESTED


def test_some_is_supported_by_any_comparison_and_refuted_only_by_all():
    assert some([SUPPORTED, REFUTED]) == SUPPORTED
    assert some([INCONCLUSIVE, SUPPORTED]) == SUPPORTED
    assert some([REFUTED, INCONCLUSIVE]) == INCONCLUSIVE
    assert some([REFUTED, EQUIVALENT]) == REFUTED
    assert some([EQUIVALENT, EQUIVALENT]) == EQUIVALENT
    assert some([REFUTED]) == REFUTED
    assert some([]) == UNTESTED
