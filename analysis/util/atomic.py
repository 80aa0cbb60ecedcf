"""Atomic file writes: a reader sees the old file or the new one, never half of either.

The temporary file sits beside its destination so the final rename stays on one file system,
where os.replace is atomic.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path


def _mode_for(path: Path) -> int:
    """The old file's permissions, else what the umask gives a new file (mkstemp's are 0600)."""
    try:
        return path.stat().st_mode & 0o7777
    except OSError:
        umask = os.umask(0)
        os.umask(umask)
        return 0o666 & ~umask


def _temporary_beside(path: Path) -> Path:
    # .NAME.PID.XXXXXXXX.tmp: the writer's PID tells a later run whether it is stale.
    handle, name = tempfile.mkstemp(prefix=f".{path.name}.{os.getpid()}.", suffix=".tmp",
                                    dir=path.parent)
    try:
        os.fchmod(handle, _mode_for(path))
    except BaseException:
        os.unlink(name)
        raise
    finally:
        os.close(handle)
    return Path(name)


def _fsync_file(path: Path) -> None:
    # Read-only suffices for fsync, and works when the mode copied from the old file is 0444.
    handle = os.open(path, os.O_RDONLY)
    try:
        os.fsync(handle)
    finally:
        os.close(handle)


def _fsync_directory(directory: Path) -> None:
    # Makes the rename itself durable; some file systems refuse fsync on a directory.
    try:
        handle = os.open(directory, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(handle)
    except OSError:
        pass
    finally:
        os.close(handle)


@contextmanager
def atomic_path(path: Path) -> Iterator[Path]:
    """Yields a temporary path beside `path`; on a clean exit fsyncs it and renames it over `path`.

    On an exception the temporary file is removed and `path` keeps its old content.
    """
    path = Path(path)
    try:
        temporary = _temporary_beside(path)
    except OSError as error:
        raise OSError(f"{path}: cannot create a temporary file beside it: {error.strerror or error}") from error
    try:
        yield temporary
        _fsync_file(temporary)
        os.replace(temporary, path)
    except BaseException as error:
        try:
            temporary.unlink(missing_ok=True)
        except OSError:
            pass  # the error that brought us here is the one to report
        if isinstance(error, OSError) and str(path) not in str(error):
            raise OSError(f"{path}: cannot write: {error.strerror or error}") from error
        raise
    _fsync_directory(path.parent)


def write_atomic(path: Path, data: str | bytes) -> None:
    """Writes `data` (text as UTF-8) to `path` atomically; raises OSError naming `path` on failure."""
    payload = data.encode("utf-8") if isinstance(data, str) else data
    with atomic_path(Path(path)) as temporary:
        with open(temporary, "wb") as handle:
            handle.write(payload)
            handle.flush()
            os.fsync(handle.fileno())
