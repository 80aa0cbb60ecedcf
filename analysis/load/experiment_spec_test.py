"""load.experiment_spec: an experiment file that cannot be used is a one-line LoadError naming it."""
from __future__ import annotations

import json
import shutil

import pytest

from analysis.conftest import EXPERIMENTS
from analysis.load.errors import LoadError, ReadError
from analysis.load.experiment_spec import profile_args


@pytest.fixture
def specs(tmp_path):
    dst = tmp_path / "experiments"
    shutil.copytree(EXPERIMENTS, dst)
    return dst


def test_the_profile_args_of_a_good_file(specs):
    assert profile_args(specs, "traversal", "quick")["spheres"]


@pytest.mark.parametrize("write", [
    lambda f: f.write_text(f.read_text()[:30]),         # truncated
    lambda f: f.write_bytes(b"\x80\x81\x82"),           # not text
    lambda f: f.write_text(json.dumps([1, 2])),         # not an object
    lambda f: f.write_text(json.dumps({"name": "traversal"})),  # fields missing
    lambda f: (f.unlink(), f.mkdir()),                  # a folder in its place
    lambda f: f.unlink(),                               # gone
])
def test_a_broken_experiment_file_is_one_line_naming_it(specs, write):
    f = specs / "traversal.json"
    write(f)
    with pytest.raises(LoadError) as e:
        profile_args(specs, "traversal", "quick")
    assert str(e.value).startswith(f"{f}: ") and "\n" not in str(e.value)


def test_an_unreadable_experiment_file_is_a_read_error(specs, monkeypatch):
    f = specs / "traversal.json"

    def refuse(self, *args, **kwargs):
        raise PermissionError(13, "Permission denied", str(self))
    monkeypatch.setattr(type(f), "read_text", refuse)
    monkeypatch.setattr(type(f), "read_bytes", refuse)
    with pytest.raises(ReadError, match=f"^{f}: "):
        profile_args(specs, "traversal", "quick")
