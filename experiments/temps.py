"""Temporary files in a results folder: analysis/util/atomic.py names each one
`.TARGET.PID.XXXXXXXX.tmp`, PID the writer's, so a run can tell a stale one from a live one.

A run removes, at its start, the temporaries of writers that are gone (one killed by SIGKILL
leaves its own), and, since it holds the measuring lock, every temporary of a results file
(no other run writes one now); at its end, whatever of its own an ill-timed signal left.
"""
from __future__ import annotations

import os
import re
import stat
from collections.abc import Callable, Iterable
from pathlib import Path

# mkstemp's eight random characters; older writers named no PID.
NAME = re.compile(r"^\.(?P<target>.+?)\.(?:(?P<pid>\d+)\.)?[a-z0-9_]{8}\.tmp$")


def owner(name: str) -> tuple[str, int | None] | None:
    """The file a temporary's name says it was to become, and its writer's PID (None if it
    names none); None if the name is not a temporary's."""
    m = NAME.match(name)
    if not m:
        return None
    return m.group("target"), int(m.group("pid")) if m.group("pid") else None


def alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True  # someone else's live process
    return True


def _temporaries(folder: Path) -> Iterable[tuple[Path, str, int | None]]:
    try:
        entries = list(os.scandir(folder))
    except OSError:
        return []  # no folder, or not one to list: nothing of ours can be in it
    found = []
    for entry in entries:
        named = owner(entry.name)
        try:
            regular = named is not None and stat.S_ISREG(entry.stat(follow_symlinks=False).st_mode)
        except OSError:
            continue  # gone meanwhile
        if named and regular:
            found.append((Path(entry.path), *named))
    return found


def remove_stale(folder: Path, results: set[str], say: Callable[[str], None]) -> list[Path]:
    """Removes the temporaries of dead writers, and of the files in `results` whoever wrote them
    (call it holding the measuring lock); says which it removed."""
    removed = []
    for path, target, pid in _temporaries(folder):
        if pid == os.getpid():
            continue
        if target in results or (pid is not None and not alive(pid)):
            path.unlink(missing_ok=True)
            removed.append(path)
            who = f"pid {pid}" if pid is not None else "an earlier run"
            say(f"removed {path}, a temporary file {who} left behind")
    return removed


def remove_own(folder: Path) -> None:
    """Removes this process's temporaries, such as one a signal caught mid-write left."""
    for path, _, pid in _temporaries(folder):
        if pid == os.getpid():
            try:
                path.unlink(missing_ok=True)
            except OSError:
                pass
