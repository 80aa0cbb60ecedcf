"""analysis.stats.goals: a goal is decided only by a whole interval; one process shows nothing."""
from __future__ import annotations

import math

from analysis.stats import Estimate, goals


def test_one_process_gives_not_shown():
    g = goals.check("x <= 1", Estimate(0.5, math.nan, math.nan), 1.0)
    assert g.status == goals.UNDECIDED
    assert "one process" in goals.line(g)
    assert goals.check("x >= 1", Estimate(2.0, math.nan, math.nan), 1.0, at_most=False).status \
        == goals.UNDECIDED


def test_whole_interval_decides():
    assert goals.check("x <= 1", Estimate(0.9, 0.8, 1.0), 1.0).status == goals.MET
    assert goals.check("x <= 1", Estimate(1.2, 1.01, 1.3), 1.0).status == goals.MISSED
    g = goals.check("x <= 1", Estimate(0.9, 0.8, 1.2), 1.0)
    assert g.status == goals.UNDECIDED and "crosses" in goals.line(g)
    assert goals.check("x <= 1", None, 1.0).status == goals.UNMEASURED
