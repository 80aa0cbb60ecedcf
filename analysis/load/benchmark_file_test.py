"""load.benchmark_file: tidy rows from Google Benchmark JSON; one-line LoadErrors naming the file."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from analysis.conftest import EXPERIMENTS, QUICK, TINY
from analysis.load.benchmark_file import load_file
from analysis.load.errors import LoadError, ReadError
from analysis.load.names import parse_name


def test_parse_name_drops_manual_time_and_makes_numbers():
    family, fields = parse_name("BM_Build/builder:homework/cutoff:8/mode:cold/n:100000/manual_time")
    assert family == "BM_Build"
    assert fields == {"builder": "homework", "cutoff": 8, "mode": "cold", "n": 100000}
    assert parse_name("BM_SlabBatch/slab:williams/hit_rate:50") == \
        ("BM_SlabBatch", {"slab": "williams", "hit_rate": 50})


def test_one_row_per_repetition_in_seconds_with_context():
    loaded = load_file(TINY / "partition_vs_sort.json")
    df = loaded.frame
    assert len(df) == 6  # the aggregate row is left out
    assert set(df["builder"]) == {"homework", "sort"}
    assert df["n"].dtype.kind == "i" and df["cutoff"].dtype.kind == "i"
    home = df[df["builder"] == "homework"].sort_values("repetition")
    assert list(home["seconds"]) == pytest.approx([4e-3, 1e-3, 2e-3])
    assert set(df["experiment"]) == {"partition_vs_sort"}
    assert set(df["git_commit"]) == {"0" * 40}
    assert set(df["name"]) == {"BM_Build/builder:homework/cutoff:8/mode:warm/n:1000",
                               "BM_Build/builder:sort/cutoff:8/mode:warm/n:1000"}


def test_time_units_are_normalised():
    df = load_file(TINY / "homework_table.json").frame
    build = df[(df["family"] == "BM_Build") & (df["n"] == 1)].sort_values("repetition")
    assert list(build["seconds"]) == pytest.approx([3e-6, 1e-6, 2e-6])
    trace = df[(df["family"] == "BM_Trace") & (df["n"] == 10)].sort_values("repetition")
    assert list(trace["seconds"]) == pytest.approx([1.5, 1.0, 2.0])
    assert set(trace["rays"]) == {262144.0}


def _write(path: Path, text: str) -> Path:
    path.write_text(text)
    return path


def _one_line(err: LoadError, path: Path) -> str:
    msg = str(err)
    assert "\n" not in msg and str(path) in msg
    return msg


def test_truncated_json(tmp_path):
    text = (QUICK / "split_axis.json").read_text()
    p = _write(tmp_path / "split_axis.json", text[: len(text) // 2])
    with pytest.raises(LoadError) as e:
        load_file(p)
    assert "not valid JSON" in _one_line(e.value, p)


def test_json_from_another_tool(tmp_path):
    p = _write(tmp_path / "x.json", json.dumps({"context": {"host_name": "h"}, "benchmarks": []}))
    with pytest.raises(LoadError) as e:
        load_file(p)
    assert "another tool" in _one_line(e.value, p)
    p = _write(tmp_path / "y.json", json.dumps([1, 2, 3]))
    with pytest.raises(LoadError) as e:
        load_file(p)
    _one_line(e.value, p)


def test_schema_and_profile_are_checked(tmp_path):
    data = json.loads((TINY / "partition_vs_sort.json").read_text())
    data["context"]["bvhlab_schema"] = "1"
    p = _write(tmp_path / "partition_vs_sort.json", json.dumps(data))
    with pytest.raises(LoadError, match="bvhlab_schema is '1', expected '2'"):
        load_file(p)
    with pytest.raises(LoadError, match="profile"):
        load_file(TINY / "partition_vs_sort.json", profile="full")


def test_missing_benchmark_the_analysis_needs_is_named(tmp_path):
    data = json.loads((TINY / "partition_vs_sort.json").read_text())
    data["benchmarks"] = [b for b in data["benchmarks"] if "builder:sort/" not in b["run_name"]]
    p = _write(tmp_path / "partition_vs_sort.json", json.dumps(data))
    with pytest.raises(LoadError) as e:
        load_file(p)
    assert "benchmark BM_Build/builder:sort missing" in _one_line(e.value, p)


def test_missing_repetition_is_named(tmp_path):
    data = json.loads((TINY / "partition_vs_sort.json").read_text())
    data["benchmarks"] = data["benchmarks"][1:]
    p = _write(tmp_path / "partition_vs_sort.json", json.dumps(data))
    with pytest.raises(LoadError, match="2 of 3 repetitions in process 0"):
        load_file(p)


def test_file_named_for_another_experiment(tmp_path):
    p = _write(tmp_path / "traversal.json", (TINY / "partition_vs_sort.json").read_text())
    with pytest.raises(LoadError, match="holds experiment 'partition_vs_sort'"):
        load_file(p, experiment="traversal")


def test_registries_are_read_in_order():
    loaded = load_file(TINY / "partition_vs_sort.json")
    assert loaded.registries.builders[:3] == ("homework", "nth_element", "sort")
    assert "williams" in loaded.registries.slabs and "uniform" in loaded.registries.scene_families


@pytest.mark.parametrize("key", ["bvhlab_builders", "bvhlab_bvh_builders", "bvhlab_traversals",
                                 "bvhlab_slabs", "bvhlab_scene_families"])
def test_a_missing_registry_is_one_line_naming_file_and_key(tmp_path, key):
    data = json.loads((TINY / "partition_vs_sort.json").read_text())
    del data["context"][key]
    p = _write(tmp_path / "partition_vs_sort.json", json.dumps(data))
    with pytest.raises(LoadError) as e:
        load_file(p)
    assert f"context lacks {key}" in _one_line(e.value, p)


def test_a_malformed_registry_is_named(tmp_path):
    data = json.loads((TINY / "partition_vs_sort.json").read_text())
    data["context"]["bvhlab_slabs"] = "williams, smits"
    p = _write(tmp_path / "partition_vs_sort.json", json.dumps(data))
    with pytest.raises(LoadError, match="bvhlab_slabs must be comma-separated names"):
        load_file(p)


def test_grid_is_checked_only_when_asked(tmp_path):
    """The tiny fixture holds one N of partition_vs_sort's three: fine alone, not against the file."""
    load_file(TINY / "partition_vs_sort.json")
    with pytest.raises(LoadError, match="missing"):
        load_file(TINY / "partition_vs_sort.json", grids=EXPERIMENTS)


