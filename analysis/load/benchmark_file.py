"""A results file -> a tidy DataFrame: one row per repetition, the benchmark name parsed into
columns, times in seconds, counters as columns, the context and the recorded registries
attached. A file merges several processes of its binary (experiments/processes.py): the frame
is indexed by `process` ("<file>#<k>"), so every column taken from it keeps which process each
repetition came from, and the statistics use that (analysis/stats). Only the kept processes'
undisturbed repetitions are rows (experiments/host_rule.py); `host` has every repetition with
its probe counters and whether it was left out. Any problem with a file raises LoadError with a
one-line message naming the file (and the benchmark)."""
from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from analysis.load import experiment_spec, registries
from analysis.load.errors import LoadError, ReadError
from analysis.load.grid import check_grid
from analysis.load.names import parse_name, strip_timing
from analysis.load.needs import check_needs
from analysis.load.runner_module import runner_module
from analysis.load.validate import check_run

SCHEMA = "2"
UNIT_SECONDS = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
# Keys of a Google Benchmark run that are not counters.
RUN_KEYS = {
    "name", "family_index", "per_family_instance_index", "run_name", "run_type", "repetitions",
    "repetition_index", "threads", "iterations", "real_time", "cpu_time", "time_unit",
    "aggregate_name", "aggregate_unit", "error_occurred", "error_message", "label",
    "bvhlab_process",
}
# Context keys copied onto every row.
ROW_CONTEXT = ("git_commit", "date", "compiler", "build_type", "cpu_model")


@dataclass
class Loaded:
    """One results file: its rows, its context, the registries it recorded, where it came from,
    its processes and every repetition's host probe (`host`: also the rows left out)."""
    experiment: str
    path: Path
    frame: pd.DataFrame
    context: dict
    registries: registries.Registries | None
    processes: list[dict]
    host: pd.DataFrame


def read_json(path: Path) -> object:
    try:
        text = path.read_text()
    except FileNotFoundError:
        raise LoadError(f"{path}: no such results file") from None
    except OSError as e:
        raise ReadError(f"{path}: cannot be read ({e.strerror or e})") from None
    except UnicodeDecodeError:
        raise LoadError(f"{path}: not valid JSON (not UTF-8 text)") from None
    try:
        return json.loads(text)
    except json.JSONDecodeError as e:
        raise LoadError(f"{path}: not valid JSON, truncated? ({e.msg} at line {e.lineno})") from None


def checked_context(path: Path, data: object, experiment: str | None, profile: str | None) -> dict:
    if not isinstance(data, dict) or not isinstance(data.get("context"), dict) \
            or not isinstance(data.get("benchmarks"), list):
        raise LoadError(f"{path}: not Google Benchmark JSON (no context and benchmarks)")
    context = data["context"]
    if "bvhlab_schema" not in context or "bvhlab_experiment" not in context:
        raise LoadError(f"{path}: JSON from another tool (no bvhlab context)")
    if context["bvhlab_schema"] != SCHEMA:
        raise LoadError(f"{path}: bvhlab_schema is {context['bvhlab_schema']!r}, expected {SCHEMA!r}")
    if experiment is not None and context["bvhlab_experiment"] != experiment:
        raise LoadError(f"{path}: holds experiment {context['bvhlab_experiment']!r}, not {experiment!r}")
    if profile is not None and context.get("bvhlab_profile") != profile:
        raise LoadError(f"{path}: profile is {context.get('bvhlab_profile')!r}, expected {profile!r}")
    return context


def _row(b: dict, name: str) -> dict:
    family, fields = parse_name(name)
    row = {"family": family, "name": strip_timing(name), **fields,
           "process_index": int(b["bvhlab_process"]),
           "repetition": int(b["repetition_index"]), "repetitions": int(b["repetitions"]),
           "iterations": int(b["iterations"])}
    scale = UNIT_SECONDS[b["time_unit"]]
    row["seconds"] = float(b["real_time"]) * scale
    row["cpu_seconds"] = float(b["cpu_time"]) * scale
    for key, value in b.items():
        if key not in RUN_KEYS and key not in row and isinstance(value, (int, float)):
            row[key] = float(value)
    return row


def rows_of(path: Path, benchmarks: list) -> list[dict]:
    rows = []
    for b in benchmarks:
        if not isinstance(b, dict) or b.get("run_type") != "iteration":
            continue
        name = str(b.get("run_name", b.get("name", "?")))
        if b.get("error_occurred"):
            raise LoadError(f"{path}: benchmark {name} failed: {b.get('error_message', '')}")
        check_run(path, name, b)
        try:
            rows.append(_row(b, name))
        except (KeyError, ValueError, TypeError) as e:
            raise LoadError(f"{path}: benchmark {name} is malformed ({e})") from None
    if not rows:
        raise LoadError(f"{path}: no benchmark repetitions in the file")
    return rows


