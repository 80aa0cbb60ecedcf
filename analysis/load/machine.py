"""Every results file of one machine and profile, and which machine a report is made from: the
one asked for, or, when it has no results of its own (a fresh clone elsewhere), the machine
whose results the repository commits (results/COMMITTED). Beside them, the machine's replicate
(`make replicate`), when it has one."""
from __future__ import annotations

import os
import stat
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

from analysis.load import paths
from analysis.load.benchmark_file import Loaded, load_file
from analysis.load.errors import LoadError, ReadError
from analysis.load.registries import Registries


@dataclass
class MachineResults:
    machine: str
    profile: str
    folder: Path
    files: dict[str, Loaded] = field(default_factory=dict)
    # One line per results file left out: an experiment with no experiment file.
    skipped: list[str] = field(default_factory=list)

    def frame(self, experiment: str) -> pd.DataFrame | None:
        loaded = self.files.get(experiment)
        return None if loaded is None else loaded.frame

    def registries(self, experiment: str) -> Registries | None:
        loaded = self.files.get(experiment)
        return None if loaded is None else loaded.registries

    @property
    def context(self) -> dict:
        """The context of the homework table if present, else of any file."""
        first = self.files.get("homework_table") or next(iter(self.files.values()), None)
        return {} if first is None else first.context


def is_folder(path: Path) -> bool:
    """Whether `path` is a folder; ReadError when it, or the way to it, cannot be read."""
    try:
        if not stat.S_ISDIR(os.stat(path).st_mode):
            return False
        with os.scandir(path):
            return True
    except (FileNotFoundError, NotADirectoryError):
        return False
    except OSError as e:
        raise ReadError(f"{path}: cannot be read ({e.strerror or e})") from None


def unknown_experiment(path: Path, grids: Path | None) -> str | None:
    """Why the results file `path` is left out (no experiment file of its name), else None."""
    if grids is None:
        return None
    spec = paths.experiment_file(grids, path.stem)
    # Anything of that name is read, and fails loudly if it is not an experiment file.
    return None if spec.exists() else f"{path}: no experiment file {spec}; left out"


def load_folder(folder: Path, machine: str, profile: str,
                grids: Path | None = paths.EXPERIMENTS) -> MachineResults:
    """Every results file in `folder`, of one machine and profile. A missing or empty folder is
    a LoadError; a file of an experiment without an experiment file is left out and named in
    `skipped`."""
    if not is_folder(folder):
        raise LoadError(f"{folder}: no such results folder")
    files = paths.experiment_files(folder)
    if not files:
        raise LoadError(f"{folder}: no results files in the folder")
    out = MachineResults(machine, profile, folder)
    for path in files:
        if (why := unknown_experiment(path, grids)) is not None:
            out.skipped.append(why)
            continue
        loaded = load_file(path, experiment=path.stem, profile=profile, machine=machine, grids=grids)
        out.files[loaded.experiment] = loaded
    return out


def load_machine(results: Path, machine: str, profile: str,
                 grids: Path | None = paths.EXPERIMENTS) -> MachineResults:
    """Every results file of one machine and profile (load_folder)."""
    return load_folder(paths.machine_dir(Path(results), machine, profile), machine, profile, grids)


def load_replicate(results: Path, machine: str, profile: str,
                   grids: Path | None = paths.EXPERIMENTS) -> MachineResults | None:
    """The machine's replicate of this profile (results/MACHINE[/quick]/replicate/), checked as
    the first run is; None when there is none (no folder, or no results files in it)."""
    folder = paths.replicate_dir(Path(results), machine, profile)
    if not is_folder(folder) or not paths.experiment_files(folder):
        return None
    return load_folder(folder, machine, profile, grids)


def load_all_machines(results: Path, profile: str,
                      grids: Path | None = paths.EXPERIMENTS) -> dict[str, MachineResults]:
    """Every machine under results/ with results of this profile; ReadError for a machine's
    folder that cannot be read rather than leaving its results out unsaid."""
    results = Path(results)
    if is_folder(results):
        for entry in results.iterdir():
            if not entry.name.startswith(".") and is_folder(entry):
                is_folder(paths.machine_dir(results, entry.name, profile))
    return {m: load_machine(results, m, profile, grids)
            for m in paths.machines(results, profile)}


def committed_machine(results: Path) -> str:
    """The machine named by results/COMMITTED (one line)."""
    path = Path(results) / paths.COMMITTED
    try:
        name = path.read_text().strip()
    except OSError as e:
        raise LoadError(f"{path}: cannot be read ({e.strerror}): it names the committed machine") from None
    if not name or "/" in name or len(name.split()) != 1:
        raise LoadError(f"{path}: must hold one machine name, not {name!r}")
    return name


def machine_to_report(results: Path, machine: str, profile: str) -> str:
    """`machine` if it has results of this profile, else the committed machine."""
    results = Path(results)
    if not is_folder(results):
        raise LoadError(f"{results}: no such results folder")
    is_folder(paths.machine_dir(results, machine, profile))  # unreadable: said, not passed over
    if paths.has_results(results, machine, profile):
        return machine
    return committed_machine(results)
