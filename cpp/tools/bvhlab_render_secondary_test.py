"""bvhlab-render --secondary: the diffuse rays after the image, the same answer from every tree
and traversal, its report fields, and what it refuses."""
from __future__ import annotations

import json
from pathlib import Path

import pytest
from matplotlib.image import imread

from bvhlab_render_test import PNG, USAGE, embree_built, render

# N = 100, four diffuse rays a hit pixel of the 512x512 image: rays, those that hit, and the sum
# of (hit sphere + 1), from the library's own sphere test (every traversal is bit-exact with it).
RAYS, HITS, CHECKSUM = 325444, 69559, 3183573
TREES = [["--builder", "homework", "--traversal", "recursive"],
         ["--builder", "presort", "--traversal", "stack", "--slab", "smits"],
         ["--builder", "sah_binned", "--traversal", "binary"],
         ["--builder", "sah_sweep", "--traversal", "packet16"],
         ["--builder", "lbvh", "--traversal", "wide8"],
         ["--builder", "homework_bvh", "--traversal", "packet16",
          "--secondary-traversal", "binary"]]


def secondary(*args: str) -> dict:
    result = render("--spheres", "100", "--threads", "2", *args)
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout)


@pytest.mark.parametrize("tree", TREES)
def test_every_tree_and_traversal_gives_the_same_diffuse_hits(tree: list[str]) -> None:
    report = secondary(*tree, "--secondary", "diffuse", "--spp", "4")
    assert (report["secondary_rays"], report["secondary_hits"],
            report["secondary_checksum"]) == (RAYS, HITS, CHECKSUM)
    assert report["secondary"] == "diffuse" and report["spp"] == 4
    assert report["secondary_seconds"] > 0 and report["secondary_box_tests_per_ray"] > 0
    assert report["checksum"] == 3728103  # the image is the image without them


@pytest.mark.parametrize("tree", TREES)
def test_occlusion_flags_exactly_the_rays_that_hit(tree: list[str]) -> None:
    report = secondary(*tree, "--secondary", "occlusion", "--spp", "4")
    assert (report["secondary_rays"], report["secondary_hits"]) == (RAYS, HITS)
    assert report["secondary_checksum"] is None


def test_one_ray_a_hit_pixel_with_spp_1() -> None:
    one = secondary("--secondary", "diffuse", "--spp", "1")
    assert one["secondary_rays"] == RAYS // 4 == one["hit_pixels"]


def test_without_secondary_its_fields_are_null() -> None:
    report = secondary()
    for key in ("secondary", "spp", "secondary_traversal", "secondary_rays", "secondary_seconds",
                "secondary_hits", "secondary_checksum", "secondary_box_tests_per_ray"):
        assert report[key] is None, key


def test_embree_traces_the_same_rays_but_for_a_few_grazing_ones() -> None:
    if not embree_built():
        pytest.skip("built without Embree")
    for kind, traversal in (("diffuse", "rtcIntersect1"), ("occlusion", "rtcIntersect1"),
                            ("diffuse", "rtcIntersect16")):
        report = secondary("--embree", "--secondary", kind, "--spp", "4",
                           "--secondary-traversal", traversal)
        assert report["secondary_rays"] == RAYS
        assert abs(report["secondary_hits"] - HITS) <= 4, report  # one ray in 10^5 may graze


def test_list_names_the_secondary_traversals() -> None:
    listed = json.loads(render("--list").stdout)
    assert {"recursive", "binary", "packet16_scalar", "wide8_scalar"} <= set(
        listed["secondary_traversals"])


def test_ambient_occlusion_shows_each_hit_pixels_share_of_open_rays(tmp_path: Path) -> None:
    report = secondary("--builder", "sah_binned", "--secondary", "occlusion", "--spp", "16",
                       "--ao", str(tmp_path / "ao.png"), "--secondary-heatmap",
                       str(tmp_path / "box.png"), "--out", str(tmp_path / "render.png"))
    assert report["secondary_rays"] == 16 * report["hit_pixels"]
    for name in ("ao.png", "box.png"):
        assert (tmp_path / name).read_bytes().startswith(PNG)
    ao, render = (imread(tmp_path / name)[..., :3] for name in ("ao.png", "render.png"))
    grey = (ao[..., 0] == ao[..., 2])  # background is bluish, occlusion grey
    background = render[0, 0]  # the image's corner sees no sphere at N = 100
    assert (grey == ~(render == background).all(axis=-1)).all()  # the same pixels hit
    assert grey.sum() == report["hit_pixels"]
    share = 1 - report["secondary_hits"] / report["secondary_rays"]
    assert abs(float(ao[grey, 0].mean()) - share) < 1 / 255


@pytest.mark.parametrize("args, words", [
    (["--secondary", "diffuse", "--ao", "ao.png"], "--ao draws occlusion rays"),
    (["--ao", "ao.png"], "--ao does not apply"),
    (["--secondary", "diffuse", "--no-counts", "--secondary-heatmap", "s.png"],
     "--secondary-heatmap needs a counting trace"),
    (["--secondary", "mirror"], "unknown --secondary 'mirror'"),
    (["--spp", "4"], "--spp does not apply"),
    (["--secondary-traversal", "stack"], "--secondary-traversal does not apply"),
    (["--secondary", "diffuse", "--spp", "0"], "--spp must be from 1 to 1024"),
    (["--secondary", "diffuse", "--secondary-traversal", "binary"],
     "'binary' is not a traversal of the homework tree"),
    (["--builder", "sah_binned", "--secondary", "diffuse", "--secondary-traversal", "wide8"],
     "'wide8' is not a traversal of the bvh tree"),
    (["--secondary", "diffuse", "--secondary-traversal", "nope"], "'nope' is not a traversal"),
])
def test_bad_secondary_requests_are_one_line_and_exit_2(tmp_path: Path, args: list[str],
                                                        words: str) -> None:
    result = render("--spheres", "10", *args, cwd=tmp_path)
    assert result.returncode == USAGE and result.stdout == ""
    assert result.stderr.count("\n") == 1 and words in result.stderr, result.stderr
    assert list(tmp_path.iterdir()) == []


def test_embree_has_no_count_for_the_heatmap() -> None:
    if not embree_built():
        pytest.skip("built without Embree")
    result = render("--spheres", "10", "--embree", "--secondary", "diffuse",
                    "--secondary-heatmap", "s.png")
    assert result.returncode == USAGE and "needs a counting trace" in result.stderr
