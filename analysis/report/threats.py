"""Section 4.2 of the report: threats to validity, each one bullet sized by a number read from
the results (their context, the host probe, the processes): nothing is measured here."""
from __future__ import annotations

import math
from collections.abc import Iterable

import numpy as np
import pandas as pd

from analysis import stats
from analysis.load import homework
from analysis.load.benchmark_file import Loaded
from analysis.report.inputs import Inputs
from analysis.report.part import Part
from analysis.tables import host as host_table
from analysis.tables import process_times as table_process_times
from analysis.util import fmt

CLOCK_NS = (20, 30)  # what one steady_clock reading costs on this VM (not measured here)
BOOKKEEPING_S = 100e-9  # an assumed bound on a debug Google Benchmark's cost an iteration
HOMEWORK_FLAGS = "-O2"


def _pct(x: float) -> str:
    return "–" if math.isnan(x) else f"{100 * x:.3g}%"


def _sum(files: Iterable[Loaded], column: str) -> float:
    return float(sum(f.host[column].sum() for f in files if column in f.host))


def host(inp: Inputs) -> str:
    c = inp.ours.context
    cpus = sorted({int(x) for f in inp.ours.files.values() for p in f.processes
                   for x in p.get("cpus", [])})
    return (f"**The host.** Every time is of one machine, `{c.get('host_name', '?')}`: "
            f"{c.get('num_cpus', '?')} vCPUs ({c.get('cpu_model', '?')}, "
            f"{c.get('mhz_per_cpu', '?')} MHz), a virtual machine on a host shared with others; "
            f"the processes ran pinned to CPU{'s' if len(cpus) != 1 else ''} "
            f"{', '.join(map(str, cpus)) or '?'}. Other CPUs, or this one on a quieter host, "
            "may rank close variants otherwise.")


def steal(inp: Inputs) -> str:
    files = list(inp.ours.files.values())
    if not any("host_steal_s" in f.host for f in files):
        return "**Steal time.** Not recorded by these results (no host probe)."
    stolen, wall = _sum(files, "host_steal_s"), _sum(files, "host_wall_s")
    reps = sum(len(f.host) for f in files)
    some = sum(int((f.host["host_steal_s"] > 0).sum()) for f in files if "host_steal_s" in f.host)
    share = stolen / wall if wall > 0 else math.nan
    return (f"**Steal time.** {fmt.seconds(stolen) if stolen > 0 else '0 s'} of steal over "
            f"{fmt.seconds(wall)} of timed repetitions ({_pct(share)}), in {some} of {reps} "
            "repetitions. Steal is only what the hypervisor admits to: this host's slow spells "
            "show in the calibration kernel instead, which is why the rule does not rely on it.")


def rejected(inp: Inputs) -> str:
    files = list(inp.ours.files.values())
    kept = [f.host[f.host["left_out"] != "replaced"] for f in files]
    disturbed = sum(int((k["left_out"] == "disturbed").sum()) for k in kept)
    reps = sum(len(k) for k in kept)
    procs = [p for f in files for p in f.processes]
    again = sum(p.get("status") == "replaced" for p in procs)
    t = host_table.table(inp.ours.files)
    worst = t.loc[t["disturbed"].idxmax()] if t["disturbed"].notna().any() else None
    tail = "" if worst is None or worst["disturbed"] == 0 else \
        f"; most in {worst['experiment']} ({_pct(float(worst['disturbed']))})"
    return (f"**Rejected measurements.** {disturbed} of {reps} repetitions of kept processes "
            f"({_pct(disturbed / reps if reps else math.nan)}) were left out as disturbed{tail}; "
            f"{again} of {len(procs)} processes were run again and replaced. What the rule "
            "keeps is cleaner, but a disturbance the probe misses stays in.")


def _rows(inp: Inputs) -> pd.DataFrame:
    """Every kept repetition of the first run, with its experiment, on a plain index."""
    frames = [f.frame.assign(experiment=e) for e, f in inp.ours.files.items()]
    df = pd.concat(frames).reset_index(drop=True) if frames else pd.DataFrame()
    if "builds_per_reading" not in df:
        df["builds_per_reading"] = float("nan")
    return df


