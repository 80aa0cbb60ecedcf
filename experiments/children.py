"""The runner's child processes, which never outlive it on a signal it can catch.

Each child runs in a process group of its own, so a signal reaches what it started too
(/usr/bin/time's tool): a caught SIGINT or SIGTERM is forwarded to the group, and the runner
waits for it to end (SIGKILL after GRACE seconds, or on a second signal) before it unwinds,
removing its temporary files and releasing the measuring lock on the way. With no child
running, the first signal raises Interrupted at once. A child is killed when the runner dies,
of SIGKILL too (PR_SET_PDEATHSIG). Results come through a pipe
(`OUTPUT` in the command), so a child writes no file in the results folder.
"""
from __future__ import annotations

import contextlib
import ctypes
import os
import queue
import signal
import subprocess
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from types import FrameType

from spec import ExperimentError

try:
    _prctl = ctypes.CDLL(None, use_errno=True).prctl
except (OSError, AttributeError):
    _prctl = None
PR_SET_PDEATHSIG = 1

# SIGINT and SIGTERM are forwarded as they are; the others, as SIGTERM.
CAUGHT = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP, signal.SIGQUIT, signal.SIGUSR1,
          signal.SIGUSR2, signal.SIGALRM)
GRACE = 5.0  # seconds a signalled child has to end before SIGKILL
TICK = 1.0  # seconds between on_tick calls while a child is quiet
OUTPUT = "\0output\0"  # in an argument, replaced by the path of the pipe the results come by
KEPT_LINES = 20  # lines of a child's stderr kept for an error message


class Interrupted(BaseException):
    """A caught signal ends the run; the runner exits 128 + signum."""

    def __init__(self, signum: int) -> None:
        super().__init__(signal.Signals(signum).name)
        self.signum = signum


@dataclass
class _State:
    caught: int | None = None
    caught_at: float = 0.0
    groups: set[int] = field(default_factory=set)
    spawning: bool = False


_state = _State()


def _forwarded(sig: int) -> int:
    return sig if sig in (signal.SIGINT, signal.SIGTERM) else signal.SIGTERM


def _send(sig: int) -> None:
    for group in list(_state.groups):
        try:
            os.killpg(group, sig)
        except (ProcessLookupError, PermissionError):
            pass


def _on_signal(signum: int, _frame: FrameType | None) -> None:
    first = _state.caught is None
    if first:
        _state.caught, _state.caught_at = signum, time.monotonic()
        _send(_forwarded(signum))
        if not _state.groups and not _state.spawning:
            raise Interrupted(signum)
    else:
        _send(signal.SIGKILL)


def install() -> None:
    """Catches CAUGHT for the rest of the process (main thread only)."""
    for sig in CAUGHT:
        signal.signal(sig, _on_signal)


def raise_if_interrupted() -> None:
    if _state.caught is not None:
        raise Interrupted(_state.caught)


@dataclass(frozen=True)
class Finished:
    status: int  # the exit status, or 128 + N for death by signal N
    stdout: str
    stderr_tail: str  # the last lines of its stderr, if it was read
    output: bytes  # what it wrote to OUTPUT


def _drain(stream: object, sink: Callable[[object], None]) -> threading.Thread:
    def read() -> None:
        try:
            for chunk in stream:  # type: ignore[attr-defined]
                sink(chunk)
        except (OSError, ValueError):
            pass
        finally:
            with contextlib.suppress(OSError, ValueError):
                stream.close()  # type: ignore[attr-defined]
            sink(None)

    thread = threading.Thread(target=read, daemon=True)
    thread.start()
    return thread


def _before_exec(parent: int, cpus: Sequence[int] | None) -> Callable[[], None]:
    """In the child, before exec: SIGKILL when the runner dies, even of a SIGKILL of its own;
    pinned to `cpus`, if given (inherited by what it starts)."""
    def arrange() -> None:
        if _prctl is not None:
            _prctl(PR_SET_PDEATHSIG, signal.SIGKILL)
            if os.getppid() != parent:  # died already, before it could be told
                os._exit(128 + signal.SIGKILL)
        if cpus:
            os.sched_setaffinity(0, cpus)
    return arrange


