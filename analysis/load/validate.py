"""The numbers of one Google Benchmark run, checked before they become rows, by the runner's own
check (experiments/results_check.py): times finite and positive, counters finite and not
negative. A NaN would otherwise become an empty cell and shift an interval, and a results file
of NaNs would reach the figures."""
from __future__ import annotations

from pathlib import Path

from analysis.load.errors import LoadError
from analysis.load.runner_module import runner_module


def check_run(path: Path, name: str, run: dict) -> None:
    """Raises LoadError naming the file, the benchmark and the first bad number of `run`."""
    problem = runner_module("results_check").number_problem(run)
    if problem is not None:
        raise LoadError(f"{path}: benchmark {name}: {problem}")
