"""The numbers of one Google Benchmark run, checked before they become rows: times finite and
positive, counters finite and not negative. A NaN would otherwise become an empty cell and shift
an interval, and a results file of NaNs would reach the figures."""
from __future__ import annotations

import math
from pathlib import Path

from analysis.load.errors import LoadError

TIMES = ("real_time", "cpu_time")


def _shown(value: object) -> str:
    return "null" if value is None else repr(value) if isinstance(value, str) else str(value)


def _is_number(value: object) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def check_run(path: Path, name: str, run: dict, not_counters: set[str]) -> None:
    """Raises LoadError naming the file, the benchmark and the first bad number of `run`.

    not_counters: the keys of a run that are not counters (its name, indices, times, unit).
    """
    for key in TIMES:
        if key not in run:
            raise LoadError(f"{path}: benchmark {name} has no {key}")
        value = run[key]
        if not _is_number(value) or not math.isfinite(value) or value <= 0:
            raise LoadError(f"{path}: benchmark {name} has {key} {_shown(value)}: "
                            "times must be finite and positive")
    for key, value in run.items():
        if key in not_counters or not _is_number(value):
            continue
        if not math.isfinite(value) or value < 0:
            raise LoadError(f"{path}: benchmark {name} has counter {key} {value}: "
                            "counters must be finite and not negative")