def check_repetitions(path: Path, df: pd.DataFrame) -> None:
    for (name, process), group in df.groupby(["name", "process_index"], sort=False):
        want = int(group["repetitions"].iloc[0])
        if group["repetition"].nunique() != want or len(group) != want:
            raise LoadError(f"{path}: benchmark {name} has {len(group)} of {want} repetitions "
                            f"in process {process}")


def processes_of(path: Path, data: dict) -> list[dict]:
    processes = data.get("bvhlab_processes")
    if not isinstance(processes, list) or not processes or not all(
            isinstance(p, dict) and isinstance(p.get("index"), int) and
            p.get("status") in ("kept", "replaced") for p in processes):
        raise LoadError(f"{path}: 'bvhlab_processes' must list each process's index and status")
    return processes


def left_out(df: pd.DataFrame, processes: list[dict]) -> pd.Series:
    """Why each repetition is not a row: "" (it is), "replaced" (its process was run again),
    "disturbed" (the host probe says so, against the best calibration of the kept processes).
    A benchmark the host disturbed in every repetition keeps them all, marked "" : they are all
    it has, and the host table counts them (`disturbed`)."""
    kept = {p["index"] for p in processes if p["status"] == "kept"}
    why = pd.Series("", index=df.index)
    why[~df["process_index"].isin(kept)] = "replaced"
    flagged = disturbed_flags(df, why == "")
    candidate = (why == "") & flagged
    untouched = (why == "") & ~flagged
    some_left = untouched.groupby(df["name"].to_numpy()).transform("any").to_numpy()
    why[candidate.to_numpy() & some_left] = "disturbed"
    return why


def disturbed_flags(df: pd.DataFrame, counted: pd.Series) -> pd.Series:
    """Whether the host disturbed each repetition (experiments/host_rule.py), the run's best
    calibration taken over the `counted` repetitions; all False without the probe."""
    rule = runner_module("host_rule")
    if not rule.has_probe(df.columns):
        return pd.Series(False, index=df.index)
    probes = df[rule.judged_counters(df.columns)].to_dict("records")
    best = rule.best_calibration([r for r, k in zip(probes, counted) if k])
    return pd.Series(rule.disturbed(probes, best), index=df.index)


def tidy(path: Path, data: dict, context: dict, machine: str | None,
         processes: list[dict]) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The checked rows of a file with its experiment, machine, profile and context columns,
    indexed by process, and the host frame (every repetition, `left_out` saying why not a row)."""
    df = pd.DataFrame(rows_of(path, data["benchmarks"]))
    listed = {p["index"] for p in processes}
    if not set(df["process_index"]) <= listed:
        raise LoadError(f"{path}: a repetition names a process 'bvhlab_processes' does not list")
    check_repetitions(path, df)
    df.insert(0, "experiment", str(context["bvhlab_experiment"]))
    df.insert(1, "machine", machine or str(context.get("host_name", "unknown")))
    df.insert(2, "profile", str(context.get("bvhlab_profile", "unknown")))
    for key in ROW_CONTEXT:
        df[key] = str(context.get(key, "unknown"))
    df["file"] = str(path)
    df.index = pd.Index([f"{path}#{k}" for k in df["process_index"]], name="process")
    df["left_out"] = left_out(df, processes)
    df["disturbed"] = disturbed_flags(df, df["left_out"] != "replaced")
    host = df.copy()
    rows = df[df["left_out"] == ""].drop(columns=["left_out", "disturbed"])
    if rows.empty:
        raise LoadError(f"{path}: every repetition was disturbed by the host or replaced")
    return rows, host


def load_file(path: Path, experiment: str | None = None, profile: str | None = None,
              machine: str | None = None, grids: Path | None = None,
              with_registries: bool = True) -> Loaded:
    """Reads one results file; raises LoadError naming the file (and benchmark) on any problem.

    grids: the folder of experiment files to check the file's grid against (None: no check).
    """
    path = Path(path)
    data = read_json(path)
    context = checked_context(path, data, experiment, profile)
    recorded = registries.from_context(path, context) if with_registries else None
    processes = processes_of(path, data)
    df, host = tidy(path, data, context, machine, processes)
    name = str(context["bvhlab_experiment"])
    if grids is not None:
        run_profile = str(context.get("bvhlab_profile"))
        profile_args = experiment_spec.profile_args(grids, name, run_profile)
        check_grid(path, df, experiment_spec.recorded_args(path, context, profile_args))
    check_needs(path, df, name)
    return Loaded(name, path, df, context, recorded, processes, host)
