"""Section 3 of the report: one subsection per experiment, each a figure, a table of medians
with intervals and the verdict of the claim it tests. An experiment not run says so."""
from __future__ import annotations

from typing import Callable

from matplotlib.figure import Figure

from analysis.claims import margins
from analysis.claims.claim import Claim
from analysis.figures import build_modes as fig_build_modes
from analysis.figures import insertion_cutoff as fig_insertion_cutoff
from analysis.figures import partition_vs_sort as fig_partition_vs_sort
from analysis.figures import power_of_two as fig_power_of_two
from analysis.figures import slab_insitu as fig_slab_insitu
from analysis.figures import slab_micro as fig_slab_micro
from analysis.figures import split_axis as fig_split_axis
from analysis.figures import traversal as fig_traversal
from analysis.report import beyond, statements
from analysis.report.homework_section import NOT_RUN
from analysis.report.inputs import Inputs
from analysis.report.part import Part
from analysis.report.tuned_text import current_cutoff, tuned_lines
from analysis.tables import build_modes as table_build_modes
from analysis.tables import build_share as table_build_share
from analysis.tables import insertion_cutoff as table_insertion_cutoff
from analysis.tables import partition_vs_sort as table_partition_vs_sort
from analysis.tables import power_of_two as table_power_of_two
from analysis.tables import slab_insitu as table_slab_insitu
from analysis.tables import slab_micro as table_slab_micro
from analysis.tables import split_axis as table_split_axis
from analysis.tables import traversal as table_traversal


def _verdict(claims: dict[str, Claim], key: str) -> str:
    c = claims[key]
    return f"**Verdict on ({key}), \"{c.hypothesis}\"**: *{c.verdict}*. {c.sentence}"


def show(part: Part, table_mod, fig_mod, t, fig: Figure, caption: str) -> list[str]:
    """The figure's link and the table's Markdown, both kept in `part` for the writer."""
    link = part.figure(fig_mod.NAME, fig)
    return [f"![{caption}]({link})", "", part.table(table_mod.NAME, table_mod.markdown(t))]


def build_modes(inp: Inputs, claims: dict[str, Claim], part: Part) -> list[str]:
    df = inp.ours.frame("homework_table")
    t = table_build_modes.table(df)
    return ["How much of the build is meeting new memory: the homework's build in each memory "
            "mode, and the page-fault share of the cold builds, 1 − warm ÷ cold. The homework "
            "table's preprocessing is the cold build.", "",
            *show(part, table_build_modes, fig_build_modes, t, fig_build_modes.figure(t),
                  "Build time by memory mode"), "",
            "The homework found preprocessing did not dominate. The build's share of build + "
            "trace, claim (a)'s effect, for each image size traced and each cold build (huge "
            "pages; 4 KiB pages), judged over the homework's N as (a) is:", "",
            part.table(table_build_share.NAME,
                       table_build_share.markdown(table_build_share.table(df, margins.A))),
            "", _verdict(claims, "a")]


def partition_vs_sort(inp: Inputs, claims: dict[str, Claim], part: Part) -> list[str]:
    t = table_partition_vs_sort.table(inp.ours.frame("partition_vs_sort"))
    return ["Warm builds of the same tree by the homework's quickselect, `std::nth_element`, "
            "`std::sort` of every subarray, and one sort per axis up front (keys tie-break by "
            "index, so every method builds the identical tree).", "",
            *show(part, table_partition_vs_sort, fig_partition_vs_sort, t,
                  fig_partition_vs_sort.figure(t, inp.ours.registries("partition_vs_sort").builders),
                  "Build time by partitioning method"), "", _verdict(claims, "b")]


def insertion_cutoff(inp: Inputs, claims: dict[str, Claim], part: Part) -> list[str]:
    t = table_insertion_cutoff.table(inp.ours.frame("insertion_cutoff"))
    fig = fig_insertion_cutoff.figure(t, current_cutoff(inp))
    out = ["Warm build time for each insertion-sort breakpoint, and quickselect alone on random "
           "keys so the breakpoint's effect shows apart from the rest of the build; every "
           "breakpoint builds the same tree.", "",
           *show(part, table_insertion_cutoff, fig_insertion_cutoff, t, fig,
                 "Build time against the breakpoint"), ""]
    return out + tuned_lines(inp) + [_verdict(claims, "c")]


