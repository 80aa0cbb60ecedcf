"""Claim (c), "8 is the best insertion-sort breakpoint": 8 against every other breakpoint at the
Bonferroni level, never against a winner picked from the same data."""
from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from analysis import stats
from analysis.claims.cutoff import CONFIRM_FRAME, claim_c

NS = (10_000, 100_000)


def _builds(centres: dict[int, float], processes: int = 4, reps: int = 3, drift: float = 0.002,
            file: str = "insertion_cutoff.json") -> pd.DataFrame:
    """Every process builds at every cutoff and N; `drift` is each process's own offset."""
    rng = np.random.Generator(np.random.PCG64(11))
    rows, labels = [], []
    for p in range(processes):
        for n in NS:
            for c, centre in centres.items():
                offset = 1 + drift * rng.standard_normal()
                for _ in range(reps):
                    rows.append({"family": "BM_Build", "n": n, "cutoff": c,
                                 "seconds": 1e-7 * n * centre * offset})
                    labels.append(f"{file}#{p}")
    return pd.DataFrame(rows, index=pd.Index(labels, name="process"))


def _c(centres: dict[int, float], **kw):
    return claim_c({"insertion_cutoff": _builds(centres, **kw)})


def test_8_beaten_by_5_percent_is_refuted():
    c = _c({4: 1.2, 8: 1.0, 16: 0.95, 128: 1.5})
    assert c.verdict == stats.REFUTED
    assert c.effect == "build at 8 ÷ build at 16" and c.value == pytest.approx(1 / 0.95, rel=5e-3)
    assert c.level == pytest.approx(1 - 0.05 / 3)
    assert "16 beat 8 by more than the 2% margin" in c.sentence


def test_8_faster_than_every_other_by_the_margin_is_supported():
    c = _c({4: 1.2, 8: 1.0, 16: 1.05, 128: 1.5})
    assert c.verdict == stats.SUPPORTED and c.effect == "build at 8 ÷ build at 16"
    assert "equivalent to 8 within it: {8}" in c.sentence


def test_8_tied_with_another_is_equivalent_and_the_set_is_named():
    c = _c({4: 1.2, 8: 1.0, 12: 1.004, 128: 1.5})
    assert c.verdict == stats.EQUIVALENT
    assert "equivalent to 8 within it: {8, 12}" in c.sentence
    assert "among the best, not the best" in c.sentence


def test_a_lucky_winner_among_equals_does_not_refute_8():
    """Every breakpoint the same but for noise: some cutoff is fastest by chance, yet none beats 8
    by the margin, and the verdict is not refuted."""
    c = _c({4: 1.0, 8: 1.0, 12: 1.0, 16: 1.0, 24: 1.0, 32: 1.0}, drift=0.01)
    assert c.verdict in (stats.EQUIVALENT, stats.INCONCLUSIVE)


def test_processes_that_disagree_leave_it_inconclusive():
    assert _c({8: 1.0, 16: 0.97, 128: 1.5}, drift=0.2).verdict == stats.INCONCLUSIVE


def test_the_confirmation_run_is_said_when_there_is_one():
    first = _builds({8: 1.0, 16: 1.05, 128: 1.5})
    plain = claim_c({"insertion_cutoff": first})
    assert "confirmation run" not in plain.sentence
    again = _builds({8: 1.0, 16: 0.95, 128: 1.5}, file="confirm/insertion_cutoff.json")
    c = claim_c({"insertion_cutoff": first, CONFIRM_FRAME: again})
    assert c.verdict == plain.verdict == stats.SUPPORTED  # decided by the first run
    assert "On the confirmation run of `make tune-cutoff` (fresh processes): *refuted*, not " \
           "*supported*" in c.sentence


def test_without_8_it_is_not_tested():
    assert _c({4: 1.0, 16: 1.0}).verdict == stats.UNTESTED
