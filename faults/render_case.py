"""bvhlab-render under faults: where the binary is, the previous outputs a run must leave alone,
and the checks every fault case makes: its exit status, its one line naming the path, the
previous files byte for byte, and no temporary left behind."""
from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest

from faults.sandbox import Outcome

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(os.environ.get("BVHLAB_BIN", ROOT / "build/release/bin")).resolve()
RENDER = BIN / "bvhlab-render"
requires_render = pytest.mark.skipif(not RENDER.is_file(),
                                     reason=f"{RENDER} not built (make build)")

USAGE, IO = 2, 5
TEMP_MARK = ".bvhlab-tmp."
# Every image extension the tool writes (bvhlab/io/image.cpp).
EXTENSIONS = ["png", "jpg", "jpeg", "tif", "tiff", "exr", "bmp", "ppm"]
# A render slow enough to write that a signal lands while its temporary exists.
SLOW_WRITE = ["--spheres", "100", "--width", "2048", "--height", "2048", "--no-counts"]
# So many spheres that building them takes far longer than refusing a request does.
HUGE = ["--spheres", "30000000"]


def command(*args: str | Path) -> list[str]:
    return [str(RENDER), *map(str, args)]


def render(*args: str | Path, env: dict[str, str] | None = None) -> Outcome:
    done = subprocess.run(command(*args), capture_output=True, text=True, env=env, timeout=300)
    return Outcome(done.returncode, done.stdout, done.stderr)


def previous(folder: Path, *names: str) -> None:
    """Real images, as an earlier good run left them, under each of `names`."""
    for name in names:
        made = render("--spheres", "10", "--width", "24", "--height", "16", "--out", folder / name)
        assert made.status == 0, made.stderr


def temps(files: dict[str, str] | list[str]) -> list[str]:
    return [name for name in files if TEMP_MARK in name]


def assert_refused(outcome: Outcome, status: int, *words: str | Path) -> None:
    """Exit `status`, nothing on stdout, one line on stderr holding each of `words`."""
    assert outcome.status == status, (outcome.status, outcome.stderr)
    assert outcome.stdout == ""
    assert outcome.stderr.count("\n") == 1 and len(outcome.message_lines) == 1, outcome.stderr
    for word in words:
        assert str(word) in outcome.stderr, (word, outcome.stderr)


def assert_intact(before: dict[str, str], after: dict[str, str]) -> None:
    """The previous files byte for byte, and nothing else: no temporary, no new file."""
    assert temps(after) == [], after
    assert after == before
