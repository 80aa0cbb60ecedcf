"""The Makefile against hostile goals and variables: no text a user gives make reaches a shell
to be read as a command. Each is run for real (not only -n) on a copy of the Makefile whose
`build` is never remade, with a marker command that must not run."""
from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
MARKER = "hostile-marker"


@pytest.fixture
def copy(tmp_path: Path) -> Path:
    shutil.copy2(REPO / "Makefile", tmp_path / "Makefile")
    (tmp_path / "experiments").mkdir()
    for spec in (REPO / "experiments").glob("*.json"):
        shutil.copy2(spec, tmp_path / "experiments" / spec.name)
    return tmp_path


def _make(folder: Path, *args: str, dry: bool = False) -> subprocess.CompletedProcess:
    # -o build -o deps: taken as made, so a recipe that takes the goal is reached at once.
    cmd = ["make", "--no-print-directory", "-o", "build", "-o", "deps", *(["-n"] if dry else []),
           *args]
    return subprocess.run(cmd, cwd=folder, capture_output=True, text=True, timeout=120,
                          env={"PATH": "/usr/bin:/bin", "MACHINE": "vm"})


HOSTILE_GOALS = [
    f"bench-x;touch {MARKER};:",
    f"bench-homework_table;touch {MARKER};:",
    f"bench-homework_table ;touch {MARKER}",
    f"bench-$(touch {MARKER})",
    f"bench-`touch {MARKER}`",
    f"bench-x\ntouch {MARKER}",
    f"x;touch {MARKER};/bench-homework_table",
    "bench-%",
]


@pytest.mark.parametrize("goal", HOSTILE_GOALS)
def test_a_hostile_bench_goal_runs_nothing(copy: Path, goal: str):
    done = _make(copy, goal)
    assert done.returncode != 0
    assert not (copy / MARKER).exists(), done.stderr
    assert "no experiment named" in done.stderr or "No rule to make target" in done.stderr
    assert not (copy / "results").exists()  # and measured nothing
    dry = _make(copy, goal, dry=True)
    assert dry.returncode != 0 and "experiments/run.py" not in dry.stdout


def test_a_known_experiment_still_runs_quoted(copy: Path):
    done = _make(copy, "bench-homework_table", dry=True)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip().endswith("--results 'results/vm' 'experiments/homework_table.json'")


@pytest.mark.parametrize("machine", [f"$$(touch$$IFS'{MARKER}')", f"`touch$$IFS'{MARKER}'`",
                                     f"x;touch$$IFS'{MARKER}';:"])
def test_a_hostile_machine_is_one_quoted_word(copy: Path, machine: str):
    done = _make(copy, "help", f"MACHINE={machine}")
    assert done.returncode == 0, done.stderr
    assert not (copy / MARKER).exists()
    shown = machine.replace("$$", "$")
    assert f"(now {shown})" in done.stdout
    dry = _make(copy, "analysis", f"MACHINE={machine}", dry=True)
    assert "--machine '" + shown.replace("'", "'\\''") + "'" in dry.stdout
    assert not (copy / MARKER).exists()


def test_a_machine_of_two_words_or_a_path_is_refused(copy: Path):
    for machine in ("two words", "a/b"):
        done = _make(copy, "help", f"MACHINE={machine}")
        assert done.returncode != 0 and "MACHINE must be one word" in done.stderr
