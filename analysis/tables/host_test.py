"""tables.host: per experiment, the processes, what the host disturbed, the spread."""
from __future__ import annotations

import math

import numpy as np
import pandas as pd

from analysis.conftest import QUICK
from analysis.load.benchmark_file import load_file
from analysis.tables import host


def _by_process(values: list[list[float]]) -> pd.DataFrame:
    rows = [{"name": "BM_X", "seconds": v} for k, vs in enumerate(values) for v in vs]
    labels = [f"f#{k}" for k, vs in enumerate(values) for _ in vs]
    return pd.DataFrame(rows, index=pd.Index(labels, name="process"))


def test_the_spread_within_and_between_processes_is_told_apart():
    # Each process repeats itself exactly; the processes differ by a fifth.
    within, between = host.spreads(_by_process([[1.0, 1.0, 1.0], [1.2, 1.2, 1.2]]))
    assert within == 0.0
    assert math.isclose(between, 0.2 / 1.1 / math.sqrt(2), rel_tol=1e-9)


def test_every_quick_fixture_has_a_row_with_its_processes():
    loaded = load_file(QUICK / "traversal.json")
    t = host.table({"traversal": loaded})
    assert list(t["experiment"]) == ["traversal"]
    assert t["processes"].iloc[0] == sum(p["status"] == "kept" for p in loaded.processes)
    text = host.markdown(t)
    assert text.startswith("| experiment | processes (run again) |") and "| traversal |" in text


def test_a_file_without_the_probe_says_so():
    loaded = load_file(QUICK / "process_times.json")
    row = host.row(loaded)
    assert math.isnan(row["disturbed"]) and math.isnan(row["together_greatest"])
    assert "no probe" in host.markdown(pd.DataFrame([row]))


def test_the_greatest_ratio_of_the_cpus_at_once_to_alone_is_shown():
    loaded = load_file(QUICK / "threads.json")
    ratio = loaded.host.columns.get_loc("host_calibration_together_ratio")
    loaded.host.iloc[:, ratio] = 1.0
    kept = np.flatnonzero(loaded.host["left_out"].to_numpy() != "replaced")
    loaded.host.iloc[kept[3], ratio] = 1.87
    row = host.row(loaded)
    assert row["together_greatest"] == 1.87
    assert "| 1.87 |" in host.markdown(pd.DataFrame([row]))
    # A replaced process's ratio is not shown, nor a ratio not measured (0).
    loaded.host.iloc[kept[0], loaded.host.columns.get_loc("left_out")] = "replaced"
    loaded.host.iloc[kept[0], ratio] = 3.0
    assert host.row(loaded)["together_greatest"] == 1.87
    loaded.host.iloc[:, ratio] = 0.0
    assert math.isnan(host.row(loaded)["together_greatest"])
    assert host.markdown(pd.DataFrame([host.row(loaded)])).rstrip().endswith("| – |")
