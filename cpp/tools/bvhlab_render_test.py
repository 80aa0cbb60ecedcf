"""bvhlab-render as a user meets it: the known answer, the JSON report, its help and version, and
every failure refused in one line with its exit status (2 usage, 4 memory, 5 input/output) and no
file left behind."""
from __future__ import annotations

import json
import os
import re
import subprocess
from pathlib import Path

import pytest

BIN = Path(os.environ.get("BVHLAB_BIN", Path(__file__).resolve().parents[2] / "build/release/bin")).resolve()
RENDER = BIN / "bvhlab-render"
PNG = b"\x89PNG\r\n\x1a\n"

pytestmark = pytest.mark.skipif(not RENDER.is_file(), reason=f"{RENDER} not built (make build)")
USAGE, OUT_OF_MEMORY, IO = 2, 4, 5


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
                "sphere_tests_per_ray", "bytes", "peak_rss_bytes", "commit"):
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
])
def test_explicit_bvhs_give_the_same_image(args: list[str]) -> None:
    result = render("--spheres", "100", "--threads", "2", *args)
    assert result.returncode == 0, result.stderr
    assert json.loads(result.stdout)["checksum"] == 3728103


@pytest.mark.parametrize("builder, leaf_size", [("homework_bvh", 1), ("sah_binned", 8)])
def test_the_report_gives_the_leaf_size_the_builder_used(builder: str, leaf_size: int) -> None:
    result = render("--spheres", "100", "--builder", builder)
    assert result.returncode == 0, result.stderr
    report = json.loads(result.stdout)
    assert report["leaf_size"] == leaf_size and report["checksum"] == 3728103


def embree_built() -> bool:
    return bool(json.loads(render("--list").stdout)["embree_traversals"])


@pytest.mark.parametrize("args", [["--embree", "--threads", "2"],
                                  ["--embree", "--traversal", "rtcIntersect16", "--threads", "2"]])
def test_embree_gives_the_same_image(args: list[str]) -> None:
    if not embree_built():
        pytest.skip("built without Embree")
    result = render("--spheres", "100", *args)
    assert result.returncode == 0, result.stderr
    assert json.loads(result.stdout)["checksum"] == 3728103


def test_without_embree_the_option_says_so() -> None:
    if embree_built():
        pytest.skip("built with Embree")
    result = render("--embree")
    assert result.returncode == USAGE and "built without Embree" in result.stderr
    assert result.stderr.count("\n") == 1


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
    assert sorted(listed["embree_traversals"]) in ([], ["rtcIntersect1", "rtcIntersect16"])
    trees = {t["name"]: t["tree"] for t in listed["traversal_registry"]}
    assert trees["recursive"] == "homework" and trees["binary"] == "bvh" and trees["wide8_scalar"] == "wide_bvh"
    rays = {t["name"]: t["rays_per_packet"] for t in listed["traversal_registry"]}
    assert rays["packet16_scalar"] == 16 and rays["binary"] == 1 and rays["wide8_scalar"] == 1
    packets = [t["name"] for t in listed["traversal_registry"] if t["rays_per_packet"] > 1]
    assert listed["registries"]["bvhlab_packet_traversals"].split(",") == packets
    most = listed["max_spheres"]
    assert most == 2**30 - 1
    beyond = render("--spheres", str(most + 1))
    assert beyond.returncode != 0 and f"--spheres must be from 1 to {most}" in beyond.stderr


@pytest.mark.parametrize("args, words", [
    (["--builder", "sah_binned", "--traversal", "recursive"], "unknown --traversal 'recursive'"),
    (["--builder", "lbvh", "--hierarchy", "t.png"], "draws the homework's tree"),
    (["--builder", "sah_binned", "--leaf-size", "17"], "--leaf-size must be from 1 to 16"),
    (["--scene", "nope"], "unknown --scene 'nope'"),
    (["--bogus"], "unknown option '--bogus'"),
    (["--spheres"], "'--spheres' needs a value"),
    (["--spheres", "--seed", "3"], "'--spheres' needs a value"),
    (["--spheres=", "--seed", "3"], "'--spheres' needs a value"),
    (["--no-counts=1"], "'--no-counts' takes no value"),
    (["--spheres", "0"], "--spheres must be from 1"),
    (["--spheres", "-3"], "--spheres must be a whole number"),
    (["--spheres", "1e6"], "--spheres must be a whole number"),
    (["--spheres", "abc"], "--spheres must be a whole number"),
    (["--builder", "nope"], "unknown --builder 'nope'"),
    (["--traversal", "nope"], "unknown --traversal 'nope'"),
    (["--slab", "nope"], "unknown --slab 'nope'"),
    (["--cutoff", "0"], "--cutoff must be from 1 to 1024"),
    (["--cutoff", "1025"], "--cutoff must be from 1 to 1024"),
    (["--spheres", "10", "--spheres=20"], "given twice"),
    (["stray"], "unexpected argument 'stray'"),
    (["--levels", "1,2"], "--levels does not apply"),
    (["--builder", "lbvh", "--traversal", "binary", "--slab", "smits"], "--slab does not apply"),
    (["--builder", "sah_binned", "--cutoff", "8"], "--cutoff does not apply"),
    (["--leaf-size", "4"], "--leaf-size does not apply"),
    (["--builder", "homework_bvh", "--leaf-size", "4"],
     "--leaf-size does not apply: homework_bvh's leaves hold 1 sphere each"),
    (["--bins", "8"], "--bins does not apply"),
    (["--builder", "lbvh", "--bins", "8"], "--bins does not apply"),
    (["--builder", "sah_sweep", "--bins", "8"], "--bins does not apply"),
])
def test_bad_input_is_one_line_and_exit_2(tmp_path: Path, args: list[str], words: str) -> None:
    result = render(*args, "--heatmap", str(tmp_path / "h.png"), cwd=tmp_path)
    assert result.returncode == USAGE
    assert result.stdout == ""
    assert result.stderr.count("\n") == 1 and words in result.stderr, result.stderr
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("args, words", [
    (["--slab", "smits"], "--slab does not apply"),
    (["--builder", "homework"], "--builder does not apply"),
    (["--cutoff", "8"], "--cutoff does not apply"),
    (["--leaf-size", "4"], "--leaf-size does not apply"),
    (["--bins", "8"], "--bins does not apply"),
    (["--traversal", "stack"], "unknown --traversal 'stack'"),
])
def test_options_embree_would_ignore_are_refused(args: list[str], words: str) -> None:
    if not embree_built():
        pytest.skip("built without Embree")
    result = render("--spheres", "10", "--embree", *args)
    assert result.returncode == USAGE and result.stdout == ""
    assert result.stderr.count("\n") == 1 and words in result.stderr, result.stderr


