"""experiments/run.py with the build's real binaries ($BVHLAB_BIN, skipped without them): a
shipped experiment, cut down to a few seconds, runs end to end into a file the runner's own
check accepts; and a SIGTERM mid-run leaves no process and the previous file as it was."""
from __future__ import annotations

import json
import os
import shutil
import signal
import sys
import time
from pathlib import Path

import pytest

from faults import sandbox
from faults.lab import PREVIOUS, REPO, RUN_PY, refused

sys.path.insert(0, str(REPO / "experiments"))
from host_rule import PROBE_COUNTERS, TOGETHER  # noqa: E402
from results_check import check_results  # noqa: E402
from spec import load_experiment  # noqa: E402

BIN = os.environ.get("BVHLAB_BIN")
# experiment: its quick profile's args, fewer, and a line the runner passes on mid-run
CASES = {
    "process_times": ({"spheres": [1, 10, 100]}, "== experiment 2 of 2"),  # its first process done
    "split_axis": ({"spheres": [10000], "builders": ["homework", "longest_axis"]},
                   "verifying every variant"),
}


def setting(tmp_path: Path, name: str) -> tuple[list[str], Path]:
    shipped = json.loads((REPO / "experiments" / f"{name}.json").read_text())
    source = Path(BIN or "/nonexistent") / shipped["binary"]
    if not BIN or not source.is_file():
        pytest.skip(f"needs {shipped['binary']} in $BVHLAB_BIN ({BIN or 'unset'})")
    (tmp_path / "bin").mkdir()
    shutil.copy2(source, tmp_path / "bin" / shipped["binary"])  # its path names this test's
    shipped["profiles"]["quick"]["args"] = CASES[name][0]
    experiment = tmp_path / "experiments" / f"{name}.json"
    experiment.parent.mkdir()
    experiment.write_text(json.dumps(shipped))
    results = tmp_path / "results"
    results.mkdir()
    (results / shipped["output"]).write_bytes(PREVIOUS)
    return [sandbox.PYTHON, str(RUN_PY), str(experiment), "--profile", "quick",
            "--bin", str(tmp_path / "bin"), "--results", str(results),
            "--lock", str(tmp_path / "measure.lock")], experiment


def still_running(folder: Path, seconds: float = 30) -> list[int]:
    """Processes started from `folder` that live on (a SIGKILL is sent before it lands)."""
    deadline = time.monotonic() + seconds
    while (found := running_from(folder)) and time.monotonic() < deadline:
        time.sleep(0.05)
    return found


def running_from(folder: Path) -> list[int]:
    found = []
    for entry in Path("/proc").iterdir():
        try:
            if entry.name.isdigit() and str(folder) in (entry / "cmdline").read_text():
                found.append(int(entry.name))
        except OSError:
            continue
    return found


@pytest.mark.parametrize("name", sorted(CASES))
def test_a_real_quick_experiment_runs_end_to_end(tmp_path: Path, name: str) -> None:
    command, experiment = setting(tmp_path, name)
    done = sandbox.run_with_file_limit(command, 1 << 30, timeout=600)
    assert done.status == 0, done.stderr
    exp = load_experiment(experiment)
    written = tmp_path / "results" / exp.output
    check_results(written, exp, "quick")
    assert sorted(os.listdir(tmp_path / "results")) == [exp.output]
    data = json.loads(written.read_text())
    assert len({e["bvhlab_process"] for e in data["benchmarks"]}) >= exp.profiles["quick"].processes
    if exp.kind == "benchmark":  # the host probe's counters, which tell a disturbed repetition
        assert all(k in e for e in data["benchmarks"] for k in (*PROBE_COUNTERS, TOGETHER))


@pytest.mark.parametrize("name", sorted(CASES))
def test_a_real_binary_signalled_mid_run_leaves_nothing(tmp_path: Path, name: str) -> None:
    command, experiment = setting(tmp_path, name)
    outcome = sandbox.run_and_signal(command, signal.SIGTERM, CASES[name][1], timeout=600)
    refused(outcome, 128 + signal.SIGTERM, "interrupted by SIGTERM")
    assert still_running(tmp_path / "bin") == []
    output = load_experiment(experiment).output
    assert sorted(os.listdir(tmp_path / "results")) == [output]
    assert (tmp_path / "results" / output).read_bytes() == PREVIOUS
