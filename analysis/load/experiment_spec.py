"""The experiment files (experiments/NAME.json) as the runner reads them, through the runner's own
reader (experiments/spec.py), so the analysis and the runner agree on what each file says."""
from __future__ import annotations

import importlib.util
import sys
from functools import cache
from pathlib import Path
from types import ModuleType

from analysis.load import paths
from analysis.load.errors import LoadError

SPEC_MODULE = "bvhlab_experiment_spec"


@cache
def _spec_module() -> ModuleType:
    location = paths.EXPERIMENTS / "spec.py"
    spec = importlib.util.spec_from_file_location(SPEC_MODULE, location)
    if spec is None or spec.loader is None:
        raise LoadError(f"{location}: cannot be imported")
    module = importlib.util.module_from_spec(spec)
    sys.modules[SPEC_MODULE] = module
    spec.loader.exec_module(module)
    return module


def profile_args(experiments: Path, experiment: str, profile: str) -> dict[str, list[int | str]]:
    """The `args` of one profile of experiments/EXPERIMENT.json; LoadError naming the file."""
    module = _spec_module()
    try:
        exp = module.load_experiment(paths.experiment_file(experiments, experiment))
    except module.ExperimentError as e:
        raise LoadError(str(e)) from None
    return dict(exp.profiles[profile].args)
