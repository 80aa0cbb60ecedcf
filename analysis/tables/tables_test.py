"""Tables from fixtures: exactly the expected Markdown for hand-made rows (one process: no
intervals), and process-level estimates that match an independent reading of the checked-in
quick-run fixtures."""
from __future__ import annotations

import json

import pytest

from analysis.conftest import QUICK, TINY
from analysis.load.benchmark_file import load_file
from analysis.tables import build_modes as table_build_modes
from analysis.tables import expected
from analysis.tables import homework as table_homework
from analysis.tables import partition_vs_sort as table_partition_vs_sort
from analysis.tables import power_of_two as table_power_of_two
from analysis.tables import slab_micro as table_slab_micro
from analysis.tables import split_axis as table_split_axis
from analysis.tables import traversal as table_traversal


def test_partition_vs_sort_exact_table():
    df = load_file(TINY / "partition_vs_sort.json").frame
    assert table_partition_vs_sort.markdown(table_partition_vs_sort.table(df)) == (
        "| N | builder | median [95% CI] | ÷ homework | p (t-test) | processes | reps |\n"
        "| :--- | :--- | ---: | ---: | ---: | ---: | ---: |\n"
        "| 1,000 | homework | 2.00 ms [–, –] | 1 (baseline) |  | 1 | 3 |\n"
        "| 1,000 | sort | 6.00 ms [–, –] | 3.00× [–, –] | – | 1 | 3 |\n")


def test_homework_exact_table():
    df = load_file(TINY / "homework_table.json").frame
    text = table_homework.markdown(table_homework.table({"tiny": df}))
    lines = text.splitlines()
    assert lines[0] == ("| N | jacoby: preprocessing | jacoby: ray tracing | jacoby: total | "
                        "tiny: preprocessing | tiny: ray tracing | tiny: total |")
    assert lines[2] == ("| 1 | 0.001 s | 0.700 s | 0.701 s | 2.00 µs [–, –] | "
                        "600 ms [–, –] | 600 ms |")
    assert lines[3] == ("| 10 | 0.001 s | 1.443 s | 1.444 s | 20.0 µs [–, –] | "
                        "1.50 s [–, –] | 1.50 s |")
    assert lines[-1] == "| 500,000 | 9.168 s | 74.23 s | 83.40 s | not run | not run | not run |"
    assert len(lines) == 2 + 7


def _runs(experiment: str, run: str) -> expected.Runs:
    return expected.runs(QUICK / f"{experiment}.json", run)


def test_partition_vs_sort_estimates_match_fixture():
    t = table_partition_vs_sort.table(load_file(QUICK / "partition_vs_sort.json").frame)
    assert len(t) == 12
    for r in t.itertuples():
        run = f"BM_Build/builder:{r.builder}/cutoff:8/mode:warm/n:{r.n}/manual_time"
        runs = _runs("partition_vs_sort", run)
        assert len(runs) == r.processes >= 2 and sum(map(len, runs.values())) == r.reps
        assert (r.median, r.lo, r.hi) == pytest.approx(expected.estimate(runs))


def test_traversal_and_slab_estimates_match_fixture():
    t = table_traversal.table(load_file(QUICK / "traversal.json").frame)
    run = "BM_Trace/builder:homework/traversal:{}/slab:williams/n:{}"
    for r in t.itertuples():
        runs = _runs("traversal", run.format(r.traversal, r.n))
        assert r.median == pytest.approx(expected.estimate(runs)[0])
        base = _runs("traversal", run.format("recursive", r.n))
        assert r.ratio == pytest.approx(expected.ratio(runs, base))
    micro = table_slab_micro.table(load_file(QUICK / "slab_test.json").frame)
    for r in micro.itertuples():
        runs = _runs("slab_test", f"BM_SlabBatch/slab:{r.slab}/hit_rate:{int(r.hit_rate)}")
        assert r.median == pytest.approx(expected.estimate(runs)[0] / 4096)


def test_build_modes_and_split_axis_and_power_of_two():
    hw = load_file(QUICK / "homework_table.json").frame
    modes = table_build_modes.table(hw)
    assert set(modes["mode"]) == {"cold", "warm"} and len(modes) == 12
    assert modes.loc[modes["mode"] == "warm", "fault_share"].isna().all()
    split = table_split_axis.table(load_file(QUICK / "split_axis.json").frame)
    base = split[split["builder"] == "homework"]
    assert (base["trace_ratio"] == 1.0).all() and (base["total_ratio"] == 1.0).all()
    r = split[(split["builder"] == "longest_axis") & (split["n"] == 10000)].iloc[0]
    b = _runs("split_axis", "BM_Build/builder:longest_axis/cutoff:8/mode:cold/n:10000/manual_time")
    t = _runs("split_axis", "BM_Trace/builder:longest_axis/traversal:recursive/slab:williams/n:10000")
    assert r.total == pytest.approx(expected.total(b, t))
    p2 = table_power_of_two.table(load_file(QUICK / "power_of_two.json").frame)
    assert list(p2["label"]) == ["2^k", "2^k + 1", "2^k + 2^(k−8)", "2^k + 2^(k−4)",
                                 "2^k + 2^(k−2)", "2^k + 2^(k−1)", "2^(k+1)"]
    assert (p2["k"] == 12).all() and list(p2.loc[p2["judged"], "n"]) == [4112, 4352]
    run = "BM_Trace/builder:homework/traversal:recursive/slab:williams/n:{}"
    perfect = _runs("power_of_two", run.format(8192))
    for r in p2[(p2["m"] > 0) & (p2["n"] < 8192)].itertuples():
        assert r.trace_ratio == pytest.approx(expected.ratio(_runs("power_of_two", run.format(r.n)),
                                                             perfect))
        assert r.trace_ratio_lo < r.trace_ratio < r.trace_ratio_hi
    counters = {(b["run_name"], b["box_tests_per_ray"]) for b in json.loads(
        (QUICK / "power_of_two.json").read_text())["benchmarks"]}
    box = {int(name.split("n:")[1]): v for name, v in counters}
    r = p2[p2["n"] == 4352].iloc[0]
    assert r.box_ratio == r.box_ratio_lo == r.box_ratio_hi == pytest.approx(box[4352] / box[8192])
    assert p2.loc[p2["m"] == 0, "trace_ratio"].isna().all()
