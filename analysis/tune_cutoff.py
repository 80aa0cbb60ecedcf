"""Chooses the insertion-sort cutoff from insertion_cutoff.json and writes tuned.json.

    /usr/bin/python3 -m analysis.tune_cutoff results/HOST/insertion_cutoff.json [--out FILE]

The choice: the cutoff of lowest build time, each N's medians divided by that N's fastest median
and averaged over N. With it, every cutoff not distinguishable from it: a Mann-Whitney U test of
the normalised repetitions (pooled over N) not significant at alpha 0.05 after Holm's correction,
or a bootstrap interval of the ratio of medians that includes 1. The C++ side reads `cutoff`.
"""
from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

import pandas as pd

from analysis import stats
from analysis.load import LoadError, load_file

METHOD = ("lowest mean over N of median build time / fastest median at that N; "
          "indistinguishable: Mann-Whitney U on repetitions normalised by the best cutoff's "
          f"median at each N, pooled over N, Holm-corrected at alpha {stats.ALPHA}, or a "
          f"{int(stats.LEVEL * 100)}% bootstrap interval ({stats.RESAMPLES} resamples within "
          f"each N, seed {stats.SEED}) of the mean over N of the ratio of medians that includes 1")


def choose_cutoff(df: pd.DataFrame) -> dict:
    """df: insertion_cutoff rows (BM_Build is used; other families are ignored)."""
    build = df[df["family"] == "BM_Build"] if "family" in df else df
    if build.empty:
        raise ValueError("no BM_Build rows")
    medians = build.groupby(["n", "cutoff"])["seconds"].median().unstack("cutoff")
    if medians.isna().any().any():
        raise ValueError("not every cutoff was measured at every N")
    relative = medians.div(medians.min(axis=1), axis=0)
    scores = relative.mean(axis=0)
    best = int(min(scores.index, key=lambda c: (scores[c], c)))
    scale = build["n"].map(medians[best])
    normalised = build.assign(norm=build["seconds"] / scale)
    samples = {int(c): g["norm"].to_numpy() for c, g in normalised.groupby("cutoff")}
    by_n = {(int(c), int(n)): g["seconds"].to_numpy()
            for (c, n), g in build.groupby(["cutoff", "n"])}
    others = sorted(c for c in samples if c != best)
    pvalues = [stats.mann_whitney(samples[c], samples[best]) for c in others]
    adjusted = stats.holm(pvalues)
    evidence, indistinguishable = [], [best]
    for c, p, ph in zip(others, pvalues, adjusted):
        r = stats.mean_ratio_ci([(by_n[c, int(n)], by_n[best, int(n)]) for n in medians.index])
        overlaps = r.lo <= 1.0 <= r.hi
        same = ph >= stats.ALPHA or overlaps
        if same:
            indistinguishable.append(c)
        evidence.append({"cutoff": c, "score": float(scores[c]), "ratio": r.value,
                         "ratio_ci": [r.lo, r.hi], "p": p, "p_holm": ph,
                         "indistinguishable": bool(same)})
    return {"cutoff": best, "indistinguishable": sorted(indistinguishable),
            "n": [int(n) for n in medians.index], "score": float(scores[best]),
            "cutoffs": [int(c) for c in medians.columns], "method": METHOD,
            "alpha": stats.ALPHA, "evidence": evidence}


def write_atomically(path: Path, obj: dict) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}")
    try:
        tmp.write_text(json.dumps(obj, indent=2) + "\n")
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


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
    parser.add_argument("results", type=Path, help="results/HOST/insertion_cutoff.json")
    parser.add_argument("--out", type=Path, help="default: tuned.json beside the results")
    args = parser.parse_args(argv)
    out = args.out or args.results.parent / "tuned.json"
    try:
        loaded = load_file(args.results, experiment="insertion_cutoff")
        choice = choose_cutoff(loaded.frame)
    except (LoadError, ValueError) as e:
        print(f"tune_cutoff: {e}", file=sys.stderr)
        return 1
    record = {"bvhlab_schema": "1", "kind": "tuned_cutoff", **choice,
              "source": str(args.results), "git_commit": loaded.context.get("git_commit"),
              "profile": loaded.context.get("bvhlab_profile"),
              "date": loaded.context.get("date")}
    write_atomically(out, record)
    print(describe(choice))
    print(f"tune_cutoff: wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
