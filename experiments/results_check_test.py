"""The runner's acceptance of a results file: Google Benchmark JSON, the experiment's, complete."""
from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from results_check import check_document, check_results  # noqa: E402
from spec import Experiment, ExperimentError, Profile, load_experiment  # noqa: E402

PROCESS = load_experiment(HERE / "process_times.json")
SIZES = PROCESS.profiles["quick"].args["spheres"]
REPS = PROCESS.profiles["quick"].repetitions


def entry(name: str, rep: int = 0, **changes: object) -> dict:
    return {"name": name, "run_name": name, "run_type": "iteration", "repetition_index": rep,
            "real_time": 0.4, "cpu_time": 0.3, "time_unit": "s", "max_rss_kb": 1000} | changes


def process_times(names: list[str], experiment: str = "process_times") -> dict:
    recorded = json.dumps({"spheres": [str(n) for n in SIZES]})
    return {"context": {"bvhlab_experiment": experiment, "bvhlab_args": recorded},
            "benchmarks": [entry(name, rep) for name in names for rep in range(REPS)]}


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
    ({"context": {}, "benchmarks": [entry("BM_Process/n:1", real_time="fast")]},
     "'real_time' is \"fast\", not a finite positive number"),
    ({"context": {}, "benchmarks": [entry("BM_Process/n:1", run_type="other")]}, "'run_type' must be"),
    (process_times(GOOD, experiment="threads"), "context names experiment 'threads'"),
    (process_times(GOOD[1:]), f"no runs of n:{SIZES[0]}"),
    ({**process_times(GOOD), "context": {"bvhlab_experiment": "process_times"}},
     "context lacks bvhlab_args"),
    ({**process_times(GOOD), "context": {"bvhlab_experiment": "process_times",
                                         "bvhlab_args": '{"spheres": ["1"]}'}},
     "measured with --spheres 1, but the experiment file asks for"),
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


sys.path.insert(0, str(HERE.parent))
from faults import fake_bench  # noqa: E402

BENCH = Experiment(name="alpha", kind="benchmark", binary="bench_alpha", description="test",
                   output="alpha.json", filter=".",
                   profiles={"quick": Profile(3, 0.01, fake_bench.ARGS),
                             "full": Profile(9, 0.05, fake_bench.ARGS)})


def test_a_complete_benchmark_file_is_accepted_with_the_cv_of_a_counter_that_is_always_0() -> None:
    doc = fake_bench.document("alpha", 3)
    assert any(math.isnan(e["misses"]) for e in doc["benchmarks"])
    check_document(fake_bench.text(doc), BENCH, "quick", "bench_alpha's results")


def test_a_spread_of_0_is_accepted() -> None:
    doc = fake_bench.document("alpha", 3)
    for e in doc["benchmarks"]:
        if e.get("aggregate_name") in ("stddev", "cv"):
            e["real_time"] = e["cpu_time"] = 0
    check_document(fake_bench.text(doc), BENCH, "quick", "bench_alpha's results")


@pytest.mark.parametrize("fault", sorted(fake_bench.BAD_OUTPUTS))
def test_every_bad_output_is_refused_naming_benchmark_and_field(fault: str) -> None:
    words = fake_bench.BAD_OUTPUTS[fault][1]
    with pytest.raises(ExperimentError) as error:
        check_document(fake_bench.bad_output(fault, "alpha", 3), BENCH, "quick", "bench_alpha's results")
    message = str(error.value)
    assert message.startswith("bench_alpha's results: ") and words in message
    assert "\n" not in message


def test_a_huge_integer_counter_is_finite_and_a_huge_float_is_not() -> None:
    doc = fake_bench.document("alpha", 3)
    doc["benchmarks"][0]["nodes"] = 10 ** 400
    check_document(fake_bench.text(doc), BENCH, "quick", "here")
    with pytest.raises(ExperimentError, match="'nodes' is inf"):
        check_document(fake_bench.text(doc).replace(b"1" + b"0" * 400, b"1e999"), BENCH, "quick", "here")


def test_process_times_have_no_aggregates() -> None:
    doc = process_times(GOOD)
    doc["benchmarks"].append(entry(GOOD[0], run_type="aggregate", aggregate_name="mean"))
    with pytest.raises(ExperimentError, match="unexpected aggregate 'mean'"):
        check_document(json.dumps(doc), PROCESS, "quick", "process_times")
