"""Makes reports/report.md and a self-contained reports/report.html from the results.

    /usr/bin/python3 -m analysis.report --results results --machine NAME --profile full|quick \
        --out reports --images reports/images

When results/NAME/ has no results of this profile (a fresh clone on another machine), the report
is made from the committed machine's (results/COMMITTED) and says so. Everything is loaded and
composed before anything is written, and written in a temporary folder swapped in at the end. A
results file that cannot be used prints one line `report: <message>` and exits 1, leaving the
previous report as it was.
"""
from __future__ import annotations

import argparse
import socket
import sys
from pathlib import Path

from analysis.load import paths
from analysis.load.errors import LoadError
from analysis.load.machine import machine_to_report
from analysis.report.compose import TITLE, compose
from analysis.report.inputs import load_inputs
from analysis.report.writer import write_report

REPORTS = paths.REPO / "reports"
IMAGES = REPORTS / "images"


def make_report(results: Path, machine: str, profile: str, out: Path, images: Path = IMAGES,
                grids: Path = paths.EXPERIMENTS) -> Path:
    """Writes the report; raises LoadError (nothing written) when a results file is unusable."""
    reported = machine_to_report(results, machine, profile)
    if reported != machine:
        print(f"report: no results for machine {machine}; reporting machine {reported}'s "
              "committed results", file=sys.stderr)
    inputs = load_inputs(results, reported, machine, profile, out, images, grids)
    return write_report(compose(inputs), out, TITLE)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python3 -m analysis.report",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("--results", type=Path, default=paths.RESULTS)
    parser.add_argument("--machine", default=socket.gethostname().split(".")[0],
                        help="whose results (default: this host's name)")
    parser.add_argument("--profile", choices=paths.PROFILES, default="full")
    parser.add_argument("--out", type=Path, default=REPORTS)
    parser.add_argument("--images", type=Path, default=IMAGES,
                        help=f"the C++ tool's images (default {IMAGES})")
    parser.add_argument("--experiments", type=Path, default=paths.EXPERIMENTS,
                        help="the experiment files the results are checked against")
    args = parser.parse_args(argv)
    try:
        md = make_report(args.results, args.machine, args.profile, args.out, args.images,
                         args.experiments)
    except (LoadError, OSError) as e:
        print(f"report: {e}", file=sys.stderr)
        return 1
    print(f"report: wrote {md} and {md.with_suffix('.html')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
