"""Makes reports/report.md and a self-contained reports/report.html from the results.

    /usr/bin/python3 -m analysis.report --results results --machine NAME --profile full|quick \
        --out reports --images reports/images

When results/NAME/ has no results of this profile (a fresh clone on another machine), the report
is made from the committed machine's (results/COMMITTED) and says so. A results file of an
experiment that has no experiment file is left out, with a warning. One run at a time writes an
output folder; another waits for it. Everything is loaded and composed before anything is
written, and written in a temporary folder swapped in at the end. Any failure prints one line
`analysis.report: <message>` naming the file and exits non-zero (2 bad input, 5 a file that
could not be read or written, 1 anything else), leaving the previous report as it was.
"""
from __future__ import annotations

import argparse
import signal
import socket
import sys
from pathlib import Path
from types import FrameType
from typing import NoReturn

from analysis.load import paths
from analysis.load.errors import LoadError
from analysis.load.machine import machine_to_report
from analysis.report.compose import TITLE, compose
from analysis.report.inputs import load_inputs
from analysis.report.lock import caller, reporting
from analysis.report.writer import write_report

PROG = "analysis.report"
REPORTS = paths.REPO / "reports"
IMAGES = REPORTS / "images"
USAGE, INTERNAL, OUT_OF_MEMORY, IO = 2, 1, 4, 5


def say(text: str) -> None:
    print(f"{PROG}: {text}", file=sys.stderr, flush=True)


class Terminated(BaseException):
    """SIGTERM, raised where the run is, so that its temporary files are removed (a
    BaseException, as KeyboardInterrupt is, so that no `except Exception` swallows it)."""


def _terminate(signum: int, frame: FrameType | None) -> NoReturn:
    raise Terminated()


def make_report(results: Path, machine: str, profile: str, out: Path, images: Path = IMAGES,
                grids: Path = paths.EXPERIMENTS) -> Path:
    """Writes the report; raises LoadError (nothing written) when a results file is unusable."""
    reported = machine_to_report(results, machine, profile)
    if reported != machine:
        say(f"no results for machine {machine}; reporting machine {reported}'s committed results")
    inputs = load_inputs(results, reported, machine, profile, out, images, grids)
    for line in inputs.skipped:
        say(f"warning: {line}")
    return write_report(compose(inputs), out, TITLE)


class UsageError(LoadError):
    """A command line naming a file where a folder must be, or no folder at all."""


def check_usage(out: Path, grids: Path) -> None:
    """The folders named on the command line, checked before anything is done."""
    for folder in (out, *out.resolve().parents):
        if folder.exists() and not folder.is_dir():
            raise UsageError(f"{folder}: exists and is not a folder, so no report can be "
                             f"written in {out}")
    if not grids.is_dir():
        raise UsageError(f"{grids}: no such folder of experiment files")


def _os_line(e: OSError) -> str:
    if e.filename is None:
        return str(e)  # the writer's and the lock's messages name their file
    where = f"{e.filename} -> {e.filename2}" if e.filename2 is not None else str(e.filename)
    return f"{where}: {e.strerror or e}"


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:
        say(f"{message} (see --help)")
        sys.exit(USAGE)


def _parser() -> argparse.ArgumentParser:
    parser = _Parser(prog=f"python3 -m {PROG}", description=__doc__.splitlines()[0])
    parser.add_argument("--results", type=Path, default=paths.RESULTS)
    parser.add_argument("--machine", default=socket.gethostname().split(".")[0],
                        help="whose results (default: this host's name)")
    parser.add_argument("--profile", choices=paths.PROFILES, default="full")
    parser.add_argument("--out", type=Path, default=REPORTS)
    parser.add_argument("--images", type=Path, default=IMAGES,
                        help=f"the C++ tool's images (default {IMAGES})")
    parser.add_argument("--experiments", type=Path, default=paths.EXPERIMENTS,
                        help="the experiment files the results are checked against")
    return parser


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    args = _parser().parse_args(argv)
    previous = signal.signal(signal.SIGTERM, _terminate)
    try:
        check_usage(args.out, args.experiments)
        with reporting(args.out, caller(argv), say):
            md = make_report(args.results, args.machine, args.profile, args.out, args.images,
                             args.experiments)
    except LoadError as e:
        say(str(e))
        return e.exit_status
    except OSError as e:
        say(_os_line(e))
        return IO
    except (KeyboardInterrupt, Terminated) as e:
        say(f"interrupted; {args.out} is left as it was")
        return 128 + (signal.SIGTERM if isinstance(e, Terminated) else signal.SIGINT)
    except MemoryError:
        say(f"out of memory; {args.out} is left as it was")
        return OUT_OF_MEMORY
    except Exception as e:  # noqa: BLE001 - a bug still ends in one line and the old report
        say(f"internal error: {type(e).__name__}: {' '.join(str(e).split())}")
        return INTERNAL
    finally:
        signal.signal(signal.SIGTERM, previous)
    print(f"{PROG}: wrote {md} and {md.with_suffix('.html')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
