"""What the analysis itself needs of each experiment's results: the benchmarks its claims and
tables compare (a baseline, the configuration a claim names) and the counters it divides by.
This is the analysis's knowledge, not a copy of what the experiments measure."""
from __future__ import annotations

from pathlib import Path

import pandas as pd

from analysis.load.errors import LoadError

# (family, {field: value}) patterns each experiment's results must contain.
BENCHMARKS: dict[str, list[tuple[str, dict]]] = {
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
    "scale": [("BM_Process", {})],
    "process_times": [("BM_Process", {})],
}
COUNTERS: dict[str, dict[str, tuple[str, ...]]] = {
    "slab_test": {"BM_SlabBatch": ("pairs",), "BM_Trace": ("box_tests_per_ray", "rays")},
    "power_of_two": {"BM_Trace": ("box_tests_per_ray", "sah_cost", "thin_fraction")},
    "process_times": {"BM_Process": ("max_rss_kb", "user_seconds", "sys_seconds")},
    "scale": {"BM_Process": ("max_rss_kb", "build_seconds")},
    "scene_families": {"BM_Secondary": ("rays", "image_rays")},
}
# The experiments a report is made of, in the order their sections come.
EXPERIMENTS = tuple(e for e in BENCHMARKS if e != "process_times")


def check_needs(path: Path, df: pd.DataFrame, experiment: str) -> None:
    for family, want in BENCHMARKS.get(experiment, []):
        rows = df[df["family"] == family]
        for key, value in want.items():
            rows = rows[rows[key] == value] if key in rows else rows.iloc[0:0]
        if rows.empty:
            pattern = "/".join([family] + [f"{k}:{v}" for k, v in want.items()])
            raise LoadError(f"{path}: benchmark {pattern} missing")
    for family, counters in COUNTERS.get(experiment, {}).items():
        rows = df[df["family"] == family]
        for counter in counters:
            bad = rows[rows[counter].isna()] if counter in rows else rows
            if not bad.empty:
                raise LoadError(f"{path}: benchmark {bad['name'].iloc[0]} lacks counter {counter}")
