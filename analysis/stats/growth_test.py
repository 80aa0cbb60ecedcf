"""analysis.stats.growth: growth laws recovered from made-up times where the answer is known."""
from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from analysis.stats import by_process, growth

NS = (10_000, 100_000, 1_000_000, 10_000_000)


def _samples(law, processes: int = 3, drift: float = 0.01, ns=NS) -> growth.Samples:
    """law(N) in each process, scaled by the process's own factor at every N."""
    rng = np.random.Generator(np.random.PCG64(7))
    out = {}
    for n in ns:
        out[n] = by_process([[law(n) * (1 + drift * rng.standard_normal())] * 3
                             for _ in range(processes)])
    return out


def test_n_lg_n_changes_by_nothing_per_decade():
    e = growth.per_decade(_samples(lambda n: 3e-9 * n * math.log2(n), drift=0.0)).estimate
    assert e.value == pytest.approx(1.0) and (e.lo, e.hi) == (pytest.approx(1.0),) * 2


def test_linear_and_faster_laws_give_their_own_factor():
    lin = growth.per_decade(_samples(lambda n: 1e-8 * n, drift=0.0)).estimate
    assert lin.value == pytest.approx(growth.linear_per_decade(list(NS)))
    assert 0.8 < lin.value < 0.9
    steep = growth.per_decade(_samples(lambda n: 1e-12 * n ** 1.5, drift=0.0)).estimate
    # N^1.5 / (N lg N): 10^0.5 per decade, times the linear law's fall of lg N
    assert steep.value == pytest.approx(10 ** 0.5 * lin.value)
    assert growth.nlogn_slope(list(NS)) == pytest.approx(1 - math.log10(lin.value))


def test_processes_that_disagree_widen_the_interval():
    tight = growth.per_decade(_samples(lambda n: n * math.log2(n), drift=0.001)).estimate
    loose = growth.per_decade(_samples(lambda n: n * math.log2(n), drift=0.2)).estimate
    assert loose.hi - loose.lo > 10 * (tight.hi - tight.lo)


def test_pooled_repetitions_are_refused():
    s = _samples(lambda n: n)
    s[NS[0]] = s[NS[0]].reset_index(drop=True)
    with pytest.raises(TypeError):
        growth.per_decade(s)


def test_fit_recovers_a_and_b_and_the_ratios():
    a, b = 4e-9, 2e-8
    fit = growth.nlogn_fit(_samples(lambda n: a * n * math.log2(n) + b * n, drift=0.0))
    assert fit.a == pytest.approx(a) and fit.b == pytest.approx(b, rel=1e-6)
    assert all(r == pytest.approx(1.0) for r in fit.ratios.values())
    assert fit.at(1000) == pytest.approx(a * 1000 * math.log2(1000) + b * 1000)


def test_the_n_lg_n_term_is_significant_only_when_it_is_there():
    noisy = dict(drift=0.02)
    assert growth.nlogn_fit(_samples(lambda n: 5e-9 * n * math.log2(n), **noisy)).f_p < 0.001
    assert growth.nlogn_fit(_samples(lambda n: 5e-8 * n, **noisy)).f_p > 0.01


def test_a_step_shows_in_the_ratios():
    fit = growth.nlogn_fit(_samples(lambda n: n * math.log2(n) * (1.5 if n >= 10 ** 6 else 1),
                                    drift=0.0))
    assert max(abs(r - 1) for r in fit.ratios.values()) > 0.1


def test_linear_fit():
    line = growth.linear_fit(_samples(lambda n: 1e8 + 44 * n, drift=0.0, ns=(1, 1000, 10 ** 6)))
    assert line.slope == pytest.approx(44) and line.intercept == pytest.approx(1e8)
    assert line.slope_lo == pytest.approx(44) and line.slope_hi == pytest.approx(44)


def test_too_few_n_is_an_error_not_a_number():
    with pytest.raises(ValueError):
        growth.per_decade({10: pd.Series([1.0], index=pd.Index(["x#0"], name="process"))})
