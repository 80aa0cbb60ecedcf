"""Child processes: results through a pipe, their status kept, nothing of theirs left running,
and a caught signal passed on to them before the runner ends."""
from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import children  # noqa: E402
from spec import ExperimentError  # noqa: E402


def gone(pid: int) -> bool:
    """Dead (a zombie is), once a SIGKILL sent to it has had time to land."""
    deadline = time.monotonic() + 30
    while True:
        try:
            if Path(f"/proc/{pid}/stat").read_text().rsplit(") ", 1)[1][0] in "ZX":
                return True
        except FileNotFoundError:
            return True
        if time.monotonic() > deadline:
            return False
        time.sleep(0.02)


def test_results_come_through_the_pipe_and_lines_through_stderr() -> None:
    lines: list[str] = []
    done = children.run(["sh", "-c", 'echo working >&2; printf "{}" > "$1"; echo out', "sh",
                         children.OUTPUT], on_line=lines.append, capture_stdout=True)
    assert (done.status, done.output, done.stdout, lines) == (0, b"{}", "out\n", ["working\n"])


def test_a_status_and_a_death_by_signal_are_kept() -> None:
    assert children.run(["sh", "-c", "echo why >&2; exit 3"]).status == 3
    assert children.run(["sh", "-c", "echo why >&2; exit 3"]).stderr_tail == "why\n"
    assert children.run(["sh", "-c", "kill -SEGV $$"]).status == 128 + signal.SIGSEGV


@pytest.mark.parametrize("cmd, words", [
    (["/nonexistent/bench"], "No such file"),
    ([__file__], "Permission denied"),
])
def test_a_binary_that_cannot_run_is_one_error(cmd: list[str], words: str) -> None:
    with pytest.raises(ExperimentError, match=f"{cmd[0]}: cannot run it: {words}"):
        children.run(cmd)


AFFINITY = ["/usr/bin/python3", "-c", "import os; print(sorted(os.sched_getaffinity(0)))"]


def test_a_child_runs_on_the_cpus_it_is_given_and_on_every_one_without() -> None:
    every = sorted(os.sched_getaffinity(0))
    done = children.run(["sh", "-c", 'exec "$@"', "sh", *AFFINITY], capture_stdout=True,
                        cpus=every[-1:])
    assert done.stdout == f"{every[-1:]}\n", "pinned, and what it starts inherits it"
    assert children.run(AFFINITY, capture_stdout=True).stdout == f"{every}\n"


def test_what_a_child_leaves_running_is_ended_with_it(tmp_path: Path) -> None:
    pid_file = tmp_path / "pid"
    done = children.run(["sh", "-c", f'sleep 1000 & echo $! > {pid_file}; echo started >&2'])
    assert done.status == 0
    assert gone(int(pid_file.read_text()))


SCRIPT = textwrap.dedent("""\
    import sys
    sys.path.insert(0, sys.argv[1])
    import children
    children.install()
    try:
        children.run(["sh", "-c", sys.argv[2], "sh"], on_line=lambda l: print(l, end="", file=sys.stderr, flush=True))
    except children.Interrupted as e:
        print(f"interrupted by {e}", flush=True)
        sys.exit(128 + e.signum)
    """)


@pytest.mark.parametrize("child", [
    "echo $$ >&2; echo ready >&2; exec sleep 1000",  # ends on the forwarded signal
    "trap '' TERM INT; echo $$ >&2; echo ready >&2; while :; do sleep 0.2; done",  # does not
])
def test_a_caught_sigterm_is_passed_on_and_waited_for(child: str) -> None:
    proc = subprocess.Popen([sys.executable, "-c", SCRIPT, str(HERE), child], text=True,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    assert proc.stderr is not None
    pid = int(proc.stderr.readline())
    assert proc.stderr.readline() == "ready\n"
    proc.send_signal(signal.SIGTERM)
    out, _ = proc.communicate(timeout=60)
    assert (proc.returncode, out) == (128 + signal.SIGTERM, "interrupted by SIGTERM\n")
    assert gone(pid)
