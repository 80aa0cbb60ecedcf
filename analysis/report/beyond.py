"""Section 3's experiments beyond the homework: Embree alongside, today's trees, every core,
secondary rays, scene families and break-even. Each a figure, a table of medians with 95% intervals and a
generated verdict (and, where the project set speed goals, a checklist of them met or missed)."""
from __future__ import annotations

import pandas as pd

from analysis.claims.claim import Claim
from analysis.figures import break_even as fig_break_even
from analysis.figures import embree as fig_embree
from analysis.figures import modern_trees as fig_modern_trees
from analysis.figures import rendering as fig_rendering
from analysis.figures import scale as fig_scale
from analysis.figures import secondary as fig_secondary
from analysis.figures import threads as fig_threads
from analysis.report.inputs import Inputs
from analysis.report.part import Part
from analysis.stats import goals
from analysis.tables import break_even as table_break_even
from analysis.tables import embree as table_embree
from analysis.tables import modern_trees as table_modern_trees
from analysis.tables import pkd as table_pkd
from analysis.tables import rendering as table_rendering
from analysis.tables import scale as table_scale
from analysis.tables import secondary as table_secondary
from analysis.tables import threads as table_threads


def _show(part: Part, table_mod, fig_mod, t, caption: str) -> list[str]:
    link = part.figure(fig_mod.NAME, fig_mod.figure(t))
    return [f"![{caption}]({link})", "", part.table(table_mod.NAME, table_mod.markdown(t))]


def embree(inp: Inputs, claims: dict[str, Claim], part: Part) -> list[str]:
    modern = inp.ours.frame("modern_trees")
    t = table_embree.table(inp.ours.frame("embree"), modern)
    with_modern = ("" if modern is None else " Rows from modern_trees (its builders' build + "
                   "collapse to 8-wide nodes, its fastest tree's trace) come from another run on "
                   "the same machine, one thread each, at the N both runs measured.")
    return ["Intel Embree 3 (Debian's libembree) on the same scene and rays in the same binary "
            "and run, one thread: each bvhlab configuration as a ratio to Embree, builds to its "
            "medium-quality build, traces to its fastest mode at that N (single rays "
            "`rtcIntersect1` or 16-ray packets `rtcIntersect16`). Image agreement: the share of "
            "pixels where Embree hits the same sphere at a t within 1e-4 of bvhlab's (relative), "
            "or misses too." + with_modern + " In the benchmarks bvhlab's builders take their "
            "large buffers from a pool that keeps freed pages for the next build "
            "(`cpp/bvhlab/util/page_pool.h`), and Embree's builds reuse memory too: "
            + (table_embree.build_memory(inp.ours.frame("embree")) or "no fault counts") + ".", "",
            *_show(part, table_embree, fig_embree, t, "bvhlab against Embree"), "",
            "**Speed goals against Embree**:", "",
            goals.checklist(table_embree.goals_of(t))]


def modern_trees(inp: Inputs, claims: dict[str, Claim], part: Part) -> list[str]:
    t = table_modern_trees.table(inp.ours.frame("modern_trees"))
    leaves = sorted({int(v) for v in t.loc[t["builder"] != "homework", "leaf"]})
    return [f"Binned SAH, full-sweep SAH and LBVH (Morton codes) with leaves of up to "
            f"{' or '.join(map(str, leaves))} spheres beside the homework tree; each traced by a "
            "binary stack traversal, by 4x4 ray packets down the binary tree (AVX-512 where the "
            "CPU has it, and a portable loop over the lanes) and, collapsed to 8-wide nodes, by "
            "the 8-wide node tests (AVX-512, AVX2, scalar). SAH cost and EPO "
            "(Aila et al. 2013; ± its sampling standard error) are the trees' own; the collapse "
            "keeps the leaves, so they are the same for both forms.", "",
            *_show(part, table_modern_trees, fig_modern_trees, t, "Today's trees"), "",
            f"**Do SAH and EPO rank the trees as their trace times do?** "
            f"{table_modern_trees.verdict(t)}", "", *pkd(inp, part)]


