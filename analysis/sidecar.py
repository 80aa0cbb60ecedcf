"""The two results files that are not Google Benchmark's: process_times.json (the render tool
under /usr/bin/time) and tuned.json (the tuned insertion-sort cutoff). Both are optional: a
missing file gives None, a broken one a LoadError naming it."""
from __future__ import annotations

from pathlib import Path

import pandas as pd

from analysis.load import SCHEMA, LoadError, _read_json

RUN_FIELDS = ("n", "repetition", "wall_seconds", "user_seconds", "sys_seconds", "max_rss_kb")
OPTIONAL_FIELDS = ("build_seconds", "trace_seconds")


def _checked(path: Path, kind: str) -> dict | None:
    if not path.exists():
        return None
    data = _read_json(path)
    if not isinstance(data, dict) or "bvhlab_schema" not in data or "kind" not in data:
        raise LoadError(f"{path}: JSON from another tool (no bvhlab_schema and kind)")
    if data["bvhlab_schema"] != SCHEMA:
        raise LoadError(f"{path}: bvhlab_schema is {data['bvhlab_schema']!r}, expected {SCHEMA!r}")
    if data["kind"] != kind:
        raise LoadError(f"{path}: kind is {data['kind']!r}, expected {kind!r}")
    return data


def load_process_times(path: Path) -> tuple[pd.DataFrame, dict] | None:
    """Rows n, repetition, wall/user/sys seconds, max_rss_kb, build/trace seconds; and the context."""
    data = _checked(Path(path), "process_times")
    if data is None:
        return None
    runs = data.get("runs")
    if not isinstance(runs, list) or not runs:
        raise LoadError(f"{path}: no runs")
    rows = []
    for i, run in enumerate(runs):
        if not isinstance(run, dict) or any(k not in run for k in RUN_FIELDS):
            missing = [k for k in RUN_FIELDS if not isinstance(run, dict) or k not in run]
            raise LoadError(f"{path}: run {i} lacks {', '.join(missing)}")
        row = {k: run[k] for k in RUN_FIELDS}
        for k in OPTIONAL_FIELDS:
            row[k] = run.get(k, float("nan"))
        rows.append(row)
    df = pd.DataFrame(rows)
    try:
        df = df.astype({"n": "int64", "repetition": "int64"})
        for k in RUN_FIELDS[2:] + OPTIONAL_FIELDS:
            df[k] = df[k].astype(float)
    except (ValueError, TypeError) as e:
        raise LoadError(f"{path}: a run has a non-numeric field ({e})") from None
    return df, dict(data.get("context", {}))


def load_tuned(path: Path) -> dict | None:
    """The tuned cutoff record, or None when `make tune-cutoff` has not run."""
    data = _checked(Path(path), "tuned_cutoff")
    if data is None:
        return None
    if not isinstance(data.get("cutoff"), int) or isinstance(data.get("cutoff"), bool):
        raise LoadError(f"{path}: field 'cutoff' must be an integer")
    return data
