"""analysis.claims.structure: (i) in one scene family, some better tree must pay off many times
over against both baselines; refuting it needs every better tree ruled out."""
from __future__ import annotations

import pandas as pd

from analysis import stats
from analysis.claims.structure import _family_verdict
from analysis.tables.rendering import BASELINES


def _trees(*intervals: tuple[tuple[float, float], tuple[float, float]]) -> pd.DataFrame:
    """One row per better tree: its (lo, hi) over each baseline."""
    return pd.DataFrame([{f"over_{b}_{end}": iv[end == "hi"] for b, iv in zip(BASELINES, tree)
                          for end in ("lo", "hi")} for tree in intervals])


def test_one_tree_over_both_baselines_supports_it():
    assert _family_verdict(_trees(((2.5, 3.0), (2.2, 2.6)), ((1.1, 1.3), (1.0, 1.2)))) \
        == stats.SUPPORTED


def test_one_baseline_below_the_margin_refutes_that_tree():
    assert _family_verdict(_trees(((2.5, 3.0), (1.3, 1.6)))) == stats.REFUTED


def test_a_tree_the_intervals_cannot_rule_out_leaves_it_open():
    assert _family_verdict(_trees(((2.5, 3.0), (1.3, 1.6)), ((1.5, 2.4), (1.4, 2.6)))) \
        == stats.INCONCLUSIVE
