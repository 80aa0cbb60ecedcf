"""Claims (d) and (f) on made-up frames: the in-situ box-test share against its 50% margin, and
every non-recursive traversal against the recursive one."""
from __future__ import annotations

import re

import numpy as np
import pandas as pd
import pytest

from analysis import stats
from analysis.claims.trace import claim_d, claim_f

NS = (10_000, 100_000)


def _rows(variants: dict[tuple[str, str], float], processes: int = 4, reps: int = 3,
          drift: float = 0.1, noise: float = 0.005, seed: int = 5) -> pd.DataFrame:
    """(family, traversal) -> time factor. Each process has its own speed (drift), shared by
    every benchmark it runs, so only a paired interval stays narrow; noise is per repetition."""
    rng = np.random.Generator(np.random.PCG64(seed))
    rows, labels = [], []
    for p in range(processes):
        speed = 1 + drift * rng.standard_normal()
        for n in NS:
            for (family, traversal), factor in variants.items():
                for r in range(reps):
                    rows.append({"family": family, "builder": "homework", "traversal": traversal,
                                 "slab": "williams", "n": n, "repetition": r,
                                 "box_tests_per_ray": 40.0, "sphere_tests_per_ray": 4.0,
                                 "seconds": 1e-6 * n * factor * speed
                                 * (1 + noise * rng.standard_normal())})
                    labels.append(f"t.json#{p}")
    return pd.DataFrame(rows, index=pd.Index(labels, name="process"))


def _d(share: float, **kw):
    df = _rows({("BM_Trace", "recursive"): 1.0, ("BM_BoxTestTwice", "recursive"): 1 + share}, **kw)
    return claim_d({"slab_test": df})


def test_an_ablation_share_of_60_percent_is_the_bottleneck():
    d = _d(0.60)
    assert d.verdict == stats.SUPPORTED and d.unit == "share"
    assert d.value == pytest.approx(0.60, abs=0.01) and 0.55 < d.lo < d.value < d.hi < 0.65
    assert d.level == pytest.approx(1 - 0.05 / len(NS))
    assert "Bonferroni over 2 comparisons" in d.sentence
    assert "GCC does not inline the box test" in d.sentence and "L1" in d.sentence


def test_an_ablation_share_of_30_percent_is_not():
    d = _d(0.30)
    assert d.verdict == stats.REFUTED and d.hi < 0.5
    assert "at most half" in d.sentence


def test_the_share_is_paired_by_process():
    """Processes 10% apart in speed: unpaired, the interval would straddle one half."""
    d = _d(0.60, drift=0.1)
    assert d.verdict == stats.SUPPORTED and d.hi - d.lo < 0.05


def test_a_share_near_one_half_or_noisy_cannot_tell():
    assert _d(0.50).verdict == stats.INCONCLUSIVE
    assert _d(0.60, processes=2, noise=0.2).verdict == stats.INCONCLUSIVE


def test_a_share_above_one_is_still_more_than_half():
    assert _d(1.3).verdict == stats.SUPPORTED


def test_without_the_ablation_the_micro_benchmark_decides_nothing():
    df = _rows({("BM_Trace", "recursive"): 1.0})
    micro = df.assign(family="BM_SlabBatch", hit_rate=50.0, pairs=4096.0)
    d = claim_d({"slab_test": pd.concat([df, micro])})
    assert d.verdict == stats.UNTESTED and "BM_BoxTestTwice" in d.sentence


def _f(**factors: float) -> object:
    variants = {("BM_Trace", t): f for t, f in {"recursive": 1.0, **factors}.items()}
    return claim_f({"traversal": _rows(variants, noise=0.001)})


def test_each_non_recursive_traversal_is_judged_bonferroni_over_traversals_and_n():
    f = _f(stack=1.0, ordered_axis=0.8, ordered_entry=1.001)
    assert f.verdict == stats.SUPPORTED
    assert f.level == pytest.approx(1 - 0.05 / (3 * len(NS)))
    assert "Bonferroni over 6 comparisons" in f.sentence
    assert f.effect.startswith("ordered_axis ÷ recursive")
    assert f.value == pytest.approx(0.8, rel=0.01)
    for t, v in (("stack", stats.EQUIVALENT), ("ordered_axis", stats.SUPPORTED),
                 ("ordered_entry", stats.EQUIVALENT)):
        assert re.search(rf"{t} [^:]*\): {v}", f.sentence), t
    assert "ordered_axis is faster than the recursive traversal" in f.sentence


def test_no_faster_traversal_refutes_or_is_equivalent():
    assert _f(stack=1.2, ordered_axis=1.1, ordered_entry=1.0).verdict == stats.REFUTED
    assert _f(stack=1.0, ordered_axis=0.999, ordered_entry=1.001).verdict == stats.EQUIVALENT


def test_one_undecided_traversal_and_none_faster_is_inconclusive():
    f = claim_f({"traversal": _rows({("BM_Trace", "recursive"): 1.0, ("BM_Trace", "stack"): 0.985,
                                     ("BM_Trace", "ordered_axis"): 1.2}, noise=0.02)})
    assert f.verdict == stats.INCONCLUSIVE
