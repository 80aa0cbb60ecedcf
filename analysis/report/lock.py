"""One report run at a time per output folder, by the lock the measuring runs use
(experiments/measure_lock.py): a second run waits, saying once which run holds it, instead of
removing the first one's temporary folder from under it."""
from __future__ import annotations

import os
import shlex
from collections.abc import Callable, Iterator
from contextlib import ExitStack, contextmanager
from pathlib import Path

from analysis.load.runner_module import runner_module


def lock_file(out: Path) -> Path:
    """Beside the output folder, as the writer's temporary folder is, so that the report's own
    folder holds only what the report writes."""
    out = Path(out).resolve()
    return out.parent / f".{out.name}.report.lock"


def caller(argv: list[str]) -> str:
    """How the lock's holder names itself to a run that waits for it."""
    return os.environ.get("BVHLAB_CALLER") or " ".join(["python3 -m analysis.report",
                                                         shlex.join(argv)]).strip()


@contextmanager
def reporting(out: Path, command: str, say: Callable[[str], None]) -> Iterator[None]:
    """Holds the lock of the output folder `out` for the body. A lock that cannot be taken (a
    full disk, a read-only folder) raises OSError naming the lock file."""
    path = lock_file(out)
    with ExitStack() as stack:
        try:
            stack.enter_context(runner_module("measure_lock").measuring(path, command, say))
        except OSError as e:
            raise OSError(f"{path}: cannot take the report lock ({e.strerror or e})") from e
        yield
