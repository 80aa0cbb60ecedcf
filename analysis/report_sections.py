"""The report's sections other than the experiments': method, the homework's table, claims,
images and provenance. Each takes the Inputs and returns Markdown."""
from __future__ import annotations

import datetime as dt
import os
import re
import subprocess
from pathlib import Path

from analysis import (fig_homework_loglog, fig_homework_normalised, fmt, homework, paths,
                      table_homework, table_process_times)
from analysis.claims import Claim, markdown as claims_markdown
from analysis.inputs import Inputs

NOT_RUN = "Not run: {file} is absent."


def method(inp: Inputs) -> str:
    c = inp.ours.context
    reps = sorted({int(r) for f in inp.ours.files.values() for r in f.frame["repetitions"]})
    lib = c.get("library_build_type", "unknown")
    lines = [
        "## 1. Method", "",
        f"- **Machine**: `{c.get('host_name', inp.host)}`, {c.get('cpu_model', 'unknown CPU')}, "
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
        f"order (profile *{inp.profile}*); every figure and table shows the median with a 95% "
        "percentile bootstrap interval (2000 resamples, seed 12345), never a single run. With "
        "few repetitions an interval is little more than the range of the runs.",
        "- **Verdicts**: a claim is *supported* when the whole interval of its effect lies on "
        "the side it predicts, *refuted* when it lies on the other side, and *not "
        "distinguishable* otherwise.",
    ]
    if lib == "debug":
        lines.append("- **Google Benchmark** is Debian's libbenchmark, a *debug* build of the "
                     "library: its own bookkeeping runs unoptimised, outside the timed regions "
                     "of manually timed builds; the traces are long enough (milliseconds) for "
                     "its per-iteration overhead not to matter.")
    return "\n".join(lines) + "\n"


def homework_section(inp: Inputs) -> str:
    out = ["## 2. The homework's table reproduced", ""]
    df = inp.ours.frame("homework_table")
    if df is None:
        return "\n".join(out + [NOT_RUN.format(file=inp.file_of("homework_table")), ""])
    machines = {inp.host: df}
    machines.update({h: r.frame("homework_table") for h, r in inp.others.items()
                     if r.frame("homework_table") is not None})
    t = table_homework.table(machines)
    process = None
    if inp.process is not None:
        process = table_process_times.table(inp.process[0], df)
    others = " and on " + ", ".join(f"`{h}`" for h in machines if h != inp.host) \
        if len(machines) > 1 else ""
    out += [f"The homework's times ({homework.MACHINE}: {homework.MACHINE_DESCRIPTION}; "
            f"{homework.TIMING}) beside ours on `{inp.host}`{others}. Ours: preprocessing is "
            "the cold build, ray tracing one image, medians [95% CI] of the repetitions; the "
            "total adds the two medians. N the homework could not run shows as *not run*.", "",
            inp.save_table(table_homework.markdown(t), table_homework.NAME), ""]
    link = inp.save_figure(fig_homework_loglog.figure(t, process, inp.host), fig_homework_loglog.NAME)
    out += [f"![Build and trace time against N, log-log]({link})", ""]
    link = inp.save_figure(fig_homework_normalised.figure(t), fig_homework_normalised.NAME)
    out += [f"![Each machine normalised to its own N = 1]({link})", "",
            f"Normalised to each machine's own N = 1 row. {homework.MACHINE}'s preprocessing at "
            "N = 1 and 10 is 0.001 s, the resolution of `time`, so its normalised preprocessing "
            "curve starts from a floor.", "",
            "### Whole-process times", ""]
    if process is None:
        out.append(NOT_RUN.format(file=paths.process_times_file(inp.results, inp.host,
                                                                 inp.profile)))
    else:
        out += ["The homework's times are whole processes under the UNIX `time` command. Ours "
                "measured that way: the render tool under `/usr/bin/time` (wall, user, sys, peak "
                "memory), the tool's own build and trace times, and the in-process Google "
                "Benchmark medians (cold build + trace) for the same N. The difference is "
                "process start, scene generation, image output and first-touch costs.", "",
                inp.save_table(table_process_times.markdown(process), table_process_times.NAME)]
    return "\n".join(out) + "\n"


def claims_section(claims: list[Claim], inp: Inputs) -> str:
    out = ["## 4. The homework's claims", "",
           "Each claim as a hypothesis, its verdict from the intervals, the effect measured and "
           "one sentence generated from the numbers.", "",
           inp.save_table(claims_markdown(claims), "claims"), ""]
    for c in claims:
        out += [f"- **({c.key}) {c.hypothesis}** *{c.verdict}.* {c.sentence}"]
    return "\n".join(out) + "\n"


IMAGE_KINDS = (
    ("render", re.compile(r"^render-(\d+)\.png$"), "Renders"),
    ("hierarchy", re.compile(r"^hierarchy-(\d+)\.png$"), "Images of the hierarchy"),
    ("heatmap", re.compile(r"^heatmap-(?:(.+)-)?(\d+)\.png$"), "Heatmaps of box tests per pixel"),
)


def _image_key(m: re.Match) -> tuple[str, int]:
    groups = m.groups()
    return (groups[0] or "") if len(groups) > 1 else "", int(groups[-1])


def images_section(inp: Inputs) -> str:
    out = ["## 5. Images", "",
           "Written by bvhlab's own tool (`bvhlab-render`) through OpenImageIO.", ""]
    files = sorted(p.name for p in inp.images.glob("*.png")) if inp.images.is_dir() else []
    rel = Path(os.path.relpath(inp.images, inp.out))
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
    return "\n".join(out) + "\n"


def _analysis_commit() -> str:
    try:
        r = subprocess.run(["git", "-C", str(paths.REPO), "rev-parse", "HEAD"], text=True,
                           capture_output=True, timeout=10)
        return r.stdout.strip() or "unknown"
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def generated_at() -> str:
    epoch = os.environ.get("SOURCE_DATE_EPOCH")
    when = dt.datetime.fromtimestamp(int(epoch), dt.timezone.utc) if epoch else \
        dt.datetime.now(dt.timezone.utc)
    return when.strftime("%Y-%m-%dT%H:%M:%SZ")


def provenance(inp: Inputs) -> str:
    rows = []
    for host in [inp.host] + sorted(inp.others):
        res = inp.ours if host == inp.host else inp.others[host]
        for name, f in sorted(res.files.items()):
            rows.append([f"`{f.path}`", name, host, str(f.context.get("bvhlab_profile", "?")),
                         f"`{f.context.get('git_commit', '?')}`", str(f.context.get("date", "?")),
                         str(len(f.frame))])
    if inp.process is not None:
        ctx = inp.process[1]
        rows.append([f"`{paths.process_times_file(inp.results, inp.host, inp.profile)}`",
                     "process_times", inp.host, inp.profile, f"`{ctx.get('git_commit', '?')}`",
                     str(ctx.get("date", "?")), str(len(inp.process[0]))])
    if inp.tuned is not None:
        rows.append([f"`{paths.tuned_file(inp.results, inp.host, inp.profile)}`", "tuned_cutoff",
                     inp.host, str(inp.tuned.get("profile", "?")),
                     f"`{inp.tuned.get('git_commit', '?')}`", str(inp.tuned.get("date", "?")), "1"])
    return "\n".join([
        "## 6. Provenance", "",
        fmt.markdown_table(["file", "experiment", "host", "profile", "git commit", "date",
                            "rows"], rows, align="lllllll"),
        f"Generated {generated_at()} by `analysis/report.py` at commit `{_analysis_commit()}`, "
        f"from `{inp.results}` (host `{inp.host}`, profile *{inp.profile}*).", ""])
