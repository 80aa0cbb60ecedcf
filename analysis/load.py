"""A results file -> a tidy DataFrame: one row per repetition, the benchmark name parsed into
columns, times in seconds, counters as columns, the context attached. Any problem with a file
raises LoadError with a one-line message naming the file (and the benchmark)."""
from __future__ import annotations

import itertools
import json
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

from analysis import paths

SCHEMA = "1"
UNIT_SECONDS = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
# Keys of a Google Benchmark run that are not counters.
RUN_KEYS = {
    "name", "family_index", "per_family_instance_index", "run_name", "run_type", "repetitions",
    "repetition_index", "threads", "iterations", "real_time", "cpu_time", "time_unit",
    "aggregate_name", "aggregate_unit", "error_occurred", "error_message", "label",
}
# Context keys copied onto every row.
ROW_CONTEXT = ("git_commit", "date", "compiler", "build_type", "cpu_model")
# What each known experiment must contain: (family, {field: value}) patterns.
REQUIRED: dict[str, list[tuple[str, dict]]] = {
    "homework_table": [("BM_Build", {"mode": "cold"}), ("BM_Trace", {})],
    "insertion_cutoff": [("BM_Build", {"cutoff": 8})],
    "partition_vs_sort": [("BM_Build", {"builder": "homework"}), ("BM_Build", {"builder": "sort"})],
    "power_of_two": [("BM_Trace", {})],
    "split_axis": [("BM_Build", {"builder": "homework"}), ("BM_Build", {"builder": "longest_axis"}),
                   ("BM_Trace", {"builder": "homework"}), ("BM_Trace", {"builder": "longest_axis"})],
    "slab_test": [("BM_SlabBatch", {"slab": "williams"}), ("BM_Trace", {"slab": "williams"})],
    "traversal": [("BM_Trace", {"traversal": "recursive"})],
    "embree": [("BM_Build", {"builder": "embree_medium"}), ("BM_Build", {"builder": "homework"}),
               ("BM_Trace", {"builder": "embree_medium"}), ("BM_Trace", {"builder": "homework"})],
    "modern_trees": [("BM_Build", {"builder": "homework"}), ("BM_Trace", {"builder": "homework"})],
    "threads": [("BM_Build", {"threads": 1}), ("BM_Trace", {"threads": 1})],
    "scene_families": [("BM_Build", {"builder": "homework"}), ("BM_Trace", {"builder": "homework"})],
}
# Experiments whose configurations are nested (each builder has its own traversals, leaf size,
# box test): the grid checked is every configuration at every N of its family.
NESTED = {"embree", "modern_trees", "scene_families", "threads"}
# Configurations an experiment measures only up to some N (its file says which): they are left
# out of the grid check, though REQUIRED still wants them present.
SHORTER: dict[str, tuple[str, tuple[object, ...]]] = {
    "partition_vs_sort": ("builder", ("sort", "presort")),
    "homework_table": ("mode", ("cold4k",)),
    "embree": ("builder", ("sah_sweep",)),
}
# Families of one file that must cover the same values of these fields.
MATCHED: dict[str, tuple[str, str, tuple[str, ...]]] = {
    "homework_table": ("BM_Build", "BM_Trace", ("n",)),
    "split_axis": ("BM_Build", "BM_Trace", ("builder", "n")),
    "insertion_cutoff": ("BM_Build", "BM_Select", ("cutoff", "n")),
}
# Counters the analysis divides by, per experiment and family.
REQUIRED_COUNTERS: dict[str, dict[str, tuple[str, ...]]] = {
    "slab_test": {"BM_SlabBatch": ("pairs",), "BM_Trace": ("box_tests_per_ray", "rays")},
    "power_of_two": {"BM_Trace": ("box_tests_per_ray", "sah_cost", "thin_fraction")},
}
KNOWN = tuple(REQUIRED)


class LoadError(Exception):
    """A results file that cannot be used, said in one line naming the file."""


@dataclass
class Loaded:
    """One results file: its rows, its context, where it came from."""
    experiment: str
    path: Path
    frame: pd.DataFrame
    context: dict


@dataclass
class HostResults:
    host: str
    profile: str
    folder: Path
    files: dict[str, Loaded] = field(default_factory=dict)

    def frame(self, experiment: str) -> pd.DataFrame | None:
        loaded = self.files.get(experiment)
        return None if loaded is None else loaded.frame

    @property
    def context(self) -> dict:
        """The context of the homework table if present, else of any file."""
        first = self.files.get("homework_table") or next(iter(self.files.values()), None)
        return {} if first is None else first.context


