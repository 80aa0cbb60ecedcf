"""Claim (l): "where there is no reflection, and only one sample per pixel, it is probably not all
that useful to spend a lot of time in pre-processing the object structure" (the one-sample part
of the homework's last paragraph; the "realistic" part is claim (i)).

From the break-even rows (analysis.tables.one_sample): each better tree's cold build + one image
of primary rays against the homework tree's, at each scene family's largest N, every interval
at the Bonferroni level over all those comparisons. A comparison refutes when the better tree's
total is below the homework tree's by more than the margin (its interval wholly below 1/1.02);
it agrees when the interval lies above 1/1.02 (slower, or within the band of no difference).
supported: every comparison agrees (the homework tree is fastest or equivalent at 1 spp in
every family); refuted: some better tree beats it at the first image; inconclusive otherwise.
The sentence says, besides, what the trees that spend longer on their build show alone, since
the homework's words are about spending a lot of time."""
from __future__ import annotations

import pandas as pd

from analysis import stats
from analysis.claims.claim import HYPOTHESES, Claim, Frames, family_text, untested
from analysis.load.registries import Registries
from analysis.tables import break_even as tb
from analysis.tables import one_sample as t1
from analysis.util import fmt

KEY = "l"


def source(frames: Frames) -> tuple[tuple[str, ...], pd.DataFrame, str] | None:
    """The rows judged: scene_families, else modern_trees as the uniform family only."""
    if frames.get("scene_families") is not None:
        return ("scene_families",), frames["scene_families"], "scene_families (cold builds)"
    if frames.get("modern_trees") is not None:
        return (("modern_trees",), tb.from_modern_trees(frames["modern_trees"]),
                "modern_trees (the uniform scene only; build + collapse for wide trees)")
    return None


def overall(verdicts: list[str]) -> str:
    if not verdicts:
        return stats.UNTESTED
    if stats.REFUTED in verdicts:
        return stats.REFUTED
    if all(v == stats.SUPPORTED for v in verdicts):
        return stats.SUPPORTED
    return stats.INCONCLUSIVE


def shown(t: pd.DataFrame, verdict: str) -> pd.Series:
    """The row that decides the verdict: the lowest total among the rows that refute (or,
    inconclusive, that cannot tell), or, supported, the one nearest to refuting."""
    deciding = t[t["verdict"] == verdict] if verdict != stats.SUPPORTED else t
    if deciding.empty:
        deciding = t
    return deciding.loc[deciding["total"].idxmin()]


def _row_text(r) -> str:
    build = ("builds faster" if r.build_ratio_hi < 1 else
             f"builds {fmt.ratio(r.build_ratio)} as long" if r.build_ratio_lo > 1 else
             "builds as fast, within the interval")
    return (f"{r.builder} ({build}) {t1.words(r)}: {fmt.ratio_ci(r.total, r.total_lo, r.total_hi)}"
            f", k* = {tb.k_ci_text(r)}")


def _costly(t: pd.DataFrame) -> str:
    """The same rule over the trees whose build is distinguishably the longer."""
    costly = t[t["build_ratio_lo"] > 1]
    if costly.empty:
        return " No better tree builds distinguishably longer than the homework tree."
    v = overall(list(costly["verdict"]))
    names = ", ".join(dict.fromkeys(costly["builder"]))
    says = {stats.SUPPORTED: "none of them beats the homework tree at one sample per pixel",
            stats.REFUTED: "even among them one beats the homework tree at the first image",
            stats.INCONCLUSIVE: "the intervals cannot tell for all of them"}[v]
    return f" Counting only the trees that spend longer on preprocessing ({names}): {says}."


def claim_l(frames: Frames, registries: Registries | None) -> Claim:
    found = source(frames)
    if found is None:
        return untested(KEY, ("scene_families",), "Not tested: neither scene_families nor "
                                                  "modern_trees was run.")
    exps, df, where = found
    t = t1.table(df, registries.scene_families if registries else (),
                 registries.pkd_builders if registries else ())
    if t.empty:
        return untested(KEY, exps, f"Not tested: {exps[0]} has no better tree beside the "
                                   "homework tree at a common N.")
    verdict = overall(list(t["verdict"]))
    best = shown(t, verdict)
    parts = [f"{scene}: " + "; ".join(_row_text(r) for r in at.itertuples())
             for scene, at in t.groupby("scene", sort=False)]
    conclusion = {stats.SUPPORTED: "the homework tree is the fastest, or as fast, at one sample "
                                   "per pixel in every family",
                  stats.REFUTED: "a better tree is faster in total from the first image",
                  stats.INCONCLUSIVE: "not every comparison is decided"}[verdict]
    sentence = (f"From {where}, build + one image of each better tree ÷ the homework tree's, at "
                f"each family's largest N, each tree at its fastest traversal "
                f"({family_text(len(t))}; k* with Fieller's interval over processes): "
                f"{' | '.join(parts)}. So {conclusion}.{_costly(t)}")
    return Claim(KEY, HYPOTHESES[KEY], verdict,
                 f"{best.builder} ÷ homework, build + 1 image, {best.scene}, N = "
                 f"{fmt.count(best.n)}", best.total, best.total_lo, best.total_hi, sentence,
                 exps, margin=t1.CLAIMED.text, level=float(best.level))
