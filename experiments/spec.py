"""Experiment files: what each experiment runs, read and checked before anything runs.

A malformed file, a missing or mistyped field: ExperimentError, one line naming the file and
the field. A file names a binary of the build's bin folder, never a path, and sets only the
experiment's own flags: Google Benchmark's (--benchmark_out among them) are the runner's.
"""
from __future__ import annotations

import json
import re
from dataclasses import dataclass
from pathlib import Path

KINDS = ("benchmark", "process")
MIN_REPETITIONS = {"full": 2, "quick": 2}  # in each process
# Intervals come from the processes (t, df = processes - 1): at the claims' Bonferroni levels
# (k = 4 to 12) the t quantile falls from 9-15 with 3 processes to 5-8 with 4, so intervals about
# half as wide. With 2 repetitions a process's median is their mean: the host rule, not the
# median, must leave a disturbed one out.
MIN_PROCESSES = {"full": 4, "quick": 2}
FILE_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.+-]*")
FLAG = re.compile(r"[a-z][a-z0-9_-]*")
WORD = re.compile(r"[A-Za-z0-9_.:+-]+")  # a value of a flag: no commas, which separate them
CONTROL = re.compile(r"[\x00-\x1f\x7f]")


class ExperimentError(Exception):
    """A problem with an experiment file or run, said in one line; `exit_status` is the runner's
    (2, bad input, unless a binary's own status says more: 3 is a failed verification)."""

    def __init__(self, message: str, exit_status: int = 2) -> None:
        super().__init__(message)
        self.exit_status = exit_status


class StaleResults(ExperimentError):
    """A results file measured for another grid than its experiment file now asks: sound, but
    out of date until measured again."""


@dataclass(frozen=True)
class Profile:
    processes: int  # separate processes of the binary, each with every repetition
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
    processes = _field(p, "processes", int, at)
    if processes < MIN_PROCESSES[name]:
        raise ExperimentError(f"{at}: field 'processes' must be at least {MIN_PROCESSES[name]}")
    reps = _field(p, "repetitions", int, at)
    if reps < MIN_REPETITIONS[name]:
        raise ExperimentError(f"{at}: field 'repetitions' must be at least {MIN_REPETITIONS[name]}")
    min_time = _field(p, "min_time", (int, float), at) if "min_time" in p or kind == "benchmark" else 0
    if kind == "benchmark" and min_time <= 0:
        raise ExperimentError(f"{at}: field 'min_time' must be positive")
    if not -1e300 < min_time < 1e300:  # NaN and infinities too; no float() of a huge int
        raise ExperimentError(f"{at}: field 'min_time' must be a finite number")
    args = _field(p, "args", dict, at)
    for key, values in args.items():
        if not FLAG.fullmatch(key):
            raise ExperimentError(f"{at}: 'args.{key}' is not a flag name (lower-case letters, digits, _ and -)")
        if key.startswith("benchmark"):
            raise ExperimentError(f"{at}: 'args.{key}' is Google Benchmark's flag, which only the runner sets")
        if key in ("help", "version"):
            raise ExperimentError(f"{at}: 'args.{key}' is not an experiment's flag")
        if not isinstance(values, list) or not values or not all(
            isinstance(v, (int, str)) and not isinstance(v, bool) for v in values
        ):
            raise ExperimentError(f"{at}: field 'args.{key}' must be a non-empty list of numbers or names")
        odd = [v for v in values if isinstance(v, str) and not WORD.fullmatch(v)]
        if odd:
            raise ExperimentError(f"{at}: field 'args.{key}': {odd[0]!r} is not a name "
                                  "(letters, digits and _.:+- only)")
    return Profile(processes, reps, float(min_time), args)


ARGS_KEY = "bvhlab_args"


def recorded_args(context: dict, profile_args: dict) -> dict[str, list[str]]:
    """The flags a results file's binary recorded it ran with (`bvhlab_args`: defaults included);
    raises StaleResults when they are missing or not the profile's `args` (such a file was
    measured for another grid than the one it is read for), ExperimentError when malformed."""
    if ARGS_KEY not in context:
        raise StaleResults(f"context lacks {ARGS_KEY} (written before runs recorded their "
                           "arguments: measure it again)")
    try:
        recorded = json.loads(context[ARGS_KEY])
    except (TypeError, json.JSONDecodeError) as e:
        raise ExperimentError(f"context {ARGS_KEY} is not JSON: {e}") from None
    if not isinstance(recorded, dict) or not all(
            isinstance(v, list) and all(isinstance(x, str) for x in v) for v in recorded.values()):
        raise ExperimentError(f"context {ARGS_KEY} must map each flag to a list of strings")
    for arg, wanted in profile_args.items():
        have = recorded.get(arg)
        if have != [str(v) for v in wanted]:
            shown = ",".join(have) if have is not None else "its default"
            raise StaleResults(f"measured with --{arg} {shown}, but the experiment file asks "
                               f"for {','.join(str(v) for v in wanted)}: measure it again")
    return recorded


def _text(obj: dict, key: str, where: str, default: str | None = None) -> str:
    value = _field(obj, key, str, where) if default is None or key in obj else default
    if CONTROL.search(value):
        raise ExperimentError(f"{where}: field '{key}' must be one line without control characters")
    return value


def load_experiment(path: Path) -> Experiment:
    """Reads and checks an experiment file; raises ExperimentError naming the file and field."""
    where = str(path)
    try:
        obj = json.loads(path.read_bytes().decode("utf-8"))
    except FileNotFoundError:
        raise ExperimentError(f"{where}: no such experiment file") from None
    except (IsADirectoryError, NotADirectoryError):
        raise ExperimentError(f"{where}: not an experiment file (not a regular file)") from None
    except OSError as e:
        raise ExperimentError(f"{where}: cannot read it: {e.strerror or e}", 5) from None
    except UnicodeDecodeError as e:
        raise ExperimentError(f"{where}: not valid JSON (not UTF-8 at byte {e.start})") from None
    except json.JSONDecodeError as e:
        raise ExperimentError(f"{where}: not valid JSON ({e.msg} at line {e.lineno})") from None
    except RecursionError:
        raise ExperimentError(f"{where}: not valid JSON (nested too deeply)") from None
    if not isinstance(obj, dict):
        raise ExperimentError(f"{where}: must be a JSON object")
    name = _field(obj, "name", str, where)
    if name != path.stem:
        raise ExperimentError(f"{where}: field 'name' is '{name}' but the file is {path.name}")
    profiles_obj = _field(obj, "profiles", dict, where)
    kind = obj.get("kind", "benchmark")
    if not isinstance(kind, str) or kind not in KINDS:
        raise ExperimentError(f"{where}: field 'kind' must be one of {', '.join(KINDS)}")
    profiles = {p: _profile(profiles_obj, p, where, kind) for p in MIN_REPETITIONS}
    output = _field(obj, "output", str, where)
    if not output.endswith(".json") or not FILE_NAME.fullmatch(output):
        raise ExperimentError(f"{where}: field 'output' must be a file name ending in .json")
    binary = _field(obj, "binary", str, where)
    if not FILE_NAME.fullmatch(binary):
        raise ExperimentError(f"{where}: field 'binary' must name a file of the build's bin "
                              f"folder, not the path {binary!r}")
    return Experiment(
        name=name,
        kind=kind,
        binary=binary,
        description=_text(obj, "description", where),
        output=output,
        profiles=profiles,
        filter=_text(obj, "filter", where, default="."),
    )


