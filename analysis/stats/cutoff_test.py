"""stats.cutoff: the fastest cutoff and those not distinguishable from it, over processes."""
from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from analysis.stats.cutoff import DEFAULT, choose_cutoff, confirm_cutoff, versus
from analysis.stats.verdicts import FASTER


def _frame(centres: dict[int, float], processes: int = 4, reps: int = 5, spread: float = 0.001,
           drift: float = 0.0) -> pd.DataFrame:
    """Every process runs every cutoff and N; `drift` is a per-process, per-cutoff offset that
    repetitions within a process share."""
    rng = np.random.Generator(np.random.PCG64(7))
    rows, labels = [], []
    for p in range(processes):
        for n, scale in ((10000, 1.0), (100000, 12.0)):
            for c, centre in centres.items():
                offset = 1 + drift * rng.standard_normal()
                for _ in range(reps):
                    rows.append({"family": "BM_Build", "n": n, "cutoff": c,
                                 "seconds": scale * centre * offset
                                 * (1 + spread * rng.standard_normal())})
                    labels.append(f"insertion_cutoff.json#{p}")
    return pd.DataFrame(rows, index=pd.Index(labels, name="process"))


def test_a_clear_winner_stands_alone():
    choice = choose_cutoff(_frame({4: 1.10, 8: 1.00, 16: 1.05, 32: 1.20}))
    assert choice["cutoff"] == 8
    assert choice["indistinguishable"] == [8]
    assert choice["n"] == [10000, 100000]
    assert choice["level"] == pytest.approx(1 - 0.05 / 3)  # Bonferroni over the 3 others
    assert all(not e["indistinguishable"] for e in choice["evidence"])


def test_equal_cutoffs_are_indistinguishable():
    choice = choose_cutoff(_frame({8: 1.0, 12: 1.0, 64: 1.5}, spread=0.02))
    assert choice["cutoff"] in (8, 12)
    assert choice["indistinguishable"] == [8, 12]


def test_processes_that_disagree_make_a_small_difference_indistinguishable():
    """Many steady repetitions within each process do not separate 1% when processes vary 5%."""
    steady = choose_cutoff(_frame({8: 1.0, 12: 1.01}, reps=50, spread=0.0001))
    assert steady["indistinguishable"] == [8]
    varied = choose_cutoff(_frame({8: 1.0, 12: 1.01}, reps=50, spread=0.0001, drift=0.05))
    assert varied["indistinguishable"] == [8, 12]


def test_pooled_rows_are_refused():
    with pytest.raises(TypeError):
        choose_cutoff(_frame({8: 1.0, 12: 1.1}).reset_index(drop=True))


def _run(centres: dict[int, float], file: str, **kw) -> pd.DataFrame:
    """A run of its own: process labels of another file, so no process is shared."""
    df = _frame(centres, **kw)
    return df.set_axis(pd.Index([i.replace("insertion_cutoff.json", file) for i in df.index],
                                name="process"))


def test_a_winner_that_does_not_beat_8_on_the_confirmation_run_leaves_8():
    confirm = _run({8: 1.0, 16: 0.99, 128: 1.3}, "confirm.json")
    c = confirm_cutoff(confirm, winner=16)
    assert c["winner"] == 16 and not c["adopt"] and c["cutoff"] == DEFAULT
    assert c["ratio"] == pytest.approx(0.99, rel=1e-3) and c["ratio_ci"][1] >= 1 / FASTER
    assert "does not beat 8" in c["reason"]


def test_a_winner_that_beats_8_by_more_than_the_margin_is_adopted():
    c = confirm_cutoff(_run({8: 1.0, 16: 0.95, 128: 1.3}, "confirm.json"), winner=16)
    assert c["adopt"] and c["cutoff"] == 16 and c["ratio_ci"][1] < 1 / FASTER
    assert c["level"] == pytest.approx(0.95)


def test_a_winner_of_8_is_the_default_whatever_the_confirmation():
    c = confirm_cutoff(_run({8: 1.0, 16: 0.9}, "confirm.json"), winner=8)
    assert not c["adopt"] and c["cutoff"] == 8 and "is 8, the default" in c["reason"]


def test_noisy_processes_do_not_adopt_a_small_lead():
    c = confirm_cutoff(_run({8: 1.0, 16: 0.95}, "confirm.json", drift=0.1), winner=16)
    assert not c["adopt"] and c["cutoff"] == DEFAULT


def test_the_set_equivalent_to_the_best_within_the_margin():
    c = confirm_cutoff(_run({8: 1.0, 12: 1.005, 16: 1.05, 64: 1.4}, "confirm.json"), winner=12)
    assert c["best"] == 8 and c["equivalent"] == [8, 12]
    assert c["equivalent_level"] == pytest.approx(1 - 0.05 / 3)


def test_a_confirmation_without_the_winner_is_refused():
    with pytest.raises(ValueError, match="did not measure cutoff 32"):
        confirm_cutoff(_run({8: 1.0, 16: 1.0}, "confirm.json"), winner=32)


def test_8_against_every_other_at_the_bonferroni_level():
    rows, level, ns = versus(_frame({4: 1.10, 8: 1.00, 16: 1.05}))
    assert [c for c, _ in rows] == [4, 16] and level == pytest.approx(1 - 0.05 / 2)
    assert ns == [10000, 100000]
    assert rows[0][1].value == pytest.approx(1 / 1.10, rel=1e-3)
