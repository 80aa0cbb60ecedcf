"""Claim (j): made-up build times whose growth law is known decide the verdict."""
from __future__ import annotations

import math

import numpy as np
import pandas as pd

from analysis import stats
from analysis.claims.scaling import claim_j

NS = (1, 10, 100, 1000, 10_000, 100_000, 1_000_000, 10_000_000)


def _builds(law, ns=NS, processes: int = 3, reps: int = 3, drift: float = 0.005) -> pd.DataFrame:
    """Cold and warm builds following law(N); each process has its own small offset."""
    rng = np.random.Generator(np.random.PCG64(11))
    rows, labels = [], []
    for p in range(processes):
        for n in ns:
            for mode in ("cold", "warm"):
                offset = 1 + drift * rng.standard_normal()
                for r in range(reps):
                    rows.append({"family": "BM_Build", "builder": "homework", "mode": mode,
                                 "n": n, "repetition": r, "seconds": law(n) * offset})
                    labels.append(f"h.json#{p}")
    return pd.DataFrame(rows, index=pd.Index(labels, name="process"))


def _nlogn(n: int) -> float:
    return 8e-9 * n * max(1.0, math.log2(n))


def test_n_lg_n_exactly_is_supported():
    j = claim_j({"homework_table": _builds(_nlogn)})
    assert j.verdict == stats.SUPPORTED and abs(j.value - 1) < 0.01
    assert "grows as N lg N" in j.sentence and "10,000,000" in j.sentence


def test_a_power_of_one_and_a_half_is_refuted():
    j = claim_j({"homework_table": _builds(lambda n: 1e-12 * n ** 1.5)})
    assert j.verdict == stats.REFUTED and j.lo > 1.1
    assert "faster than N lg N" in j.sentence


def test_a_linear_build_is_refuted_as_slower():
    j = claim_j({"homework_table": _builds(lambda n: 1e-7 * n)})
    assert j.verdict == stats.REFUTED and j.hi < 1 / 1.1
    assert "slower than N lg N" in j.sentence


def test_a_step_outside_the_band_leaves_it_inconclusive():
    # N lg N but half as dear again in the middle of the range: the trend stays inside the
    # margin, the shape does not
    law = (lambda n: _nlogn(n) * (1.5 if n in (100_000, 1_000_000) else 1.0))
    j = claim_j({"homework_table": _builds(law)})
    assert j.verdict == stats.INCONCLUSIVE and "misses a step" in j.sentence


def test_small_n_below_the_fit_do_not_decide():
    # a cache-resident regime at small N, four times cheaper: shown, not judged
    law = (lambda n: _nlogn(n) * (0.25 if n < 10_000 else 1.0))
    j = claim_j({"homework_table": _builds(law)})
    assert j.verdict == stats.SUPPORTED and "Below 10,000 (not judged)" in j.sentence


def test_two_n_in_the_fit_range_are_too_few():
    j = claim_j({"homework_table": _builds(_nlogn, ns=(1000, 10_000, 100_000))})
    assert j.verdict == stats.INCONCLUSIVE and "too few" in j.sentence


def test_processes_that_disagree_cannot_support_it():
    j = claim_j({"homework_table": _builds(_nlogn, processes=2, drift=0.3)})
    assert j.verdict == stats.INCONCLUSIVE


def test_not_run_is_not_tested():
    assert claim_j({}).verdict == stats.UNTESTED
    assert claim_j({"homework_table": _builds(_nlogn, ns=(10, 100))}).verdict == stats.UNTESTED


def test_the_sentence_follows_the_numbers():
    a = claim_j({"homework_table": _builds(_nlogn)}).sentence
    b = claim_j({"homework_table": _builds(lambda n: 2 * _nlogn(n) * (n / 1e4) ** 0.02)}).sentence
    assert a != b