def timer(inp: Inputs) -> str:
    df = _rows(inp)
    if df.empty:
        return "**Timer resolution.** No timings."
    s = df.loc[df["seconds"].idxmin()]
    text = (f"**Timer resolution.** The shortest time per iteration is "
            f"{fmt.seconds(float(s['seconds']))} ({s['name']}, {s['experiment']}).")
    batched = df[df["builds_per_reading"].notna()]
    if not batched.empty:
        span = batched["seconds"] * batched["builds_per_reading"]
        r = batched.loc[span.idxmin()]
        text += (f" Builds are timed by hand, `builds_per_reading` builds to one clock span: "
                 f"the shortest span is {fmt.seconds(float(span.min()))} "
                 f"({int(r['builds_per_reading'])} builds of {r['name']}), against the steady "
                 f"clock's ~{CLOCK_NS[0]}-{CLOCK_NS[1]} ns a reading (not measured here), which "
                 f"the span includes: up to {_pct(CLOCK_NS[1] * 1e-9 / float(span.min()))} of it.")
    other = df[df["builds_per_reading"].isna()]
    if not other.empty:
        o = other.loc[other["seconds"].idxmin()]
        text += (f" Every other iteration takes at least {fmt.seconds(float(o['seconds']))} "
                 f"({o['name']}): read once an iteration, the clock is at most "
                 f"{_pct(CLOCK_NS[1] * 1e-9 / float(o['seconds']))} of it.")
    return text


def page_sizes(inp: Inputs) -> str:
    head = ("**Page sizes.** *cold* builds ask for transparent huge pages (madvise), *cold4k* "
            "forbids them. Whether the kernel granted them depends on "
            "`/sys/kernel/mm/transparent_hugepage/` (enabled, defrag), which the results do not "
            "record: they record the mode each build asked for.")
    df = inp.ours.frame("homework_table")
    build = None if df is None else df[df["family"] == "BM_Build"]
    if build is None or "mode" not in build or not (build["mode"] == "cold4k").any():
        return head + " This run has no cold4k builds, so the effect is not sized."
    ns = sorted(set(build.loc[build["mode"] == "cold4k", "n"])
                & set(build.loc[build["mode"] == "cold", "n"]))
    if not ns:
        return head + " No N has both modes, so the effect is not sized."
    n = ns[-1]
    at = build[build["n"] == n]
    r = stats.ratio_ci(at.loc[at["mode"] == "cold4k", "seconds"],
                       at.loc[at["mode"] == "cold", "seconds"])
    return (head + f" cold4k ÷ cold at N = {fmt.count(n)}: {fmt.ratio_ci(r.value, r.lo, r.hi)}; "
            "a ratio near 1 would mean that huge pages do not matter or that they were not "
            "granted, which the results cannot tell apart.")


def _at_o2(inp: Inputs, family: str, mode: str | None) -> str | None:
    """homework_table_o2's time over homework_table's for one family at their largest common N
    (each built with its own flags), or None where either lacks it. The two files share no
    processes: the interval is Welch's."""
    ours, o2 = inp.ours.frame("homework_table"), inp.ours.frame("homework_table_o2")
    if ours is None or o2 is None:
        return None
    pick = lambda df: homework.at_homework_image(  # noqa: E731
        df[(df["family"] == family) & ((df["mode"] == mode) if mode else True)])
    a, b = pick(o2), pick(ours)
    ns = sorted(set(a["n"]) & set(b["n"]))
    if not ns:
        return None
    n = ns[-1]
    r = stats.ratio_ci(a.loc[a["n"] == n, "seconds"], b.loc[b["n"] == n, "seconds"])
    return f"{fmt.ratio_ci(r.value, r.lo, r.hi)} at N = {fmt.count(n)}"


def flags(inp: Inputs) -> str:
    c = inp.ours.context
    head = (f"**Compiler flags.** Ours: {c.get('compiler', '?')} `{c.get('cxx_flags', '?')}` "
            f"({c.get('build_type', '?')}); the homework's: gcc at `{HOMEWORK_FLAGS}` (its "
            "\"second-level optimizations\"), a 1990s gcc for a MIPS R4400.")
    build, trace = _at_o2(inp, "BM_Build", "cold"), _at_o2(inp, "BM_Trace", None)
    if build is None or trace is None:
        return (head + " Not sized: no build at the homework's flags was measured, so the "
                "ratios to the homework's times mix flags, compiler version and machine.")
    o2 = inp.ours.files["homework_table_o2"].context.get("cxx_flags", "?")
    return (head + f" The same code built at `{o2}` (homework_table_o2) takes, over ours, "
            f"{build} for the cold build and {trace} for the trace: that much of the ratios "
            "to the homework's times is our flags; the rest is compiler version and machine.")


