"""Tables and figures of claims (j), (k), (l) from the quick fixtures, and break-even's k*
interval (Fieller's) against its definition."""
from __future__ import annotations

import math

import numpy as np
import pytest
from matplotlib.figure import Figure
from scipy import stats as sps

from analysis.conftest import QUICK
from analysis.figures import build_growth as fig_build_growth
from analysis.figures import footprint as fig_footprint
from analysis.load.benchmark_file import load_file
from analysis.load.process_times import load_process_times
from analysis.stats import by_process
from analysis.tables import break_even as tb
from analysis.tables import build_growth, footprint, one_sample


def test_build_growth_from_the_quick_run():
    t = build_growth.table(load_file(QUICK / "homework_table.json").frame)
    assert set(t["mode"]) == {"cold", "warm"}
    fitted = t[t["fitted"]]
    assert sorted(set(fitted["n"])) == [10_000, 100_000]
    assert all(abs(r - 1) < 0.15 for r in fitted["ratio"])  # two N, two parameters
    md = build_growth.markdown(t)
    assert md.startswith("| N | cold build |") and "| 10,000 |" in md and "(0." in md
    assert isinstance(fig_build_growth.figure(t), Figure)


def test_footprint_from_the_quick_run():
    t = footprint.table(load_process_times(QUICK / "process_times.json").frame)
    assert list(t["n"]) == [1, 10, 100, 1000]
    assert all(120 < w / 2 ** 20 < 150 for w in t["whole"])
    assert math.isnan(t["grown"].iloc[0]) and t["grown_lo"].iloc[-1] < 0 < t["grown_hi"].iloc[-1]
    md = footprint.markdown(t)
    assert "| 1 | 13" in md and "MiB = 2^20 bytes" in md
    assert isinstance(fig_footprint.figure(t), Figure)


def test_one_sample_from_the_quick_run():
    loaded = load_file(QUICK / "scene_families.json")
    t = one_sample.table(loaded.frame, loaded.registries.scene_families,
                         loaded.registries.pkd_builders)
    assert len(t) == 8 and set(t["n"]) == {10_000} and "pkd" not in set(t["builder"])
    # The P-k-d tree is in the run; only the builders not sought leave it out.
    assert "pkd" in set(one_sample.table(loaded.frame, loaded.registries.scene_families)["builder"])
    assert t["level"].iloc[0] == pytest.approx(1 - 0.05 / 8)
    assert set(t["verdict"]) <= {"supported", "refuted", "inconclusive"}
    assert "99.38%" in one_sample.markdown(t)


def _pair(values):
    return by_process([[v] * 3 for v in values])


def test_k_star_is_fiellers_interval():
    bh, th = [1.0, 1.1, 0.9, 1.05], [10.0, 10.2, 9.9, 10.1]
    bx, tx = [5.0, 5.3, 4.8, 5.1], [6.0, 6.3, 5.8, 6.1]
    e = tb.k_star_ci(_pair(bx), _pair(tx), _pair(bh), _pair(th))
    u = np.subtract(bx, bh)
    v = np.subtract(th, tx)
    assert e.value == pytest.approx(u.mean() / v.mean())
    crit = sps.t.ppf(0.975, len(u) - 1)
    for theta in (e.lo, e.hi):  # the bounds: where the t test of u − θ·v = 0 just rejects
        d = u - theta * v
        assert abs(d.mean()) / (d.std(ddof=1) / math.sqrt(len(d))) == pytest.approx(crit)
    assert e.lo < e.value < e.hi


def test_k_star_edges():
    same = _pair([1.0, 1.0, 1.0])
    faster_build = tb.k_star_ci(_pair([0.5, 0.5, 0.5]), _pair([5.0, 5.1, 4.9]), same,
                                _pair([10.0, 10.1, 9.9]))
    assert (faster_build.value, faster_build.lo, faster_build.hi) == (0.0, 0.0, 0.0)
    slower = tb.k_star_ci(_pair([2.0, 2.1, 1.9]), _pair([12.0, 12.1, 11.9]), same,
                          _pair([10.0, 10.1, 9.9]))
    assert math.isinf(slower.value) and math.isinf(slower.lo)
    unclear = tb.k_star_ci(_pair([2.0, 2.1, 1.9]), _pair([9.0, 11.0, 10.5]), same,
                           _pair([10.0, 10.1, 9.9]))
    assert math.isnan(unclear.lo) and math.isnan(unclear.hi)
    one = tb.k_star_ci(_pair([2.0]), _pair([5.0]), _pair([1.0]), _pair([10.0]))
    assert one.value == pytest.approx(0.2) and math.isnan(one.lo)
