"""Process-level replication: the order processes run in, the CPUs each is pinned to, which ones
the host disturbed so much that they run again, and the merged results file."""
from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent))
import host_rule  # noqa: E402
from faults import fake_bench  # noqa: E402
from processes import (KEPT, REPLACED, ExperimentRuns, Job, Process, cpus_for,  # noqa: E402
                       interleaved, next_index, parse_process)
from results_check import check_merged  # noqa: E402
from spec import Experiment, ExperimentError, Profile  # noqa: E402

REPS = 3


def experiment(name: str, processes: int = 2, args: dict | None = None) -> Experiment:
    args = fake_bench.ARGS if args is None else args
    return Experiment(name=name, kind="benchmark", binary=f"bench_{name}", description="test",
                      output=f"{name}.json", filter=".",
                      profiles={"quick": Profile(processes, REPS, 0.01, args),
                                "full": Profile(max(processes, 4), REPS, 0.05, args)})


def test_processes_run_round_robin_each_experiment_its_own_count() -> None:
    exps = [(experiment("a", 3), Path("a.json")), (experiment("b", 2), Path("b.json")),
            (experiment("c", 4), Path("c.json"))]
    jobs = interleaved(exps, "quick")
    assert [j.label for j in jobs] == ["a #1", "b #1", "c #1", "a #2", "b #2", "c #2",
                                       "a #3", "c #3", "c #4"]
    assert [(j.exp.name, j.index) for j in jobs][:3] == [("a", 0), ("b", 0), ("c", 0)]
    assert all(j.path == Path(f"{j.exp.name}.json") for j in jobs)
    assert [j.label for j in interleaved(exps[1:2], "quick")] == ["b #1", "b #2"]
    assert next_index(jobs, exps[0][0]) == 3 and next_index(jobs, exps[2][0]) == 4
    jobs.append(Job(exps[0][0], Path("a.json"), 3))
    assert next_index(jobs, exps[0][0]) == 4


@pytest.mark.parametrize("threads, available, cpus", [
    (None, [0, 1], [1]),  # one thread: the last CPU, away from the first one's interrupts
    (None, [3, 0, 2, 1], [3]),
    ([1], [0, 1, 2, 3], [3]),
    ([1, 2], [0, 1], [0, 1]),
    (["1", "2"], [0, 1, 2, 3], [2, 3]),
    ([4], [0, 1], [0, 1]),  # never more than there are
    ([2], [5], [5]),
])
def test_a_process_gets_as_many_cpus_as_its_most_threads_the_last_ones(
        threads: list | None, available: list[int], cpus: list[int]) -> None:
    args = dict(fake_bench.ARGS) | ({"threads": threads} if threads is not None else {})
    assert cpus_for(experiment("t", args=args), "quick", available) == cpus


def rep(name: str, r: int, calibration: float = 50.0, switches: int = 0) -> dict:
    """An iteration entry with the host probe's counters."""
    probe = dict.fromkeys(host_rule.PROBE_COUNTERS, 0.0)
    probe.update({host_rule.WALL: 0.02, host_rule.CALIBRATION: calibration,
                  host_rule.SWITCHES: switches, "host_started_s": 0.1 + r})
    return {"name": name, "run_name": name, "run_type": "iteration", "repetition_index": r,
            "iterations": 10, "real_time": 1.0, "cpu_time": 1.0, "time_unit": "ms", **probe}


def process(index: int, disturbed: int = 0, calibration: float = 50.0,
            probed: bool = True, calibrations: list[float] | None = None) -> Process:
    """REPS repetitions of each stand-in benchmark, the first `disturbed` of them by another
    process on the CPU; `calibrations`, one a repetition, instead of the one `calibration`."""
    entries = []
    for name in fake_bench.NAMES:
        for r in range(REPS):
            c = calibrations[len(entries)] if calibrations else calibration
            e = rep(name, r, c, 500 if len(entries) < disturbed else 0)
            entries.append({k: v for k, v in e.items() if probed or not k.startswith("host_")})
    context = fake_bench.document("alpha", REPS)["context"] | {"load_avg": [0.5]}
    return Process(index, [1], "2024-01-01T00:00:00+00:00", 1.0, context,
                   [e | {"bvhlab_process": index} for e in entries])


def runs(processes: int = 2) -> ExperimentRuns:
    return ExperimentRuns(experiment("alpha", processes), Path("alpha.json"), "quick")


TOTAL = len(fake_bench.NAMES) * REPS  # 6 repetitions a process


def test_a_process_mostly_disturbed_is_replaced_and_one_barely_disturbed_is_kept() -> None:
    limit = int(host_rule.REPLACE_SHARE * TOTAL)  # 3 of 6: not more than the share
    got = runs(3)
    assert got.add(process(0, disturbed=limit)) is False
    assert got.processes[0].status == KEPT and got.processes[0].disturbed == limit
    assert got.add(process(1, disturbed=limit + 1)) is True
    assert got.processes[1].status == REPLACED and got.processes[1].disturbed == limit + 1
    assert got.add(process(2, disturbed=TOTAL)) is True
    assert got.replaced == 2 and [p.index for p in got.kept()] == [0]
    assert not got.complete()


