"""python3 -m analysis.tune_cutoff: a breakpoint picked on the sweep is written only when a run of
its own confirms it beats 8 by the margin; nothing is written on a bad file or without --out."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from analysis import tune_cutoff
from analysis.conftest import EXPERIMENTS, QUICK
from analysis.load.benchmark_file import SCHEMA
from analysis.load.names import parse_name
from analysis.load.tuned import load_tuned

SWEEP_FACTORS = {2: 1.10, 8: 1.00, 16: 0.90, 128: 1.40}  # the sweep: 16 wins clearly


def _run(folder: Path, factors: dict[int, float], hour: str) -> Path:
    """A run of insertion_cutoff with set times: the fixture's file, its build times made
    1 ms · N/10^4 · factor(cutoff) · (1 + 0.001 · process), its processes started at `hour`
    (a run of its own)."""
    data = json.loads((QUICK / "insertion_cutoff.json").read_text())
    for p in data["bvhlab_processes"]:
        p["started"] = f"2026-12-17T{hour}:00:00+00:00"
    for b in data["benchmarks"]:
        _, f = parse_name(b["run_name"])
        ms = f["n"] / 1e4 * factors[f["cutoff"]] * (1 + 1e-3 * b["bvhlab_process"]
                                                    + 1e-4 * b["repetition_index"])
        b["real_time"] = b["cpu_time"] = ms * {"ns": 1e6, "us": 1e3, "ms": 1.0}[b["time_unit"]]
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / "insertion_cutoff.json"
    path.write_text(json.dumps(data))
    return path


def _main(sweep: Path, confirm: Path, out: Path | None) -> int:
    return tune_cutoff.main([str(sweep), "--confirm", str(confirm),
                             *(["--out", str(out)] if out else []),
                             "--experiments", str(EXPERIMENTS)])


def test_a_winner_confirmed_on_a_fresh_run_is_written(tmp_path, capsys):
    sweep = _run(tmp_path, SWEEP_FACTORS, "01")
    confirm = _run(tmp_path / "confirm", {**SWEEP_FACTORS, 16: 0.95}, "02")
    out = tmp_path / "tuned.json"
    assert _main(sweep, confirm, out) == 0
    data = json.loads(out.read_text())
    assert data["bvhlab_schema"] == SCHEMA and data["kind"] == "tuned_cutoff"
    assert data["cutoff"] == 16 and isinstance(data["cutoff"], int)
    assert data["decision"] == "adopted" and data["winner"] == 16
    assert data["confirmation"]["ratio"] == pytest.approx(0.95, rel=2e-3)
    assert data["confirm_source"] == str(confirm) and data["source"] == str(sweep)
    assert load_tuned(out)["cutoff"] == 16  # the analysis reads it as the tools do
    text = capsys.readouterr().out
    assert "decision: cutoff 16 (adopted)" in text and f"wrote {out}" in text


def test_a_winner_that_does_not_beat_8_on_the_confirmation_leaves_8(tmp_path, capsys):
    """The sweep's 10% lead of 16 is its own luck: on the fresh run 16 is within 1% of 8."""
    sweep = _run(tmp_path, SWEEP_FACTORS, "01")
    confirm = _run(tmp_path / "confirm", {**SWEEP_FACTORS, 16: 0.99}, "02")
    out = tmp_path / "tuned.json"
    assert _main(sweep, confirm, out) == 0
    data = json.loads(out.read_text())
    assert data["winner"] == 16 and data["cutoff"] == 8 and data["decision"] == "default"
    assert "does not beat 8" in data["reason"]
    assert data["equivalent"] == [8, 16]  # within 2% of the confirmation's best
    assert "decision: cutoff 8 (the default)" in capsys.readouterr().out


def test_without_out_the_decision_is_printed_and_nothing_written(tmp_path, capsys):
    sweep = _run(tmp_path, SWEEP_FACTORS, "01")
    confirm = _run(tmp_path / "confirm", {**SWEEP_FACTORS, 16: 0.95}, "02")
    before = sorted(p.name for p in tmp_path.rglob("*"))
    assert _main(sweep, confirm, None) == 0
    assert sorted(p.name for p in tmp_path.rglob("*")) == before
    text = capsys.readouterr().out
    assert "decision: cutoff 16" in text and "no tuned file written" in text


@pytest.mark.parametrize("same", ["the file", "a copy"])
def test_a_confirmation_of_the_same_processes_is_refused(tmp_path, capsys, same):
    sweep = _run(tmp_path, SWEEP_FACTORS, "01")
    confirm = sweep if same == "the file" else _run(tmp_path / "confirm", SWEEP_FACTORS, "01")
    out = tmp_path / "tuned.json"
    out.write_text("previous\n")
    assert _main(sweep, confirm, out) == 2
    assert out.read_text() == "previous\n"
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "the confirmation must be a run of its own" in err


def test_the_confirmation_is_required(tmp_path, capsys):
    with pytest.raises(SystemExit) as e:
        tune_cutoff.main([str(QUICK / "insertion_cutoff.json")])
    assert e.value.code == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("tune_cutoff: ") and "--confirm" in err and "\n" not in err


def test_a_bad_file_writes_nothing(tmp_path, capsys):
    bad = tmp_path / "insertion_cutoff.json"
    bad.write_text("{")
    assert _main(bad, _run(tmp_path / "confirm", SWEEP_FACTORS, "02"), tmp_path / "t.json") == 2
    assert not (tmp_path / "t.json").exists()
    err = capsys.readouterr().err.strip()
    assert err.startswith("tune_cutoff: ") and str(bad) in err and "\n" not in err


def test_the_grid_is_checked_against_the_experiment_file(tmp_path, capsys):
    """The repository's experiment file asks for cutoffs the trimmed fixture was not run with."""
    confirm = _run(tmp_path / "confirm", SWEEP_FACTORS, "02")
    assert tune_cutoff.main([str(QUICK / "insertion_cutoff.json"), "--confirm", str(confirm),
                             "--out", str(tmp_path / "t.json")]) == 2
    assert "measured with --cutoffs 2,8,16,128, but the experiment file asks for" in \
        capsys.readouterr().err
    assert not (tmp_path / "t.json").exists()
