"""Everything a report is made from, loaded before anything is composed: the reported machine's
results, its replicate (a second run, when there is one) and its tuning's confirmation run,
other machines' of the same profile, the whole-process times, the tuned cutoff and the names of
the C++ tool's images. Plain data: the sections read it and load nothing."""
from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from analysis.claims.cutoff import CONFIRM_FRAME
from analysis.load import paths
from analysis.load.benchmark_file import Loaded, load_file
from analysis.load.errors import LoadError, ReadError, StaleError
from analysis.load.machine import (MachineResults, load_all_machines, load_machine,
                                   load_replicate, unknown_experiment)
from analysis.load.needs import EXPERIMENTS
from analysis.load.process_times import load_process_times
from analysis.load.registries import Registries
from analysis.load.tuned import load_tuned


def registries_of(res: MachineResults) -> Registries | None:
    """As the homework table's run recorded them, else any run's."""
    for experiment in ("homework_table", *res.files):
        if (r := res.registries(experiment)) is not None:
            return r
    return None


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
    replicate: MachineResults | None = None  # make replicate's second run, if any
    replicate_stale: str | None = None  # why a replicate there is left out: measured otherwise
    replicate_process: Loaded | None = None  # its whole-process times
    confirm: Loaded | None = None  # insertion_cutoff measured again by make tune-cutoff

    @property
    def frames(self) -> dict[str, pd.DataFrame | None]:
        """The first run's frames, and the tuning's confirmation run for claim (c)."""
        frames = {e: self.ours.frame(e) for e in EXPERIMENTS}
        frames[CONFIRM_FRAME] = None if self.confirm is None else self.confirm.frame
        frames["process_times"] = None if self.process is None else self.process.frame
        return frames

    @property
    def replicate_frames(self) -> dict[str, pd.DataFrame | None] | None:
        if self.replicate is None:
            return None
        frames = {e: self.replicate.frame(e) for e in EXPERIMENTS}
        frames["process_times"] = (None if self.replicate_process is None
                                   else self.replicate_process.frame)
        return frames

    @property
    def replicate_registries(self) -> Registries | None:
        return None if self.replicate is None else registries_of(self.replicate)

    @property
    def registries(self) -> Registries | None:
        return registries_of(self.ours)

    @property
    def substituted(self) -> bool:
        return self.machine != self.asked

    def file_of(self, experiment: str) -> Path:
        return paths.results_file(self.results, self.machine, self.profile, experiment)


def _process_times(path: Path, profile: str, grids: Path) -> tuple[Loaded | None, list[str]]:
    if path.exists() and (why := unknown_experiment(path, grids)) is not None:
        return None, [why]
    return load_process_times(path, profile, grids), []


def _confirm(results: Path, machine: str, profile: str,
             grids: Path) -> tuple[Loaded | None, list[str]]:
    """The tuning's confirmation run; one it cannot use (e.g. a benchmark whose repetitions were
    all disturbed, which make tune-cutoff refused too) is left out with a warning, since it only
    adds a sentence to claim (c)."""
    path = paths.confirm_dir(results, machine, profile) / "insertion_cutoff.json"
    if not path.exists():
        return None, []
    try:
        return load_file(path, experiment="insertion_cutoff", profile=profile, machine=machine,
                         grids=grids), []
    except ReadError:
        raise
    except LoadError as e:
        return None, [f"{e}; the confirmation run is left out"]


def _replicate(results: Path, machine: str, profile: str, grids: Path
               ) -> tuple[MachineResults | None, Loaded | None, list[str], str | None]:
    """The replicate and its whole-process times; none of it, and why, when any of its files was
    measured for other experiment files than these."""
    try:
        replicate = load_replicate(results, machine, profile, grids)
        if replicate is None:
            return None, None, [], None
        again, skipped = _process_times(
            paths.replicate_dir(results, machine, profile) / f"{paths.PROCESS_TIMES}.json",
            profile, grids)
        return replicate, again, skipped, None
    except StaleError as e:
        return None, None, [], str(e)


def load_inputs(results: Path, machine: str, asked: str, profile: str, out: Path,
                images: Path, grids: Path = paths.EXPERIMENTS) -> Inputs:
    """Loads everything first, so a LoadError stops the report before anything is written."""
    ours = load_machine(results, machine, profile, grids)
    others = {m: r for m, r in load_all_machines(results, profile, grids).items() if m != machine}
    process, process_skipped = _process_times(
        paths.process_times_file(results, machine, profile), profile, grids)
    replicate, again, again_skipped, stale = _replicate(results, machine, profile, grids)
    confirm, confirm_skipped = _confirm(results, machine, profile, grids)
    stale_skipped = () if stale is None else (f"{stale}; the replicate is left out",)
    skipped = (*ours.skipped, *process_skipped, *(replicate.skipped if replicate else ()),
               *stale_skipped,
               *again_skipped, *confirm_skipped, *(s for r in others.values() for s in r.skipped))
    files = tuple(sorted(p.name for p in images.glob("*.png"))) if images.is_dir() else ()
    return Inputs(results=results, machine=machine, asked=asked, profile=profile, ours=ours,
                  others=others, process=process,
                  tuned=load_tuned(paths.tuned_file(results, machine)), images=images,
                  image_files=files,
                  images_link=Path(os.path.relpath(images.resolve(), out.resolve())).as_posix(),
                  skipped=skipped, replicate=replicate, replicate_stale=stale,
                  replicate_process=again,
                  confirm=confirm)
