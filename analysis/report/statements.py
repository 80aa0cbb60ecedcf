"""Section 3's subsections for the homework's statements judged by claims (j), (k) and (l): the
build's growth with N and the program's memory against the homework machine's 128 MB, and the
trees at one sample per pixel."""
from __future__ import annotations

from analysis.claims.claim import Claim
from analysis.claims.footprint import FITS
from analysis.claims.scaling import BAND, N_FIT_MIN, PER_DECADE
from analysis.figures import build_growth as fig_build_growth
from analysis.figures import footprint as fig_footprint
from analysis.report.homework_section import NOT_RUN
from analysis.report.inputs import Inputs
from analysis.report.part import Part
from analysis.tables import build_growth as table_build_growth
from analysis.tables import footprint as table_footprint
from analysis.tables import one_sample as table_one_sample
from analysis.util import fmt


def _verdict(claims: dict[str, Claim], key: str) -> str:
    c = claims[key]
    return f"**Verdict on ({key}), \"{c.hypothesis}\"**: *{c.verdict}*. {c.sentence}"


def _show(part: Part, table_mod, fig_mod, t, caption: str) -> list[str]:
    link = part.figure(fig_mod.NAME, fig_mod.figure(t))
    return [f"![{caption}]({link})", "", part.table(table_mod.NAME, table_mod.markdown(t))]


def growth(inp: Inputs, claims: dict[str, Claim], part: Part) -> list[str]:
    t = table_build_growth.table(inp.ours.frame("homework_table"))
    out = ["**The build's time against N lg N** (claim (j)). The homework tree's builds, cold "
           "and warm, as time per N·lg2 N, and against the fit t = a·N lg2 N + b·N (weighted "
           f"least squares on relative residuals) at N >= {fmt.count(N_FIT_MIN)}. Judged: how "
           "much the time per N lg N changes per tenfold N, inside "
           f"({1 / PER_DECADE:.3f}, {PER_DECADE:g}), and the fit within ±{BAND:.0%} at every "
           "fitted N.", "",
           *_show(part, table_build_growth, fig_build_growth, t, "Build time per N lg N"), "",
           _verdict(claims, "j"), "",
           "**Memory against the homework machine's 128 MB** (claim (k)). Peak resident memory "
           "of whole bvhlab-render runs (build, trace, image written) under `/usr/bin/time`. "
           "Judged: the part that grows with N at N = 1,000,000, above all of 128 MiB "
           f"(supported) or below {FITS:g} of it (refuted). This is our program's footprint, "
           "not the homework's; and thrashing itself is not measured, only the peak memory.", ""]
    if inp.process is None:
        out += [NOT_RUN.format(file="process_times.json"), ""]
    else:
        ft = table_footprint.table(inp.process.frame)
        out += [*_show(part, table_footprint, fig_footprint, ft, "Peak memory against N"), ""]
    return out + [_verdict(claims, "k")]


def one_sample(inp: Inputs, claims: dict[str, Claim], part: Part) -> list[str]:
    registries = inp.ours.registries("scene_families")
    t = table_one_sample.table(inp.ours.frame("scene_families"), registries.scene_families,
                               registries.pkd_builders)
    return ["**One sample per pixel** (claim (l)): each better tree's cold build + one image "
            "against the homework tree's, at each family's largest N (the break-even rows "
            "above; k* with Fieller's interval over processes). Each tree is traced by its "
            "fastest traversal, so a better tree's total carries its traversal too.", "",
            part.table(table_one_sample.NAME, table_one_sample.markdown(t)), "",
            _verdict(claims, "l")]


SECTIONS = [
    ("Growth with N: build time and memory", "homework_table", growth),
    ("One sample per pixel", "scene_families", one_sample),
]
