"""Everything a report is made from, loaded before anything is composed: the reported machine's
results, other machines' of the same profile, the whole-process times, the tuned cutoff and the
names of the C++ tool's images. Plain data: the sections read it and load nothing."""
from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from analysis.load import paths
from analysis.load.benchmark_file import Loaded
from analysis.load.machine import (MachineResults, load_all_machines, load_machine,
                                   unknown_experiment)
from analysis.load.needs import EXPERIMENTS
from analysis.load.process_times import load_process_times
from analysis.load.registries import Registries
from analysis.load.tuned import load_tuned


@dataclass(frozen=True)
class Inputs:
    results: Path
    machine: str              # whose results these are
    asked: str                # the machine the report was asked for
    profile: str
    ours: MachineResults
    others: dict[str, MachineResults]
    process: Loaded | None
    tuned: dict | None
    images: Path              # the C++ tool's renders, heatmaps and hierarchy drawings
    image_files: tuple[str, ...]
    images_link: str          # the images folder relative to the report
    skipped: tuple[str, ...] = ()  # results files left out, one line each

    @property
    def frames(self) -> dict[str, pd.DataFrame | None]:
        return {e: self.ours.frame(e) for e in EXPERIMENTS}

    @property
    def registries(self) -> Registries | None:
        """As the homework table's run recorded them, else any run's."""
        for experiment in ("homework_table", *self.ours.files):
            if (r := self.ours.registries(experiment)) is not None:
                return r
        return None

    @property
    def substituted(self) -> bool:
        return self.machine != self.asked

    def file_of(self, experiment: str) -> Path:
        return paths.results_file(self.results, self.machine, self.profile, experiment)


def _process_times(results: Path, machine: str, profile: str,
                   grids: Path) -> tuple[Loaded | None, list[str]]:
    path = paths.process_times_file(results, machine, profile)
    if path.exists() and (why := unknown_experiment(path, grids)) is not None:
        return None, [why]
    return load_process_times(path, profile, grids), []


def load_inputs(results: Path, machine: str, asked: str, profile: str, out: Path,
                images: Path, grids: Path = paths.EXPERIMENTS) -> Inputs:
    """Loads everything first, so a LoadError stops the report before anything is written."""
    ours = load_machine(results, machine, profile, grids)
    others = {m: r for m, r in load_all_machines(results, profile, grids).items() if m != machine}
    process, process_skipped = _process_times(results, machine, profile, grids)
    skipped = (*ours.skipped, *process_skipped, *(s for r in others.values() for s in r.skipped))
    files = tuple(sorted(p.name for p in images.glob("*.png"))) if images.is_dir() else ()
    return Inputs(results=results, machine=machine, asked=asked, profile=profile, ours=ours,
                  others=others, process=process,
                  tuned=load_tuned(paths.tuned_file(results, machine)), images=images,
                  image_files=files,
                  images_link=Path(os.path.relpath(images.resolve(), out.resolve())).as_posix(),
                  skipped=skipped)
