"""load.process_times: the whole-process times in Google Benchmark's schema."""
from __future__ import annotations

import json
import statistics

import pytest

from analysis.conftest import EXPERIMENTS, QUICK
from analysis.load.errors import LoadError
from analysis.load.process_times import load_process_times

FILE = QUICK / "process_times.json"


def test_rows_per_repetition_with_the_counters():
    df = load_process_times(FILE, "quick", EXPERIMENTS).frame
    raw = json.loads(FILE.read_text())["benchmarks"]
    assert len(df) == len(raw) and sorted(set(df["n"])) == [1, 10, 100, 1000]
    at = [b for b in raw if b["run_name"] == "BM_Process/n:1000"]
    rows = df[df["n"] == 1000]
    assert statistics.median(rows["wall_seconds"]) == pytest.approx(
        statistics.median(b["real_time"] for b in at))
    assert list(rows["cpu_seconds"]) == pytest.approx(list(rows["user_seconds"] + rows["sys_seconds"]))
    assert rows["max_rss_kb"].notna().all() and rows["build_seconds"].notna().all()


def test_absent_is_none_and_the_old_schema_is_one_line(tmp_path):
    assert load_process_times(tmp_path / "process_times.json") is None
    old = tmp_path / "process_times.json"
    old.write_text(json.dumps({"bvhlab_schema": "1", "kind": "process_times", "context": {}, "runs": []}))
    with pytest.raises(LoadError, match="not Google Benchmark JSON"):
        load_process_times(old)


def test_a_missing_counter_is_named(tmp_path):
    data = json.loads(FILE.read_text())
    del data["benchmarks"][0]["max_rss_kb"]
    path = tmp_path / "process_times.json"
    path.write_text(json.dumps(data))
    with pytest.raises(LoadError, match="lacks counter max_rss_kb"):
        load_process_times(path)
