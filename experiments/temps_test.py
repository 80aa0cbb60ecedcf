"""Temporary files: atomic.py's names tell their writer, and only stale ones are removed."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent))
import temps  # noqa: E402
from analysis.util.atomic import atomic_path  # noqa: E402


def dead_pid() -> int:
    proc = subprocess.Popen(["true"])
    proc.wait()
    return proc.pid


def test_atomic_paths_temporary_names_its_target_and_writer(tmp_path: Path) -> None:
    with atomic_path(tmp_path / "alpha.json") as temporary:
        assert temps.owner(temporary.name) == ("alpha.json", os.getpid())
    assert temps.owner("alpha.json") is None
    assert temps.owner(".alpha.json.k3j4h5_x.tmp") == ("alpha.json", None)


def test_a_temporary_is_not_left_when_its_mode_cannot_be_set(tmp_path: Path,
                                                              monkeypatch: pytest.MonkeyPatch) -> None:
    def refuse(fd: int, mode: int) -> None:
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "fchmod", refuse)
    with pytest.raises(OSError, match="alpha.json"):
        with atomic_path(tmp_path / "alpha.json"):
            pass
    assert list(tmp_path.iterdir()) == []


def test_only_stale_temporaries_are_removed(tmp_path: Path) -> None:
    live = subprocess.Popen(["sleep", "60"])
    try:
        files = {
            "dead": f".tuned.json.{dead_pid()}.abcdefgh.tmp",  # its writer is gone
            "results": f".alpha.json.{live.pid}.abcdefgh.tmp",  # a results file: ours to clean
            "old": ".alpha.json.abcdefgh.tmp",  # an older writer's, of a results file
            "live": f".tuned.json.{live.pid}.abcdefgh.tmp",  # another live writer's
            "mine": f".alpha.json.{os.getpid()}.abcdefgh.tmp",  # this run's own
            "unnamed": ".tuned.json.abcdefgh.tmp",  # no writer named, not a results file
            "plain": "alpha.json",
        }
        for name in files.values():
            (tmp_path / name).write_text("x")
        (tmp_path / f".beta.json.{dead_pid()}.abcdefgh.tmp").symlink_to(tmp_path / "plain")
        said: list[str] = []
        removed = temps.remove_stale(tmp_path, {"alpha.json"}, said.append)
        assert sorted(p.name for p in removed) == sorted(files[k] for k in ("dead", "results", "old"))
        assert len(said) == 3 and all("removed" in s and "left behind" in s for s in said)
        left = {p.name for p in tmp_path.iterdir()}
        assert {files[k] for k in ("live", "mine", "unnamed", "plain")} <= left
        temps.remove_own(tmp_path)
        assert files["mine"] not in {p.name for p in tmp_path.iterdir()}
    finally:
        live.kill()
        live.wait()


def test_a_missing_folder_has_no_temporaries(tmp_path: Path) -> None:
    assert temps.remove_stale(tmp_path / "missing", set(), print) == []
    temps.remove_own(tmp_path / "missing")