def _number(text: str) -> int | float | str:
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def parse_name(name: str) -> tuple[str, dict[str, int | float | str]]:
    """'BM_Build/builder:homework/n:10/manual_time' -> ('BM_Build', {'builder': 'homework', 'n': 10})."""
    family, *parts = name.split("/")
    fields: dict[str, int | float | str] = {}
    for part in parts:
        if part in ("manual_time", "real_time", "process_time"):
            continue
        key, sep, value = part.partition(":")
        if not sep:
            raise ValueError(f"segment '{part}' is not key:value")
        fields[key] = _number(value)
    return family, fields


def _read_json(path: Path) -> object:
    try:
        text = path.read_text()
    except FileNotFoundError:
        raise LoadError(f"{path}: no such results file") from None
    except OSError as e:
        raise LoadError(f"{path}: cannot be read ({e.strerror})") from None
    try:
        return json.loads(text)
    except json.JSONDecodeError as e:
        raise LoadError(f"{path}: not valid JSON, truncated? ({e.msg} at line {e.lineno})") from None


def _context(path: Path, data: object, experiment: str | None, profile: str | None) -> dict:
    if not isinstance(data, dict) or not isinstance(data.get("context"), dict) \
            or not isinstance(data.get("benchmarks"), list):
        raise LoadError(f"{path}: not Google Benchmark JSON (no context and benchmarks)")
    context = data["context"]
    if "bvhlab_schema" not in context or "bvhlab_experiment" not in context:
        raise LoadError(f"{path}: JSON from another tool (no bvhlab context)")
    if context["bvhlab_schema"] != SCHEMA:
        raise LoadError(f"{path}: bvhlab_schema is {context['bvhlab_schema']!r}, expected {SCHEMA!r}")
    if experiment is not None and context["bvhlab_experiment"] != experiment:
        raise LoadError(f"{path}: holds experiment {context['bvhlab_experiment']!r}, not {experiment!r}")
    if profile is not None and context.get("bvhlab_profile") != profile:
        raise LoadError(f"{path}: profile is {context.get('bvhlab_profile')!r}, expected {profile!r}")
    return context


def _rows(path: Path, benchmarks: list, context: dict) -> list[dict]:
    rows = []
    for b in benchmarks:
        if not isinstance(b, dict) or b.get("run_type") != "iteration":
            continue
        name = str(b.get("run_name", b.get("name", "?")))
        if b.get("error_occurred"):
            raise LoadError(f"{path}: benchmark {name} failed: {b.get('error_message', '')}")
        try:
            family, fields = parse_name(name)
            row = {"family": family, "name": name.removesuffix("/manual_time").removesuffix("/real_time")}
            row.update(fields)
            row.update(repetition=int(b["repetition_index"]), repetitions=int(b["repetitions"]),
                       iterations=int(b["iterations"]))
            scale = UNIT_SECONDS[b["time_unit"]]
            row["seconds"] = float(b["real_time"]) * scale
            row["cpu_seconds"] = float(b["cpu_time"]) * scale
        except (KeyError, ValueError, TypeError) as e:
            raise LoadError(f"{path}: benchmark {name} is malformed ({e})") from None
        for key, value in b.items():
            if key not in RUN_KEYS and key not in row and isinstance(value, (int, float)):
                row[key] = float(value)
        rows.append(row)
    return rows


def _check_repetitions(path: Path, df: pd.DataFrame) -> None:
    for name, group in df.groupby("name", sort=False):
        want = int(group["repetitions"].iloc[0])
        if group["repetition"].nunique() != want or len(group) != want:
            raise LoadError(f"{path}: benchmark {name} has {len(group)} of {want} repetitions")


def _field_text(value: object) -> str:
    """A field's value as it is written in a name: 1000, not 1000.0 (a column mixing families
    holds NaN for the family without the field, so its numbers are floats)."""
    if isinstance(value, float) and value.is_integer():
        return str(int(value))
    return str(value)


def _missing_name(template: str, values: dict) -> str:
    family, fields = parse_name(template)
    fields.update({k: _field_text(v) for k, v in values.items()})
    return "/".join([family] + [f"{k}:{v}" for k, v in fields.items()])


def _configurations(group: pd.DataFrame, fields: dict) -> pd.DataFrame:
    """One column `config` naming each row's fields other than n, for a nested grid."""
    others = [k for k in fields if k != "n"]
    out = group.copy()
    out["config"] = out[others].astype(str).agg("/".join, axis=1) if others else ""
    return out


