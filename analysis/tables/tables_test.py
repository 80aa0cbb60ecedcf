"""Tables from fixtures: exactly the expected Markdown for hand-made rows, and medians that
match an independent reading of the checked-in quick-run fixtures."""
from __future__ import annotations

import json
import statistics

import pytest

from analysis.conftest import QUICK, TINY
from analysis.load.benchmark_file import load_file
from analysis.tables import build_modes as table_build_modes
from analysis.tables import homework as table_homework
from analysis.tables import partition_vs_sort as table_partition_vs_sort
from analysis.tables import power_of_two as table_power_of_two
from analysis.tables import slab_micro as table_slab_micro
from analysis.tables import split_axis as table_split_axis
from analysis.tables import traversal as table_traversal


def test_partition_vs_sort_exact_table():
    df = load_file(TINY / "partition_vs_sort.json").frame
    assert table_partition_vs_sort.markdown(table_partition_vs_sort.table(df)) == (
        "| N | builder | median [95% CI] | ÷ homework | p (Mann-Whitney) | reps |\n"
        "| :--- | :--- | ---: | ---: | ---: | ---: |\n"
        "| 1,000 | homework | 2.00 ms [1.00, 4.00] | 1 (baseline) |  | 3 |\n"
        "| 1,000 | sort | 6.00 ms [5.00, 8.00] | 3.00× [1.25, 8.00] | 0.100 | 3 |\n")


def test_homework_exact_table():
    df = load_file(TINY / "homework_table.json").frame
    text = table_homework.markdown(table_homework.table({"tiny": df}))
    lines = text.splitlines()
    assert lines[0] == ("| N | jacoby: preprocessing | jacoby: ray tracing | jacoby: total | "
                        "tiny: preprocessing | tiny: ray tracing | tiny: total |")
    assert lines[2] == ("| 1 | 0.001 s | 0.700 s | 0.701 s | 2.00 µs [1.00, 3.00] | "
                        "600 ms [500, 700] | 600 ms |")
    assert lines[3] == ("| 10 | 0.001 s | 1.443 s | 1.444 s | 20.0 µs [10.0, 30.0] | "
                        "1.50 s [1.00, 2.00] | 1.50 s |")
    assert lines[-1] == "| 500,000 | 9.168 s | 74.23 s | 83.40 s | not run | not run | not run |"
    assert len(lines) == 2 + 7


def _raw(experiment: str) -> dict[str, list[float]]:
    """Seconds of every repetition by run name, read without the loader."""
    data = json.loads((QUICK / f"{experiment}.json").read_text())
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
    out: dict[str, list[float]] = {}
    for b in data["benchmarks"]:
        if b["run_type"] == "iteration":
            out.setdefault(b["run_name"], []).append(b["real_time"] * scale[b["time_unit"]])
    return out


def test_partition_vs_sort_medians_match_fixture():
    t = table_partition_vs_sort.table(load_file(QUICK / "partition_vs_sort.json").frame)
    raw = _raw("partition_vs_sort")
    assert len(t) == len(raw) == 12
    for r in t.itertuples():
        runs = raw[f"BM_Build/builder:{r.builder}/cutoff:8/mode:warm/n:{r.n}/manual_time"]
        assert r.median == pytest.approx(statistics.median(runs))
        assert r.lo == pytest.approx(min(runs)) and r.hi == pytest.approx(max(runs))


def test_traversal_and_slab_medians_match_fixture():
    t = table_traversal.table(load_file(QUICK / "traversal.json").frame)
    raw = _raw("traversal")
    for r in t.itertuples():
        runs = raw[f"BM_Trace/builder:homework/traversal:{r.traversal}/slab:williams/n:{r.n}"]
        assert r.median == pytest.approx(statistics.median(runs))
    micro = table_slab_micro.table(load_file(QUICK / "slab_test.json").frame)
    raw = _raw("slab_test")
    for r in micro.itertuples():
        runs = raw[f"BM_SlabBatch/slab:{r.slab}/hit_rate:{int(r.hit_rate)}"]
        assert r.median == pytest.approx(statistics.median(runs) / 4096)


def test_build_modes_and_split_axis_and_power_of_two():
    hw = load_file(QUICK / "homework_table.json").frame
    modes = table_build_modes.table(hw)
    assert set(modes["mode"]) == {"cold", "warm"} and len(modes) == 12
    assert modes.loc[modes["mode"] == "warm", "fault_share"].isna().all()
    split = table_split_axis.table(load_file(QUICK / "split_axis.json").frame)
    base = split[split["builder"] == "homework"]
    assert (base["trace_ratio"] == 1.0).all() and (base["total_ratio"] == 1.0).all()
    raw = _raw("split_axis")
    r = split[(split["builder"] == "longest_axis") & (split["n"] == 10000)].iloc[0]
    b = statistics.median(raw["BM_Build/builder:longest_axis/cutoff:8/mode:cold/n:10000/manual_time"])
    t = statistics.median(raw["BM_Trace/builder:longest_axis/traversal:recursive/slab:williams/n:10000"])
    assert r.total == pytest.approx(b + t)
    p2 = table_power_of_two.table(load_file(QUICK / "power_of_two.json").frame)
    assert list(p2["kind"][:3]) == ["2^k", "2^k+1", "1.5*2^k"]
    assert [table_power_of_two.kind(n) for n in (1, 2, 3, 5, 6, 7, 12)] == \
        ["2^k", "2^k", "2^k+1", "2^k+1", "1.5*2^k", "other", "1.5*2^k"]
