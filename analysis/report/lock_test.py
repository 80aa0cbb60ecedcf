"""report.lock: a second report run on the same output folder waits for the first, saying which
run holds the lock; a lock that cannot be taken is an OSError naming its file."""
from __future__ import annotations

import os
import threading
from pathlib import Path

import pytest

from analysis.report.lock import caller, lock_file, reporting

PATIENCE = 120.0  # seconds; only a broken lock waits this long


def test_the_lock_sits_beside_the_output_folder(tmp_path: Path):
    assert lock_file(tmp_path / "reports" / "quick") == tmp_path / "reports" / ".quick.report.lock"
    assert lock_file(tmp_path / "reports") == tmp_path / ".reports.report.lock"


def test_the_holder_names_itself_by_the_make_goal_or_its_command(monkeypatch):
    monkeypatch.setenv("BVHLAB_CALLER", "make analysis PROFILE=full MACHINE=vm")
    assert caller(["--out", "x"]) == "make analysis PROFILE=full MACHINE=vm"
    monkeypatch.delenv("BVHLAB_CALLER")
    assert caller(["--out", "a b"]) == "python3 -m analysis.report --out 'a b'"


def test_a_second_run_waits_and_says_who_holds_the_lock(tmp_path: Path):
    out = tmp_path / "reports"
    said: list[str] = []
    waiting, done = threading.Event(), threading.Event()

    def say(text: str) -> None:
        said.append(text)
        waiting.set()

    def second() -> None:
        with reporting(out, "the second run", say):
            done.set()

    with reporting(out, "the first run", lambda text: pytest.fail(text)):
        thread = threading.Thread(target=second)
        thread.start()
        assert waiting.wait(PATIENCE), "the second run did not say it waits"
        assert not done.is_set()
        assert lock_file(out).read_text().endswith(": the first run\n")
    thread.join(PATIENCE)
    assert done.is_set()
    assert said[0].startswith("waiting: ")
    assert f"{lock_file(out)} (pid {os.getpid()}, since " in said[0]
    assert said[0].endswith(": the first run)")
    assert lock_file(out).read_text() == ""  # released: it names no holder


def test_a_lock_that_cannot_be_taken_names_its_file(tmp_path: Path):
    (tmp_path / "file").write_text("")
    out = tmp_path / "file" / "reports"
    with pytest.raises(OSError, match=f"^{lock_file(out)}: cannot take the report lock "):
        with reporting(out, "a run", print):
            pass