def pkd(inp: Inputs, part: Part) -> list[str]:
    """The balanced P-k-d tree against the fastest BVH, from modern_trees' rows."""
    registries = inp.ours.registries("modern_trees")
    t = table_pkd.table(inp.ours.frame("modern_trees"), registries.bvh_builders,
                        registries.pkd_builders)
    return ["**The homework tree without boxes.** The balanced P-k-d tree (Wald et al. 2015) "
            "keeps the homework's median splits and cycling axes but makes every node a sphere, "
            "in heap order: no boxes and no ids beyond the sphere's own, 16 bytes a sphere in "
            "all. Its traversal clips the ray's interval at each node's split plane widened by "
            "the spheres' radius. Set against the fastest BVH traced a ray at a time (its "
            "structure: nodes, ids and the leaf-ordered spheres it reads):", "",
            part.table(table_pkd.NAME, table_pkd.markdown(t)), "",
            f"**Verdict**: {table_pkd.verdict(t)}", "",
            "**Goal**:", "", goals.checklist(table_pkd.goals_of(t))]


def threads(inp: Inputs, claims: dict[str, Claim], part: Part) -> list[str]:
    t = table_threads.table(inp.ours.frame("threads"))
    return ["The homework's build (warm, breakpoint 8) and its traces, and the binned-SAH "
            "tree's trace by 4x4 ray packets, on 1 and 2 threads (std::thread), of the image and "
            "of its diffuse secondary rays (the secondary rays' workload, nearest hits): the "
            "same tree, the same image and the same hits for any thread count. "
            "Speedup = one thread's median ÷ T threads' median, with a bootstrap interval.", "",
            *_show(part, table_threads, fig_threads, t, "Speedup over one thread"), "",
            f"**Verdict**: {table_threads.verdict(t)}", "",
            "**Speed goal**:", "", goals.checklist(table_threads.goals_of(t))]


def secondary(inp: Inputs, claims: dict[str, Claim], part: Part) -> list[str]:
    t = table_secondary.table(inp.ours.frame("secondary"))
    return ["What a renderer traces after the image: from each pixel whose primary ray hit a "
            "sphere, in row-major pixel order, spp diffuse rays (`trace/diffuse.h`): from the "
            "hit point moved 1e-3 min(r, 0.25/cbrt(N)) along the outward normal (but at "
            "least 2^-22 (max |centre coordinate| + r), a few float spacings of the sphere's "
            "own coordinates), "
            "cosine-weighted about it (Malley's method in the basis of Duff et al. 2017), the "
            "two uniforms of each ray from one SplitMix64 seeded 777. The rays are made from the "
            "reference image before any clock starts and are the same array for every "
            "structure; each is traced for the nearest hit and for occlusion (stopping at the "
            "first hit). Every answer is checked first against the homework tree's recursive "
            "traversal: bvhlab's nearest hits bit for bit (sphere and t) and its occlusion flags "
            "all alike; Embree's on at least 99.9% of the rays (agreement: the share that match, "
            "t within 1e-4, relative above t = 1). Embree's lines are hinted incoherent and named "
            "by their nearest-hit entry points: for occlusion they call `rtcOccluded1` and "
            "`rtcOccluded16`. Packets take 16 consecutive rays of the batch; *sorted* packets "
            "first reorder the batch by direction octant and the Morton code of the origin, in "
            "pieces of 2^16 rays (the sort is timed). Bold: bvhlab's fastest at that N, query "
            f"and thread count. {table_secondary.ABOVE_CORES}: a speedup whose whole interval is "
            "above the thread count, more than the cores can give: the host's speed differed "
            "between that line's one- and two-thread repetitions, and the figure says nothing. "
            "bvhlab's fastest and Embree's are each picked by their medians "
            "from the same measurements their ratio comes from, which flatters the pick a "
            "little; a goal counts only when `make replicate` agrees.", "",
            *_show(part, table_secondary, fig_secondary, t,
                   "Secondary rays against Embree"), "",
            "**Speed goals on secondary rays**:", "",
            goals.checklist(table_secondary.goals_of(t))]


