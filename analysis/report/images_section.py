"""Section 5 of the report: the C++ tool's renders, hierarchy drawings and heatmaps, linked
from reports/images/ (the report renders nothing)."""
from __future__ import annotations

import re
from pathlib import PurePosixPath

from analysis.report.inputs import Inputs
from analysis.report.part import Part
from analysis.util import fmt

IMAGE_KINDS = (
    ("render", re.compile(r"^render-(\d+)\.png$"), "Renders"),
    ("hierarchy", re.compile(r"^hierarchy-(\d+)\.png$"), "Images of the hierarchy"),
    ("heatmap", re.compile(r"^heatmap-(?:(.+)-)?(\d+)\.png$"), "Heatmaps of box tests per pixel"),
    ("ao", re.compile(r"^ao-(.+)-(\d+)\.png$"),
     "Ambient occlusion: the share of 16 diffuse rays a hit pixel that nothing occludes"),
    ("secondary_heatmap", re.compile(r"^secondary-heatmap-(.+)-(\d+)\.png$"),
     "Box tests per diffuse ray (4 a hit pixel, each pixel's mean; 8-wide BVH)"),
)


def _image_key(m: re.Match) -> tuple[str, int]:
    groups = m.groups()
    return (groups[0] or "") if len(groups) > 1 else "", int(groups[-1])


def images_section(inp: Inputs) -> Part:
    out = ["## 5. Images", "",
           "Written by bvhlab's own tool (`bvhlab-render`) through OpenImageIO.", ""]
    files = inp.image_files
    rel = PurePosixPath(inp.images_link)
    found = False
    for _, pattern, title in IMAGE_KINDS:
        matched = [(m, f) for f in files if (m := pattern.match(f))]
        if not matched:
            continue
        found = True
        out += [f"### {title}", ""]
        for builder, n, f in sorted(_image_key(m) + (f,) for m, f in matched):
            label = f"N = {fmt.count(n)}" + (f", {builder}" if builder else "")
            out += [f"![{title}: {label}]({(rel / f).as_posix()})", f"*{label}*", ""]
    if not found:
        out.append(f"Not run: no images in {inp.images}.")
    return Part(out + [""])
