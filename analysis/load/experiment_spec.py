"""The experiment files (experiments/NAME.json) as the runner reads them, through the runner's own
reader (experiments/spec.py), so the analysis and the runner agree on what each file says."""
from __future__ import annotations

from pathlib import Path
from types import ModuleType

from analysis.load import paths
from analysis.load.errors import LoadError, ReadError, StaleError
from analysis.load.runner_module import runner_module


def _spec_module() -> ModuleType:
    try:
        return runner_module("spec")
    except ImportError as e:
        raise LoadError(str(e)) from None


def profile_args(experiments: Path, experiment: str, profile: str) -> dict[str, list[int | str]]:
    """The `args` of one profile of experiments/EXPERIMENT.json; LoadError naming the file."""
    module = _spec_module()
    path = paths.experiment_file(experiments, experiment)
    try:
        exp = module.load_experiment(path)
    except module.ExperimentError as e:
        # The reader's own status tells an unreadable file (5) from a malformed one.
        error = ReadError if getattr(e, "exit_status", 2) == ReadError.exit_status else LoadError
        raise error(str(e)) from None
    return dict(exp.profiles[profile].args)


def recorded_args(path: Path, context: dict, profile_args: dict) -> dict[str, list[str]]:
    """The flags the run of results file `path` recorded, checked against the profile's `args`
    by the runner's own check; LoadError naming the file."""
    module = _spec_module()
    try:
        return module.recorded_args(context, profile_args)
    except module.StaleResults as e:
        raise StaleError(f"{path}: {e}") from None
    except module.ExperimentError as e:
        raise LoadError(f"{path}: {e}") from None
