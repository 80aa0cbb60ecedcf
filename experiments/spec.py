"""Experiment files: what each experiment runs, read and checked before anything runs.

A malformed file, a missing or mistyped field: ExperimentError, one line naming the file and
the field.
"""
from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

KINDS = ("benchmark", "process")
MIN_REPETITIONS = {"full": 9, "quick": 3}


class ExperimentError(Exception):
    """A problem with an experiment file or run, said in one line; `exit_status` is the runner's
    (2, bad input, unless a binary's own status says more: 3 is a failed verification)."""

    def __init__(self, message: str, exit_status: int = 2) -> None:
        super().__init__(message)
        self.exit_status = exit_status


@dataclass(frozen=True)
class Profile:
    repetitions: int
    min_time: float
    args: dict[str, list[int | str]]


@dataclass(frozen=True)
class Experiment:
    name: str
    kind: str  # "benchmark": a Google Benchmark binary; "process": a tool timed by /usr/bin/time
    binary: str
    description: str
    output: str
    profiles: dict[str, Profile]
    filter: str


def _field(obj: dict, key: str, kind: type | tuple, where: str) -> object:
    if not isinstance(obj, dict) or key not in obj:
        raise ExperimentError(f"{where}: missing field '{key}'")
    value = obj[key]
    if not isinstance(value, kind) or isinstance(value, bool):
        names = kind.__name__ if isinstance(kind, type) else " or ".join(k.__name__ for k in kind)
        raise ExperimentError(f"{where}: field '{key}' must be {names}")
    return value


def _profile(obj: dict, name: str, where: str, kind: str) -> Profile:
    p = _field(obj, name, dict, where)
    at = f"{where}: profiles.{name}"
    reps = _field(p, "repetitions", int, at)
    if reps < MIN_REPETITIONS[name]:
        raise ExperimentError(f"{at}: field 'repetitions' must be at least {MIN_REPETITIONS[name]}")
    min_time = _field(p, "min_time", (int, float), at) if "min_time" in p or kind == "benchmark" else 0
    if kind == "benchmark" and min_time <= 0:
        raise ExperimentError(f"{at}: field 'min_time' must be positive")
    args = _field(p, "args", dict, at)
    for key, values in args.items():
        if not isinstance(values, list) or not values or not all(
            isinstance(v, (int, str)) and not isinstance(v, bool) for v in values
        ):
            raise ExperimentError(f"{at}: field 'args.{key}' must be a non-empty list of numbers or names")
    return Profile(reps, float(min_time), args)


def load_experiment(path: Path) -> Experiment:
    """Reads and checks an experiment file; raises ExperimentError naming the file and field."""
    where = str(path)
    try:
        obj = json.loads(path.read_text())
    except FileNotFoundError:
        raise ExperimentError(f"{where}: no such experiment file") from None
    except json.JSONDecodeError as e:
        raise ExperimentError(f"{where}: not valid JSON ({e.msg} at line {e.lineno})") from None
    if not isinstance(obj, dict):
        raise ExperimentError(f"{where}: must be a JSON object")
    name = _field(obj, "name", str, where)
    if name != path.stem:
        raise ExperimentError(f"{where}: field 'name' is '{name}' but the file is {path.name}")
    profiles_obj = _field(obj, "profiles", dict, where)
    kind = obj.get("kind", "benchmark")
    if kind not in KINDS:
        raise ExperimentError(f"{where}: field 'kind' must be one of {', '.join(KINDS)}")
    profiles = {p: _profile(profiles_obj, p, where, kind) for p in MIN_REPETITIONS}
    output = _field(obj, "output", str, where)
    if not output.endswith(".json") or "/" in output:
        raise ExperimentError(f"{where}: field 'output' must be a file name ending in .json")
    return Experiment(
        name=name,
        kind=kind,
        binary=_field(obj, "binary", str, where),
        description=_field(obj, "description", str, where),
        output=output,
        profiles=profiles,
        filter=obj.get("filter", "."),
    )