def test_a_file_that_is_not_text_or_cannot_be_read(tmp_path, monkeypatch):
    p = tmp_path / "partition_vs_sort.json"
    p.write_bytes(b"\xff\xfe{\x00")
    with pytest.raises(LoadError) as e:
        load_file(p)
    assert "not valid JSON (not UTF-8 text)" in _one_line(e.value, p)
    p.write_text("{}")

    def refuse(self, *args, **kwargs):
        raise PermissionError(13, "Permission denied", str(self))
    monkeypatch.setattr(Path, "read_text", refuse)
    with pytest.raises(ReadError, match=f"^{p}: cannot be read \\(Permission denied\\)$"):
        load_file(p)


PROBE = {"host_started_s": 1.0, "host_wall_s": 0.1, "host_calibration_compute_ns": 1e6,
         "host_calibration_cache_ns": 3e5, "host_calibration_memory_ns": 1e6,
         "host_calibration_branch_ns": 3e4, "host_calibration_together_ratio": 1.0,
         "host_steal_s": 0.0, "host_idle_s": 0.0, "host_involuntary_switches": 0.0}


def _two_processes(tmp_path: Path, statuses: tuple[str, str] = ("kept", "kept"),
                   slow: tuple[int, int] | None = None) -> Path:
    """The tiny partition_vs_sort file (two benchmarks) as two processes, each with the host
    probe; `slow` is (process, repetition) of the repetitions, one of each benchmark, whose
    calibration took four times the others'."""
    data = json.loads((TINY / "partition_vs_sort.json").read_text())
    runs = [b for b in data["benchmarks"] if b["run_type"] == "iteration"]
    merged = []
    for k in (0, 1):
        for b in runs:
            e = dict(b, bvhlab_process=k, **PROBE)
            if slow == (k, b["repetition_index"]):
                e["host_calibration_branch_ns"] = 2 * PROBE["host_calibration_branch_ns"]
            merged.append(e)
    data["benchmarks"] = merged
    data["bvhlab_processes"] = [{"index": k, "status": s} for k, s in enumerate(statuses)]
    return _write(tmp_path / "partition_vs_sort.json", json.dumps(data))


