"""write_atomic and atomic_path: the new content lands whole, a failure leaves the old file."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from analysis.util.atomic import atomic_path, write_atomic


def _leftovers(directory: Path) -> list[str]:
    return sorted(p.name for p in directory.iterdir() if p.name.endswith(".tmp"))


def test_write_atomic_writes_text_and_bytes(tmp_path: Path) -> None:
    target = tmp_path / "a.txt"
    write_atomic(target, "héllo\n")
    assert target.read_bytes() == "héllo\n".encode()
    write_atomic(target, b"\x00\x01")
    assert target.read_bytes() == b"\x00\x01"
    assert _leftovers(tmp_path) == []


def test_atomic_path_keeps_old_file_on_exception(tmp_path: Path) -> None:
    target = tmp_path / "b.txt"
    target.write_bytes(b"old")
    with pytest.raises(RuntimeError):
        with atomic_path(target) as temporary:
            temporary.write_bytes(b"half")
            raise RuntimeError("interrupted")
    assert target.read_bytes() == b"old"
    assert _leftovers(tmp_path) == []


def test_atomic_path_renames_on_success(tmp_path: Path) -> None:
    target = tmp_path / "c.txt"
    target.write_bytes(b"old")
    with atomic_path(target) as temporary:
        assert temporary.parent == tmp_path
        temporary.write_bytes(b"new")
    assert target.read_bytes() == b"new"


def test_write_atomic_names_the_path_when_directory_is_missing(tmp_path: Path) -> None:
    target = tmp_path / "missing" / "d.txt"
    with pytest.raises(OSError, match="missing/d.txt"):
        write_atomic(target, "x")


def test_write_atomic_keeps_old_file_when_rename_fails(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    target = tmp_path / "e.txt"
    target.write_bytes(b"old")

    def refuse(source: object, destination: object) -> None:
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "replace", refuse)
    with pytest.raises(OSError, match="e.txt"):
        write_atomic(target, "new")
    assert target.read_bytes() == b"old"
    assert _leftovers(tmp_path) == []


def test_new_files_get_the_umask_mode_and_old_files_keep_theirs(tmp_path: Path) -> None:
    umask = os.umask(0o022)
    try:
        fresh = tmp_path / "f.txt"
        write_atomic(fresh, "x")
        assert fresh.stat().st_mode & 0o777 == 0o644
        fresh.chmod(0o600)
        write_atomic(fresh, "y")
        assert fresh.stat().st_mode & 0o777 == 0o600
    finally:
        os.umask(umask)
