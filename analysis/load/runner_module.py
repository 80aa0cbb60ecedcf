"""A module of the runner's (experiments/NAME.py) for the analysis to share instead of copying:
experiments/ is a folder of scripts, not a package, so each is imported by its file, once, with
the folder on the path (last, shadowing nothing) while it imports its neighbours."""
from __future__ import annotations

import importlib.util
import sys
from functools import cache
from types import ModuleType

from analysis.load import paths


@cache
def runner_module(name: str) -> ModuleType:
    """experiments/NAME.py as module `bvhlab_NAME`; ImportError naming the file if it cannot be."""
    location = paths.EXPERIMENTS / f"{name}.py"
    module_name = f"bvhlab_{name}"
    spec = importlib.util.spec_from_file_location(module_name, location)
    if spec is None or spec.loader is None:
        raise ImportError(f"{location}: cannot be imported")
    module = importlib.util.module_from_spec(spec)
    sys.modules[module_name] = module
    folder = str(paths.EXPERIMENTS)
    sys.path.append(folder)
    try:
        spec.loader.exec_module(module)
    finally:
        if sys.path and sys.path[-1] == folder:
            sys.path.pop()
    return module