def test_rows_are_indexed_by_their_file_and_process(tmp_path):
    p = _two_processes(tmp_path)
    df = load_file(p).frame
    assert df.index.name == "process"
    assert set(df.index) == {f"{p}#0", f"{p}#1"}
    home = df[df["builder"] == "homework"]["seconds"]
    assert home.index.name == "process" and len(home) == 6


def test_a_disturbed_repetition_and_a_replaced_process_are_left_out_but_kept_in_host(tmp_path):
    p = _two_processes(tmp_path, slow=(1, 2))
    loaded = load_file(p)
    assert len(loaded.frame) == 10
    assert (loaded.host["left_out"] == "disturbed").sum() == 2
    assert "left_out" not in loaded.frame.columns
    p = _two_processes(tmp_path, statuses=("replaced", "kept"))
    loaded = load_file(p)
    assert set(loaded.frame.index) == {f"{p}#1"}
    assert (loaded.host["left_out"] == "replaced").sum() == 6


@pytest.mark.parametrize("ratio, slow, left_out", [(1.3, None, 2), (1.0, None, 0), (None, None, 0),
                                                   (None, (1, 2), 2)])
def test_cpus_that_slowed_each_other_leave_a_repetition_out_where_the_file_records_it(
        tmp_path, ratio, slow, left_out):
    """A ratio of the CPUs together to alone above the rule's margin (1.25) disturbs its
    repetitions, one of each benchmark; a file without the counter is judged by the rest."""
    p = _two_processes(tmp_path, slow=slow)
    data = json.loads(p.read_text())
    for e in data["benchmarks"]:
        if ratio is None:
            del e["host_calibration_together_ratio"]
        elif (e["bvhlab_process"], e["repetition_index"]) == (1, 2):
            e["host_calibration_together_ratio"] = ratio
    _write(p, json.dumps(data))
    assert (load_file(p).host["left_out"] == "disturbed").sum() == left_out


def test_a_repetition_of_an_unlisted_process_is_refused(tmp_path):
    p = _two_processes(tmp_path)
    data = json.loads(p.read_text())
    data["bvhlab_processes"] = data["bvhlab_processes"][:1]
    _write(p, json.dumps(data))
    with pytest.raises(LoadError, match="names a process 'bvhlab_processes' does not list"):
        load_file(p)


def test_a_benchmark_disturbed_in_every_repetition_keeps_them_all(tmp_path):
    """They are all it has: left out, the benchmark would be missing from the file."""
    p = _two_processes(tmp_path)
    data = json.loads(p.read_text())
    for e in data["benchmarks"]:
        if "builder:sort/" in e["run_name"]:
            e["host_calibration_branch_ns"] = 2 * PROBE["host_calibration_branch_ns"]
    _write(p, json.dumps(data))
    loaded = load_file(p)
    assert len(loaded.frame) == 12
    assert int(loaded.host["disturbed"].sum()) == 6
    assert (loaded.host["left_out"] == "disturbed").sum() == 0
