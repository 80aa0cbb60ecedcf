"""The rule of disturbed repetitions: numpy's quantile without numpy, and each of its five causes
at its threshold and on either side of it."""
from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy
import pytest

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import host_rule  # noqa: E402
from host_rule import (CALIBRATION, CALIBRATION_MARGIN, MIN_SWITCHES, STEAL, STEAL_SHARE,  # noqa: E402
                       SWITCHES, SWITCHES_PER_SECOND, TOGETHER, TOGETHER_MARGIN, WALL)

ARRAYS = [[4.0], [3.0, 1.0], [3.0, 1.0, 2.0], [5.0, 1.0, 4.0, 2.0, 3.0, 10.0],
          [0.25, 7.5, 7.5, 1e6, -3.0, 0.0, 2.0, 2.0, 9.0, 11.0, 13.5]]


@pytest.mark.parametrize("values", ARRAYS, ids=lambda v: f"{len(v)}_values")
@pytest.mark.parametrize("q", [0.0, 0.1, 0.25, 0.5, 0.9, 0.97, 1.0])
def test_quantile_is_numpys_default(values: list[float], q: float) -> None:
    assert host_rule.quantile(values, q) == pytest.approx(float(numpy.quantile(values, q)),
                                                          rel=1e-12, abs=1e-12)


def test_the_quantile_of_nothing_is_nan_and_the_input_is_left_unsorted() -> None:
    assert math.isnan(host_rule.quantile([], 0.5))
    values = [3.0, 1.0, 2.0]
    host_rule.quantile(values, 0.1)
    assert values == [3.0, 1.0, 2.0]


BEST = 100.0


def rep(calibration: float = BEST, switches: float = 0, steal: float = 0.0,
        wall: float = 1.0, together: float = 1.0) -> dict[str, float]:
    return {CALIBRATION: calibration, SWITCHES: switches, STEAL: steal, WALL: wall,
            TOGETHER: together}


@pytest.mark.parametrize("calibration, disturbed", [
    (BEST, False),
    (CALIBRATION_MARGIN * BEST - 1.0, False),
    (CALIBRATION_MARGIN * BEST, False),  # at the margin: not above it
    (CALIBRATION_MARGIN * BEST + 0.01, True),
    (4 * BEST, True),  # a slow spell of the host
])
def test_a_slow_calibration_after_it_disturbed_it(calibration: float, disturbed: bool) -> None:
    assert host_rule.is_disturbed(rep(calibration=calibration), BEST) is disturbed


@pytest.mark.parametrize("together, disturbed", [
    (0.0, False),  # not measured: no thread started, or the affinity mask not read
    (1.0, False),
    (TOGETHER_MARGIN, False),  # at the margin: not above it
    (TOGETHER_MARGIN + 0.01, True),
    (2.0, True),  # both vCPUs on one core of the host
])
def test_cpus_that_slow_each_other_disturbed_it(together: float, disturbed: bool) -> None:
    assert host_rule.is_disturbed(rep(together=together), BEST) is disturbed


def test_a_repetition_measured_before_the_ratio_was_recorded_is_judged_by_the_rest() -> None:
    def older(calibration: float) -> dict[str, float]:
        return {k: v for k, v in rep(calibration=calibration).items() if k != TOGETHER}
    assert not host_rule.is_disturbed(older(BEST), BEST)
    assert host_rule.is_disturbed(older(2 * BEST), BEST)


@pytest.mark.parametrize("switches, wall, disturbed", [
    (SWITCHES_PER_SECOND - 1, 1.0, False),
    (SWITCHES_PER_SECOND, 1.0, False),  # at the rate: not above it
    (SWITCHES_PER_SECOND + 1, 1.0, True),
    (MIN_SWITCHES - 1, 0.03, False),  # far above the rate, but too few to say
    (MIN_SWITCHES, 0.03, True),
    (MIN_SWITCHES, 2 * MIN_SWITCHES / SWITCHES_PER_SECOND, False),  # enough, but at half the rate
    (MIN_SWITCHES, 0.0, True),  # no wall time measured: no division by 0
])
def test_involuntary_switches_disturbed_it(switches: float, wall: float, disturbed: bool) -> None:
    assert host_rule.is_disturbed(rep(switches=switches, wall=wall), BEST) is disturbed


@pytest.mark.parametrize("steal, wall, disturbed", [
    (0.0, 1.0, False),
    (STEAL_SHARE * 1.0, 1.0, False),  # at the share: not above it
    (STEAL_SHARE * 1.0 + 1e-6, 1.0, True),
    (STEAL_SHARE * 2.0, 2.0, False),
    (0.05, 2.0, True),
])
def test_steal_time_disturbed_it(steal: float, wall: float, disturbed: bool) -> None:
    assert host_rule.is_disturbed(rep(steal=steal, wall=wall), BEST) is disturbed


def test_the_rule_judges_a_run_against_its_own_best_unless_given_one() -> None:
    reps = [rep(calibration=c) for c in [100.0] * 9 + [160.0]]
    assert host_rule.best_calibration(reps) == pytest.approx(100.0)
    assert host_rule.disturbed(reps) == [False] * 9 + [True]
    assert host_rule.disturbed(reps, best=120.0) == [False] * 10
    assert host_rule.disturbed(reps, best=60.0) == [True] * 10


@pytest.mark.parametrize("processes, budget", [(2, 1), (3, 2), (4, 2), (5, 3)])
def test_half_of_an_experiments_processes_may_run_again(processes: int, budget: int) -> None:
    assert host_rule.replace_budget(processes) == budget
