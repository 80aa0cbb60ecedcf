"""Section 1 of the report: how everything was measured, from the results' own context."""
from __future__ import annotations

from analysis.report.inputs import Inputs
from analysis.report.part import Part
from analysis.stats import RESAMPLES, SEED


def method(inp: Inputs) -> Part:
    c = inp.ours.context
    reps = sorted({int(r) for f in inp.ours.files.values() for r in f.frame["repetitions"]})
    lib = c.get("library_build_type", "unknown")
    lines = [
        "## 1. Method", "",
        f"- **Machine**: `{inp.machine}` (host `{c.get('host_name', '?')}`), {c.get('cpu_model', 'unknown CPU')}, "
        f"{c.get('num_cpus', '?')} CPUs at {c.get('mhz_per_cpu', '?')} MHz (as Google Benchmark "
        "reports them).",
        f"- **Compiler**: {c.get('compiler', 'unknown')}, build type {c.get('build_type', '?')}, "
        f"flags `{str(c.get('cxx_flags', '')).strip()}`.",
        f"- **Scene**: {c.get('scene', '?')}, radius {c.get('radius_rule', '?')}, seed "
        f"{c.get('seed', '?')}; camera: {c.get('camera', '?')}.",
        f"- **Resolution**: {c.get('image', '?')}, one ray a pixel, no shadows or reflections. "
        "The homework does not say its resolution: 512x512 is our assumption.",
        "- **What is timed**: *preprocessing* is the build: the spheres' boxes into the tree's "
        "slots, the partitioning and box computation, and the gather of the spheres into leaf "
        "order; making the scene is not timed. *Ray tracing* is one whole image; writing images "
        "is not timed. Build modes: *cold* builds into fresh memory with huge pages, so page "
        "faults are timed (as in a fresh process); *cold4k* the same with 4 KiB pages; *warm* "
        "reuses its buffers. The homework's preprocessing is set beside our cold build.",
        f"- **Repetitions**: {' or '.join(map(str, reps))} per benchmark, in random interleaved "
        f"order (profile *{inp.profile}*); every figure and table shows the median, never a "
        "single run, with its 95% order-statistic interval (distribution-free, from the "
        "binomial; with fewer than 6 repetitions, the range of the runs); ratios and sums of "
        f"medians carry a 95% percentile bootstrap interval (scipy, {RESAMPLES} resamples, seed "
        f"{SEED}). With few repetitions an interval is little more than the range of the runs.",
        "- **Verdicts**: a claim is *supported* when the whole interval of its effect lies on "
        "the side it predicts, *refuted* when it lies on the other side, and *not "
        "distinguishable* otherwise.",
    ]
    if lib == "debug":
        lines.append("- **Google Benchmark** is Debian's libbenchmark, a *debug* build of the "
                     "library: its own bookkeeping runs unoptimised, outside the timed regions "
                     "of manually timed builds; the traces are long enough (milliseconds) for "
                     "its per-iteration overhead not to matter.")
    return Part(lines + [""])
