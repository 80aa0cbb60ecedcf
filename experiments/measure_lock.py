"""One measuring run at a time on a machine: a lock file held for the whole run.

Two runs timing at once on a 2-core machine would each slow the other, so a second run waits,
saying once which run holds the lock: the holder writes its pid, command and start time into
the lock file. The kernel releases the lock when its holder exits, however it exits.

    experiments/measure_lock.py COMMAND [ARG...]   runs COMMAND holding the lock (the images)
"""
from __future__ import annotations

import datetime
import fcntl
import os
import shlex
import sys
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path

import children
from spec import ExperimentError

DEFAULT_LOCK = Path(__file__).resolve().parent.parent / "results" / ".measure.lock"
HOLDER_WRITE_WAIT = 1.0  # seconds a holder may take between locking and naming itself


def holder_line(pid: int, command: str, since: datetime.datetime) -> str:
    return f"pid {pid}, since {since.strftime('%Y-%m-%d %H:%M:%S %Z')}: {command}\n"


def _holder(fd: int) -> str:
    deadline = time.monotonic() + HOLDER_WRITE_WAIT
    while True:
        text = os.pread(fd, 4096, 0).decode(errors="replace").strip()
        if text or time.monotonic() > deadline:
            return text or "a run that has not yet named itself"
        time.sleep(0.05)


@contextmanager
def measuring(path: Path, command: str, say: Callable[[str], None]) -> Iterator[None]:
    """Holds the lock at `path` for the body, waiting first while another run holds it."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o666)
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            say(f"waiting: another measuring run holds {path} ({_holder(fd)})")
            fcntl.flock(fd, fcntl.LOCK_EX)
            say("the other measuring run ended; measuring now")
        os.ftruncate(fd, 0)
        now = datetime.datetime.now(datetime.timezone.utc)
        os.pwrite(fd, holder_line(os.getpid(), command, now).encode(), 0)
        try:
            yield
        finally:
            os.ftruncate(fd, 0)
    finally:
        os.close(fd)


def main(argv: list[str]) -> int:
    if not argv:
        print("measure_lock.py: usage: measure_lock.py COMMAND [ARG...]", file=sys.stderr)
        return 2
    caller = os.environ.get("BVHLAB_CALLER") or shlex.join(argv)

    def say(text: str) -> None:
        print(f"measure_lock.py: {text}", file=sys.stderr, flush=True)

    children.install()
    try:
        with measuring(DEFAULT_LOCK, caller, say):
            # Its own process group, which a caught SIGINT or SIGTERM is passed on to.
            return children.run(argv, read_stderr=False, stdin_devnull=False).status
    except ExperimentError as e:
        say(str(e))
        return e.exit_status
    except OSError as e:
        say(f"{e.filename}: {e.strerror}" if e.filename else str(e))
        return 5
    except children.Interrupted as e:
        say(f"interrupted by {e}")
        return 128 + e.signum


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
