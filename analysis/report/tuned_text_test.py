"""The tuned breakpoint in the report: never a tuned file of another run shown as these results'
conclusion; a confirmation run, when there is one, reaches claim (c)."""
from __future__ import annotations

import json
import shutil

from analysis.claims.cutoff import CONFIRM_FRAME, claim_c
from analysis.conftest import EXPERIMENTS, RESULTS
from analysis.report.inputs import load_inputs
from analysis.report.tuned_text import NONE, current_cutoff, tuned_lines

NOT_FROM = "**It was not made from the insertion_cutoff results shown here**"


def _inputs(results, tmp_path):
    return load_inputs(results, "vm", "vm", "quick", tmp_path / "out", tmp_path / "images",
                       EXPERIMENTS)


def _tuned(results, **changes) -> None:
    path = results / "vm" / "tuned.json"
    data = json.loads(path.read_text())
    data.update(changes)
    path.write_text(json.dumps(data))


def _of_the_results_shown(results) -> None:
    """The tuned fixture made the sweep of the quick insertion_cutoff fixture: its commit and
    date, whichever run the fixtures were last made from."""
    sweep = json.loads((results / "vm" / "quick" / "insertion_cutoff.json").read_text())
    _tuned(results, git_commit=sweep["context"]["git_commit"], date=sweep["context"]["date"])


def test_a_tuned_file_of_the_results_shown_is_marked(tmp_path):
    results = tmp_path / "results"
    shutil.copytree(RESULTS, results)
    _of_the_results_shown(results)
    inp = _inputs(results, tmp_path)
    text = " ".join(tuned_lines(inp))
    assert text.startswith("**Tuned breakpoint** (") and NOT_FROM not in text
    assert f"at commit `{inp.tuned['git_commit']}`" in text
    assert "predates the confirmation run" in text  # the fixture's was picked on one sweep
    assert current_cutoff(inp) == inp.tuned["cutoff"]


def test_a_tuned_file_of_another_commit_is_said_so_and_not_marked(tmp_path):
    results = tmp_path / "results"
    shutil.copytree(RESULTS, results)
    _tuned(results, git_commit="0123abc")
    inp = _inputs(results, tmp_path)
    text = " ".join(tuned_lines(inp))
    assert NOT_FROM in text and "commit `0123abc`, not the results' `" in text
    assert current_cutoff(inp) is None


def test_a_tuned_file_of_another_profile_or_run_is_said_so(tmp_path):
    results = tmp_path / "results"
    shutil.copytree(RESULTS, results)
    _of_the_results_shown(results)
    _tuned(results, profile="full")
    assert "profile *full*, not *quick*" in " ".join(tuned_lines(_inputs(results, tmp_path)))
    _tuned(results, profile="quick", date="2020-01-01T00:00:00+00:00")
    inp = _inputs(results, tmp_path)
    assert "the run of 2020-01-01T00:00:00+00:00, not the one shown" in " ".join(tuned_lines(inp))
    assert current_cutoff(inp) is None


def test_a_confirmed_decision_is_told(tmp_path):
    results = tmp_path / "results"
    shutil.copytree(RESULTS, results)
    _tuned(results, cutoff=8, decision="default", winner=16, default=8, equivalent=[8, 16],
           reason="on the confirmation run 16 does not beat 8 by more than the 2% margin",
           confirmation={"ratio": 0.99, "ratio_ci": [0.97, 1.01], "best": 16},
           confirm_source="c.json", confirm_git_commit="abc", confirm_date="d")
    text = " ".join(tuned_lines(_inputs(results, tmp_path)))
    assert "The sweep's winner was 16; on the confirmation run (`c.json`, commit `abc`" in text
    assert "16 ÷ 8 = 0.990× [0.970, 1.010], so on the confirmation run 16 does not beat 8" in text
    assert "Equivalent within the margin to that run's best, 16: 8, 16." in text


def test_no_tuned_file(tmp_path):
    results = tmp_path / "results"
    shutil.copytree(RESULTS, results)
    (results / "vm" / "tuned.json").unlink()
    assert tuned_lines(_inputs(results, tmp_path)) == [NONE, ""]


def test_a_confirmation_run_reaches_claim_c(tmp_path):
    results = tmp_path / "results"
    shutil.copytree(RESULTS, results)
    assert _inputs(results, tmp_path).frames[CONFIRM_FRAME] is None
    confirm = results / "vm" / "quick" / "confirm"
    confirm.mkdir()
    shutil.copy(results / "vm" / "quick" / "insertion_cutoff.json", confirm)
    frames = _inputs(results, tmp_path).frames
    assert frames[CONFIRM_FRAME] is not None
    assert "On the confirmation run of `make tune-cutoff`" in claim_c(frames).sentence


def test_an_unusable_confirmation_run_is_left_out_with_a_warning(tmp_path):
    results = tmp_path / "results"
    shutil.copytree(RESULTS, results)
    confirm = results / "vm" / "quick" / "confirm"
    confirm.mkdir()
    (confirm / "insertion_cutoff.json").write_text("{")
    inp = _inputs(results, tmp_path)
    assert inp.confirm is None and inp.frames[CONFIRM_FRAME] is None
    assert [line for line in inp.skipped if "confirm" in line] == [
        f"{confirm / 'insertion_cutoff.json'}: not valid JSON, truncated? (Expecting property "
        "name enclosed in double quotes at line 1); the confirmation run is left out"]
