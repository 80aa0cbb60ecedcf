"""experiments/run.py signalled mid-run: the binary gets the signal and is waited for, nothing
of it keeps running, no temporary file is left, the measuring lock is free again, and the
previous results file is byte for byte; a SIGKILL's leftovers are cleaned by the next run."""
from __future__ import annotations

import fcntl
import os
import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from faults import sandbox
from faults.lab import NAME, REPO, Lab, dead, gone, make_lab, previous_kept, refused, run

WHEN = "fake: sleeping"  # the stand-in's line once it is running


@pytest.fixture
def lab(tmp_path: Path) -> Lab:
    return make_lab(tmp_path)


def lock_is_free(lab: Lab) -> bool:
    with open(lab.root / "measure.lock", "r+") as lock:
        try:
            fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            return False
        return lock.read() == ""  # and names no holder


def nothing_left_running(lab: Lab) -> None:
    logged = lab.logged()
    assert logged, "the stand-in never started"
    runner = logged[0]["ppid"]
    for entry in logged:
        assert gone(entry["pid"]), entry
        assert running(entry["pid"]) == [], entry  # the binary's own process group
    assert running(runner) == []  # the runner's group (run_and_signal made it its own)


def running(group: int) -> list[int]:
    """The group's processes that still run: a dead one init has yet to reap is not one."""
    return [pid for pid in sandbox.orphans(group) if not gone(pid)]  # gone() waits a while


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGINT, signal.SIGHUP])
def test_a_signal_is_passed_on_and_the_run_ends_clean(lab: Lab, signum: int) -> None:
    lab.fake(lab.good(), mode="sleep")
    outcome = sandbox.run_and_signal(lab.command(), signum, WHEN, env=lab.env(), timeout=60)
    refused(outcome, 128 + signum, f"interrupted by {signal.Signals(signum).name}",
            "every results file left as it was")
    nothing_left_running(lab)
    previous_kept(lab)
    assert lock_is_free(lab)


def test_a_signal_in_a_later_process_writes_nothing_of_the_first(lab: Lab) -> None:
    lab.fake(lab.good(), later=(lab.good(), "sleep"))
    outcome = sandbox.run_and_signal(lab.command(), signal.SIGTERM, WHEN, env=lab.env(), timeout=60)
    refused(outcome, 128 + signal.SIGTERM, "interrupted by SIGTERM", "every results file left as it was")
    assert len(lab.logged()) == 2, "the signal came in the second process"
    nothing_left_running(lab)
    previous_kept(lab)
    assert lock_is_free(lab)


@pytest.mark.parametrize("mode", ["stubborn", "parent"])
def test_a_binary_that_ignores_sigterm_or_has_a_child_still_ends(lab: Lab, mode: str) -> None:
    lab.fake(lab.good(), mode=mode)
    outcome = sandbox.run_and_signal(lab.command(), signal.SIGTERM, WHEN, env=lab.env(), timeout=60)
    refused(outcome, 128 + signal.SIGTERM, "interrupted by SIGTERM")
    assert len(lab.logged()) == (2 if mode == "parent" else 1)
    nothing_left_running(lab)
    previous_kept(lab)
    assert lock_is_free(lab)


def test_a_second_signal_ends_a_stubborn_binary_at_once(lab: Lab) -> None:
    lab.fake(lab.good(), mode="stubborn")
    proc = subprocess.Popen(lab.command(), stderr=subprocess.PIPE, text=True, env=lab.env(),
                            start_new_session=True)
    assert proc.stderr is not None
    for line in proc.stderr:
        if WHEN in line:
            break
    proc.send_signal(signal.SIGTERM)
    proc.send_signal(signal.SIGINT)
    rest = proc.communicate(timeout=60)[1]
    # Both may be pending at once, and the lower-numbered is delivered first.
    first = signal.SIGINT if proc.returncode == 128 + signal.SIGINT else signal.SIGTERM
    refused(sandbox.Outcome(proc.returncode, "", rest), 128 + first, f"interrupted by {first.name}")
    nothing_left_running(lab)
    previous_kept(lab)


HOLDER = textwrap.dedent("""\
    import pathlib, sys
    sys.path.insert(0, sys.argv[2])
    from measure_lock import measuring
    with measuring(pathlib.Path(sys.argv[1]), "the holder", print):
        print("held", flush=True)
        sys.stdin.read()
    """)


def test_a_signal_while_waiting_for_the_lock_ends_the_wait(lab: Lab) -> None:
    holder = subprocess.Popen([sys.executable, "-c", HOLDER, str(lab.root / "measure.lock"),
                               str(REPO / "experiments")], stdin=subprocess.PIPE,
                              stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout is not None and holder.stdout.readline() == "held\n"
        outcome = sandbox.run_and_signal(lab.command(), signal.SIGTERM, "waiting", env=lab.env(),
                                         timeout=60)
        refused(outcome, 128 + signal.SIGTERM, "interrupted by SIGTERM")
        assert holder.poll() is None and "the holder" in (lab.root / "measure.lock").read_text()
    finally:
        holder.communicate("", timeout=10)
    assert lab.logged() == []
    previous_kept(lab)
    assert lock_is_free(lab)


def test_after_a_sigkill_the_binary_dies_too_and_the_next_run_cleans_up(lab: Lab) -> None:
    lab.fake(lab.good(), mode="sleep")
    outcome = sandbox.run_and_signal(lab.command(), signal.SIGKILL, WHEN, env=lab.env(), timeout=60)
    assert outcome.status == -signal.SIGKILL
    (fake,) = lab.logged()
    try:
        assert gone(fake["pid"]), "the binary outlived the runner's SIGKILL"
    finally:
        if not dead(fake["pid"]):
            os.kill(fake["pid"], signal.SIGKILL)
    previous_kept(lab)
    # What a SIGKILL in the middle of writing the results would have left:
    stale = lab.results / f".{NAME}.json.{fake['ppid']}.k1ll3d_x.tmp"
    stale.write_text('{"half": ')
    lab.fake(lab.good())
    again = run(lab)
    assert again.status == 0, again.stderr
    assert f"removed {stale}, a temporary file pid {fake['ppid']} left behind" in again.stderr
    assert sorted(os.listdir(lab.results)) == [f"{NAME}.json"]
    lab.written()