def test_a_slow_host_is_judged_against_the_best_of_every_process_so_far() -> None:
    got = runs()
    assert got.add(process(0, calibration=50.0)) is False
    # Twice as slow as the first process throughout: each repetition, measured alone, is not.
    assert host_rule.disturbed(process(1, calibration=100.0).entries) == [False] * TOTAL
    assert got.add(process(1, calibration=100.0)) is True
    assert got.processes[1].disturbed == TOTAL


def test_a_process_slow_throughout_is_judged_again_against_the_best_of_all() -> None:
    got = runs(3)
    assert got.add(process(0, calibration=100.0)) is False  # its own best: nothing disturbed
    assert got.add(process(1, calibration=50.0)) is False
    assert got.add(process(2, calibration=50.0)) is False
    assert got.complete() and got.processes[0].disturbed == 0
    assert got.rejudge() == 1
    assert got.processes[0].status == REPLACED and got.processes[0].disturbed == TOTAL
    assert not got.complete()
    assert got.add(process(3, calibration=50.0)) is False
    assert got.complete() and got.rejudge() == 0


def test_judging_again_spends_the_same_budget() -> None:
    got = runs(2)
    assert got.add(process(0, calibration=100.0)) is False
    assert got.add(process(1, disturbed=TOTAL)) is True  # slow against process 0: one spent
    assert got.add(process(2, calibration=50.0)) is False
    assert got.rejudge() == 0  # process 0 is slow against 50, but the budget of 1 is spent
    assert got.processes[0].status == KEPT and got.processes[0].disturbed == TOTAL


def test_judging_again_gives_the_budget_left_to_the_most_disturbed_first() -> None:
    got = runs(3)  # a budget of two
    assert got.add(process(0, disturbed=TOTAL)) is True  # one spent on another process's CPU
    partly = [80.0] * 4 + [60.0] * (TOTAL - 4)  # against its own best, none above 1.5x
    assert got.add(process(1, calibrations=partly)) is False
    assert got.add(process(2, calibration=85.0)) is False  # under 1.5x the best so far
    assert got.add(process(3, calibration=50.0)) is False
    # Against 50: process 1 is slow in 4 of 6, process 2 throughout; one run left for them,
    # and it goes to process 2, though process 1 comes first.
    assert got.rejudge() == 1
    assert [(p.index, p.status, p.disturbed) for p in got.processes[1:]] == \
        [(1, KEPT, 4), (2, REPLACED, TOTAL), (3, KEPT, 0)]


def test_the_replace_budget_keeps_a_disturbed_process_once_spent() -> None:
    got = runs(2)
    budget = host_rule.replace_budget(2)
    for index in range(budget):
        assert got.add(process(index, disturbed=TOTAL)) is True
    assert got.add(process(budget, disturbed=TOTAL)) is False
    assert got.processes[-1].status == KEPT and got.processes[-1].disturbed == TOTAL
    assert got.replaced == budget


@pytest.mark.parametrize("spoil", ["none", "one_counter"])
def test_a_process_without_the_probes_counters_is_never_replaced(spoil: str) -> None:
    got = runs()
    if spoil == "none":
        unprobed = process(0, disturbed=TOTAL, probed=False)
    else:
        unprobed = process(0, disturbed=TOTAL)
        del unprobed.entries[-1][host_rule.STEAL]
    assert got.add(unprobed) is False
    assert unprobed.status == KEPT and unprobed.disturbed == 0 and got.replaced == 0


def test_the_merge_passes_the_stored_files_check_and_lists_the_replaced_process() -> None:
    got = runs(2)
    assert got.add(process(0)) is False
    assert got.add(process(1, disturbed=TOTAL)) is True
    assert got.add(process(2)) is False
    assert got.complete()
    text = got.merged()
    check_merged(text, got.exp, "quick", "merged")
    data = json.loads(text)
    assert data["context"]["bvhlab_schema"] == "2"
    listed = data["bvhlab_processes"]
    assert [(p["index"], p["status"], p["disturbed"]) for p in listed] == \
        [(0, KEPT, 0), (1, REPLACED, TOTAL), (2, KEPT, 0)]
    assert all(p["cpus"] == [1] and p["load_avg"] == [0.5] for p in listed)
    assert [e["bvhlab_process"] for e in data["benchmarks"]] == \
        [k for k in range(3) for _ in range(TOTAL)]


def test_a_merge_short_of_a_kept_process_is_refused() -> None:
    got = runs(2)
    got.add(process(0))
    got.add(process(1, disturbed=TOTAL))
    with pytest.raises(ExperimentError, match="1 kept processes, not 2"):
        got.merged()


def test_one_processs_output_is_checked_and_its_repetitions_named_by_it() -> None:
    exp = experiment("alpha")
    doc = fake_bench.document("alpha", REPS)
    got = parse_process(fake_bench.text(doc), exp, "quick", "bench_alpha's results", 4, [1],
                        "2024-01-01T00:00:00+00:00", 2.5)
    assert len(got.entries) == TOTAL and all(e["run_type"] == "iteration" for e in got.entries)
    assert {e["bvhlab_process"] for e in got.entries} == {4}
    assert got.record()["repetitions"] == TOTAL and got.record()["seconds"] == 2.5
    with pytest.raises(ExperimentError, match="^bench_alpha's results: .* has 2 repetitions, not 3$"):
        parse_process(fake_bench.bad_output("missing_repetition", "alpha", REPS), exp, "quick",
                      "bench_alpha's results", 0, [1], "", 0.0)
