"""Assembles reports/report.md and a self-contained reports/report.html from the results.

    /usr/bin/python3 -m analysis.report --results results --host vm --profile full|quick \
        --out reports [--images reports/images]

Everything is built in a temporary folder beside the output and swapped in only when all of it
succeeded. A results file that cannot be used prints one line `report: <message>` and exits
non-zero, leaving the previous report as it was.
"""
from __future__ import annotations

import argparse
import os
import shutil
import socket
import sys
from pathlib import Path

from analysis import paths, report_experiments, report_html, report_sections
from analysis.claims import evaluate
from analysis.inputs import Inputs, load_inputs
from analysis.load import LoadError

TITLE = "bvhlab: a naive BVH for ray tracing spheres, measured"


def compose(inp: Inputs) -> str:
    claims = evaluate(inp.frames)
    parts = [
        f"# {TITLE}", "",
        "A reproduction of an old homework report (Mike Stark, *Efficiency Structures for "
        "Ray-Tracing*): a complete binary tree of bounding boxes over N spheres, built by "
        "median partitioning with cycling split axes, traced recursively. Every number below "
        "comes from a results file listed in section 6, except the homework's own table.", "",
        report_sections.method(inp),
        report_sections.homework_section(inp),
        report_experiments.experiments(inp, claims),
        report_sections.claims_section(claims, inp),
        report_sections.images_section(inp),
        report_sections.provenance(inp),
    ]
    return "\n".join(parts)


def _swap_in(work: Path, out: Path) -> None:
    """Moves each generated item of `work` into `out`, the old one aside first."""
    out.mkdir(parents=True, exist_ok=True)
    for name in paths.GENERATED:
        new, old, aside = work / name, out / name, work / f".old-{name}"
        if not new.exists():
            continue
        if old.exists():
            os.replace(old, aside)
        os.replace(new, old)


def make_report(results: Path, host: str, profile: str, out: Path,
                images: Path | None = None) -> Path:
    """Writes out/report.md, out/report.html, out/figures/, out/tables/; raises LoadError."""
    out = out.resolve()
    out.parent.mkdir(parents=True, exist_ok=True)
    work = out.parent / f".{out.name}.report-tmp{os.getpid()}"
    inp = load_inputs(results, host, profile, out, work, images)
    for stale in out.parent.glob(f".{out.name}.report-tmp*"):  # left by a killed run
        shutil.rmtree(stale, ignore_errors=True)
    work.mkdir()
    try:
        text = compose(inp)
        paths.report_md(work).write_text(text)
        html = report_html.to_html(text, [work, out], TITLE)
        paths.report_html(work).write_text(html)
        _swap_in(work, out)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return paths.report_md(out)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--results", type=Path, default=paths.RESULTS)
    parser.add_argument("--host", default=socket.gethostname().split(".")[0])
    parser.add_argument("--profile", choices=paths.PROFILES, default="full")
    parser.add_argument("--out", type=Path, default=paths.REPORTS)
    parser.add_argument("--images", type=Path, default=None,
                        help=f"the C++ tool's images (default {paths.IMAGES})")
    args = parser.parse_args(argv)
    try:
        md = make_report(args.results, args.host, args.profile, args.out, args.images)
    except LoadError as e:
        print(f"report: {e}", file=sys.stderr)
        return 1
    print(f"report: wrote {md} and {md.with_suffix('.html')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
