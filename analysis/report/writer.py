"""The one writer: every table, figure (PNG and SVG) and the report itself, built in a temporary
folder beside the output and swapped in only when all of it was written, each file atomically.
Nothing else in the analysis writes a file of the report."""
from __future__ import annotations

import os
import shutil
from pathlib import Path

from matplotlib.figure import Figure

from analysis.figures import style
from analysis.report.html import to_html
from analysis.report.part import FIGURES, TABLES, Part
from analysis.util.atomic import atomic_path, write_atomic

REPORT_MD = "report.md"
REPORT_HTML = "report.html"
# What the report writes into its output folder; swapped in together when all succeeded.
GENERATED = (FIGURES, TABLES, REPORT_HTML, REPORT_MD)
FIGURE_FORMATS = ("png", "svg")


def write_figure(fig: Figure, stem: Path) -> list[Path]:
    """stem.png and stem.svg, each written atomically."""
    fig.tight_layout()
    written = []
    for fmt in FIGURE_FORMATS:
        path = stem.with_suffix(f".{fmt}")
        with atomic_path(path) as temporary:
            # No timestamps or software tags, so unchanged figures are unchanged files.
            metadata = {"Software": None} if fmt == "png" else {"Date": None, "Creator": None}
            fig.savefig(temporary, format=fmt, dpi=style.DPI, metadata=metadata)
        written.append(path)
    return written


def _swap_in(work: Path, out: Path) -> None:
    """Moves each generated item of `work` into `out`, the old one aside first; when a move
    fails, puts back what was moved, so `out` holds all of the old report or all of the new."""
    out.mkdir(parents=True, exist_ok=True)
    moved: list[tuple[str, bool, bool]] = []  # (name, old one set aside, new one in place)
    try:
        for name in GENERATED:
            new, old, aside = work / name, out / name, work / f".old-{name}"
            if not new.exists():
                continue
            had_old = old.exists() or old.is_symlink()
            if had_old:
                os.replace(old, aside)
            moved.append((name, had_old, False))
            os.replace(new, old)
            moved[-1] = (name, had_old, True)
    except BaseException:
        for name, had_old, placed in reversed(moved):
            if placed:
                os.replace(out / name, work / name)
            if had_old:
                os.replace(work / f".old-{name}", out / name)
        raise


def _write_all(report: Part, work: Path, out: Path, title: str) -> None:
    (work / TABLES).mkdir()
    (work / FIGURES).mkdir()
    for name, text in report.tables.items():
        write_atomic(work / TABLES / f"{name}.md", text)
    for name, fig in report.figures.items():
        write_figure(fig, work / FIGURES / name)
    write_atomic(work / REPORT_MD, report.text)
    write_atomic(work / REPORT_HTML, to_html(report.text, [work, out], title))


def write_report(report: Part, out: Path, title: str) -> Path:
    """Writes out/report.md, out/report.html, out/figures/, out/tables/; returns report.md."""
    out = out.resolve()
    out.parent.mkdir(parents=True, exist_ok=True)
    for stale in out.parent.glob(f".{out.name}.report-tmp*"):  # left by a killed run
        shutil.rmtree(stale, ignore_errors=True)
    work = out.parent / f".{out.name}.report-tmp{os.getpid()}"
    work.mkdir()
    try:
        _write_all(report, work, out, title)
        _swap_in(work, out)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return out / REPORT_MD

