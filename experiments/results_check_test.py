"""The runner's acceptance of a results file: Google Benchmark JSON, the experiment's, complete."""
from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from results_check import check_results  # noqa: E402
from spec import ExperimentError, load_experiment  # noqa: E402

PROCESS = load_experiment(HERE / "process_times.json")
SIZES = PROCESS.profiles["quick"].args["spheres"]
REPS = PROCESS.profiles["quick"].repetitions


def entry(name: str, **changes: object) -> dict:
    return {"name": name, "run_name": name, "run_type": "iteration", "real_time": 0.4,
            "cpu_time": 0.3, "time_unit": "s"} | changes


def process_times(names: list[str], experiment: str = "process_times") -> dict:
    return {"context": {"bvhlab_experiment": experiment},
            "benchmarks": [entry(name) for name in names for _ in range(REPS)]}


GOOD = [f"BM_Process/n:{n}" for n in SIZES]


def check(tmp_path: Path, doc: object) -> None:
    path = tmp_path / "process_times.json"
    path.write_text(doc if isinstance(doc, str) else json.dumps(doc))
    check_results(path, PROCESS, "quick")


def test_process_times_in_google_benchmark_schema_are_accepted(tmp_path: Path) -> None:
    check(tmp_path, process_times(GOOD))


@pytest.mark.parametrize("doc, words", [
    ('{"context": {}, "benchmarks": [', "not a complete JSON results file"),
    ({"kind": "process_times", "runs": []}, "no 'context' object"),
    ({"context": {}, "runs": []}, "no 'benchmarks' list"),
    ({"context": {}, "benchmarks": [entry("BM_Process/n:1", time_unit="minutes")]}, "'time_unit' must be"),
    ({"context": {}, "benchmarks": [entry("BM_Process/n:1", real_time="fast")]}, "'real_time' must be a number"),
    ({"context": {}, "benchmarks": [entry("BM_Process/n:1", run_type="other")]}, "'run_type' must be"),
    (process_times(GOOD, experiment="threads"), "context names experiment 'threads'"),
    (process_times(GOOD[1:]), f"no runs of n:{SIZES[0]}"),
    (process_times([*GOOD, "BM_Process/n:7"]), "runs of n:7, which the profile does not list"),
    (process_times([*GOOD[1:], f"BM_Process/spheres:{SIZES[0]}"]), "is not named BM_Process/n:N"),
    ({**process_times(GOOD), "benchmarks": process_times(GOOD)["benchmarks"][1:]},
     f"BM_Process/n:{SIZES[0]} has {REPS - 1} repetitions, not {REPS}"),
])
def test_a_file_the_runner_would_not_accept_is_named_with_its_problem(tmp_path: Path, doc: object,
                                                                      words: str) -> None:
    with pytest.raises(ExperimentError) as error:
        check(tmp_path, doc)
    assert words in str(error.value) and "process_times.json" in str(error.value)
