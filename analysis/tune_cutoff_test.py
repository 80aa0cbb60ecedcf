"""python3 -m analysis.tune_cutoff: the tuned.json it writes, and nothing on a bad file."""
from __future__ import annotations

import json

from analysis import tune_cutoff
from analysis.conftest import EXPERIMENTS, QUICK


def test_main_writes_tuned_json(tmp_path, capsys):
    out = tmp_path / "tuned.json"
    assert tune_cutoff.main([str(QUICK / "insertion_cutoff.json"), "--out", str(out),
                             "--experiments", str(EXPERIMENTS)]) == 0
    data = json.loads(out.read_text())
    assert data["bvhlab_schema"] == "1" and data["kind"] == "tuned_cutoff"
    assert isinstance(data["cutoff"], int) and data["cutoff"] in data["indistinguishable"]
    assert "cutoff" in capsys.readouterr().out
    assert [p.name for p in tmp_path.iterdir()] == ["tuned.json"]


def test_main_on_a_bad_file_writes_nothing(tmp_path, capsys):
    bad = tmp_path / "insertion_cutoff.json"
    bad.write_text("{")
    assert tune_cutoff.main([str(bad)]) == 1
    assert not (tmp_path / "tuned.json").exists()
    err = capsys.readouterr().err.strip()
    assert err.startswith("tune_cutoff: ") and str(bad) in err and "\n" not in err


def test_main_checks_the_grid_against_the_experiment_file(tmp_path, capsys):
    """The repository's experiment file asks for cutoffs the trimmed fixture was not run with."""
    assert tune_cutoff.main([str(QUICK / "insertion_cutoff.json"), "--out", str(tmp_path / "t.json")]) == 1
    err = capsys.readouterr().err
    assert "measured with --cutoffs 2,8,16,128, but the experiment file asks for" in err
    assert not (tmp_path / "t.json").exists()
