"""load.machine.load_replicate: the replicate folder, when there is one, checked as the first run
is; its processes are its own."""
from __future__ import annotations

import json
import shutil

import pytest

from analysis.conftest import EXPERIMENTS, QUICK
from analysis.load import paths
from analysis.load.errors import LoadError
from analysis.load.machine import load_machine, load_replicate


def test_no_folder_or_an_empty_one_is_no_replicate(tmp_path):
    shutil.copytree(QUICK, tmp_path / "vm" / "quick")
    assert load_replicate(tmp_path, "vm", "quick", EXPERIMENTS) is None
    paths.replicate_dir(tmp_path, "vm", "quick").mkdir()
    assert load_replicate(tmp_path, "vm", "quick", EXPERIMENTS) is None


def test_a_replicate_loads_with_processes_of_its_own(tmp_path):
    shutil.copytree(QUICK, tmp_path / "vm" / "quick")
    folder = paths.replicate_dir(tmp_path, "vm", "quick")
    assert folder == tmp_path / "vm" / "quick" / "replicate"
    assert paths.replicate_dir(tmp_path, "vm", "full") == tmp_path / "vm" / "replicate"
    folder.mkdir()
    shutil.copy(QUICK / "traversal.json", folder)
    again = load_replicate(tmp_path, "vm", "quick", EXPERIMENTS)
    first = load_machine(tmp_path, "vm", "quick", EXPERIMENTS)
    assert list(again.files) == ["traversal"] and again.folder == folder
    assert set(first.files) > {"traversal"}  # the replicate's folder is not the first run's
    assert not set(again.frame("traversal").index) & set(first.frame("traversal").index)


def test_a_broken_replicate_file_is_a_load_error(tmp_path):
    shutil.copytree(QUICK, tmp_path / "vm" / "quick")
    folder = paths.replicate_dir(tmp_path, "vm", "quick")
    folder.mkdir()
    data = json.loads((QUICK / "traversal.json").read_text())
    data["context"]["bvhlab_profile"] = "full"
    (folder / "traversal.json").write_text(json.dumps(data))
    with pytest.raises(LoadError, match="replicate/traversal.json: profile is 'full'"):
        load_replicate(tmp_path, "vm", "quick", EXPERIMENTS)
