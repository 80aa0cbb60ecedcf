"""The fault sandbox itself: its full disk is full, its limit limits, its signal arrives."""
from __future__ import annotations

import signal
from pathlib import Path

from faults import sandbox


def test_full_disk_refuses_a_large_write_and_keeps_the_old_files(tmp_path: Path) -> None:
    (tmp_path / "good.txt").write_text("good")
    before = sandbox.listing(tmp_path)
    outcome, after = sandbox.run_on_full_disk(
        ["dd", "if=/dev/zero", f"of={tmp_path}/big", "bs=65536", "count=64"], tmp_path, 4096)
    assert outcome.status != 0
    assert after["good.txt"] == before["good.txt"]
    assert sandbox.listing(tmp_path) == before  # the real folder is untouched


def test_full_disk_still_takes_a_small_write(tmp_path: Path) -> None:
    outcome, after = sandbox.run_on_full_disk(
        ["sh", "-c", f"echo small > {tmp_path}/small"], tmp_path, 65536)
    assert outcome.status == 0
    assert "small" in after


def test_file_limit_fails_a_write_past_it(tmp_path: Path) -> None:
    outcome = sandbox.run_with_file_limit(
        ["dd", "if=/dev/zero", f"of={tmp_path}/big", "bs=4096", "count=16"], 8192)
    assert outcome.status != 0
    assert (tmp_path / "big").stat().st_size <= 8192


def test_signal_arrives_when_its_line_is_printed() -> None:
    outcome = sandbox.run_and_signal(
        ["sh", "-c", "echo ready >&2; exec sleep 30"], signal.SIGTERM, "ready", timeout=10)
    assert outcome.status == -signal.SIGTERM
    assert "late" not in outcome.stdout


def test_signal_arrives_when_the_condition_holds(tmp_path: Path) -> None:
    flag = tmp_path / "flag"
    outcome = sandbox.run_and_signal_when(
        ["sh", "-c", f"touch {flag}; exec sleep 30"], signal.SIGTERM, flag.exists,
        timeout=10)
    assert outcome.status == -signal.SIGTERM


def test_a_moment_that_never_comes_fails_the_test(tmp_path: Path) -> None:
    try:
        sandbox.run_and_signal_when(["true"], signal.SIGTERM, lambda: False, timeout=10)
    except AssertionError as e:
        assert "before the moment" in str(e)
    else:
        raise AssertionError("no error for a command that ended unsignalled")


def test_cpu_limit_stops_a_busy_command() -> None:
    outcome = sandbox.run_with_cpu_limit(["sh", "-c", "while :; do :; done"], 1, timeout=60)
    assert outcome.status in (-signal.SIGXCPU, -signal.SIGKILL)


def test_read_only_folder_refuses_a_write_and_is_writable_again(tmp_path: Path) -> None:
    outcome = sandbox.run_on_read_only(["sh", "-c", f"echo x > {tmp_path}/f"], tmp_path)
    assert outcome.status != 0 and not (tmp_path / "f").exists()
    (tmp_path / "g").write_text("writable again")
