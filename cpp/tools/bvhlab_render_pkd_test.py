"""bvhlab-render --builder pkd: the P-k-d tree gives the homework tree's image and diffuse rays bit
for bit, reports its own size, tells its progress on long builds, and refuses what it lacks."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from bvhlab_render_secondary_test import CHECKSUM, HITS, RAYS
from bvhlab_render_test import PNG, USAGE, render

BUILDERS = ["pkd", "pkd_longest"]


def _supported(name: str) -> bool:
    listed = json.loads(render("--list").stdout)["traversal_registry"]
    return any(t["name"] == name and t["supported"] for t in listed)


# pkd_avx512 has no portable line to fall back on: only where this CPU runs it.
TRAVERSALS = ["pkd", "pkd_packet16", "pkd_packet16_scalar",
              *(["pkd_avx512"] if _supported("pkd_avx512") else [])]


def report(*args: str) -> dict:
    result = render(*args)
    assert result.returncode == 0, result.stderr
    assert result.stderr == ""
    return json.loads(result.stdout)


@pytest.mark.parametrize("builder", BUILDERS)
@pytest.mark.parametrize("traversal", TRAVERSALS)
@pytest.mark.parametrize("threads", ["1", "2"])
def test_the_known_answer_and_its_size(builder: str, traversal: str, threads: str) -> None:
    tree = ["--builder", builder, "--traversal", traversal, "--threads", threads]
    assert report("--spheres", "100", *tree)["checksum"] == 3728103
    r = report("--spheres", "1000", *tree)
    assert (r["checksum"], r["hit_pixels"]) == (65945430, 134237)
    assert r["traversal"] == traversal and r["builder"] == builder
    assert r["nodes"] == 1000 and r["depth"] == 9 and r["bytes"] == 16 * 1000
    assert r["box_tests_per_ray"] == 0 and r["sphere_tests_per_ray"] > 0


def test_the_breakpoint_changes_nothing_but_the_report() -> None:
    r = report("--spheres", "1000", "--builder", "pkd", "--cutoff", "1")
    assert r["checksum"] == 65945430 and r["cutoff"] == 1 and r["cutoff_from"] == "option"


def test_the_render_is_the_homework_trees_byte_for_byte(tmp_path: Path) -> None:
    report("--spheres", "1000", "--out", str(tmp_path / "homework.png"))
    report("--spheres", "1000", "--builder", "pkd", "--out", str(tmp_path / "pkd.png"))
    assert (tmp_path / "pkd.png").read_bytes().startswith(PNG)
    assert (tmp_path / "pkd.png").read_bytes() == (tmp_path / "homework.png").read_bytes()


@pytest.mark.parametrize("scene", ["clustered", "mixed_radii", "ground"])
def test_every_family_gives_the_homework_trees_image(scene: str) -> None:
    want = report("--spheres", "2000", "--scene", scene)
    for builder in BUILDERS:
        got = report("--spheres", "2000", "--scene", scene, "--builder", builder, "--threads", "2")
        assert (got["checksum"], got["hit_pixels"]) == (want["checksum"], want["hit_pixels"])
    if scene == "clustered":  # one radius: none kept beside the nodes
        assert got["bytes"] == 16 * 2000
    else:
        assert got["bytes"] > 16 * 2000


@pytest.mark.parametrize("kind", ["diffuse", "occlusion"])
@pytest.mark.parametrize("traversal", TRAVERSALS)
def test_the_diffuse_rays_are_the_homework_trees(kind: str, traversal: str) -> None:
    r = report("--spheres", "100", "--threads", "2", "--builder", "pkd", "--traversal", traversal,
               "--secondary", kind)
    assert (r["secondary_rays"], r["secondary_hits"]) == (RAYS, HITS)
    assert r["secondary_checksum"] == (CHECKSUM if kind == "diffuse" else None)
    assert r["secondary_box_tests_per_ray"] == 0


def test_a_long_build_tells_its_progress() -> None:
    result = render("--spheres", "10000000", "--builder", "pkd", "--threads", "2", "--width", "8",
                    "--height", "8", "--no-counts")
    assert result.returncode == 0, result.stderr
    lines = result.stderr.splitlines()
    steps = [f"{p}%" for p in range(10, 101, 10)]
    for stage in ("making the spheres", "building"):
        told = [line.rsplit(" ", 1)[1] for line in lines if f"P-k-d tree: {stage} " in line]
        assert told == steps, result.stderr
    assert len(lines) == 20 and all(line.startswith("bvhlab-render: ") for line in lines)
    assert json.loads(result.stdout)["spheres"] == 10000000


@pytest.mark.parametrize("args, words", [
    (["--slab", "smits"], "--slab does not apply"),
    (["--leaf-size", "4"], "--leaf-size does not apply"),
    (["--bins", "8"], "--bins does not apply"),
    (["--heatmap", "h.png"], "--heatmap does not apply: it counts box tests"),
    (["--secondary", "diffuse", "--secondary-heatmap", "h.png"], "--secondary-heatmap does not apply"),
    (["--hierarchy", "t.png"], "draws the homework's tree"),
    (["--traversal", "recursive"], "unknown --traversal 'recursive'"),
    (["--traversal", "binary"], "unknown --traversal 'binary'"),
    (["--spheres", "1073741824"], "--spheres must be from 1 to 1073741823"),
])
def test_what_the_pkd_tree_lacks_is_refused(tmp_path: Path, args: list[str], words: str) -> None:
    result = render("--builder", "pkd", *args, cwd=tmp_path)
    assert result.returncode == USAGE and result.stdout == ""
    assert result.stderr.count("\n") == 1 and words in result.stderr, result.stderr
    assert list(tmp_path.iterdir()) == []
