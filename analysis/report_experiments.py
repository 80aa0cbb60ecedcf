"""Section 3 of the report: one subsection per experiment, each a figure, a table of medians
with intervals and the verdict of the claim it tests. An experiment not run says so."""
from __future__ import annotations

from typing import Callable

from analysis import (fig_build_modes, fig_insertion_cutoff, fig_partition_vs_sort,
                      fig_power_of_two, fig_slab_insitu, fig_slab_micro, fig_split_axis,
                      fig_traversal, table_build_modes, table_insertion_cutoff,
                      table_partition_vs_sort, table_power_of_two, table_slab_insitu,
                      table_slab_micro, table_split_axis, table_traversal)
from analysis import fmt, report_beyond
from analysis.claims import Claim
from analysis.inputs import Inputs
from analysis.report_sections import NOT_RUN


def _verdict(claims: dict[str, Claim], key: str) -> str:
    c = claims[key]
    return f"**Verdict on ({key}), \"{c.hypothesis}\"**: *{c.verdict}*. {c.sentence}"


def _show(inp: Inputs, table_mod, fig_mod, t, caption: str, fig=None) -> list[str]:
    link = inp.save_figure(fig if fig is not None else fig_mod.figure(t), fig_mod.NAME)
    return [f"![{caption}]({link})", "", inp.save_table(table_mod.markdown(t), table_mod.NAME)]


def build_modes(inp: Inputs, claims: dict[str, Claim]) -> list[str]:
    df = inp.ours.frame("homework_table")
    t = table_build_modes.table(df)
    return ["How much of the build is meeting new memory: the homework's build in each memory "
            "mode, and the page-fault share of the cold builds, 1 − warm ÷ cold. The homework "
            "table's preprocessing is the cold build.", "",
            *_show(inp, table_build_modes, fig_build_modes, t, "Build time by memory mode")]


def partition_vs_sort(inp: Inputs, claims: dict[str, Claim]) -> list[str]:
    t = table_partition_vs_sort.table(inp.ours.frame("partition_vs_sort"))
    return ["Warm builds of the same tree by the homework's quickselect, `std::nth_element`, "
            "`std::sort` of every subarray, and one sort per axis up front (keys tie-break by "
            "index, so every method builds the identical tree).", "",
            *_show(inp, table_partition_vs_sort, fig_partition_vs_sort, t,
                   "Build time by partitioning method"), "", _verdict(claims, "b")]


def insertion_cutoff(inp: Inputs, claims: dict[str, Claim]) -> list[str]:
    t = table_insertion_cutoff.table(inp.ours.frame("insertion_cutoff"))
    tuned = inp.tuned.get("cutoff") if inp.tuned else None
    fig = fig_insertion_cutoff.figure(t, tuned)
    out = ["Warm build time for each insertion-sort breakpoint, and quickselect alone on random "
           "keys so the breakpoint's effect shows apart from the rest of the build; every "
           "breakpoint builds the same tree.", "",
           *_show(inp, table_insertion_cutoff, fig_insertion_cutoff, t,
                  "Build time against the breakpoint", fig=fig), ""]
    if inp.tuned:
        same = ", ".join(map(str, inp.tuned.get("indistinguishable", [])))
        out += [f"**Tuned breakpoint** (`make tune-cutoff`, tuned.json): {tuned}, over "
                f"N = {', '.join(fmt.count(n) for n in inp.tuned.get('n', []))}; not distinguishable from it: "
                f"{same}. Method: {inp.tuned.get('method', '?')}.", ""]
    else:
        out += ["**Tuned breakpoint**: not run (no tuned.json; `make tune-cutoff` writes it).",
                ""]
    return out + [_verdict(claims, "c")]


def slab_test(inp: Inputs, claims: dict[str, Claim]) -> list[str]:
    df = inp.ours.frame("slab_test")
    micro, insitu = table_slab_micro.table(df), table_slab_insitu.table(df)
    return ["**Micro-benchmark**: each box test over a fixed batch of ray-box pairs with a set "
            "share of hits; time per test.", "",
            *_show(inp, table_slab_micro, fig_slab_micro, micro, "Time per box test"), "",
            "**In situ**: the homework tree traced with each box test in the recursive "
            "traversal.", "",
            *_show(inp, table_slab_insitu, fig_slab_insitu, insitu, "Trace time by box test"),
            "", _verdict(claims, "d"), "", _verdict(claims, "e")]


def traversal(inp: Inputs, claims: dict[str, Claim]) -> list[str]:
    t = table_traversal.table(inp.ours.frame("traversal"))
    return ["The homework tree traced by the recursive traversal, an explicit stack, and "
            "stacks that visit the nearer child first (by the split axis, or by entry "
            "distance); Williams box test throughout.", "",
            *_show(inp, table_traversal, fig_traversal, t, "Trace time by traversal"), "",
            _verdict(claims, "f")]


def split_axis(inp: Inputs, claims: dict[str, Claim]) -> list[str]:
    t = table_split_axis.table(inp.ours.frame("split_axis"))
    return ["The homework's rewrite: cut each node along its longest extent instead of cycling "
            "x, y, z. Cold build and trace time, their total, and the trees' SAH cost.", "",
            *_show(inp, table_split_axis, fig_split_axis, t, "Longest-axis cuts"), "",
            _verdict(claims, "h")]


def power_of_two(inp: Inputs, claims: dict[str, Claim]) -> list[str]:
    t = table_power_of_two.table(inp.ours.frame("power_of_two"))
    return ["The homework tree at N = 2^k, 2^k + 1 and 1.5 · 2^k. *Thin boxes*: the share of "
            "interior boxes whose longest extent is over 4 times their shortest; the *right "
            "spine* is the path of right children from the root.", "",
            *_show(inp, table_power_of_two, fig_power_of_two, t, "Powers of two"), "",
            _verdict(claims, "g")]


SECTIONS: list[tuple[str, str, Callable[[Inputs, dict[str, Claim]], list[str]]]] = [
    ("Memory: cold and warm builds", "homework_table", build_modes),
    ("Partitioning against sorting", "partition_vs_sort", partition_vs_sort),
    ("The insertion-sort breakpoint", "insertion_cutoff", insertion_cutoff),
    ("Box tests: micro-benchmark and in situ", "slab_test", slab_test),
    ("Traversals", "traversal", traversal),
    ("Split axis: cycling against longest", "split_axis", split_axis),
    ("Powers of two", "power_of_two", power_of_two),
    *report_beyond.SECTIONS,
]


def experiments(inp: Inputs, claims: list[Claim]) -> str:
    by_key = {c.key: c for c in claims}
    out = ["## 3. The experiments", ""]
    for i, (title, experiment, make) in enumerate(SECTIONS, start=1):
        out += [f"### 3.{i} {title}", ""]
        if inp.ours.frame(experiment) is None:
            out += [NOT_RUN.format(file=inp.file_of(experiment)), ""]
            continue
        out += make(inp, by_key) + [""]
    return "\n".join(out)