def debug_library(inp: Inputs) -> str:
    kind = inp.ours.context.get("library_build_type", "unknown")
    if kind != "debug":
        return f"**Google Benchmark** is a *{kind}* build of the library."
    df = _rows(inp)
    other = df[df["builds_per_reading"].isna()] if not df.empty else df
    if other.empty:
        return ("**Google Benchmark** is Debian's *debug* build; every timing here is a batched "
                "build, whose clock spans keep its bookkeeping out.")
    shortest = float(other["seconds"].min())
    return ("**Google Benchmark** is Debian's *debug* build. Batched builds keep its bookkeeping "
            "outside their clock spans; for the rest, at an assumed "
            f"{fmt.seconds(BOOKKEEPING_S)} an iteration it would be at most "
            f"{_pct(BOOKKEEPING_S / shortest)} of the shortest such iteration "
            f"({fmt.seconds(shortest)}).")


def whole_process(inp: Inputs) -> str:
    df = inp.ours.frame("homework_table")
    if inp.process is None or df is None:
        return ("**Whole process against in-process.** The homework timed whole processes; "
                "process_times, which sizes the difference, was not run.")
    t = table_process_times.table(inp.process.frame, df).dropna(subset=["bench_seconds"])
    if t.empty:
        return ("**Whole process against in-process.** No N has both a whole-process time and "
                "an in-process one.")
    r = t.iloc[-1]
    return (f"**Whole process against in-process.** The homework's times are whole processes "
            f"under `time`; ours are in-process. At N = {fmt.count(int(r.n))} the tool's whole "
            f"process takes {fmt.seconds(r.wall_seconds)} wall against "
            f"{fmt.seconds(r.bench_seconds)} in process (cold build + trace): "
            f"{fmt.ratio(r.wall_seconds / r.bench_seconds)}, process start, scene generation "
            "and output included.")


def layout(inp: Inputs) -> str:
    t = host_table.table(inp.ours.files)
    cv = t["cv_between"].dropna()
    if cv.empty:
        return ("**Layout effects** (Mytkowicz et al., ASPLOS 2009): one process per "
                "experiment gives no spread between processes to size them.")
    worst = t.loc[t["cv_between"].idxmax()]
    return ("**Layout effects** (Mytkowicz et al., ASPLOS 2009: link order and environment size "
            "move timings by several percent). Each process gets a fresh address-space layout, "
            "so the intervals include that spread: the CV between processes is "
            f"{_pct(float(np.median(cv)))} at the median over experiments, at most "
            f"{_pct(float(worst['cv_between']))} ({worst['experiment']}). One binary means one "
            "link order, whose bias all processes share and no interval shows.")


def image_size(inp: Inputs) -> str:
    image = inp.ours.context.get("image", f"{homework.IMAGE}x{homework.IMAGE}")
    head = (f"**The image size.** The homework does not say its resolution; every trace here is "
            f"{image} unless named, an assumption.")
    df = inp.ours.frame("homework_table")
    trace = None if df is None else df[df["family"] == "BM_Trace"]
    if trace is None or "image" not in trace:
        return head
    sizes = sorted(int(s) for s in trace["image"].dropna().unique())
    other = [s for s in sizes if s != homework.IMAGE]
    if homework.IMAGE not in sizes or not other:
        return head
    s = other[0]
    ns = sorted(set(trace.loc[trace["image"] == s, "n"])
                & set(trace.loc[trace["image"] == homework.IMAGE, "n"]))
    n = ns[-1]
    at = trace[trace["n"] == n]
    r = stats.ratio_ci(at.loc[at["image"] == homework.IMAGE, "seconds"],
                       at.loc[at["image"] == s, "seconds"])
    return (head + f" At N = {fmt.count(n)}, {homework.IMAGE}² ÷ {s}² takes "
            f"{fmt.ratio_ci(r.value, r.lo, r.hi)} the trace time for "
            f"{(homework.IMAGE / s) ** 2:g}× the pixels: the build-to-trace balance, and so "
            "claim (a), moves with the assumption.")


def threats_section(inp: Inputs) -> Part:
    bullets = [host(inp), steal(inp), rejected(inp), timer(inp), page_sizes(inp), flags(inp),
               debug_library(inp), whole_process(inp), layout(inp), image_size(inp)]
    return Part(["### 4.2 Threats to validity", "",
                 "What could make these numbers wrong, each sized from the recorded results "
                 "where they allow it.", "", *(f"- {b}" for b in bullets), ""])
