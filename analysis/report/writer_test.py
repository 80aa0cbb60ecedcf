"""report.writer: all of the new report or all of the old one, whatever fails on the way, and no
temporary file or folder left behind."""
from __future__ import annotations

import hashlib
import os
from pathlib import Path

import pytest
from matplotlib.figure import Figure

from analysis.report import writer
from analysis.report.part import Part


def _part(label: str) -> Part:
    part = Part([f"# {label}", "", "| a |", "|---|", "| 1 |"])
    part.table("numbers", f"| {label} |\n")
    fig = Figure(figsize=(1, 1))
    fig.add_subplot().plot([0, 1])
    part.add(f"![plot]({part.figure('plot', fig)})")
    return part


def _tree(folder: Path) -> dict[str, str]:
    return {str(p.relative_to(folder)): "folder" if p.is_dir() else
            hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(folder.rglob("*"))}


@pytest.fixture
def old(tmp_path: Path) -> tuple[Path, dict[str, str]]:
    out = tmp_path / "reports"
    writer.write_report(_part("old"), out, "old")
    (out / "notes.txt").write_text("not the report's\n")
    return out, _tree(tmp_path)


def test_a_report_replaces_the_old_one_and_leaves_other_files(old):
    out, _ = old
    md = writer.write_report(_part("new"), out, "new")
    assert md == out.resolve() / "report.md" and md.read_text().startswith("# new")
    assert (out / "tables" / "numbers.md").read_text() == "| new |\n"
    assert (out / "notes.txt").read_text() == "not the report's\n"
    assert {p.name for p in out.parent.iterdir()} == {"reports"}


@pytest.mark.parametrize("failing", [1, 2, 3, 5, 8])
def test_a_failed_move_puts_the_old_report_back(old, monkeypatch, failing):
    """The n-th rename of the swap fails (EXDEV, say: a mount point); those before it undone."""
    out, before = old
    real = os.replace
    calls = []

    def replace(src, dst):
        calls.append((src, dst))
        if len(calls) == failing:
            raise OSError(18, "Invalid cross-device link", str(src), None, str(dst))
        return real(src, dst)
    monkeypatch.setattr(writer.os, "replace", replace)
    monkeypatch.setattr(writer, "write_atomic", _write_in_place)
    monkeypatch.setattr(writer, "write_figure", _figure_in_place)
    with pytest.raises(OSError, match="cross-device"):
        writer.write_report(_part("new"), out, "new")
    assert _tree(out.parent) == before


# Writes without renames, so that the renames counted are the swap's.
def _write_in_place(path: Path, data: str | bytes) -> None:
    path.write_bytes(data.encode() if isinstance(data, str) else data)


def _figure_in_place(fig: Figure, stem: Path) -> list[Path]:
    for fmt in writer.FIGURE_FORMATS:
        fig.savefig(stem.with_suffix(f".{fmt}"), format=fmt)
    return []


@pytest.mark.parametrize("nth", [1, 2, 3])
def test_a_failed_write_leaves_the_old_report(old, monkeypatch, nth):
    out, before = old
    real = writer.write_atomic
    calls = []

    def write(path: Path, data: str | bytes) -> None:
        calls.append(path)
        if len(calls) == nth:
            raise OSError(f"{path}: cannot write: No space left on device")
        real(path, data)
    monkeypatch.setattr(writer, "write_atomic", write)
    with pytest.raises(OSError, match="No space left on device"):
        writer.write_report(_part("new"), out, "new")
    assert _tree(out.parent) == before


def test_an_interrupt_while_writing_leaves_the_old_report(old, monkeypatch):
    out, before = old

    def interrupted(fig: Figure, stem: Path) -> list[Path]:
        raise KeyboardInterrupt
    monkeypatch.setattr(writer, "write_figure", interrupted)
    with pytest.raises(KeyboardInterrupt):
        writer.write_report(_part("new"), out, "new")
    assert _tree(out.parent) == before


def test_a_killed_run_s_temporary_folder_is_removed_by_the_next(old):
    out, _ = old
    stale = out.parent / ".reports.report-tmp99999"
    (stale / "figures").mkdir(parents=True)
    writer.write_report(_part("new"), out, "new")
    assert not stale.exists()
