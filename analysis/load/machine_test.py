"""load.machine: every file of a machine, all machines, and the committed machine."""
from __future__ import annotations

import os
from pathlib import Path

import pytest

from analysis.conftest import EXPERIMENTS, RESULTS
from analysis.load.errors import LoadError, ReadError
from analysis.load.machine import (committed_machine, is_folder, load_all_machines, load_machine,
                                   machine_to_report)


def test_quick_fixture_loads_every_experiment():
    res = load_machine(RESULTS, "vm", "quick", EXPERIMENTS)
    assert set(res.files) == {"homework_table", "insertion_cutoff", "partition_vs_sort",
                              "power_of_two", "split_axis", "slab_test", "traversal",
                              "embree", "modern_trees", "threads", "scene_families",
                              "secondary", "scale"}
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


def _copy(results_copy, experiment="homework_table", machine="vm"):
    src = results_copy / machine / "quick" / f"{experiment}.json"
    stray = src.with_name("retired.json")
    stray.write_bytes(src.read_bytes())
    return stray


def test_a_file_of_an_unknown_experiment_is_left_out_and_named(results_copy):
    stray = _copy(results_copy)
    res = load_machine(results_copy, "vm", "quick", EXPERIMENTS)
    assert "retired" not in res.files and "homework_table" in res.files
    assert res.skipped == [f"{stray}: no experiment file {EXPERIMENTS / 'retired.json'}; left out"]
    lab = load_all_machines(results_copy, "quick", EXPERIMENTS)["lab"]
    assert lab.skipped == []
    # Without experiment files to check against, nothing is known to be unknown: all is read.
    with pytest.raises(LoadError, match="holds experiment 'homework_table', not 'retired'"):
        load_machine(results_copy, "vm", "quick", None)


def _refuse(monkeypatch, refused):
    real = os.scandir

    def scandir(path="."):
        if Path(path) == refused:
            raise PermissionError(13, "Permission denied", str(path))
        return real(path)
    monkeypatch.setattr(os, "scandir", scandir)


@pytest.mark.parametrize("where", [("vm", "quick"), ("lab",), ()])
def test_an_unreadable_folder_is_a_read_error_not_an_absent_one(results_copy, monkeypatch, where):
    refused = results_copy.joinpath(*where)
    _refuse(monkeypatch, refused)
    # The report asks which machine first, then loads every machine: one of them says it.
    with pytest.raises(ReadError, match=f"^{refused}: cannot be read \\(Permission denied\\)$"):
        machine_to_report(results_copy, "vm", "quick")
        load_all_machines(results_copy, "quick", EXPERIMENTS)


def test_a_missing_results_folder(tmp_path):
    with pytest.raises(LoadError, match=f"^{tmp_path / 'nowhere'}: no such results folder$"):
        machine_to_report(tmp_path / "nowhere", "vm", "quick")
    (tmp_path / "file").write_text("")
    assert not is_folder(tmp_path / "file") and not is_folder(tmp_path / "file" / "below")
