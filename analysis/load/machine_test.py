"""load.machine: every file of a machine, all machines, and the committed machine."""
from __future__ import annotations

import pytest

from analysis.conftest import EXPERIMENTS, RESULTS
from analysis.load.errors import LoadError
from analysis.load.machine import (committed_machine, load_all_machines, load_machine,
                                   machine_to_report)


def test_quick_fixture_loads_every_experiment():
    res = load_machine(RESULTS, "vm", "quick", EXPERIMENTS)
    assert set(res.files) == {"homework_table", "insertion_cutoff", "partition_vs_sort",
                              "power_of_two", "split_axis", "slab_test", "traversal",
                              "embree", "modern_trees", "threads", "scene_families"}
    assert res.context["bvhlab_experiment"] == "homework_table"
    assert res.registries("traversal").traversals[:4] == ("ordered_axis", "ordered_entry", "stack",
                                                         "recursive")


def test_all_machines_are_found():
    assert sorted(load_all_machines(RESULTS, "quick", EXPERIMENTS)) == ["lab", "vm"]
    assert load_all_machines(RESULTS, "full", EXPERIMENTS) == {}


def test_missing_or_empty_folder(tmp_path):
    with pytest.raises(LoadError, match="no such results folder"):
        load_machine(tmp_path, "nohost", "quick")
    (tmp_path / "h" / "quick").mkdir(parents=True)
    with pytest.raises(LoadError, match="no results files"):
        load_machine(tmp_path, "h", "quick")


def test_the_committed_machine_stands_in_for_one_without_results(tmp_path):
    assert committed_machine(RESULTS) == "vm"
    assert machine_to_report(RESULTS, "lab", "quick") == "lab"
    assert machine_to_report(RESULTS, "elsewhere", "quick") == "vm"
    with pytest.raises(LoadError, match="COMMITTED: cannot be read"):
        machine_to_report(tmp_path, "elsewhere", "quick")
    (tmp_path / "COMMITTED").write_text("two words\n")
    with pytest.raises(LoadError, match="must hold one machine name"):
        committed_machine(tmp_path)
