"""load.validate: times finite and positive, counters finite and not negative, else one line
naming the file and the benchmark; and load_file refuses a file holding such a number."""
from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from analysis.conftest import TINY
from analysis.load.benchmark_file import load_file
from analysis.load.errors import LoadError
from analysis.load.validate import check_run

PATH = Path("results/vm/x.json")
NAME = "BM_Trace/n:10"


def _run(**change: object) -> dict:
    run = {"run_name": NAME, "run_type": "iteration", "iterations": 3, "repetitions": 3,
           "repetition_index": 0, "real_time": 1.5, "cpu_time": 1.25, "time_unit": "ms",
           "rays": 262144.0, "box_tests_per_ray": 0.0}
    run.update(change)
    return run


def _message(run: dict) -> str:
    with pytest.raises(LoadError) as e:
        check_run(PATH, NAME, run)
    message = str(e.value)
    assert "\n" not in message and message.startswith(f"{PATH}: benchmark {NAME}: ")
    return message


def test_a_good_run_passes_zero_counters_too():
    check_run(PATH, NAME, _run())
    check_run(PATH, NAME, _run(label="a label", extra=True))


@pytest.mark.parametrize("value, shown", [
    (math.nan, "nan"), (math.inf, "inf"), (-math.inf, "-inf"), (-1.0, "-1.0"), (0, "0"),
    (0.0, "0.0"), (None, "null"), ("1.5", '"1.5"'), (True, "true")])
@pytest.mark.parametrize("key", ["real_time", "cpu_time"])
def test_a_time_must_be_finite_and_positive(key, value, shown):
    assert _message(_run(**{key: value})).endswith(
        f"'{key}' is {shown}, not a finite positive number")


@pytest.mark.parametrize("key", ["real_time", "cpu_time"])
def test_a_missing_time(key):
    run = _run()
    del run[key]
    assert _message(run).endswith(f"'{key}' is missing")


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf, -0.5, -3])
def test_a_counter_must_be_finite_and_not_negative(value):
    assert _message(_run(rays=value)).endswith(
        f"'rays' is {value}, not a finite number of at least 0")


def _corrupt(tmp_path: Path, change) -> tuple[Path, str]:
    data = json.loads((TINY / "partition_vs_sort.json").read_text())
    runs = [b for b in data["benchmarks"] if b["run_type"] == "iteration"]
    change(runs)
    path = tmp_path / "partition_vs_sort.json"
    path.write_text(json.dumps(data))  # NaN and Infinity, as Google Benchmark writes them
    return path, runs[0]["run_name"]


def test_load_file_refuses_a_nan_time(tmp_path):
    path, name = _corrupt(tmp_path, lambda runs: runs[0].update(real_time=math.nan))
    with pytest.raises(LoadError, match=f"^{path}: benchmark {name}: 'real_time' is nan"):
        load_file(path)


def test_load_file_refuses_a_file_of_nans(tmp_path):
    def every(runs):
        for run in runs:
            run["cpu_time"] = math.nan
    path, name = _corrupt(tmp_path, every)
    with pytest.raises(LoadError, match=f"^{path}: benchmark {name}: 'cpu_time' is nan"):
        load_file(path)


def test_an_aggregate_is_not_checked(tmp_path):
    data = json.loads((TINY / "partition_vs_sort.json").read_text())
    for b in data["benchmarks"]:
        if b["run_type"] != "iteration":
            b["real_time"] = math.nan  # a coefficient of variation of one repetition, say
    path = tmp_path / "partition_vs_sort.json"
    path.write_text(json.dumps(data))
    assert len(load_file(path).frame) == 6
