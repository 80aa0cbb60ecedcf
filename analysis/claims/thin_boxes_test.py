"""Claim (g) on made-up power_of_two frames: thin right spines at 2^k + m, 1 << m << 2^k, and
whether rays pay for them against 2^(k+1)."""
from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from analysis import stats
from analysis.claims.thin_boxes import claim_g, conjunction
from analysis.tables import power_of_two as tp

K = 12
GRID = [1 << K, (1 << K) + 1, (1 << K) + (1 << (K - 8)), (1 << K) + (1 << (K - 4)),
        (1 << K) + (1 << (K - 2)), (1 << K) + (1 << (K - 1)), 1 << (K + 1)]
JUDGED = GRID[2:4]


def _frame(aspect: float, box: float, time: float, faster_at: int | None = None,
           processes: int = 4, reps: int = 3, noise: float = 0.002) -> pd.DataFrame:
    """The judged N with this right-spine aspect, box tests and time relative to 2^(k+1) (the
    other N at 2^(k+1)'s, or 0.9 of its time at `faster_at`)."""
    rng = np.random.Generator(np.random.PCG64(7))
    rows, labels = [], []
    for p in range(processes):
        speed = 1 + 0.1 * rng.standard_normal()
        for n in GRID:
            judged = n in JUDGED
            t = time if judged else 0.9 if n == faster_at else 1.0
            for r in range(reps):
                rows.append({"family": "BM_Trace", "n": n, "repetition": r,
                             "right_spine_aspect": aspect if judged else 1.5,
                             "right_spine_length": 5.0, "thin_fraction": 0.02,
                             "area_weighted_aspect": 1.8, "sah_cost": 60.0,
                             "nodes_visited_per_ray": 26.0,
                             "box_tests_per_ray": 40.0 * (box if judged else 1.0),
                             "seconds": 0.1 * t * speed * (1 + noise * rng.standard_normal())})
                labels.append(f"p.json#{p}")
    return pd.DataFrame(rows, index=pd.Index(labels, name="process"))


def _g(*args, **kw):
    return claim_g({"power_of_two": _frame(*args, **kw)})


def test_thin_spines_that_cost_rays_support_it_bonferroni_over_every_pair():
    g = _g(aspect=7.0, box=1.10, time=1.10)
    assert g.verdict == stats.SUPPORTED
    assert g.level == pytest.approx(1 - 0.05 / 5)  # 2^k + m for five m, each against 2^(k+1)
    assert g.value == pytest.approx(1.10, rel=0.01) and "4,352" in g.effect
    assert "Bonferroni over 5 comparisons" in g.sentence


def test_no_more_cost_than_the_perfect_tree_is_equivalent():
    assert _g(aspect=7.0, box=1.0, time=1.0).verdict == stats.EQUIVALENT


def test_without_thin_boxes_it_is_refuted_whatever_the_cost():
    g = _g(aspect=2.0, box=1.10, time=1.10)
    assert g.verdict == stats.REFUTED and "not thin" in g.sentence


def test_fewer_box_tests_refute_it_even_when_the_time_cannot_tell():
    g = _g(aspect=7.0, box=0.95, time=1.02, noise=0.05)
    assert g.verdict == stats.REFUTED and "fewer box tests" in g.sentence


def test_every_pair_is_reported_also_those_that_trace_faster():
    g = _g(aspect=7.0, box=1.10, time=1.10, faster_at=GRID[4])
    assert "faster at N = 5,120" in g.sentence
    for n in GRID[1:-1]:
        assert f"{n:,} (" in g.sentence.split("Every pair's trace")[1]


def test_the_old_grid_is_not_tested():
    df = _frame(aspect=7.0, box=1.1, time=1.1)
    old = df[df["n"].isin([GRID[0], GRID[1], GRID[-1]])]
    assert claim_g({"power_of_two": old}).verdict == stats.UNTESTED


def test_conjunction():
    S, R, E, I = stats.SUPPORTED, stats.REFUTED, stats.EQUIVALENT, stats.INCONCLUSIVE
    assert conjunction([S, S, S]) == S
    assert conjunction([S, I, S]) == I
    assert conjunction([S, E, E]) == E
    assert conjunction([S, E, I]) == R
    assert conjunction([R, S, S]) == R


def test_pairs_of_the_full_grid():
    full = [b + m for k in (12, 16, 20) for b in [1 << k]
            for m in (0, 1, 1 << (k - 12), 1 << (k - 8), 1 << (k - 4), 1 << (k - 2),
                      1 << (k - 1), 1 << k)]
    pairs = tp.pair_ns(full)
    assert len(pairs) == 5 + 6 + 6  # m = 2^(k-12) is 1 at k = 12
    assert all(perfect == 2 << k for k, _, perfect in pairs)
    judged = [(k, n - (1 << k)) for k, n, _ in pairs if tp.judged(k, n - (1 << k))]
    assert judged == [(12, 16), (12, 256), (16, 256), (16, 4096), (20, 4096), (20, 65536)]
    assert tp.label(16, 256) == "2^k + 2^(k−8)" and tp.label(12, 1 << 12) == "2^(k+1)"
