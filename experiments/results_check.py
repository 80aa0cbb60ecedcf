"""What a results file must hold before the runner puts it in place of the previous one.

Each process's output is Google Benchmark JSON, with the fields its own tools (compare.py) read,
and every benchmark of the experiment with each of the declared repetitions and, from a
benchmark binary, its mean, median, stddev and cv. Every number is checked: times finite and
positive (a stddev or cv may be 0), counters finite and not negative. The one exception is
Google Benchmark's own: the cv of a counter whose mean is 0 is NaN.
"""
from __future__ import annotations

import json
import math
import re
from collections import Counter, defaultdict
from pathlib import Path

import process_times
from spec import Experiment, ExperimentError, recorded_args

TIME_UNITS = ("ns", "us", "ms", "s")
TIMES = ("real_time", "cpu_time")
AGGREGATES = ("mean", "median", "stddev", "cv")  # what --benchmark_repetitions adds to each
SPREADS = ("stddev", "cv")  # aggregates that are 0 when the repetitions agree
PROCESS_NAME = re.compile(r"^(BM_Process(?:/[a-z_]+:[^/]+)*/n:\d+)(?:/real_time|/manual_time)?$")


def _number(value: object) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _finite(value: int | float) -> bool:
    return isinstance(value, int) or math.isfinite(value)  # an int is, however large


def _shown(value: object) -> str:
    return json.dumps(value) if not isinstance(value, float) else repr(value)


def number_problem(entry: dict, means: dict[str, dict] | None = None) -> str | None:
    """What is wrong with one Google Benchmark entry's numbers ("'real_time' is nan, not a
    finite positive number"), or None. means: each run's mean aggregate by run name, for the one
    exception (the cv of a counter whose mean is 0)."""
    aggregate = entry.get("aggregate_name") if entry.get("run_type") == "aggregate" else None
    for field in TIMES:
        value = entry.get(field)
        if field not in entry:
            return f"'{field}' is missing"
        floor_ok = aggregate in SPREADS and _number(value) and value == 0
        if not _number(value) or not _finite(value) or (value <= 0 and not floor_ok):
            return f"'{field}' is {_shown(value)}, not a finite positive number"
    for field, value in entry.items():
        if field in TIMES or not _number(value):
            continue
        if aggregate == "cv" and isinstance(value, float) and math.isnan(value) and \
                (means or {}).get(entry.get("run_name", ""), {}).get(field) == 0:
            continue  # 0/0: Google Benchmark's cv of a counter that is always 0
        if not _finite(value) or value < 0:
            return f"'{field}' is {_shown(value)}, not a finite number of at least 0"
    return None


def _check_numbers(entry: dict, name: str, where: str, means: dict[str, dict]) -> None:
    if (problem := number_problem(entry, means)) is not None:
        raise ExperimentError(f"{where}: {name}: {problem}")


def google_benchmark_entries(data: object, where: str) -> list[dict]:
    """The entries of a Google Benchmark JSON document; ExperimentError if it is not one, or if
    a number in it is not one a measurement can be."""
    if not isinstance(data, dict) or not isinstance(data.get("context"), dict):
        raise ExperimentError(f"{where}: not Google Benchmark JSON (no 'context' object)")
    entries = data.get("benchmarks")
    if not isinstance(entries, list) or not entries:
        raise ExperimentError(f"{where}: not Google Benchmark JSON (no 'benchmarks' list)")
    for entry in entries:
        name = entry.get("name") if isinstance(entry, dict) else None
        if not isinstance(name, str):
            raise ExperimentError(f"{where}: a benchmark entry has no 'name'")
        if entry.get("run_type") not in ("iteration", "aggregate"):
            raise ExperimentError(f"{where}: {name}: 'run_type' must be iteration or aggregate")
        if entry.get("time_unit") not in TIME_UNITS:
            raise ExperimentError(f"{where}: {name}: 'time_unit' must be one of {', '.join(TIME_UNITS)}")
        if entry.get("error_occurred"):
            raise ExperimentError(f"{where}: {name}: failed: {entry.get('error_message', 'no message')}")
        if not isinstance(entry.get("run_name", name), str):
            raise ExperimentError(f"{where}: {name}: 'run_name' must be a string")
    means = {e.get("run_name", ""): e for e in entries
             if e["run_type"] == "aggregate" and e.get("aggregate_name") == "mean"}
    for entry in entries:
        _check_numbers(entry, entry["name"], where, means)
    return entries


def _repetitions(runs: list[dict], want: int, where: str) -> Counter:
    per_name = Counter(b.get("run_name", b["name"]) for b in runs)
    short = sorted(name for name, count in per_name.items() if count != want)
    if short:
        raise ExperimentError(f"{where}: {short[0]} has {per_name[short[0]]} repetitions, not {want}")
    indices: dict[str, set] = defaultdict(set)
    for b in runs:
        indices[b.get("run_name", b["name"])].add(b.get("repetition_index"))
    odd = sorted(name for name, seen in indices.items() if seen != set(range(want)))
    if odd:
        raise ExperimentError(f"{where}: {odd[0]}: 'repetition_index' is not each of 0 to {want - 1}")
    return per_name


def _aggregates(entries: list[dict], runs: Counter, expected: tuple[str, ...], where: str) -> None:
    seen: dict[str, Counter] = defaultdict(Counter)
    for b in entries:
        if b["run_type"] == "aggregate":
            run = b.get("run_name", b["name"])
            if run not in runs:
                raise ExperimentError(f"{where}: {b['name']}: an aggregate of no benchmark that ran")
            seen[run][b.get("aggregate_name")] += 1
    for run in sorted(runs):
        for aggregate in expected:
            if seen[run][aggregate] != 1:
                raise ExperimentError(f"{where}: {run} has {seen[run][aggregate]} '{aggregate}' "
                                      "aggregates, not 1")
        extra = sorted(str(a) for a, n in seen[run].items() if a not in expected or n != 1)
        if extra:
            raise ExperimentError(f"{where}: {run}: unexpected aggregate '{extra[0]}'")


