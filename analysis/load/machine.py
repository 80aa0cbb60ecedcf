"""Every results file of one machine and profile, and which machine a report is made from: the
one asked for, or, when it has no results of its own (a fresh clone elsewhere), the machine
whose results the repository commits (results/COMMITTED)."""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

from analysis.load import paths
from analysis.load.benchmark_file import Loaded, load_file
from analysis.load.errors import LoadError
from analysis.load.registries import Registries


@dataclass
class MachineResults:
    machine: str
    profile: str
    folder: Path
    files: dict[str, Loaded] = field(default_factory=dict)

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


def load_machine(results: Path, machine: str, profile: str,
                 grids: Path | None = paths.EXPERIMENTS) -> MachineResults:
    """Every results file of one machine and profile. A missing or empty folder is a LoadError."""
    folder = paths.machine_dir(Path(results), machine, profile)
    if not folder.is_dir():
        raise LoadError(f"{folder}: no such results folder")
    files = paths.experiment_files(folder)
    if not files:
        raise LoadError(f"{folder}: no results files in the folder")
    out = MachineResults(machine, profile, folder)
    for path in files:
        loaded = load_file(path, experiment=path.stem, profile=profile, machine=machine, grids=grids)
        out.files[loaded.experiment] = loaded
    return out


def load_all_machines(results: Path, profile: str,
                      grids: Path | None = paths.EXPERIMENTS) -> dict[str, MachineResults]:
    """Every machine under results/ with results of this profile."""
    return {m: load_machine(Path(results), m, profile, grids)
            for m in paths.machines(Path(results), profile)}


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
    if paths.has_results(Path(results), machine, profile):
        return machine
    return committed_machine(results)
