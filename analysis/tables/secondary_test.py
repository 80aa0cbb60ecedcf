"""The secondary rays' table and goals: ratios and speedups traced to the quick fixture by an
independent reading of its JSON, and the goals met, missed or not shown on hand-made rows."""
from __future__ import annotations

import math

import pandas as pd
import pytest

from analysis.conftest import QUICK
from analysis.load.benchmark_file import load_file
from analysis.stats import goals
from analysis.tables import expected
from analysis.tables import secondary as table_secondary

FILE = QUICK / "secondary.json"


def _name(builder: str, traversal: str, query: str, threads: int, leaf: str | None = "16") -> str:
    leaf_part = f"/leaf:{leaf}" if leaf else ""
    return (f"BM_Secondary/builder:{builder}{leaf_part}/traversal:{traversal}/query:{query}"
            f"/spp:1/threads:{threads}/n:10000/real_time")


def _table() -> pd.DataFrame:
    return table_secondary.table(load_file(FILE).frame)


@pytest.mark.parametrize("query", ["closest", "any"])
def test_ratio_to_embrees_fastest_traces_to_the_fixture(query):
    t = _table()
    embree = {m: expected.runs(FILE, _name("embree_medium", m, query, 1, leaf=None))
              for m in ("rtcIntersect1", "rtcIntersect16")}
    fastest = min(embree, key=lambda m: expected.estimate(embree[m])[0])
    packets = expected.runs(FILE, _name("sah_binned", "packet16_avx512", query, 1))
    row = t[(t["config"] == "sah_binned (leaf 16) / packet16_avx512") & (t["query"] == query) &
            (t["threads"] == 1)].iloc[0]
    assert row.embree == f"embree_medium / {fastest}"
    assert row.ratio == pytest.approx(expected.ratio(packets, embree[fastest]))
    assert row["median"] == pytest.approx(expected.estimate(packets)[0])
    assert row.agreement == 1.0 and row.box_tests > 0
    base = t[(t["config"] == row.embree) & (t["query"] == query) & (t["threads"] == 1)].iloc[0]
    assert base.ratio == pytest.approx(1.0)


def test_speedup_over_one_thread_traces_to_the_fixture():
    t = _table()
    one = expected.runs(FILE, _name("sah_binned_wide8", "wide8_avx512", "closest", 1))
    two = expected.runs(FILE, _name("sah_binned_wide8", "wide8_avx512", "closest", 2))
    row = t[(t["config"] == "sah_binned_wide8 (leaf 16) / wide8_avx512") &
            (t["query"] == "closest") & (t["threads"] == 2)].iloc[0]
    assert row.speedup == pytest.approx(1.0 / expected.ratio(two, one))
    assert t.loc[t["threads"] == 1, "speedup"].isna().all()
    # The homework tree is traced a ray at a time, on one thread only.
    assert set(t.loc[t["config"] == "homework / recursive", "threads"]) == {1}


def test_one_fastest_bvhlab_line_a_group():
    t = _table()
    for _, g in t.groupby(table_secondary.KEYS):
        fastest = g[g["fastest"]]
        assert len(fastest) == 1 and not fastest["config"].iloc[0].startswith("embree")
        ours = g[~g["config"].str.startswith("embree")]
        assert fastest["median"].iloc[0] == ours["median"].min()


def test_quick_run_measures_only_the_thread_goals():
    statuses = [g.status for g in table_secondary.goals_of(_table())]
    assert statuses[:4] == [goals.UNMEASURED] * 4
    assert goals.UNMEASURED not in statuses[4:] and len(statuses) == 6


def _row(n: int, query: str, threads: int, config: str, ratio: tuple[float, float, float],
         speedup: tuple[float, float, float] = (math.nan,) * 3, fastest: bool = True) -> dict:
    return {"n": n, "spp": 4, "query": query, "threads": threads, "config": config,
            "embree": "embree_medium / rtcIntersect16", "ratio": ratio[0], "ratio_lo": ratio[1],
            "ratio_hi": ratio[2], "speedup": speedup[0], "speedup_lo": speedup[1],
            "speedup_hi": speedup[2], "fastest": fastest}


def test_goals_are_judged_on_the_whole_interval():
    rows = [_row(1_000_000, "closest", 1, "a", (0.7, 0.65, 0.75)),
            _row(1_000_000, "any", 1, "a", (0.85, 0.82, 0.88)),
            _row(10_000_000, "closest", 1, "a", (0.78, 0.72, 0.83)),
            _row(10_000_000, "closest", 1, "b", (0.9, 0.8, 1.0), fastest=False),
            _row(10_000_000, "any", 1, "a", (0.6, 0.5, 0.7)),
            _row(10_000_000, "closest", 2, "a", (0.7, 0.6, 0.8), speedup=(1.9, 1.85, 1.95)),
            _row(10_000_000, "closest", 2, "b", (0.7, 0.6, 0.8), speedup=(1.1, 1.0, 1.2)),
            _row(10_000_000, "any", 2, "a", (0.7, 0.6, 0.8), speedup=(1.85, 1.7, 1.95))]
    got = table_secondary.goals_of(pd.DataFrame(rows))
    assert [g.status for g in got] == [goals.MET, goals.MISSED, goals.UNDECIDED, goals.MET,
                                       goals.MET, goals.UNDECIDED]
    assert "(a, N = 10,000,000, spp 4)" in got[4].text


def test_a_speedup_above_the_thread_count_is_marked():
    rows = [dict(_row(10, "closest", 2, "a", (1.0, 1.0, 1.0), speedup=(2.1, 2.05, 2.2)),
                 mrays=1.0, median=0.1, lo=0.1, hi=0.1, agreement=1.0, box_tests=math.nan),
            dict(_row(10, "closest", 2, "b", (1.0, 1.0, 1.0), speedup=(1.9, 1.8, 2.1)),
                 mrays=1.0, median=0.1, lo=0.1, hi=0.1, agreement=1.0, box_tests=math.nan)]
    text = table_secondary.markdown(pd.DataFrame(rows)).splitlines()
    assert text[2].count(table_secondary.ABOVE_CORES) == 1
    assert table_secondary.ABOVE_CORES not in text[3]
