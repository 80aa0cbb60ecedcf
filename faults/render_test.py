"""bvhlab-render against a full disk, a full or closed stdout, and outputs that cannot be written:
each refused in one line naming the path, with a non-zero status (2 usage, 5 input/output), the
previous outputs byte for byte and no temporary left; a bad output is refused before any work."""
from __future__ import annotations

import os
import signal
import subprocess
from pathlib import Path

import pytest

from faults import sandbox
from faults.render_case import (EXTENSIONS, HUGE, IO, USAGE, assert_intact, assert_refused,
                                command, previous, render, requires_render)

pytestmark = requires_render
BUSY = (-signal.SIGXCPU, -signal.SIGKILL)  # what the CPU limit does to a run that did the work


@pytest.mark.parametrize("ext", EXTENSIONS)
def test_a_full_disk_keeps_the_previous_image(tmp_path: Path, ext: str) -> None:
    good = tmp_path / f"good.{ext}"
    previous(tmp_path, good.name)
    before = sandbox.listing(tmp_path)
    outcome, after = sandbox.run_on_full_disk(command("--spheres", "1000", "--out", good),
                                              tmp_path, 4096)
    assert_refused(outcome, IO, f"--out {good}", "No space left on device")
    assert_intact(before, after)


def test_a_full_disk_keeps_the_previous_heatmap(tmp_path: Path) -> None:
    heatmap = tmp_path / "h.png"
    previous(tmp_path, heatmap.name)
    before = sandbox.listing(tmp_path)
    outcome, after = sandbox.run_on_full_disk(command("--spheres", "1000", "--heatmap", heatmap),
                                              tmp_path, 4096)
    assert_refused(outcome, IO, f"--heatmap {heatmap}")
    assert_intact(before, after)


# The render fits, the heatmap written after it does not: neither file is replaced.
def test_a_run_that_fails_on_its_second_output_replaces_neither(tmp_path: Path) -> None:
    sizes = tmp_path / "sizes"
    sizes.mkdir()
    args = ["--spheres", "1000"]
    assert render(*args, "--out", sizes / "r.png", "--heatmap", sizes / "h.png").status == 0
    render_bytes, heatmap_bytes = ((sizes / n).stat().st_size for n in ("r.png", "h.png"))
    disk = tmp_path / "disk"
    disk.mkdir()
    previous(disk, "good.png", "h.png")
    before = sandbox.listing(disk)
    outcome, after = sandbox.run_on_full_disk(
        command(*args, "--out", disk / "good.png", "--heatmap", disk / "h.png"), disk,
        render_bytes + heatmap_bytes // 2)
    assert_refused(outcome, IO, f"--heatmap {disk / 'h.png'}")
    assert_intact(before, after)


def test_a_full_stdout_fails_and_replaces_no_image(tmp_path: Path) -> None:
    previous(tmp_path, "good.png")
    before = sandbox.listing(tmp_path)
    with open("/dev/full", "w") as full:
        done = subprocess.run(command("--spheres", "100", "--out", tmp_path / "good.png"),
                              stdout=full, stderr=subprocess.PIPE, text=True, timeout=300)
    assert_refused(sandbox.Outcome(done.returncode, "", done.stderr), IO,
                   "cannot write the report to stdout: No space left on device")
    assert_intact(before, sandbox.listing(tmp_path))


def test_a_stdout_nobody_reads_fails_instead_of_killing_the_run(tmp_path: Path) -> None:
    previous(tmp_path, "good.png")
    before = sandbox.listing(tmp_path)
    read_end, write_end = os.pipe()
    os.close(read_end)
    try:
        done = subprocess.run(command("--spheres", "100", "--out", tmp_path / "good.png"),
                              stdout=write_end, stderr=subprocess.PIPE, text=True, timeout=300)
    finally:
        os.close(write_end)
    assert_refused(sandbox.Outcome(done.returncode, "", done.stderr), IO, "Broken pipe")
    assert_intact(before, sandbox.listing(tmp_path))


@pytest.mark.parametrize("args, what", [
    (HUGE, "the report"), (["--help"], "the help"), (["--version"], "the version")])
def test_a_closed_stdout_is_refused_before_any_work(tmp_path: Path, args: list[str],
                                                     what: str) -> None:
    previous(tmp_path, "good.png")
    before = sandbox.listing(tmp_path)
    out = ["--out", str(tmp_path / "good.png")] if args == HUGE else []
    done = subprocess.run(command(*args, *out), stdout=None, stderr=subprocess.PIPE, text=True,
                          preexec_fn=lambda: os.close(1), timeout=120)
    assert done.returncode not in BUSY
    assert_refused(sandbox.Outcome(done.returncode, "", done.stderr), IO,
                   f"cannot write {what}", "stdout is closed")
    assert_intact(before, sandbox.listing(tmp_path))


def refused_before_work(args: list[str], folder: Path) -> sandbox.Outcome:
    """Runs a request too big to build within the CPU limit: a refusal must come first."""
    outcome = sandbox.run_with_cpu_limit(command(*HUGE, *args), 10, timeout=120)
    assert outcome.status not in BUSY, "the run started the work before refusing its outputs"
    return outcome


@pytest.mark.parametrize("name, status, words", [
    ("r.xyz", USAGE, "unknown image extension '.xyz'"),
    ("r", USAGE, "unknown image extension ''"),
    ("missing/r.png", IO, "does not exist or is not writable"),
    ("dir.png", IO, "is a directory"),
    ("fifo.png", IO, "is not a regular file"),
])
def test_a_bad_output_is_refused_before_any_work(tmp_path: Path, name: str, status: int,
                                                 words: str) -> None:
    previous(tmp_path, "good.png")
    (tmp_path / "dir.png").mkdir()
    os.mkfifo(tmp_path / "fifo.png")
    before = sandbox.listing(tmp_path)
    target = tmp_path / name
    outcome = refused_before_work(["--out", str(tmp_path / "good.png"), "--heatmap", str(target)],
                                  tmp_path)
    assert_refused(outcome, status, f"--heatmap {target}", words)
    assert_intact(before, sandbox.listing(tmp_path))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["dir.png", "fifo.png", "good.png"]


def test_a_read_only_directory_is_refused_before_any_work(tmp_path: Path) -> None:
    previous(tmp_path, "good.png")
    before = sandbox.listing(tmp_path)
    outcome = sandbox.run_on_read_only(command(*HUGE, "--out", tmp_path / "good.png"), tmp_path)
    assert_refused(outcome, IO, f"--out {tmp_path / 'good.png'}",
                   "does not exist or is not writable")
    assert_intact(before, sandbox.listing(tmp_path))


@pytest.mark.parametrize("other", ["good.png", "./good.png", "sub/../good.png", "link.png"])
def test_two_outputs_naming_one_file_are_refused_before_any_work(tmp_path: Path,
                                                                 other: str) -> None:
    previous(tmp_path, "good.png")
    (tmp_path / "sub").mkdir()
    (tmp_path / "link.png").symlink_to(tmp_path / "good.png")
    before = sandbox.listing(tmp_path)
    outcome = refused_before_work(["--out", str(tmp_path / "good.png"), "--heatmap",
                                   f"{tmp_path}/{other}"], tmp_path)
    assert_refused(outcome, USAGE, f"--heatmap {tmp_path}/{other}",
                   f"names the same file as --out {tmp_path / 'good.png'}")
    assert_intact(before, sandbox.listing(tmp_path))