def run(cmd: Sequence[str], on_line: Callable[[str], None] | None = None,
        on_tick: Callable[[], None] | None = None, capture_stdout: bool = False,
        read_stderr: bool = True, stdin_devnull: bool = True,
        cpus: Sequence[int] | None = None) -> Finished:
    """Runs `cmd` (a list: no shell) in its own process group and waits for it and its group.
    Its stderr goes line by line to `on_line` (if read_stderr), its results through OUTPUT; it
    runs on `cpus` if given.
    Raises ExperimentError if it cannot be started, Interrupted if a signal was caught."""
    raise_if_interrupted()
    read_fd, write_fd = os.pipe() if any(OUTPUT in a for a in cmd) else (-1, -1)
    argv = [a.replace(OUTPUT, f"/dev/fd/{write_fd}") for a in cmd]
    _state.spawning = True
    try:
        proc = subprocess.Popen(
            argv, stdin=subprocess.DEVNULL if stdin_devnull else None,
            stdout=subprocess.PIPE if capture_stdout else None,
            stderr=subprocess.PIPE if read_stderr else None, text=True, errors="replace",
            pass_fds=(write_fd,) if write_fd >= 0 else (), process_group=0,
            preexec_fn=_before_exec(os.getpid(), cpus))
    except (OSError, subprocess.SubprocessError) as e:
        for fd in (read_fd, write_fd):
            if fd >= 0:
                os.close(fd)
        _state.spawning = False
        raise_if_interrupted()
        why = e.strerror if isinstance(e, OSError) and e.strerror else e
        raise ExperimentError(f"{argv[0]}: cannot run it: {why}") from None
    _state.groups.add(proc.pid)
    _state.spawning = False
    if _state.caught is not None:  # caught while starting it: it gets the signal now
        _send(_forwarded(_state.caught))
    try:
        return _wait(proc, read_fd, write_fd, on_line, on_tick)
    finally:
        _end_group(proc)
        raise_if_interrupted()


def _wait(proc: subprocess.Popen, read_fd: int, write_fd: int,
          on_line: Callable[[str], None] | None, on_tick: Callable[[], None] | None) -> Finished:
    events: queue.Queue[tuple[str, object]] = queue.Queue()
    open_streams = 0
    output: list[bytes] = []
    stdout: list[str] = []
    if read_fd >= 0:
        os.close(write_fd)
        open_streams += 1
        _drain(os.fdopen(read_fd, "rb"), lambda c: events.put(("out", c)))  # buffered: few reads
    if proc.stdout is not None:
        open_streams += 1
        _drain(proc.stdout, lambda c: events.put(("stdout", c)))
    if proc.stderr is not None:
        open_streams += 1
        _drain(proc.stderr, lambda c: events.put(("err", c)))
    tail: list[str] = []
    ended_at: float | None = None
    while open_streams or proc.poll() is None:
        _escalate()
        if proc.poll() is not None:
            if ended_at is None:
                ended_at = time.monotonic()
                _kill_group(proc.pid)  # what it left behind holds its pipes open
            elif time.monotonic() - ended_at > GRACE:
                break  # a pipe held by something that left its group: stop reading it
        if not open_streams:  # only the exit to wait for: Popen.wait sees it within ~1 ms
            try:
                proc.wait(timeout=TICK)
            except subprocess.TimeoutExpired:
                if on_tick:
                    on_tick()
            continue
        try:
            kind, chunk = events.get(timeout=TICK)
        except queue.Empty:
            if on_tick:
                on_tick()
            continue
        if chunk is None:
            open_streams -= 1
        elif kind == "out":
            output.append(chunk)  # type: ignore[arg-type]
        elif kind == "stdout":
            stdout.append(chunk)  # type: ignore[arg-type]
        else:
            tail = (tail + [str(chunk)])[-KEPT_LINES:]
            if on_line:
                on_line(str(chunk))
    status = proc.wait()
    return Finished(status if status >= 0 else 128 - status, "".join(stdout), "".join(tail),
                    b"".join(output))


def _escalate() -> None:
    if _state.caught is not None and time.monotonic() - _state.caught_at > GRACE:
        _send(signal.SIGKILL)


def _kill_group(group: int) -> None:
    try:
        os.killpg(group, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass


def _end_group(proc: subprocess.Popen) -> None:
    """However the wait ended, nothing of the child's group outlives this call."""
    if proc.poll() is None:
        _kill_group(proc.pid)
        proc.wait()
    _kill_group(proc.pid)
    _state.groups.discard(proc.pid)
