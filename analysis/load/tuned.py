"""tuned.json, the tuned insertion-sort cutoff: a setting the tools read, with its own small
schema. Optional: a missing file gives None, a broken one a LoadError naming it."""
from __future__ import annotations

from pathlib import Path

from analysis.load.benchmark_file import SCHEMA, read_json
from analysis.load.errors import LoadError

KIND = "tuned_cutoff"


def load_tuned(path: Path) -> dict | None:
    """The tuned cutoff record, or None when `make tune-cutoff` has not run."""
    path = Path(path)
    if not path.exists():
        return None
    data = read_json(path)
    if not isinstance(data, dict) or "bvhlab_schema" not in data or "kind" not in data:
        raise LoadError(f"{path}: JSON from another tool (no bvhlab_schema and kind)")
    if data["bvhlab_schema"] != SCHEMA:
        raise LoadError(f"{path}: bvhlab_schema is {data['bvhlab_schema']!r}, expected {SCHEMA!r}")
    if data["kind"] != KIND:
        raise LoadError(f"{path}: kind is {data['kind']!r}, expected {KIND!r}")
    if not isinstance(data.get("cutoff"), int) or isinstance(data.get("cutoff"), bool):
        raise LoadError(f"{path}: field 'cutoff' must be an integer")
    return data
