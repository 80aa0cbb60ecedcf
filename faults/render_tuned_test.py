"""bvhlab-render's tuned cutoff file ($BVHLAB_TUNED): a file that is wrong (out of range, 0,
not JSON, no cutoff) is refused in one line naming the file and the field, exit 2, before any
work; help, the version and the list never read it; a file that is not there is no tuning."""
from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

from faults.render_case import (IO, USAGE, assert_intact, assert_refused, previous, render,
                                requires_render)
from faults.sandbox import listing

pytestmark = requires_render


def env_naming(path: Path) -> dict[str, str]:
    return {**os.environ, "BVHLAB_TUNED": str(path)}


@pytest.mark.parametrize("text, words", [
    ('{"cutoff": 1025}', "field 'cutoff' must be a whole number from 1 to 1024, got 1025"),
    ('{"cutoff": 99999999999999999999}', "got 99999999999999999999"),
    ('{"cutoff": 0}', "field 'cutoff' must be a whole number from 1 to 1024, got 0"),
    ('{"cutoff": -4}', "got -4"),
    ('{"cutoff": 16.5}', "got 16.5"),
    ('{"cutoff": "16"}', "got \"16\""),
    ('{"kind": "tuned_cutoff"}', "field 'cutoff' is missing"),
    ('{"cutoff": 16,', "not valid JSON: line 1 column 15"),
    ("", "not valid JSON"),
    ("[16]", "must hold a JSON object"),
])
def test_a_wrong_tuned_file_is_refused_naming_it(tmp_path: Path, text: str, words: str) -> None:
    tuned = tmp_path / "tuned.json"
    tuned.write_text(text)
    previous(tmp_path, "good.png")
    before = listing(tmp_path)
    outcome = render("--spheres", "100", "--out", tmp_path / "good.png", env=env_naming(tuned))
    assert_refused(outcome, USAGE, f"tuned file {tuned}", words)
    assert "stoul" not in outcome.stderr
    assert_intact(before, listing(tmp_path))


@pytest.mark.parametrize("args", [["--help"], ["--version"], ["--list"], ["-h", "--spheres", "0"]])
def test_help_version_and_list_never_read_the_tuned_file(tmp_path: Path, args: list[str]) -> None:
    tuned = tmp_path / "tuned.json"
    tuned.write_text('{"cutoff": 99999999999999999999}')
    outcome = render(*args, env=env_naming(tuned))
    assert outcome.status == 0 and outcome.stderr == "", outcome.stderr
    assert outcome.stdout


def test_help_names_the_tuned_file_it_did_not_read(tmp_path: Path) -> None:
    tuned = tmp_path / "tuned.json"
    tuned.write_text("not json")
    text = render("--help", env=env_naming(tuned)).stdout
    assert str(tuned) in "".join(line.strip() for line in text.splitlines())


def test_a_tuned_file_that_is_not_there_is_no_tuning(tmp_path: Path) -> None:
    outcome = render("--spheres", "100", env=env_naming(tmp_path / "missing" / "tuned.json"))
    assert outcome.status == 0, outcome.stderr
    assert json.loads(outcome.stdout)["cutoff_from"] == "default"


def test_a_tuned_file_that_cannot_be_read_is_an_io_failure(tmp_path: Path) -> None:
    outcome = render("--spheres", "100", env=env_naming(tmp_path))  # a directory
    assert_refused(outcome, IO, f"tuned file {tmp_path}", "is a directory")


def test_a_good_tuned_file_is_the_default_and_the_option_wins(tmp_path: Path) -> None:
    tuned = tmp_path / "tuned.json"
    tuned.write_text('{"evidence": [{"cutoff": 1}], "cutoff": 24}')
    report = json.loads(render("--spheres", "100", env=env_naming(tuned)).stdout)
    assert (report["cutoff"], report["cutoff_from"]) == (24, "tuned")
    report = json.loads(render("--spheres", "100", "--cutoff", "4", env=env_naming(tuned)).stdout)
    assert (report["cutoff"], report["cutoff_from"]) == (4, "option")
