"""Claim (k): made-up peak memories decide the verdict by the memory that grows with N."""
from __future__ import annotations

import numpy as np
import pandas as pd

from analysis import stats
from analysis.claims.footprint import MIB, claim_k

NS = (1, 1000, 100_000, 1_000_000, 10_000_000)
FIXED = 130 * MIB  # a whole process over 128 MiB at N = 1: libraries, not spheres


def _runs(per_sphere: float, fixed: float = FIXED, ns=NS, processes: int = 3,
          reps: int = 3, noise: float = 200 * 1024) -> pd.DataFrame:
    rng = np.random.Generator(np.random.PCG64(5))
    rows, labels = [], []
    for p in range(processes):
        for n in ns:
            for r in range(reps):
                peak = fixed + per_sphere * n + noise * rng.standard_normal()
                rows.append({"family": "BM_Process", "n": n, "repetition": r,
                             "max_rss_kb": peak / 1024, "baseline_rss_bytes": fixed - 8 * MIB,
                             "bytes": 28.0 * n})
                labels.append(f"p.json#{p}")
    return pd.DataFrame(rows, index=pd.Index(labels, name="process"))


def test_200_mb_at_a_million_is_supported():
    k = claim_k({"process_times": _runs(200 * MIB / 1e6)})
    assert k.verdict == stats.SUPPORTED and k.lo > 1
    assert "would have thrashed" in k.sentence


def test_a_small_footprint_is_refuted_even_with_a_large_fixed_part():
    k = claim_k({"process_times": _runs(44.0)})
    assert k.verdict == stats.REFUTED and k.hi < 0.5
    assert "44" in k.sentence and "bytes per sphere" in k.sentence
    # the whole process is over 128 MiB at every N, and the sentence says it cannot tell
    assert "5 of 5 N, N = 1 too, and cannot tell" in k.sentence


def test_between_half_and_all_of_128_mb_is_inconclusive():
    k = claim_k({"process_times": _runs(90 * MIB / 1e6)})
    assert k.verdict == stats.INCONCLUSIVE and 0.5 < k.value < 1


def test_the_largest_n_that_fits_follows_the_slope():
    k = claim_k({"process_times": _runs(64.0, noise=0.0)})
    assert f"{int(128 * MIB / 64):,}" in k.sentence


def test_without_a_run_at_a_million_it_is_not_tested():
    k = claim_k({"process_times": _runs(44.0, ns=(1, 10, 100, 1000))})
    assert k.verdict == stats.UNTESTED and "no run at N = 1,000,000" in k.sentence
    assert claim_k({}).verdict == stats.UNTESTED


def test_one_process_decides_nothing():
    k = claim_k({"process_times": _runs(200 * MIB / 1e6, processes=1)})
    assert k.verdict == stats.INCONCLUSIVE


def test_a_small_fixed_part_lets_the_whole_process_speak():
    k = claim_k({"process_times": _runs(44.0, fixed=10 * MIB)})
    assert k.verdict == stats.REFUTED and "cannot tell" not in k.sentence
    assert "over 128 MiB at 1 of 5 N" in k.sentence and "up to N = " in k.sentence