def _same_traversal(frame, families: tuple[str, ...], part: Part) -> list[str]:
    tables = [table_break_even.table(frame, families, traversal=t)
              for t in table_break_even.same_traversals(frame)]
    tables = [t for t in tables if len(t)]
    if not tables:
        return []
    t = pd.concat(tables, ignore_index=True)
    return ["Each tree at its fastest traversal mixes the tree with how it is traced: the "
            "homework tree one ray at a time, the others by packets. The same families with every "
            f"tree at one traversal, against the homework tree laid out as a BVH "
            f"({table_break_even.SAME_TRAVERSAL_BASELINE}: the same tree and images, traced as "
            "the others are):", "",
            part.table(table_break_even.SAME_TRAVERSAL_NAME, table_break_even.markdown(t)), "",
            f"**Verdict**: {table_break_even.verdict(t)}", ""]


def _rendering(frame, families: tuple[str, ...], part: Part) -> list[str]:
    t = table_rendering.table(frame, families)
    if t.empty:
        return []
    spp, stride = int(t["spp"].iloc[0]), int(t["row_stride"].iloc[0])
    return ["**The realistic render, measured.** After the primary image, "
            f"{spp} diffuse rays from every hit pixel (the secondary rays' workload: seeded, "
            "cosine-weighted about the normal), their nearest hits traced by each tree's fastest "
            "traversal, checked first bit for bit against the homework tree's recursive one. "
            f"A render that long is timed on the diffuse rays of one row in {stride}, the very "
            "rays the whole render has there, and their time scaled by the whole render's ray "
            "count over theirs (a systematic sample: rows apart share less cache than "
            "neighbouring rows, so the scaled time may err long, for every tree). Each render "
            "total B + T + S with "
            "its interval, and how many times over the homework tree's total it is, against "
            "the homework tree at its own traversal and laid out as a BVH at the same one:", "",
            *_show(part, table_rendering, fig_rendering, t,
                   "Render time by part, per scene family"), "",
            f"**Verdict**: {table_rendering.verdict(t)}", ""]


def break_even(inp: Inputs, claims: dict[str, Claim], part: Part) -> list[str]:
    frame = inp.ours.frame("scene_families")
    families = inp.ours.registries("scene_families").scene_families
    t = table_break_even.table(frame, families)
    c = claims["i"]
    return ["The homework tree against better builders on each scene family: cold builds (from "
            "the spheres' boxes to the traceable structure) and one image of primary rays (1 "
            "spp) at each builder's fastest traversal. Break-even k* = (B_x − B_homework) / "
            "(T_homework − T_x) images; *never* when x does not trace faster, *0* when it builds "
            "faster too. The totals B + k·T are a model: k samples per pixel as k images of "
            "primary rays, each costing one.", "",
            *_show(part, table_break_even, fig_break_even, t,
                   "Total time against samples per pixel"), "",
            f"**Verdict**: {table_break_even.verdict(t)}", "",
            *_same_traversal(frame, families, part),
            *_rendering(frame, families, part),
            f"**Verdict on (i), \"{c.hypothesis}\"**: *{c.verdict}*. {c.sentence}"]


def scale(inp: Inputs, claims: dict[str, Claim], part: Part) -> list[str]:
    loaded = inp.ours.files["scale"]
    memory, most = table_scale.limits(loaded.context)
    t = table_scale.table(loaded.frame, memory, most)
    link = part.figure(fig_scale.NAME, fig_scale.figure(loaded.frame, t, memory))
    return ["The homework stopped at 500,000 spheres on 128 MB (\"the machine didn't seem to "
            "want to let me do it\"). Each structure's whole run of `bvhlab-render` under "
            "`/usr/bin/time` (making the spheres, the build, the image), its peak resident "
            "memory at each N, and the line peak = c + s·N through them: s is what a sphere "
            "costs, c what the process holds at any N (the libraries it links, the image). Every "
            "structure is built from the scene's definition; the P-k-d tree's nodes are the "
            "spheres themselves, with no boxes, ids or leaf-ordered copy beside them.", "",
            f"![How far each structure scales]({link})", "",
            part.table(table_scale.NAME, table_scale.markdown(t)), "",
            f"**Verdict**: {table_scale.verdict(t, memory)}"]


SECTIONS = [
    ("Embree alongside", "embree", embree),
    ("Today's trees", "modern_trees", modern_trees),
    ("Every core", "threads", threads),
    ("Secondary rays", "secondary", secondary),
    ("Scene families and break-even", "scene_families", break_even),
    ("How far each structure scales", "scale", scale),
]