def _parsed(text: bytes | str, exp: Experiment, profile: str, where: str) -> tuple[dict, list[dict]]:
    """The document and its entries, if it is Google Benchmark JSON of this experiment, run with
    the profile's arguments."""
    try:
        data = json.loads(text)
    except (UnicodeDecodeError, json.JSONDecodeError, RecursionError) as e:
        detail = f"{e}" if text else "it is empty"
        raise ExperimentError(f"{where}: not a complete JSON results file ({detail})") from None
    entries = google_benchmark_entries(data, where)
    context = data["context"]
    if context.get("bvhlab_experiment") != exp.name:
        raise ExperimentError(f"{where}: context names experiment {context.get('bvhlab_experiment')!r}")
    try:
        recorded_args(context, exp.profiles[profile].args)
    except ExperimentError as e:
        raise ExperimentError(f"{where}: {e}") from None
    return data, entries


def check_document(text: bytes | str, exp: Experiment, profile: str, where: str) -> None:
    """Raises ExperimentError, naming `where`, unless `text` is a complete results file of this
    experiment and profile."""
    data, entries = _parsed(text, exp, profile, where)
    runs = [b for b in entries if b["run_type"] == "iteration"]
    if not runs:
        raise ExperimentError(f"{where}: no benchmark ran (is the filter '{exp.filter}' right?)")
    per_name = _repetitions(runs, exp.profiles[profile].repetitions, where)
    _aggregates(entries, per_name, AGGREGATES if exp.kind == "benchmark" else (), where)
    _process_names(set(per_name), exp, profile, where)


def _process_names(names: set[str], exp: Experiment, profile: str, where: str) -> None:
    """Whole-process times: one BM_Process benchmark for each configuration and N the profile
    lists, as process_times.benchmark_names names them."""
    if exp.kind != "process":
        return
    want = process_times.benchmark_names(exp.profiles[profile].args)
    matched = {name: PROCESS_NAME.match(name) for name in names}
    odd = sorted(name for name, match in matched.items() if not match)
    if odd:
        raise ExperimentError(f"{where}: {odd[0]} is not named BM_Process/[field:value/]n:N")
    measured = {match.group(1) for match in matched.values() if match}
    missing = [name for name in want if name not in measured]
    if missing:
        raise ExperimentError(f"{where}: no runs of {_short(missing[0])}")
    extra = sorted(measured - set(want))
    if extra:
        raise ExperimentError(f"{where}: runs of {_short(extra[0])}, which the profile does not list")


def _short(name: str) -> str:
    return name.removeprefix(process_times.FAMILY + "/")


def check_results(path: Path, exp: Experiment, profile: str) -> None:
    """Raises ExperimentError unless `path` is a complete results file of this experiment (the
    runner's merge of its processes)."""
    try:
        text = path.read_bytes()
    except OSError as e:
        raise ExperimentError(f"{path}: cannot read it: {e.strerror or e}") from None
    check_merged(text, exp, profile, str(path))


def check_merged(text: bytes | str, exp: Experiment, profile: str, where: str) -> None:
    """Raises ExperimentError, naming `where`, unless `text` is a complete merged results file of
    this experiment and profile: schema 2, its processes listed, each kept one with every
    benchmark's declared repetitions, the same benchmarks in each, and every number sound."""
    data, entries = _parsed(text, exp, profile, where)
    schema = data["context"].get("bvhlab_schema")
    if schema != "2":
        raise ExperimentError(f"{where}: bvhlab_schema is {schema!r}, not '2'")
    processes = data.get("bvhlab_processes")
    if not isinstance(processes, list) or not all(
            isinstance(p, dict) and type(p.get("index")) is int and
            p.get("status") in ("kept", "replaced") for p in processes):
        raise ExperimentError(f"{where}: 'bvhlab_processes' must list each process's index and status")
    status = {p["index"]: p["status"] for p in processes}
    if len(status) != len(processes):
        raise ExperimentError(f"{where}: 'bvhlab_processes' lists a process twice")
    kept = sorted(i for i, s in status.items() if s == "kept")
    want = exp.profiles[profile].processes
    if len(kept) != want:
        raise ExperimentError(f"{where}: {len(kept)} kept processes, not {want}")
    by_process: dict[int, list[dict]] = defaultdict(list)
    for e in entries:
        if e["run_type"] != "iteration":
            raise ExperimentError(f"{where}: {e['name']}: a merged file holds repetitions only")
        index = e.get("bvhlab_process")
        if type(index) is not int or index not in status:  # true is no index, though it == 1
            raise ExperimentError(f"{where}: {e['name']}: 'bvhlab_process' names no listed process")
        by_process[index].append(e)
    names = None
    for index in kept:
        runs = by_process.get(index, [])
        if not runs:
            raise ExperimentError(f"{where}: process {index} has no repetitions")
        counted = _repetitions(runs, exp.profiles[profile].repetitions, f"{where}: process {index}")
        if names is None:
            names = set(counted)
        elif set(counted) != names:
            odd = sorted(set(counted) ^ names)[0]
            raise ExperimentError(f"{where}: process {index} and process {kept[0]} differ in {odd}")
    _process_names(names or set(), exp, profile, where)