def slab_test(inp: Inputs, claims: dict[str, Claim], part: Part) -> list[str]:
    df = inp.ours.frame("slab_test")
    micro, insitu = table_slab_micro.table(df), table_slab_insitu.table(df)
    slabs = inp.ours.registries("slab_test").slabs
    return ["**Micro-benchmark**: each box test over a fixed batch of ray-box pairs with a set "
            "share of hits; time per test.", "",
            *show(part, table_slab_micro, fig_slab_micro, micro, fig_slab_micro.figure(micro, slabs),
                  "Time per box test"), "",
            "**In situ**: the homework tree traced with each box test in the recursive "
            "traversal. Claim (d) is judged from the ablation beside it: the same traversal "
            "evaluating the Williams test twice at every box (`BM_BoxTestTwice`); the "
            "micro-benchmark is context, not evidence for (d).", "",
            *show(part, table_slab_insitu, fig_slab_insitu, insitu,
                  fig_slab_insitu.figure(insitu, slabs), "Trace time by box test"),
            "", _verdict(claims, "d"), "", _verdict(claims, "e")]


def traversal(inp: Inputs, claims: dict[str, Claim], part: Part) -> list[str]:
    t = table_traversal.table(inp.ours.frame("traversal"))
    return ["The homework tree traced by the recursive traversal, an explicit stack, and "
            "stacks that visit the nearer child first (by the split axis, or by entry "
            "distance); Williams box test throughout.", "",
            *show(part, table_traversal, fig_traversal, t,
                  fig_traversal.figure(t, inp.ours.registries("traversal").traversals),
                  "Trace time by traversal"), "",
            _verdict(claims, "f")]


def split_axis(inp: Inputs, claims: dict[str, Claim], part: Part) -> list[str]:
    t = table_split_axis.table(inp.ours.frame("split_axis"))
    return ["The homework's rewrite: cut each node along its longest extent instead of cycling "
            "x, y, z. Cold build and trace time, their total, and the trees' SAH cost.", "",
            *show(part, table_split_axis, fig_split_axis, t, fig_split_axis.figure(t),
                  "Longest-axis cuts"), "",
            _verdict(claims, "h")]


def power_of_two(inp: Inputs, claims: dict[str, Claim], part: Part) -> list[str]:
    t = table_power_of_two.table(inp.ours.frame("power_of_two"))
    return ["The homework tree at N = 2^k, 2^k + m and 2^(k+1), the perfect tree as deep as "
            "every 2^k + m. *Right spine*: the path of right children from the root, where the "
            "homework expected long thin boxes; its *aspect* is the longest over the shortest "
            "extent of its boxes, weighted by their area. *Thin boxes*: the share of interior "
            "boxes whose longest extent is over 4 times their shortest. Ratios are to 2^(k+1), "
            "which without the artefact costs a ray at least as much; † marks the N claim (g) "
            "is judged at.", "",
            *show(part, table_power_of_two, fig_power_of_two, t, fig_power_of_two.figure(t),
                  "Powers of two"), "",
            _verdict(claims, "g")]


SECTIONS: list[tuple[str, str, Callable[[Inputs, dict[str, Claim], Part], list[str]]]] = [
    ("Memory: cold and warm builds", "homework_table", build_modes),
    ("Partitioning against sorting", "partition_vs_sort", partition_vs_sort),
    ("The insertion-sort breakpoint", "insertion_cutoff", insertion_cutoff),
    ("Box tests: micro-benchmark and in situ", "slab_test", slab_test),
    ("Traversals", "traversal", traversal),
    ("Split axis: cycling against longest", "split_axis", split_axis),
    ("Powers of two", "power_of_two", power_of_two),
    *beyond.SECTIONS,
    *statements.SECTIONS,
]


def experiments(inp: Inputs, claims: list[Claim]) -> Part:
    by_key = {c.key: c for c in claims}
    part = Part(["## 3. The experiments", ""])
    for i, (title, experiment, make) in enumerate(SECTIONS, start=1):
        part.add(f"### 3.{i} {title}", "")
        if inp.ours.frame(experiment) is None:
            part.add(NOT_RUN.format(file=inp.file_of(experiment)), "")
            continue
        part.add(*make(inp, by_key, part), "")
    return part