def _check_grid(path: Path, df: pd.DataFrame, nested: bool = False) -> None:
    """Within a family every combination of the fields that vary must be present; in a nested
    experiment, every configuration at every N."""
    for family, group in df.groupby("family", sort=False):
        _, fields = parse_name(group["name"].iloc[0])
        if nested and "n" in fields:
            group = _configurations(group, fields)
            fields = {"config": "", "n": 0}
        varying = [k for k in fields if group[k].nunique() > 1]
        if not varying:
            continue
        have = set(map(tuple, group[varying].drop_duplicates().itertuples(index=False)))
        for combo in itertools.product(*(sorted(group[k].unique(), key=str) for k in varying)):
            if combo not in have:
                values = dict(zip(varying, combo))
                template = group["name"].iloc[0]
                if "config" in values:
                    template = group.loc[group["config"] == values.pop("config"), "name"].iloc[0]
                missing = _missing_name(template, values)
                raise LoadError(f"{path}: benchmark {missing} missing")


def _check_expected(path: Path, df: pd.DataFrame, experiment: str) -> None:
    for family, want in REQUIRED.get(experiment, []):
        rows = df[df["family"] == family]
        for key, value in want.items():
            rows = rows[rows[key] == value] if key in rows else rows.iloc[0:0]
        if rows.empty:
            pattern = "/".join([family] + [f"{k}:{v}" for k, v in want.items()])
            raise LoadError(f"{path}: benchmark {pattern} missing")
    for family, counters in REQUIRED_COUNTERS.get(experiment, {}).items():
        rows = df[df["family"] == family]
        for counter in counters:
            bad = rows[rows[counter].isna()] if counter in rows else rows
            if not bad.empty:
                raise LoadError(f"{path}: benchmark {bad['name'].iloc[0]} lacks counter {counter}")
    if experiment in MATCHED:
        first, second, keys = MATCHED[experiment]
        a, b = df[df["family"] == first], df[df["family"] == second]
        if a.empty or b.empty:
            return
        for src, dst in ((a, b), (b, a)):
            have = set(map(tuple, dst[list(keys)].drop_duplicates().itertuples(index=False)))
            for combo in src[list(keys)].drop_duplicates().itertuples(index=False):
                if tuple(combo) not in have:
                    template = dst["name"].iloc[0]
                    missing = _missing_name(template, dict(zip(keys, combo)))
                    raise LoadError(f"{path}: benchmark {missing} missing")


def load_file(path: Path, experiment: str | None = None, profile: str | None = None,
              host: str | None = None) -> Loaded:
    """Reads one results file; raises LoadError naming the file (and benchmark) on any problem."""
    path = Path(path)
    data = _read_json(path)
    context = _context(path, data, experiment, profile)
    name = str(context["bvhlab_experiment"])
    rows = _rows(path, data["benchmarks"], context)
    if not rows:
        raise LoadError(f"{path}: no benchmark repetitions in the file")
    df = pd.DataFrame(rows)
    _check_repetitions(path, df)
    grid = df
    if name in SHORTER and SHORTER[name][0] in df:
        key, values = SHORTER[name]
        grid = df[~df[key].isin(values)]
    _check_grid(path, grid, nested=name in NESTED)
    _check_expected(path, df, name)
    df.insert(0, "experiment", name)
    df.insert(1, "host", host or str(context.get("host_name", "unknown")))
    df.insert(2, "profile", str(context.get("bvhlab_profile", "unknown")))
    for key in ROW_CONTEXT:
        df[key] = str(context.get(key, "unknown"))
    df["file"] = str(path)
    return Loaded(name, path, df, context)


def load_host(results: Path, host: str, profile: str) -> HostResults:
    """Every results file of one host and profile. A missing or empty folder is a LoadError."""
    folder = paths.host_dir(Path(results), host, profile)
    if not folder.is_dir():
        raise LoadError(f"{folder}: no such results folder")
    files = paths.experiment_files(folder)
    if not files:
        raise LoadError(f"{folder}: no results files in the folder")
    out = HostResults(host, profile, folder)
    for path in files:
        loaded = load_file(path, experiment=path.stem, profile=profile, host=host)
        out.files[loaded.experiment] = loaded
    return out


def load_all_hosts(results: Path, profile: str) -> dict[str, HostResults]:
    """Every host under results/ with results of this profile: others' beside ours."""
    return {h: load_host(Path(results), h, profile) for h in paths.hosts(Path(results), profile)}
