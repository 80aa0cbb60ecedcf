"""Chooses the insertion-sort cutoff from insertion_cutoff.json and writes tuned.json.

    /usr/bin/python3 -m analysis.tune_cutoff results/MACHINE/insertion_cutoff.json [--out FILE]

The choice and its evidence are analysis.stats.cutoff's; the C++ side reads `cutoff`. The results
file is checked against its experiment file (experiments/insertion_cutoff.json) first.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from analysis.load import paths
from analysis.load.benchmark_file import load_file
from analysis.load.errors import LoadError
from analysis.load.tuned import KIND
from analysis.stats.cutoff import choose_cutoff
from analysis.util.atomic import write_atomic


def describe(choice: dict) -> str:
    lines = [f"cutoff {choice['cutoff']} (N = {', '.join(map(str, choice['n']))}); "
             f"indistinguishable: {', '.join(map(str, choice['indistinguishable']))}"]
    for e in choice["evidence"]:
        lo, hi = e["ratio_ci"]
        lines.append(f"  cutoff {e['cutoff']:>4}: {e['ratio']:.3f}x [{lo:.3f}, {hi:.3f}] of the best, "
                     f"p = {e['p']:.3g} (Holm {e['p_holm']:.3g})"
                     + ("  indistinguishable" if e["indistinguishable"] else ""))
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", type=Path, help="results/MACHINE/insertion_cutoff.json")
    parser.add_argument("--out", type=Path, help="default: tuned.json beside the results")
    parser.add_argument("--experiments", type=Path, default=paths.EXPERIMENTS,
                        help="the experiment files the results are checked against")
    args = parser.parse_args(argv)
    out = args.out or args.results.parent / paths.TUNED
    try:
        loaded = load_file(args.results, experiment="insertion_cutoff", grids=args.experiments)
        choice = choose_cutoff(loaded.frame)
        record = {"bvhlab_schema": "1", "kind": KIND, **choice,
                  "source": str(args.results), "git_commit": loaded.context.get("git_commit"),
                  "profile": loaded.context.get("bvhlab_profile"),
                  "date": loaded.context.get("date")}
        out.parent.mkdir(parents=True, exist_ok=True)
        write_atomic(out, json.dumps(record, indent=2) + "\n")
    except (LoadError, ValueError, OSError) as e:
        print(f"tune_cutoff: {e}", file=sys.stderr)
        return 1
    print(describe(choice))
    print(f"tune_cutoff: wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
