"""Section 1 of the report: how everything was measured, from the results' own context."""
from __future__ import annotations

import pandas as pd

from analysis.load.runner_module import runner_module
from analysis.report.inputs import Inputs
from analysis.report.part import Part
from analysis.stats import EQUIVALENCE, FASTER, LEVEL, MUCH_FASTER, RESAMPLES, SEED
from analysis.tables import host as host_table


def host_rule():
    return runner_module("host_rule")


def _pct(x: float) -> str:
    return f"{100 * x:.3g}%"


def _counts(values: set[int]) -> str:
    return " to ".join(map(str, sorted({min(values), max(values)}))) if values else "?"


def _processes(frame: pd.DataFrame) -> set[int]:
    """How many processes ran each benchmark, from the loader's process index."""
    return {int(g.index.get_level_values("process").nunique()) for _, g in frame.groupby("name")}


def method(inp: Inputs) -> Part:
    c = inp.ours.context
    reps = sorted({int(r) for f in inp.ours.files.values() for r in f.frame["repetitions"]})
    procs = {p for f in inp.ours.files.values() for p in _processes(f.frame)}
    ran = {sum(p.get("status") == "kept" for p in f.processes) for f in inp.ours.files.values()}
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
        f"- **Processes and repetitions**: each experiment ran as {_counts(ran)} separate "
        f"processes of {' or '.join(map(str, reps))} repetitions of each benchmark, in random "
        f"interleaved order (profile *{inp.profile}*); repetitions the host probe marked as "
        f"disturbed are left out, so a benchmark kept {_counts(procs)} processes.",
        "- **Estimates** (process-level, after Kalibera and Jones, ISMM 2013): each process "
        "counts once, by the median of its repetitions, since the variance between processes "
        "is real; a benchmark's value is the geometric mean of its per-process medians, with "
        "Student's t interval on their logs (df = processes − 1, 95%). One process gives no "
        "interval (–) and decides nothing. A ratio is paired where both benchmarks ran in the "
        "same processes (t on the per-process log ratios), else Welch's t on the two sets of "
        "log medians; sums, ratios of sums and means over N are taken per process when all "
        "their benchmarks share processes, else with a percentile bootstrap over processes "
        f"(scipy, {RESAMPLES} resamples, seed {SEED}). A table's p is that of the same t-test.",
        "- **Verdicts**: each claim states its practical margin (e.g. *faster* = at least "
        f"{_pct(FASTER - 1)} less time, a ratio below {1 / FASTER:.3f}; *much faster* = at least "
        f"{MUCH_FASTER:g}×). *Supported*: the whole interval beyond the margin on the claimed "
        "side; *equivalent within the margin*: the whole interval inside "
        f"[1/{1 + EQUIVALENCE:g}, {1 + EQUIVALENCE:g}], the interval form of the two one-sided "
        "tests (TOST), here with the same two-sided interval as the other verdicts, so at "
        f"{_pct((1 - LEVEL) / 2)} rather than the 5% of a 90% interval; *refuted*: the whole "
        "interval on the other side and not inside that band; *inconclusive* otherwise. A claim "
        f"over k comparisons (one per N, say) takes each interval at 1 − {1 - LEVEL:.2f}/k "
        "(Bonferroni), so all k intervals hold together. A claim that must hold at every N (or "
        "in every scene family, or in both its parts) is supported when every comparison "
        "supports it and refuted as soon as one excludes the claimed effect (refuted or "
        "equivalent there); a claim that one of several variants is enough for, (f)'s "
        "traversals or (i)'s better trees in a family, is supported by any one and refuted "
        "only when every one is. (g) joins its three parts at each N = 2^k + m so that a pair "
        "whose excluding parts show no difference, the rest holding, is equivalent.",
    ]
    part = Part()
    lines += [
        "- **The host**: this is a shared virtual machine whose speed drifts from minute to "
        "minute. Each process is pinned to as many CPUs as it runs threads, and the "
        "experiments' processes are interleaved in round robin, so a slow spell of the host "
        "falls on different experiments. Around every repetition the binary times a fixed "
        "calibration kernel and reads its CPUs' steal and idle time and its involuntary "
        f"context switches (`cpp/bench/host_probe.h`); {host_rule().RULE_TEXT}. The table "
        "gives, per experiment, what that left out, the spread of what counts and the greatest "
        "ratio of the kernel of multiplies and adds on all a process's CPUs at once to each "
        "alone (0.74-1.04 in quick runs here; – where the results do not record it):", "",
        part.table(host_table.NAME, host_table.markdown(host_table.table(inp.ours.files))),
    ]
    if lib == "debug":
        lines.append("- **Google Benchmark** is Debian's libbenchmark, a *debug* build of the "
                     "library: its own bookkeeping runs unoptimised, outside the timed regions "
                     "of manually timed builds; the traces are long enough (milliseconds) for "
                     "its per-iteration overhead not to matter.")
    part.lines = lines + [""]
    return part
