"""The report against its system: a full disk and a file-size limit while it writes, a signal
while it waits or writes, a second run at the same time. A failed run ends in one line and leaves
the previous report, byte for byte, with no temporary file; two runs at once both succeed, the
second waiting for the first and saying which run holds the lock."""
from __future__ import annotations

import json
import shlex
import signal
import subprocess
import time
from pathlib import Path

import pytest

from analysis.report.lock import lock_file, reporting
from faults import sandbox
from faults.report_case import (PROG, REPO, TREE_SCRIPT, assert_one_line, command,
                                craft_results, environment, temporaries, tree, without_lock)

POLL = 0.02  # seconds between looks at a file another process is about to write
PATIENCE = 300.0  # seconds to wait for it before calling the test failed


def _previous_report(out: Path) -> None:
    """A small previous report, so that it fits on the tiny file system, and a file of the
    user's among it that no report writes."""
    (out / "figures").mkdir(parents=True)
    (out / "tables").mkdir()
    (out / "report.md").write_text("# the previous report\n")
    (out / "report.html").write_text("<!DOCTYPE html><p>the previous report</p>\n")
    (out / "figures" / "homework.png").write_bytes(b"\x89PNG\r\n\x1a\nprevious")
    (out / "tables" / "homework.md").write_text("| previous |\n")
    (out / "notes.txt").write_text("the user's own file\n")


@pytest.fixture
def setup(tmp_path: Path) -> tuple[list[str], Path, Path]:
    results = craft_results(tmp_path)
    reports = tmp_path / "reports"
    out = reports / "quick"
    _previous_report(out)
    return command(results, out, images=tmp_path / "no-images"), reports, out


def _left_alone(reports: Path, before: dict[str, str], after: dict[str, str]) -> None:
    assert temporaries(after) == []
    assert without_lock(after) == before


@pytest.mark.parametrize("free", [0, 64 * 1024, 512 * 1024])
def test_a_full_disk_leaves_the_previous_report(setup, tmp_path: Path, free: int) -> None:
    cmd, reports, _ = setup
    before = tree(reports)
    seen = tmp_path / "seen.json"
    # The tree is taken inside the private mount, where the full file system is.
    script = (f"{shlex.join(cmd)}; status=$?; "
              f"{sandbox.PYTHON} -c {shlex.quote(TREE_SCRIPT)} {shlex.quote(str(reports))} "
              f"> {shlex.quote(str(seen))}; exit $status")
    outcome, _ = sandbox.run_on_full_disk(["bash", "-c", script], reports, free, cwd=REPO,
                                          env=environment())
    after = json.loads(seen.read_text()) if sandbox.CAN_MOUNT else tree(reports)
    reason = "No space left on device" if sandbox.CAN_MOUNT else "File too large"
    assert_one_line(outcome, 5, reason, str(reports))
    _left_alone(reports, before, after)
    assert tree(reports) == before  # the real folder was never the full one


def test_a_file_size_limit_leaves_the_previous_report(setup) -> None:
    cmd, reports, _ = setup
    before = tree(reports)
    outcome = sandbox.run_with_file_limit(cmd, 32 * 1024, cwd=REPO, env=environment())
    assert_one_line(outcome, 5, "File too large", str(reports))
    _left_alone(reports, before, tree(reports))


def _say(lines: list[str]):
    return lines.append


def test_a_signal_while_waiting_for_the_lock_leaves_the_previous_report(setup) -> None:
    cmd, reports, out = setup
    before = tree(reports)
    with reporting(out, "the test's own run", _say([])):
        outcome = sandbox.run_and_signal(cmd, signal.SIGTERM, "waiting", cwd=REPO,
                                         env=environment())
    assert outcome.status == 128 + signal.SIGTERM, outcome.stderr
    lines = outcome.message_lines
    assert len(lines) == 2, outcome.stderr
    assert lines[0].startswith(f"{PROG}waiting: ") and "the test's own run" in lines[0]
    assert lines[1] == f"{PROG}interrupted; {out} is left as it was"
    _left_alone(reports, before, tree(reports))  # the lock was the test's, empty again


def _wait_for(condition, what: str) -> None:
    deadline = time.monotonic() + PATIENCE
    while not condition():
        assert time.monotonic() < deadline, f"never saw {what}"
        time.sleep(POLL)


def test_a_signal_while_writing_leaves_the_previous_report(setup) -> None:
    cmd, reports, out = setup
    before = tree(reports)
    proc = subprocess.Popen(cmd, cwd=REPO, env=environment(), stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    try:
        _wait_for(lambda: any(reports.glob(".quick.report-tmp*")) or proc.poll() is not None,
                  "the report's temporary folder")
        proc.send_signal(signal.SIGSTOP)  # so that the signal comes while it writes
        assert any(reports.glob(".quick.report-tmp*")), "it ended before it began writing"
        proc.send_signal(signal.SIGTERM)
        proc.send_signal(signal.SIGCONT)
        _, err = proc.communicate(timeout=PATIENCE)
    finally:
        if proc.poll() is None:
            proc.kill()
    outcome = sandbox.Outcome(proc.returncode, "", err)
    assert_one_line(outcome, 128 + signal.SIGTERM, f"interrupted; {out} is left as it was")
    _left_alone(reports, before, tree(reports))


def test_two_runs_at_once_both_succeed_one_after_the_other(setup) -> None:
    cmd, reports, out = setup
    notes = tree(reports)["quick/notes.txt"]
    lock = lock_file(out)
    first = subprocess.Popen(cmd, cwd=REPO, env=environment(BVHLAB_CALLER="the first run"),
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        _wait_for(lambda: f"pid {first.pid}," in (lock.read_text() if lock.exists() else "")
                  or first.poll() is not None, "the first run holding the lock")
        first.send_signal(signal.SIGSTOP)  # holds the lock until the second run has seen it
        assert first.poll() is None, "the first run ended before the second began"
        second = subprocess.Popen(cmd, cwd=REPO, env=environment(), stdout=subprocess.PIPE,
                                  stderr=subprocess.PIPE, text=True)
        assert second.stderr is not None
        waiting = second.stderr.readline()
        first.send_signal(signal.SIGCONT)
        out1, err1 = first.communicate(timeout=PATIENCE)
        out2, err2 = second.communicate(timeout=PATIENCE)
    finally:
        for proc in (first, locals().get("second")):
            if proc is not None and proc.poll() is None:
                proc.send_signal(signal.SIGCONT)
                proc.kill()
    assert first.returncode == 0, err1
    assert second.returncode == 0, err2
    assert waiting.startswith(f"{PROG}waiting: ") and str(lock) in waiting
    assert f"(pid {first.pid}, since " in waiting and waiting.rstrip().endswith(": the first run)")
    assert err1 == "" and f"{PROG}wrote {out / 'report.md'}" in out1 and out2.startswith(f"{PROG}wrote")
    after = tree(reports)
    assert temporaries(after) == []
    assert "## 6. Provenance" in (out / "report.md").read_text()
    assert (out / "report.html").read_text().startswith("<!DOCTYPE html>")
    assert after["quick/notes.txt"] == notes
