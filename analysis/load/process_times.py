"""process_times.json: the render tool timed under /usr/bin/time, in Google Benchmark's schema
(one BM_Process/n:N benchmark per N, every repetition, counters for the peak memory, user and
system time and the tool's own build and trace times). Optional: a missing file gives None."""
from __future__ import annotations

from pathlib import Path

from analysis.load.benchmark_file import Loaded, load_file

FAMILY = "BM_Process"
OPTIONAL = ("build_seconds", "trace_seconds")


def load_process_times(path: Path, profile: str | None = None,
                       grids: Path | None = None) -> Loaded | None:
    """Rows n, repetition, seconds (wall), cpu_seconds, user/sys seconds, max_rss_kb, the tool's
    build and trace seconds; None when the file does not exist, LoadError when it is broken."""
    path = Path(path)
    if not path.exists():
        return None
    loaded = load_file(path, experiment="process_times", profile=profile, grids=grids,
                       with_registries=False)
    df = loaded.frame[loaded.frame["family"] == FAMILY].copy()
    for column in OPTIONAL:
        if column not in df:
            df[column] = float("nan")
    df["n"] = df["n"].astype("int64")
    df["wall_seconds"] = df["seconds"]
    return Loaded(loaded.experiment, path, df, loaded.context, None, loaded.processes, loaded.host)
