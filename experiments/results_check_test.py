"""The runner's acceptance of a results file: each process's output Google Benchmark JSON, the
experiment's, complete; the stored file their merge, every kept process with every repetition."""
from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from results_check import check_document, check_merged, check_results  # noqa: E402
from spec import Experiment, ExperimentError, Profile, load_experiment  # noqa: E402

PROCESS = load_experiment(HERE / "process_times.json")
SIZES = PROCESS.profiles["quick"].args["spheres"]
REPS = PROCESS.profiles["quick"].repetitions
PROCESSES = PROCESS.profiles["quick"].processes
RECORDED = json.dumps({"spheres": [str(n) for n in SIZES]})


def entry(name: str, rep: int = 0, **changes: object) -> dict:
    return {"name": name, "run_name": name, "run_type": "iteration", "repetition_index": rep,
            "real_time": 0.4, "cpu_time": 0.3, "time_unit": "s", "max_rss_kb": 1000} | changes


def process_times(names: list[str], experiment: str = "process_times") -> dict:
    """One process's output, as process_times.measure writes it."""
    return {"context": {"bvhlab_experiment": experiment, "bvhlab_args": RECORDED},
            "benchmarks": [entry(name, rep) for name in names for rep in range(REPS)]}


def merged(names: list[str], experiment: str = "process_times", processes: int = PROCESSES,
           replaced: tuple[int, ...] = ()) -> dict:
    """The stored file the runner merges from `processes` runs of process_times (`replaced` of
    them marked so), every one of which measured `names`."""
    listed = [{"index": k, "status": "replaced" if k in replaced else "kept", "cpus": [1]}
              for k in range(processes)]
    return {"context": {"bvhlab_experiment": experiment, "bvhlab_args": RECORDED,
                        "bvhlab_schema": "2"},
            "bvhlab_processes": listed,
            "benchmarks": [entry(name, rep, bvhlab_process=k) for k in range(processes)
                           for name in names for rep in range(REPS)]}


GOOD = [f"BM_Process/n:{n}" for n in SIZES]


def check(tmp_path: Path, doc: object) -> None:
    path = tmp_path / "process_times.json"
    path.write_text(doc if isinstance(doc, str) else json.dumps(doc))
    check_results(path, PROCESS, "quick")


def test_process_times_in_google_benchmark_schema_are_accepted(tmp_path: Path) -> None:
    check(tmp_path, merged(GOOD))
    check(tmp_path, merged(GOOD, processes=PROCESSES + 1, replaced=(0,)))
    check_document(json.dumps(process_times(GOOD)), PROCESS, "quick", "one process")


def without(doc: dict, pick) -> dict:
    return doc | {"benchmarks": [e for e in doc["benchmarks"] if not pick(e)]}


