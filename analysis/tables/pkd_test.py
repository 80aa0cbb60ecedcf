"""The P-k-d tree against the fastest BVH, from the modern_trees fixture: the trace ratio and
the structures' bytes checked against an independent reading of the JSON, and the goal."""
from __future__ import annotations

import json

import pandas as pd
import pytest

from analysis.conftest import QUICK
from analysis.load.benchmark_file import load_file
from analysis.stats import goals
from analysis.tables import expected
from analysis.tables import pkd as table_pkd


def _table() -> pd.DataFrame:
    loaded = load_file(QUICK / "modern_trees.json")
    return table_pkd.table(loaded.frame, loaded.registries.bvh_builders,
                           loaded.registries.pkd_builders)


def _single_ray_medians(n: int) -> dict[str, float]:
    """Each BVH single-ray trace's estimate at n, by its run name, read from the JSON."""
    data = json.loads((QUICK / "modern_trees.json").read_text())
    bvhs = data["context"]["bvhlab_bvh_builders"].split(",")
    names = {b["run_name"] for b in data["benchmarks"]
             if b["run_name"].startswith("BM_Trace/") and b["run_name"].endswith(f"/n:{n}")
             and b.get("rays_per_packet") == 1
             and b["run_name"].split("builder:")[1].split("/")[0] in bvhs}
    path = QUICK / "modern_trees.json"
    return {name: expected.estimate(expected.runs(path, name))[0] for name in names}


def test_pkd_against_the_fastest_single_ray_bvh_traces_to_the_fixture():
    t = _table()
    r = t[(t["n"] == 100000) & (t["builder"] == "pkd") & (t["traversal"] == "pkd")].iloc[0]
    medians = _single_ray_medians(100000)
    fastest = min(medians, key=medians.get)
    builder = fastest.split("builder:")[1].split("/")[0]
    traversal = fastest.split("traversal:")[1].split("/")[0]
    assert r.bvh == f"{builder} ({traversal})"
    assert r.bvh_trace == pytest.approx(medians[fastest])
    path = QUICK / "modern_trees.json"
    ours = expected.estimate(expected.runs(
        path, "BM_Trace/builder:pkd/traversal:pkd/slab:planes/n:100000"))[0]
    assert r.trace == pytest.approx(ours)
    assert r.ratio_lo < r.ratio < r.ratio_hi
    # 16 bytes a sphere: the nodes are the spheres; a BVH adds nodes and ids to its spheres.
    assert r.bytes == 16.0 and r.bvh_bytes > 16.0 + 4.0
    assert r.bytes_ratio == pytest.approx(16.0 / r.bvh_bytes)


def _at_goal(ratio: tuple[float, float, float], bytes_ratio: float) -> pd.DataFrame:
    return pd.DataFrame([{"n": table_pkd.GOAL_N, "builder": "pkd", "traversal": "pkd_avx512",
                          "trace": 0.08, "bvh": "lbvh (wide8_avx512)",
                          "ratio": ratio[0], "ratio_lo": ratio[1], "ratio_hi": ratio[2],
                          "bytes": 16.0, "bvh_bytes": 16.0 / bytes_ratio,
                          "bytes_ratio": bytes_ratio}])


def test_the_goal_needs_the_whole_interval_and_the_structure():
    assert table_pkd.goals_of(_table())[0].status == goals.UNMEASURED  # the fixture stops at 10^5
    assert table_pkd.goals_of(_at_goal((1.3, 1.2, 1.45), 0.5))[0].status == goals.MET
    assert table_pkd.goals_of(_at_goal((1.4, 1.3, 1.6), 0.5))[0].status == goals.UNDECIDED
    assert table_pkd.goals_of(_at_goal((2.3, 2.1, 2.5), 0.5))[0].status == goals.MISSED
    # A trace within the goal with too large a structure is missed.
    assert table_pkd.goals_of(_at_goal((1.3, 1.2, 1.45), 0.7))[0].status == goals.MISSED


def test_markdown_names_both_structures():
    t = _table()
    md = table_pkd.markdown(t)
    assert "| 100,000 | pkd |" in md and t["bvh"].iloc[-1] in md
