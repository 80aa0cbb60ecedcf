"""analysis.load: tidy rows from Google Benchmark JSON; one-line LoadErrors naming the file."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from analysis import load
from analysis.conftest import QUICK, RESULTS, TINY
from analysis.load import LoadError


def test_parse_name_drops_manual_time_and_makes_numbers():
    family, fields = load.parse_name("BM_Build/builder:homework/cutoff:8/mode:cold/n:100000/manual_time")
    assert family == "BM_Build"
    assert fields == {"builder": "homework", "cutoff": 8, "mode": "cold", "n": 100000}
    assert load.parse_name("BM_SlabBatch/slab:williams/hit_rate:50") == \
        ("BM_SlabBatch", {"slab": "williams", "hit_rate": 50})


def test_one_row_per_repetition_in_seconds_with_context():
    loaded = load.load_file(TINY / "partition_vs_sort.json")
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
    df = load.load_file(TINY / "homework_table.json").frame
    build = df[(df["family"] == "BM_Build") & (df["n"] == 1)].sort_values("repetition")
    assert list(build["seconds"]) == pytest.approx([3e-6, 1e-6, 2e-6])
    trace = df[(df["family"] == "BM_Trace") & (df["n"] == 10)].sort_values("repetition")
    assert list(trace["seconds"]) == pytest.approx([1.5, 1.0, 2.0])
    assert set(trace["rays"]) == {262144.0}


def test_quick_fixture_loads_every_experiment():
    res = load.load_host(RESULTS, "vm", "quick")
    assert set(res.files) == {"homework_table", "insertion_cutoff", "partition_vs_sort",
                              "power_of_two", "split_axis", "slab_test", "traversal",
                              "embree", "modern_trees", "threads", "scene_families"}
    assert res.context["bvhlab_experiment"] == "homework_table"


def test_all_hosts_are_found():
    hosts = load.load_all_hosts(RESULTS, "quick")
    assert sorted(hosts) == ["lab", "vm"]
    assert load.load_all_hosts(RESULTS, "full") == {}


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
        load.load_file(p)
    assert "not valid JSON" in _one_line(e.value, p)


def test_json_from_another_tool(tmp_path):
    p = _write(tmp_path / "x.json", json.dumps({"context": {"host_name": "h"}, "benchmarks": []}))
    with pytest.raises(LoadError) as e:
        load.load_file(p)
    assert "another tool" in _one_line(e.value, p)
    p = _write(tmp_path / "y.json", json.dumps([1, 2, 3]))
    with pytest.raises(LoadError) as e:
        load.load_file(p)
    _one_line(e.value, p)


def test_schema_and_profile_are_checked(tmp_path):
    data = json.loads((TINY / "partition_vs_sort.json").read_text())
    data["context"]["bvhlab_schema"] = "2"
    p = _write(tmp_path / "partition_vs_sort.json", json.dumps(data))
    with pytest.raises(LoadError, match="bvhlab_schema"):
        load.load_file(p)
    with pytest.raises(LoadError, match="profile"):
        load.load_file(TINY / "partition_vs_sort.json", profile="full")


def test_missing_benchmark_is_named(tmp_path):
    data = json.loads((QUICK / "homework_table.json").read_text())
    gone = "BM_Trace/builder:homework/traversal:recursive/slab:williams/n:1000"
    data["benchmarks"] = [b for b in data["benchmarks"] if b["run_name"] != gone]
    p = _write(tmp_path / "homework_table.json", json.dumps(data))
    with pytest.raises(LoadError) as e:
        load.load_file(p)
    assert gone in _one_line(e.value, p)


def test_missing_grid_point_is_named(tmp_path):
    data = json.loads((QUICK / "partition_vs_sort.json").read_text())
    gone = "BM_Build/builder:nth_element/cutoff:8/mode:warm/n:10000/manual_time"
    data["benchmarks"] = [b for b in data["benchmarks"] if b["run_name"] != gone]
    p = _write(tmp_path / "partition_vs_sort.json", json.dumps(data))
    with pytest.raises(LoadError) as e:
        load.load_file(p)
    assert "BM_Build/builder:nth_element/cutoff:8/mode:warm/n:10000 missing" in _one_line(e.value, p)


@pytest.mark.parametrize("experiment, shorter, other", [
    ("partition_vs_sort", "builder:presort", "builder:nth_element"),
    ("homework_table", "mode:cold4k", "mode:warm"),
    ("embree", "builder:sah_sweep", "builder:sah_binned"),
])
def test_configurations_measured_only_up_to_some_n(tmp_path, experiment, shorter, other):
    """The full profile leaves some configurations out at the largest N (their files say so):
    those may be absent there, any other configuration may not."""
    data = json.loads((QUICK / f"{experiment}.json").read_text())
    largest = max(int(b["run_name"].split("/n:")[1].split("/")[0]) for b in data["benchmarks"])
    at_largest = f"n:{largest}"

    def without(word: str) -> str:
        kept = [b for b in data["benchmarks"]
                if not (word in b["run_name"] and at_largest in b["run_name"])]
        return json.dumps({**data, "benchmarks": kept})

    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    load.load_file(_write(tmp_path / "a" / f"{experiment}.json", without(shorter)))
    with pytest.raises(LoadError):
        load.load_file(_write(tmp_path / "b" / f"{experiment}.json", without(other)))


def test_missing_repetition_is_named(tmp_path):
    data = json.loads((TINY / "partition_vs_sort.json").read_text())
    data["benchmarks"] = data["benchmarks"][1:]
    p = _write(tmp_path / "partition_vs_sort.json", json.dumps(data))
    with pytest.raises(LoadError, match="2 of 3 repetitions"):
        load.load_file(p)


def test_missing_or_empty_folder(tmp_path):
    with pytest.raises(LoadError, match="no such results folder"):
        load.load_host(tmp_path, "nohost", "quick")
    (tmp_path / "h" / "quick").mkdir(parents=True)
    with pytest.raises(LoadError, match="no results files"):
        load.load_host(tmp_path, "h", "quick")


def test_file_named_for_another_experiment(tmp_path):
    p = _write(tmp_path / "traversal.json", (TINY / "partition_vs_sort.json").read_text())
    with pytest.raises(LoadError, match="holds experiment 'partition_vs_sort'"):
        load.load_file(p, experiment="traversal")