@pytest.mark.parametrize("doc, words", [
    ('{"context": {}, "benchmarks": [', "not a complete JSON results file"),
    ({"kind": "process_times", "runs": []}, "no 'context' object"),
    ({"context": {}, "runs": []}, "no 'benchmarks' list"),
    ({"context": {}, "benchmarks": [entry("BM_Process/n:1", time_unit="minutes")]}, "'time_unit' must be"),
    ({"context": {}, "benchmarks": [entry("BM_Process/n:1", real_time="fast")]},
     "'real_time' is \"fast\", not a finite positive number"),
    ({"context": {}, "benchmarks": [entry("BM_Process/n:1", run_type="other")]}, "'run_type' must be"),
    (merged(GOOD, experiment="threads"), "context names experiment 'threads'"),
    (merged(GOOD[1:]), f"no runs of n:{SIZES[0]}"),
    ({**merged(GOOD), "context": {"bvhlab_experiment": "process_times", "bvhlab_schema": "2"}},
     "context lacks bvhlab_args"),
    ({**merged(GOOD), "context": {"bvhlab_experiment": "process_times", "bvhlab_schema": "2",
                                  "bvhlab_args": '{"spheres": ["1"]}'}},
     "measured with --spheres 1, but the experiment file asks for"),
    (merged([*GOOD, "BM_Process/n:7"]), "runs of n:7, which the profile does not list"),
    (merged([*GOOD[1:], f"BM_Process/spheres:{SIZES[0]}"]), "is not named BM_Process/[field:value/]n:N"),
    (merged([*GOOD, "BM_Process/builder:pkd/n:1"]), "runs of builder:pkd/n:1, which the profile does not list"),
    ({**merged(GOOD), "benchmarks": merged(GOOD)["benchmarks"][1:]},
     f"process 0: BM_Process/n:{SIZES[0]} has {REPS - 1} repetitions, not {REPS}"),
    # What only a merged file can get wrong:
    (process_times(GOOD), "bvhlab_schema is None, not '2'"),
    ({**merged(GOOD), "context": merged(GOOD)["context"] | {"bvhlab_schema": "1"}},
     "bvhlab_schema is '1', not '2'"),
    (merged(GOOD, processes=PROCESSES - 1), f"{PROCESSES - 1} kept processes, not {PROCESSES}"),
    (merged(GOOD, processes=PROCESSES + 1, replaced=()), f"{PROCESSES + 1} kept processes"),
    (without(merged(GOOD), lambda e: e["bvhlab_process"] == 1), "process 1 has no repetitions"),
    (without(merged(GOOD), lambda e: e["bvhlab_process"] == 1 and e["name"] == GOOD[-1]),
     f"process 1 and process 0 differ in {GOOD[-1]}"),
    ({**merged(GOOD), "benchmarks": [*merged(GOOD)["benchmarks"],
                                     entry(GOOD[0], 0, bvhlab_process=PROCESSES)]},
     "'bvhlab_process' names no listed process"),
    ({**merged(GOOD), "benchmarks": [*merged(GOOD)["benchmarks"][1:], entry(GOOD[0], 0)]},
     f"{GOOD[0]}: 'bvhlab_process' names no listed process"),
    ({**merged(GOOD), "benchmarks": [*merged(GOOD)["benchmarks"],
                                     entry(GOOD[0], run_type="aggregate", aggregate_name="mean",
                                           bvhlab_process=0)]},
     "a merged file holds repetitions only"),
    ({**merged(GOOD), "benchmarks": [*merged(GOOD)["benchmarks"][1:],
                                     entry(GOOD[0], 0, bvhlab_process=True)]},
     f"{GOOD[0]}: 'bvhlab_process' names no listed process"),
    ({**merged(GOOD), "bvhlab_processes": [{"index": 0, "status": "lost"}]},
     "'bvhlab_processes' must list each process's index and status"),
    ({**merged(GOOD), "bvhlab_processes": [*merged(GOOD)["bvhlab_processes"],
                                           {"index": 0, "status": "kept"}]},
     "'bvhlab_processes' lists a process twice"),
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
                   profiles={"quick": Profile(2, 3, 0.01, fake_bench.ARGS),
                             "full": Profile(3, 3, 0.05, fake_bench.ARGS)})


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


def bench_merged(processes: int = 2) -> dict:
    """The stand-in's output merged as the runner merges it: its repetitions, no aggregates."""
    doc = fake_bench.document("alpha", 3)
    runs = [e for e in doc["benchmarks"] if e["run_type"] == "iteration"]
    return {"context": doc["context"] | {"bvhlab_schema": "2"},
            "bvhlab_processes": [{"index": k, "status": "kept"} for k in range(processes)],
            "benchmarks": [e | {"bvhlab_process": k} for k in range(processes) for e in runs]}


def _with_aggregates(doc: dict) -> dict:
    aggregates = [e | {"bvhlab_process": 0} for e in fake_bench.document("alpha", 3)["benchmarks"]
                  if e["run_type"] == "aggregate"]
    return doc | {"benchmarks": doc["benchmarks"] + aggregates}


@pytest.mark.parametrize("change, words", [
    (lambda d: d | {"context": d["context"] | {"bvhlab_schema": "1"}}, "bvhlab_schema is '1', not '2'"),
    (lambda d: d | {"bvhlab_processes": d["bvhlab_processes"][:1]}, "1 kept processes, not 2"),
    (lambda d: d | {"benchmarks": [e for e in d["benchmarks"] if e["bvhlab_process"] == 0]},
     "process 1 has no repetitions"),
    (lambda d: d | {"benchmarks": [e for e in d["benchmarks"] if e["bvhlab_process"] == 0 or
                                   e["name"] != fake_bench.NAMES[1]]},
     f"process 1 and process 0 differ in {fake_bench.NAMES[1]}"),
    (lambda d: d | {"benchmarks": d["benchmarks"] + [d["benchmarks"][0] | {"bvhlab_process": 5}]},
     f"{fake_bench.NAMES[0]}: 'bvhlab_process' names no listed process"),
    (_with_aggregates, f"{fake_bench.NAMES[0]}_mean: a merged file holds repetitions only"),
    (lambda d: d | {"benchmarks": d["benchmarks"][1:]},
     f"process 0: {fake_bench.NAMES[0]} has 2 repetitions, not 3"),
])
def test_a_merged_benchmark_file_is_refused_naming_its_problem(change, words: str) -> None:
    check_merged(fake_bench.text(bench_merged()), BENCH, "quick", "alpha.json")
    with pytest.raises(ExperimentError) as error:
        check_merged(fake_bench.text(change(bench_merged())), BENCH, "quick", "alpha.json")
    assert str(error.value).startswith("alpha.json: ") and words in str(error.value)


def test_a_replaced_process_stays_in_a_merged_file_beside_the_kept_ones() -> None:
    doc = bench_merged(3)
    doc["bvhlab_processes"][1]["status"] = "replaced"
    doc["benchmarks"] = [e for e in doc["benchmarks"]
                         if e["bvhlab_process"] != 1 or e["repetition_index"] == 0]  # cut short
    check_merged(fake_bench.text(doc), BENCH, "quick", "alpha.json")
