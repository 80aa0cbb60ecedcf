"""Tunes the insertion-sort cutoff: picked on a sweep, tested on a fresh run, then tuned.json.

    /usr/bin/python3 -m analysis.tune_cutoff SWEEP --confirm CONFIRM [--out FILE]

SWEEP and CONFIRM are two runs of experiments/insertion_cutoff.json in separate processes
(results/MACHINE/insertion_cutoff.json and results/MACHINE/confirm/insertion_cutoff.json). The
winner W is the sweep's (analysis.stats.cutoff.choose_cutoff); a winner picked from many noisy
estimates looks better than it is, so it is tested on CONFIRM, which did not pick it: W is
written only when the whole interval of W ÷ 8 there is below 1/1.02, else 8 (the homework's)
is written, with the reason. Without --out the decision is printed and nothing is written.
The C++ tools read `cutoff` (an integer); the rest is the evidence. Both files are checked
against their experiment file first. A failure is one line and exit status 2 (bad input) or 5
(a file that cannot be read or written), and the previous tuned file stays as it was.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import NoReturn

from analysis.load import paths
from analysis.load.benchmark_file import SCHEMA, Loaded, load_file
from analysis.load.errors import LoadError
from analysis.load.tuned import KIND
from analysis.stats.cutoff import CONFIRM_METHOD, DEFAULT, choose_cutoff, confirm_cutoff
from analysis.util.atomic import write_atomic

PROG = "tune_cutoff"
USAGE, IO = 2, 5


def _num(x: float | None, spec: str = ".3f") -> str:
    return "–" if x is None else format(x, spec)


def describe_sweep(choice: dict, source: Path) -> list[str]:
    lines = [f"sweep {source}: winner {choice['cutoff']} (N = {', '.join(map(str, choice['n']))})"
             f"; not distinguishable from it: {', '.join(map(str, choice['indistinguishable']))}"]
    for e in choice["evidence"]:
        lo, hi = e["ratio_ci"]
        lines.append(f"  cutoff {e['cutoff']:>4}: {e['ratio']:.3f}x [{_num(lo)}, {_num(hi)}] of "
                     f"the winner ({choice['level']:.1%} interval), p = {_num(e['p'], '.3g')} "
                     f"(Holm {_num(e['p_holm'], '.3g')})"
                     + ("  indistinguishable" if e["indistinguishable"] else ""))
    return lines


def _others(c: dict) -> str:
    others = [x for x in c["equivalent"] if x != c["best"]]
    return ", ".join(map(str, others)) if others else "no other (none inside the band)"


def describe_confirmation(c: dict, source: Path) -> list[str]:
    lo, hi = c["ratio_ci"]
    return [f"confirmation {source} (fresh processes): {c['winner']} ÷ {c['default']} = "
            f"{c['ratio']:.3f}x [{_num(lo)}, {_num(hi)}] ({c['level']:.0%} interval, mean over "
            f"N = {', '.join(map(str, c['n']))})",
            f"  equivalent within the margin to its best, {c['best']}: {_others(c)} "
            f"({c['equivalent_level']:.1%} intervals)",
            f"decision: cutoff {c['cutoff']} ({'adopted' if c['adopt'] else 'the default'}): "
            f"{c['reason']}"]


def _shared_processes(sweep: Loaded, confirm: Loaded) -> bool:
    """Whether the two files hold a process in common (same start time and CPUs): a copy of the
    sweep is not a confirmation."""
    def keys(f: Loaded) -> set[tuple[str, str]]:
        return {(str(p.get("started")), str(p.get("cpus"))) for p in f.processes}
    return bool(keys(sweep) & keys(confirm))


def check_runs(sweep: Loaded, confirm: Loaded) -> list[str]:
    """ValueError when CONFIRM cannot confirm SWEEP; warnings (lines) when it can, with a
    caveat."""
    if sweep.path.resolve() == confirm.path.resolve() or _shared_processes(sweep, confirm):
        raise ValueError(f"{confirm.path}: holds the processes of {sweep.path}; the "
                         "confirmation must be a run of its own")
    profiles = [f.context.get("bvhlab_profile") for f in (sweep, confirm)]
    if profiles[0] != profiles[1]:
        raise ValueError(f"{confirm.path}: profile {profiles[1]!r}, but the sweep's is "
                         f"{profiles[0]!r}")
    commits = [f.context.get("git_commit") for f in (sweep, confirm)]
    if commits[0] != commits[1]:
        return [f"warning: the sweep was measured at commit {commits[0]}, the confirmation at "
                f"{commits[1]}"]
    return []


def record(sweep: Loaded, confirm: Loaded, choice: dict, c: dict) -> dict:
    """tuned.json: `cutoff` (what the tools read), the decision and its evidence."""
    ctx, cctx = sweep.context, confirm.context
    return {"bvhlab_schema": SCHEMA, "kind": KIND, "cutoff": int(c["cutoff"]),
            "decision": "adopted" if c["adopt"] else "default", "reason": c["reason"],
            "winner": choice["cutoff"], "default": DEFAULT, "equivalent": c["equivalent"],
            "n": choice["n"], "cutoffs": choice["cutoffs"], "method": CONFIRM_METHOD,
            "sweep": choice, "confirmation": c,
            "source": str(sweep.path), "git_commit": ctx.get("git_commit"),
            "profile": ctx.get("bvhlab_profile"), "date": ctx.get("date"),
            "confirm_source": str(confirm.path), "confirm_git_commit": cctx.get("git_commit"),
            "confirm_date": cctx.get("date")}


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:
        print(f"{PROG}: {message} (see --help)", file=sys.stderr)
        sys.exit(USAGE)


def _parser() -> argparse.ArgumentParser:
    parser = _Parser(prog=f"python3 -m analysis.{PROG}", description=__doc__.splitlines()[0])
    parser.add_argument("sweep", type=Path, help="results/MACHINE/insertion_cutoff.json")
    parser.add_argument("--confirm", type=Path, required=True,
                        help="a second run of it: results/MACHINE/confirm/insertion_cutoff.json")
    parser.add_argument("--out", type=Path,
                        help="the tuned file to write (without it: print the decision only)")
    parser.add_argument("--experiments", type=Path, default=paths.EXPERIMENTS,
                        help="the experiment files the results are checked against")
    return parser


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        sweep, confirm = (load_file(p, experiment="insertion_cutoff", grids=args.experiments)
                          for p in (args.sweep, args.confirm))
        warnings = check_runs(sweep, confirm)
        choice = choose_cutoff(sweep.frame)
        c = confirm_cutoff(confirm.frame, choice["cutoff"])
        text = json.dumps(record(sweep, confirm, choice, c), indent=2) + "\n"
        if args.out is not None:
            args.out.parent.mkdir(parents=True, exist_ok=True)
            write_atomic(args.out, text)
    except LoadError as e:
        print(f"{PROG}: {e}", file=sys.stderr)
        return e.exit_status
    except ValueError as e:
        print(f"{PROG}: {e}", file=sys.stderr)
        return USAGE
    except OSError as e:
        where = f"{e.filename}: " if e.filename else ""
        print(f"{PROG}: {where}{e.strerror or e}", file=sys.stderr)
        return IO
    for line in warnings:
        print(f"{PROG}: {line}", file=sys.stderr)
    print("\n".join(describe_sweep(choice, args.sweep) + describe_confirmation(c, args.confirm)))
    print(f"{PROG}: wrote {args.out}" if args.out is not None else
          f"{PROG}: no --out: the decision is printed, no tuned file written")
    return 0


if __name__ == "__main__":
    sys.exit(main())