def test_values_follow_the_option_either_way() -> None:
    spaced = json.loads(render("--spheres", "10", "--width", "64").stdout)
    joined = json.loads(render("--spheres=10", "--width=64").stdout)
    assert spaced["checksum"] == joined["checksum"] and joined["width"] == 64
    assert json.loads(render("--spheres=10").stdout)["checksum"] == 275503


@pytest.mark.parametrize("args", [["-h"], ["--help"], ["--spheres", "10", "-h"],
                                  ["--bogus", "-h"], ["--spheres", "0", "--help"],
                                  ["stray", "--version", "-h"], ["--spheres", "-h"]])
def test_help_wins_over_everything_else(args: list[str]) -> None:
    result = render(*args)
    assert result.returncode == 0 and result.stderr == ""
    assert result.stdout.startswith("Builds a tree")
    assert "--spheres N" in result.stdout and "Exit status:" in result.stdout


def test_help_fits_80_columns_and_names_every_json_field_and_exit_status() -> None:
    text = render("--help").stdout
    assert max(len(line) for line in text.splitlines()) <= 80
    fields = json.loads(render("--spheres", "10", "--builder", "sah_binned").stdout)
    documented = text.split("Output:")[1].split("Exit status:")[0]
    for field in fields:
        assert f" {field} " in documented or f" {field}," in documented, field
    statuses = [line.split()[0] for line in text.split("Exit status:")[1].splitlines() if line.strip()]
    assert statuses == ["0", "1", "2", "3", "4", "5"]


def test_version_names_the_commit_the_report_carries() -> None:
    result = render("--version")
    assert result.returncode == 0 and result.stderr == ""
    name, commit = result.stdout.splitlines()
    assert re.fullmatch(r"bvhlab-render \d+\.\d+\.\d+", name), name
    assert re.fullmatch(r"commit ([0-9a-f]{40}(-dirty)?|unknown)", commit), commit
    assert json.loads(render("--spheres", "1").stdout)["commit"] == commit.split()[1]


def test_more_memory_than_there_is_is_exit_4(tmp_path: Path) -> None:
    result = render("--spheres", "1000000000", "--out", str(tmp_path / "r.png"))
    assert result.returncode == OUT_OF_MEMORY and result.stdout == ""
    assert result.stderr.count("\n") == 1 and "needs about" in result.stderr
    assert list(tmp_path.iterdir()) == []


def test_an_output_directory_that_is_not_there_is_exit_5() -> None:
    result = render("--spheres", "10", "--out", "/nonexistent/r.png")
    assert result.returncode == IO and result.stdout == ""
    assert result.stderr.count("\n") == 1
    assert "/nonexistent does not exist or is not writable" in result.stderr


def test_a_report_that_cannot_be_written_is_exit_5() -> None:
    with open("/dev/full", "w") as full:
        result = subprocess.run([str(RENDER), "--spheres", "10"], stdout=full, stderr=subprocess.PIPE,
                                text=True)
    assert result.returncode == IO and "cannot write the report" in result.stderr


def test_an_unwritable_file_leaves_nothing_behind(tmp_path: Path) -> None:
    target = tmp_path / "r.png"
    target.mkdir()  # a directory where the image should go: the final rename must fail
    result = render("--spheres", "10", "--out", str(target))
    assert result.returncode == IO and result.stderr.count("\n") == 1
    assert [p.name for p in tmp_path.iterdir()] == ["r.png"] and target.is_dir()
    assert list(target.iterdir()) == []
