"""How far each structure scales, from the scale fixture: the line through each structure's
peaks checked against a fit of our own, the largest N against the memory and the tool's limit."""
from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from analysis.conftest import QUICK
from analysis.load.benchmark_file import load_file
from analysis.tables import scale as table_scale


def _loaded():
    return load_file(QUICK / "scale.json")


def test_the_slope_is_a_least_squares_line_through_every_process_median():
    loaded = _loaded()
    memory, most = table_scale.limits(loaded.context)
    assert memory > 2**30 and most == 2**30 - 1  # as the run recorded them
    t = table_scale.table(loaded.frame, memory, most)
    df = loaded.frame
    for r in t.itertuples():
        g = df[df["builder"] == r.builder]
        medians = (g["max_rss_kb"] * 1024.0).groupby([g.index, g["n"]]).median().reset_index()
        slope, intercept = np.polyfit(medians["n"], medians["max_rss_kb"], 1)
        assert r.slope == pytest.approx(slope) and r.fixed == pytest.approx(intercept)
        assert r.n == g["n"].max() and r.slope_lo < r.slope < r.slope_hi


def _frame(slope: float, fixed: float = 100e6) -> pd.DataFrame:
    """Two processes at three N whose peaks lie on fixed + slope·N, a little apart."""
    rows = []
    for k in range(2):
        for n in (10**4, 10**5, 10**6):
            for rep in range(2):
                peak = fixed + slope * n + 4096.0 * (k + rep)
                rows.append({"builder": "pkd", "threads": 2, "n": n, "max_rss_kb": peak / 1024,
                             "build_seconds": 0.01, "process": f"x#{k}"})
    return pd.DataFrame(rows).set_index("process")


def test_the_largest_n_is_what_the_memory_holds_along_the_line_at_most_the_tools_limit():
    t = table_scale.table(_frame(16.0), 8 * 2**30, 2**30 - 1)
    r = t.iloc[0]
    assert r.grows and r.slope == pytest.approx(16.0, rel=1e-3)
    assert r.largest == pytest.approx((8 * 2**30 - 100e6) / 16.0, rel=1e-3) and not r.capped
    capped = table_scale.table(_frame(16.0), 8 * 2**30, 10**8).iloc[0]
    assert capped.capped and capped.largest == 10**8
    assert "(the tool's limit)" in table_scale.markdown(pd.DataFrame([capped]))


def test_a_peak_that_does_not_grow_holds_no_largest_n():
    t = table_scale.table(_frame(0.0), 24 * 2**30, 2**30 - 1)
    assert not t.iloc[0].grows and math.isnan(t.iloc[0].largest)
    assert "reaches 0" in table_scale.markdown(t)
    assert "grows measurably" in table_scale.verdict(t, 24 * 2**30)
