"""What a results file must hold before the runner puts it in place of the previous one.

Every results file is Google Benchmark JSON, with the fields its own tools (compare.py) read,
and every benchmark of the experiment with each of the declared repetitions.
"""
from __future__ import annotations

import json
import re
from collections import Counter
from pathlib import Path

from spec import Experiment, ExperimentError

TIME_UNITS = ("ns", "us", "ms", "s")
PROCESS_NAME = re.compile(r"^BM_Process/n:(\d+)(/real_time|/manual_time)?$")


def google_benchmark_entries(data: object, where: str) -> list[dict]:
    """The entries of a Google Benchmark JSON document; ExperimentError if it is not one."""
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
        for field in ("real_time", "cpu_time"):
            if not isinstance(entry.get(field), (int, float)) or isinstance(entry.get(field), bool):
                raise ExperimentError(f"{where}: {name}: '{field}' must be a number")
    return entries


def _repetitions(runs: list[dict], want: int, where: str) -> Counter:
    per_name = Counter(b.get("run_name", b["name"]) for b in runs)
    short = sorted(name for name, count in per_name.items() if count != want)
    if short:
        raise ExperimentError(f"{where}: {short[0]} has {per_name[short[0]]} repetitions, not {want}")
    return per_name


def check_results(path: Path, exp: Experiment, profile: str) -> None:
    """Raises ExperimentError unless `path` is a complete results file of this experiment."""
    try:
        data = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise ExperimentError(f"{path}: not a complete JSON results file ({e})") from None
    entries = google_benchmark_entries(data, str(path))
    context = data["context"]
    if context.get("bvhlab_experiment") != exp.name:
        raise ExperimentError(f"{path}: context names experiment {context.get('bvhlab_experiment')!r}")
    runs = [b for b in entries if b["run_type"] == "iteration"]
    if not runs:
        raise ExperimentError(f"{path}: no benchmark ran (is the filter '{exp.filter}' right?)")
    per_name = _repetitions(runs, exp.profiles[profile].repetitions, str(path))
    if exp.kind == "process":
        sizes = {int(n) for n in exp.profiles[profile].args["spheres"]}
        named = {name: PROCESS_NAME.match(name) for name in per_name}
        odd = sorted(name for name, match in named.items() if not match)
        if odd:
            raise ExperimentError(f"{path}: {odd[0]} is not named BM_Process/n:N")
        measured = {int(match.group(1)) for match in named.values() if match}
        if sizes - measured:
            raise ExperimentError(f"{path}: no runs of n:{min(sizes - measured)}")
        if measured - sizes:
            raise ExperimentError(f"{path}: runs of n:{min(measured - sizes)}, which the profile does not list")
