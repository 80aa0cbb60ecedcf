"""bvhlab-render stopped while it writes: SIGINT, SIGTERM and SIGHUP remove its temporaries and
end it by the signal, the previous outputs byte for byte; a SIGKILL leaves a temporary under a
recognisable name (".NAME.bvhlab-tmp.PID"), which the next run writing that output removes once
its process is dead, and only then."""
from __future__ import annotations

import os
import signal
import subprocess
from pathlib import Path
from typing import Callable

import pytest

from faults import sandbox
from faults.render_case import (SLOW_WRITE, TEMP_MARK, assert_intact, command, previous,
                                render, requires_render, temps)

pytestmark = requires_render


def writing(folder: Path) -> Callable[[], bool]:
    """True once the run has a temporary in `folder`: it is writing its outputs."""
    return lambda: bool(temps([p.name for p in folder.iterdir()]))


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGINT, signal.SIGHUP])
def test_a_signal_while_writing_removes_the_temporary(tmp_path: Path, signum: int) -> None:
    previous(tmp_path, "good.png")
    before = sandbox.listing(tmp_path)
    outcome = sandbox.run_and_signal_when(command(*SLOW_WRITE, "--out", tmp_path / "good.png"),
                                          signum, writing(tmp_path))
    assert outcome.status == -signum, outcome.stderr
    assert outcome.stdout == ""
    assert_intact(before, sandbox.listing(tmp_path))


def test_a_signal_while_writing_two_outputs_removes_both_temporaries(tmp_path: Path) -> None:
    previous(tmp_path, "good.png", "tree.png")
    before = sandbox.listing(tmp_path)
    outcome = sandbox.run_and_signal_when(
        command(*SLOW_WRITE, "--out", tmp_path / "good.png", "--hierarchy", tmp_path / "tree.png"),
        signal.SIGTERM, writing(tmp_path))
    assert outcome.status == -signal.SIGTERM, outcome.stderr
    assert_intact(before, sandbox.listing(tmp_path))


def dead_pid() -> int:
    """A pid no process has now: a child's, reaped."""
    child = subprocess.Popen(["true"])
    child.wait()
    return child.pid


def test_a_killed_run_leaves_a_recognisable_temporary_that_the_next_run_removes(
        tmp_path: Path) -> None:
    previous(tmp_path, "good.png")
    before = sandbox.listing(tmp_path)
    killed = sandbox.run_and_signal_when(command(*SLOW_WRITE, "--out", tmp_path / "good.png"),
                                         signal.SIGKILL, writing(tmp_path))
    assert killed.status == -signal.SIGKILL
    left = temps([p.name for p in tmp_path.iterdir()])
    assert len(left) == 1 and left[0].startswith(".good.png" + TEMP_MARK), left
    assert not os.path.exists(f"/proc/{left[0].rsplit('.', 1)[1]}")  # its process is dead
    assert sandbox.listing(tmp_path)["good.png"] == before["good.png"]
    again = render("--spheres", "100", "--out", tmp_path / "good.png")
    assert again.status == 0, again.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["good.png"]


def test_only_the_temporaries_of_dead_processes_are_removed(tmp_path: Path) -> None:
    previous(tmp_path, "good.png")
    stale = tmp_path / f".good.png{TEMP_MARK}{dead_pid()}"
    alive = tmp_path / f".good.png{TEMP_MARK}{os.getpid()}"
    other = tmp_path / f".other.png{TEMP_MARK}{dead_pid()}"
    for path in (stale, alive, other):
        path.write_bytes(b"partial")
    outcome = render("--spheres", "100", "--out", tmp_path / "good.png")
    assert outcome.status == 0, outcome.stderr
    assert not stale.exists()
    assert alive.read_bytes() == b"partial" and other.read_bytes() == b"partial"
