"""analysis.claims: verdicts from the numbers; the sentence changes when the numbers do."""
from __future__ import annotations

from analysis import stats
from analysis.claims.evaluate import evaluate as evaluate_frames
from analysis.conftest import EXPERIMENTS, RESULTS
from analysis.load.machine import load_machine
from analysis.load.needs import EXPERIMENTS as KNOWN

RESULTS_VM = load_machine(RESULTS, "vm", "quick", EXPERIMENTS)


def _frames() -> dict:
    return {e: RESULTS_VM.frame(e) for e in KNOWN}


def evaluate(frames: dict) -> list:
    return evaluate_frames(frames, RESULTS_VM.registries("homework_table"))


def test_every_claim_has_a_verdict_and_a_sentence():
    out = evaluate(_frames())
    assert [c.key for c in out] == list("abcdefghi")
    for c in out:
        assert c.verdict in (stats.SUPPORTED, stats.REFUTED, stats.UNCLEAR, stats.UNTESTED)
        assert c.sentence
    by = {c.key: c for c in out}
    assert by["a"].verdict == stats.REFUTED  # tracing dominates, as the homework found
    assert by["b"].verdict == stats.SUPPORTED
    assert by["f"].verdict == stats.SUPPORTED  # the fixture's stack is 10% faster
    assert by["i"].verdict == stats.SUPPORTED  # scene_families: sah_binned pays off everywhere
    frames = _frames()
    frames["scene_families"] = None
    assert evaluate(frames)[8].verdict == stats.SUPPORTED  # from modern_trees
    frames["modern_trees"] = None
    assert evaluate(frames)[8].verdict == stats.UNTESTED


def test_missing_experiments_are_not_tested():
    frames = {e: None for e in KNOWN}
    out = evaluate(frames)
    assert all(c.verdict == stats.UNTESTED for c in out)
    assert "not run" in out[5].sentence


def test_words_follow_the_numbers():
    frames = _frames()
    t = frames["traversal"].copy()
    stack = t["traversal"] == "stack"
    t.loc[stack, "seconds"] = t.loc[stack, "seconds"] * 1.5  # now slower than recursive
    frames["traversal"] = t
    f = evaluate(frames)[5]
    assert f.verdict == stats.REFUTED
    assert "the opposite holds" in f.sentence and f.value > 1
