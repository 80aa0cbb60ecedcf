"""Chooses the insertion-sort cutoff from insertion_cutoff's builds.

The choice: the cutoff of lowest build time, each N's medians divided by that N's fastest median
and averaged over N. With it, every cutoff not distinguishable from it: a Mann-Whitney U test of
the normalised repetitions (pooled over N) not significant at alpha 0.05 after Holm's correction,
or a bootstrap interval of the ratio of medians that includes 1.
"""
from __future__ import annotations

import pandas as pd

from analysis.stats.hypothesis_tests import ALPHA, holm, mann_whitney
from analysis.stats.intervals import LEVEL, RESAMPLES, SEED, mean_ratio_ci

METHOD = ("lowest mean over N of median build time / fastest median at that N; "
          "indistinguishable: Mann-Whitney U on repetitions normalised by the best cutoff's "
          f"median at each N, pooled over N, Holm-corrected at alpha {ALPHA}, or a "
          f"{int(LEVEL * 100)}% bootstrap interval ({RESAMPLES} resamples within "
          f"each N, seed {SEED}) of the mean over N of the ratio of medians that includes 1")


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
    pvalues = [mann_whitney(samples[c], samples[best]) for c in others]
    adjusted = holm(pvalues)
    evidence, indistinguishable = [], [best]
    for c, p, ph in zip(others, pvalues, adjusted):
        r = mean_ratio_ci([(by_n[c, int(n)], by_n[best, int(n)]) for n in medians.index])
        overlaps = r.lo <= 1.0 <= r.hi
        same = ph >= ALPHA or overlaps
        if same:
            indistinguishable.append(c)
        evidence.append({"cutoff": c, "score": float(scores[c]), "ratio": r.value,
                         "ratio_ci": [r.lo, r.hi], "p": p, "p_holm": ph,
                         "indistinguishable": bool(same)})
    return {"cutoff": best, "indistinguishable": sorted(indistinguishable),
            "n": [int(n) for n in medians.index], "score": float(scores[best]),
            "cutoffs": [int(c) for c in medians.columns], "method": METHOD,
            "alpha": ALPHA, "evidence": evidence}
