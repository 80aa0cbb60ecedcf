"""analysis.claims: verdicts from process-level intervals against each claim's margin; the
sentence changes when the numbers do."""
from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from analysis import stats
from analysis.claims.build import claim_b
from analysis.claims.evaluate import evaluate as evaluate_frames
from analysis.claims.trace import claim_e, claim_f
from analysis.conftest import EXPERIMENTS, RESULTS
from analysis.load.needs import EXPERIMENTS as KNOWN

NS = (10_000, 100_000)


def _trace(field: str, factors: dict[str, float], processes: int = 4, reps: int = 5,
           drift: float = 0.002, family: str = "BM_Trace", file: str = "t.json") -> pd.DataFrame:
    """Every process runs every variant at every N; `drift` is each process's own offset (the
    same for all its repetitions), so the interval reflects the processes, not the repetitions."""
    rng = np.random.Generator(np.random.PCG64(3))
    rows, labels = [], []
    for p in range(processes):
        for n in NS:
            for name, factor in factors.items():
                offset = 1 + drift * rng.standard_normal()
                for r in range(reps):
                    rows.append({"family": family, "n": n, field: name, "repetition": r,
                                 "seconds": 1e-6 * n * factor * offset})
                    labels.append(f"{file}#{p}")
    return pd.DataFrame(rows, index=pd.Index(labels, name="process"))


def test_faster_by_the_margin_is_supported_with_bonferroni_over_n():
    f = claim_f({"traversal": _trace("traversal", {"stack": 0.9, "recursive": 1.0})})
    assert f.verdict == stats.SUPPORTED and f.value == pytest.approx(0.9, rel=0.01)
    assert f.level == pytest.approx(1 - 0.05 / len(NS))
    assert "Bonferroni over 2 comparisons" in f.sentence and "0.980" in f.margin
    df = _trace("traversal", {"stack": 0.9, "recursive": 1.0})
    at = df[df["n"] == NS[-1]]
    plain = stats.ratio_ci(at.loc[at["traversal"] == "stack", "seconds"],
                           at.loc[at["traversal"] == "recursive", "seconds"])
    assert f.lo < plain.lo and plain.hi < f.hi  # the family's interval is the wider


def test_a_tiny_difference_is_equivalent_not_supported():
    f = claim_f({"traversal": _trace("traversal", {"stack": 0.995, "recursive": 1.0})})
    assert f.verdict == stats.EQUIVALENT
    assert "no difference beyond" in f.sentence


def test_words_follow_the_numbers():
    f = claim_f({"traversal": _trace("traversal", {"stack": 1.5, "recursive": 1.0})})
    assert f.verdict == stats.REFUTED
    assert "the opposite holds" in f.sentence and f.value > 1


def _no_gain_at_the_largest_n(df: pd.DataFrame, traversal: str) -> pd.DataFrame:
    at = (df["n"] == NS[-1]) & (df["traversal"] == traversal)
    return df.assign(seconds=df["seconds"].where(~at, df["seconds"] / 0.9))


def test_one_n_without_the_effect_refutes_a_claim_made_at_every_n():
    df = _no_gain_at_the_largest_n(_trace("traversal", {"stack": 0.9, "recursive": 1.0}),
                                   "stack")
    f = claim_f({"traversal": df})
    assert f.verdict == stats.REFUTED
    assert "faster by the margin at N = 10,000" in f.sentence
    assert "no difference beyond" in f.sentence


def test_one_traversal_faster_at_every_n_is_enough_for_f():
    df = _trace("traversal", {"stack": 0.9, "ordered_axis": 0.8, "recursive": 1.0})
    f = claim_f({"traversal": _no_gain_at_the_largest_n(df, "stack")})
    assert f.verdict == stats.SUPPORTED and "ordered_axis is faster" in f.sentence
    assert "stack" in f.sentence and f.value == pytest.approx(0.8, rel=0.01)


def test_processes_that_disagree_leave_it_inconclusive_whatever_the_repetitions():
    df = _trace("traversal", {"stack": 0.9, "recursive": 1.0}, reps=200, drift=0.3)
    assert claim_f({"traversal": df}).verdict == stats.INCONCLUSIVE


def test_one_process_decides_nothing():
    df = _trace("traversal", {"stack": 0.5, "recursive": 1.0}, processes=1)
    f = claim_f({"traversal": df})
    assert f.verdict == stats.INCONCLUSIVE and np.isnan(f.lo)


def test_pooled_rows_are_refused():
    df = _trace("traversal", {"stack": 0.9, "recursive": 1.0}).reset_index(drop=True)
    with pytest.raises(TypeError):
        claim_f({"traversal": df})


def test_much_faster_needs_one_and_a_half_times():
    def b(sort: float) -> str:
        return claim_b({"partition_vs_sort": _trace("builder", {"sort": sort, "homework": 1.0},
                                                    family="BM_Build")}).verdict
    assert b(2.0) == stats.SUPPORTED
    assert b(1.3) == stats.REFUTED  # faster, but not "much"
    assert b(1.5) == stats.INCONCLUSIVE  # the interval straddles the margin


def _slab(smits: float) -> dict:
    trace = _trace("slab", {"smits": smits, "williams": 1.0})
    micro = _trace("slab", {"smits": smits, "williams": 1.0}, family="BM_SlabBatch")
    micro = micro.assign(hit_rate=50.0, pairs=4096.0)
    return {"slab_test": pd.concat([trace, micro])}


def test_a_large_effect_contradicts_not_enough_to_get_excited_about():
    e = claim_e(_slab(1.4))
    assert e.verdict == stats.REFUTED and "contradicts" in e.sentence
    assert claim_e(_slab(1.1)).verdict == stats.SUPPORTED
    assert claim_e(_slab(1.0)).verdict == stats.EQUIVALENT


def test_missing_experiments_are_not_tested():
    frames = {e: None for e in KNOWN}
    out = evaluate_frames(frames, None)
    assert all(c.verdict == stats.UNTESTED for c in out)
    assert "not run" in out[5].sentence


def test_every_claim_from_the_fixtures_has_a_verdict_a_margin_and_a_sentence():
    from analysis.load.machine import load_machine
    results = load_machine(RESULTS, "vm", "quick", EXPERIMENTS)
    frames = {e: results.frame(e) for e in KNOWN}
    out = evaluate_frames(frames, results.registries("homework_table"))
    assert [c.key for c in out] == list("abcdefghijkl")
    for c in out:
        assert c.verdict in (*stats.OUTCOMES, stats.UNTESTED)
        assert c.sentence and (c.margin or c.verdict == stats.UNTESTED)
