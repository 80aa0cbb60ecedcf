"""analysis.claims: verdicts from the numbers; the sentence changes when the numbers do."""
from __future__ import annotations

from analysis import claims, load, stats
from analysis.conftest import RESULTS


def _frames() -> dict:
    res = load.load_host(RESULTS, "vm", "quick")
    return {e: res.frame(e) for e in load.KNOWN}


def test_every_claim_has_a_verdict_and_a_sentence():
    out = claims.evaluate(_frames())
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
    assert claims.evaluate(frames)[8].verdict == stats.SUPPORTED  # from modern_trees
    frames["modern_trees"] = None
    assert claims.evaluate(frames)[8].verdict == stats.UNTESTED


def test_missing_experiments_are_not_tested():
    frames = {e: None for e in load.KNOWN}
    out = claims.evaluate(frames)
    assert all(c.verdict == stats.UNTESTED for c in out)
    assert "not run" in out[5].sentence


def test_words_follow_the_numbers():
    frames = _frames()
    t = frames["traversal"].copy()
    stack = t["traversal"] == "stack"
    t.loc[stack, "seconds"] = t.loc[stack, "seconds"] * 1.5  # now slower than recursive
    frames["traversal"] = t
    f = claims.evaluate(frames)[5]
    assert f.verdict == stats.REFUTED
    assert "the opposite holds" in f.sentence and f.value > 1
