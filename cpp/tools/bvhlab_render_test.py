"""bvhlab-render as a user meets it: the known answer, the JSON report, and bad input refused in
one line with exit status 2 and no file left behind."""
from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

import pytest

BIN = Path(os.environ.get("BVHLAB_BIN", Path(__file__).resolve().parents[2] / "build/release/bin")).resolve()
RENDER = BIN / "bvhlab-render"
PNG = b"\x89PNG\r\n\x1a\n"

pytestmark = pytest.mark.skipif(not RENDER.is_file(), reason=f"{RENDER} not built (make build)")


def render(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([str(RENDER), *args], capture_output=True, text=True, cwd=cwd)


def test_the_known_answer_and_its_report(tmp_path: Path) -> None:
    result = render("--spheres", "1000", "--out", str(tmp_path / "r.png"), "--heatmap",
                    str(tmp_path / "h.png"), "--hierarchy", str(tmp_path / "t.png"))
    assert result.returncode == 0, result.stderr
    report = json.loads(result.stdout)
    assert report["checksum"] == 65945430 and report["hit_pixels"] == 134237
    for key in ("spheres", "seed", "width", "height", "builder", "cutoff", "traversal",
                "build_seconds", "trace_seconds", "nodes", "depth", "box_tests_per_ray",
                "sphere_tests_per_ray", "bytes", "peak_rss_bytes"):
        assert key in report
    assert report["nodes"] == 1999 and report["depth"] == 10 and report["bytes"] == 28000
    for name in ("r.png", "h.png", "t.png"):
        assert (tmp_path / name).read_bytes().startswith(PNG)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["h.png", "r.png", "t.png"]


@pytest.mark.parametrize("builder", ["homework", "nth_element", "sort", "presort", "longest_axis"])
@pytest.mark.parametrize("traversal", ["recursive", "stack", "ordered_axis", "ordered_entry"])
def test_every_builder_and_traversal_gives_the_same_image(builder: str, traversal: str) -> None:
    result = render("--spheres", "100", "--builder", builder, "--traversal", traversal, "--threads", "2")
    assert result.returncode == 0, result.stderr
    assert json.loads(result.stdout)["checksum"] == 3728103


@pytest.mark.parametrize("args", [
    ["--builder", "sah_binned"], ["--builder", "sah_sweep", "--traversal", "binary"],
    ["--builder", "lbvh", "--traversal", "wide8_scalar", "--leaf-size", "1"],
    ["--builder", "sah_binned", "--bins", "8", "--leaf-size", "16"],
    ["--builder", "lbvh", "--traversal", "packet16_scalar"], ["--builder", "sah_binned", "--traversal", "packet16"],
    ["--builder", "sah_sweep", "--traversal", "wide8"],
    ["--embree"], ["--embree", "--traversal", "rtcIntersect16"],
])
def test_explicit_bvhs_and_embree_give_the_same_image(args: list[str]) -> None:
    result = render("--spheres", "100", "--threads", "2", *args)
    assert result.returncode == 0, result.stderr
    assert json.loads(result.stdout)["checksum"] == 3728103


def test_packets_cover_images_not_made_of_whole_tiles() -> None:
    size = ["--spheres", "1000", "--width", "98", "--height", "61", "--builder", "sah_binned"]
    sums = {json.loads(render(*size, "--traversal", t).stdout)["checksum"]
            for t in ("binary", "packet16", "packet16_scalar")}
    assert len(sums) == 1


def test_list_names_everything_a_script_can_sweep() -> None:
    listed = json.loads(render("--list").stdout)
    assert {"uniform", "clustered", "mixed_radii", "ground"} <= set(listed["scenes"])
    assert {"homework", "sah_binned", "sah_sweep", "lbvh"} <= set(listed["builders"])
    assert "recursive" in listed["traversals"]
    assert {"binary", "packet16", "packet16_scalar", "wide8"} <= set(listed["bvh_traversals"])
    assert listed["embree_traversals"] == ["rtcIntersect1", "rtcIntersect16"]


@pytest.mark.parametrize("args, words", [
    (["--builder", "sah_binned", "--traversal", "recursive"], "unknown --traversal 'recursive'"),
    (["--embree", "--traversal", "stack"], "unknown --traversal 'stack'"),
    (["--builder", "lbvh", "--hierarchy", "t.png"], "draws the homework's tree"),
    (["--leaf-size", "17"], "--leaf-size must be from 1 to 16"),
    (["--scene", "nope"], "unknown --scene 'nope'"),
    (["--bogus"], "unknown option '--bogus'"),
    (["--spheres"], "'--spheres' needs a value"),
    (["--spheres", "0"], "--spheres must be from 1"),
    (["--spheres", "-3"], "--spheres must be a whole number"),
    (["--spheres", "1e6"], "--spheres must be a whole number"),
    (["--spheres", "abc"], "--spheres must be a whole number"),
    (["--spheres", "1000000000"], "needs about"),
    (["--builder", "nope"], "unknown --builder 'nope'"),
    (["--traversal", "nope"], "unknown --traversal 'nope'"),
    (["--slab", "nope"], "unknown --slab 'nope'"),
    (["--cutoff", "0"], "--cutoff must be from 1 to 1024"),
    (["--cutoff", "1025"], "--cutoff must be from 1 to 1024"),
    (["--out", "/nonexistent/r.png"], "/nonexistent does not exist or is not writable"),
    (["--spheres", "10", "--spheres", "20"], "given twice"),
    (["stray"], "unexpected argument 'stray'"),
])
def test_bad_input_is_one_line_and_exit_2(tmp_path: Path, args: list[str], words: str) -> None:
    result = render(*args, "--heatmap", str(tmp_path / "h.png"), cwd=tmp_path)
    assert result.returncode == 2
    assert result.stdout == ""
    assert result.stderr.count("\n") == 1 and words in result.stderr, result.stderr
    assert list(tmp_path.iterdir()) == []


def test_an_unwritable_file_leaves_nothing_behind(tmp_path: Path) -> None:
    target = tmp_path / "r.png"
    target.mkdir()  # a directory where the image should go: the final rename must fail
    result = render("--spheres", "10", "--out", str(target))
    assert result.returncode == 2 and result.stderr.count("\n") == 1
    assert [p.name for p in tmp_path.iterdir()] == ["r.png"] and target.is_dir()
    assert list(target.iterdir()) == []
