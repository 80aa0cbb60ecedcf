"""stats.cutoff: the fastest cutoff and those not distinguishable from it."""
from __future__ import annotations

import numpy as np
import pandas as pd

from analysis.stats.cutoff import choose_cutoff


def _frame(centres: dict[int, float], reps: int = 9, spread: float = 0.001) -> pd.DataFrame:
    rng = np.random.Generator(np.random.PCG64(7))
    rows = []
    for n, scale in ((10000, 1.0), (100000, 12.0)):
        for c, centre in centres.items():
            for r in range(reps):
                rows.append({"family": "BM_Build", "n": n, "cutoff": c,
                             "seconds": scale * centre * (1 + spread * rng.standard_normal())})
    return pd.DataFrame(rows)


def test_a_clear_winner_stands_alone():
    choice = choose_cutoff(_frame({4: 1.10, 8: 1.00, 16: 1.05, 32: 1.20}))
    assert choice["cutoff"] == 8
    assert choice["indistinguishable"] == [8]
    assert choice["n"] == [10000, 100000]
    assert all(not e["indistinguishable"] for e in choice["evidence"])


def test_equal_cutoffs_are_indistinguishable():
    choice = choose_cutoff(_frame({8: 1.0, 12: 1.0, 64: 1.5}, spread=0.02))
    assert choice["cutoff"] in (8, 12)
    assert choice["indistinguishable"] == [8, 12]
