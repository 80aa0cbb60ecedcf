"""Everything a report is made from, loaded once: our host's results, other hosts', the
whole-process times and the tuned cutoff; and where its files are written."""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd
from matplotlib.figure import Figure

from analysis import paths, style
from analysis.load import KNOWN, HostResults, load_all_hosts, load_host
from analysis.sidecar import load_process_times, load_tuned


@dataclass
class Inputs:
    results: Path
    host: str
    profile: str
    ours: HostResults
    others: dict[str, HostResults]
    process: tuple[pd.DataFrame, dict] | None
    tuned: dict | None
    images: Path      # the C++ tool's renders, heatmaps and hierarchy drawings
    out: Path         # the final output folder (links are relative to it)
    work: Path        # where this run writes, swapped into `out` at the end
    written: list[Path] = field(default_factory=list)

    @property
    def frames(self) -> dict[str, pd.DataFrame | None]:
        return {e: self.ours.frame(e) for e in KNOWN}

    def file_of(self, experiment: str) -> Path:
        return paths.results_file(self.results, self.host, self.profile, experiment)

    def save_figure(self, fig: Figure, name: str) -> str:
        """Writes figures/NAME.png into the work folder; returns the link for the report."""
        path = style.save(fig, paths.figure_path(self.work, name))
        self.written.append(path)
        return f"figures/{name}.png"

    def save_table(self, text: str, name: str) -> str:
        path = paths.table_path(self.work, name)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
        self.written.append(path)
        return text


def load_inputs(results: Path, host: str, profile: str, out: Path, work: Path,
                images: Path | None = None) -> Inputs:
    """Loads everything first, so a LoadError stops the report before anything is written."""
    ours = load_host(results, host, profile)
    others = {h: r for h, r in load_all_hosts(results, profile).items() if h != host}
    return Inputs(results=results, host=host, profile=profile, ours=ours, others=others,
                  process=load_process_times(paths.process_times_file(results, host, profile)),
                  tuned=load_tuned(paths.tuned_file(results, host, profile)),
                  images=images if images is not None else paths.IMAGES, out=out, work=work)
