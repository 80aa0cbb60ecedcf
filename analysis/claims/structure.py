"""Claim (i): "for more 'realistic' ray-tracing problems, a good structure (that is, better than
the one I used) could certainly pay off many times over", judged on a measured realistic render
(analysis.tables.rendering): cold build, primary image and many diffuse rays a hit pixel, the
homework tree's total over some better tree's in every scene family, against the homework tree
at its own traversal and laid out as a BVH at the same traversal as the others. The sentence
shows each family's better tree of the smallest total, the one with the largest ratios."""
from __future__ import annotations

import math

import pandas as pd

from analysis import stats
from analysis.claims import margins
from analysis.claims.claim import HYPOTHESES, Claim, Frames, by_n, family_text, untested
from analysis.load.registries import Registries
from analysis.tables import rendering as tr
from analysis.util import fmt


def _smaller(a: float, b: float) -> bool:
    """a < b, with NaN larger than any number."""
    return not math.isnan(a) and (math.isnan(b) or a < b)


def _family_verdict(better: pd.DataFrame) -> str:
    """One family: some better tree pays off many times over against both baselines: one tree
    suffices to support it, every one must be ruled out to refute it."""
    return stats.some(stats.every(stats.verdict(r[f"over_{base}_lo"], r[f"over_{base}_hi"],
                                                margins.I) for base in tr.BASELINES)
                      for _, r in better.iterrows())


def _claim_i_measured(frames: Frames, scene_families: tuple[str, ...],
                      not_sought: tuple[str, ...]) -> Claim | None:
    """(i) in every family at its largest N with both baselines rendered: supported when in
    each some better tree beats both baselines by the margin and every family with a render was
    judged; refuted when in some family no better tree can. The family of intervals counts every
    better tree's comparisons, as the best is chosen on the same data. The builders `not_sought`
    are left out of the render's trees."""
    sf = frames.get("scene_families")
    if sf is None or not (sf["family"] == tr.FAMILY).any():
        return None
    sf = sf[~sf["builder"].isin(not_sought)]
    first = tr.table(sf, scene_families)
    k = sum(len(at) for at in tr.judged(first).values()) * len(tr.BASELINES)
    if not k:
        return Claim("i", HYPOTHESES["i"], stats.INCONCLUSIVE, "–", math.nan, math.nan,
                     math.nan, f"The render was measured, but {tr.unjudged_text(first)}.",
                     ("scene_families",), margin=margins.I.text)
    level = stats.bonferroni(k)
    t = tr.table(sf, scene_families, level)
    per, parts, shown = [], [], None
    better = tr.judged(t)
    for scene, b in tr.best_better(t).items():
        per.append(_family_verdict(better[scene]))
        for base in tr.BASELINES:
            if shown is None or _smaller(b[f"over_{base}"], shown[1][f"over_{shown[0]}"]):
                shown = (base, b)
        parts.append(f"{scene} (N = {fmt.count(b['n'])}, {b['builder']} by {b['traversal']}): "
                     + ", ".join(tr.over_text(b, base) for base in tr.BASELINES))
    if (unjudged := tr.unjudged_text(t)) is not None:
        per.append(stats.INCONCLUSIVE)
        parts.append(unjudged)
    base, r = shown
    sentence = (f"A render of {r['spp']} diffuse rays a hit pixel after the primary image, cold "
                "build included, each tree at its fastest traversal: the homework tree's total "
                "over the better tree's of the smallest, against the homework tree at its own "
                f"traversal ({tr.BASELINE}) and laid out as a BVH at the same traversal as the "
                f"others ({tr.SAME_TRAVERSAL_BASELINE}), at each family's largest N with both "
                "rendered — "
                + "; ".join(parts) + f" ({family_text(k)}, every better tree's; "
                f"{tr.sample_text(r)}).")
    return Claim("i", HYPOTHESES["i"], stats.every(per),
                 f"{base} ÷ {r['builder']} render total, {r['scene']}, N = {fmt.count(r['n'])}",
                 r[f"over_{base}"], r[f"over_{base}_lo"], r[f"over_{base}_hi"], sentence,
                 ("scene_families",), margin=margins.I.text, level=level)


def claim_i(frames: Frames, registries: Registries | None) -> Claim:
    """registries: the builders of the homework's tree are not the better structure sought, nor
    the P-k-d tree's, which the homework's tree became to save memory, not to trace faster."""
    families = registries.scene_families if registries else ()
    pkd = registries.pkd_builders if registries else ()
    if (measured := _claim_i_measured(frames, families, pkd)) is not None:
        return measured
    exps = ("split_axis",)
    homework_tree = set(registries.builders) if registries else set()
    better = sorted({b for df in frames.values() if df is not None and "builder" in df
                     for b in set(df["builder"].dropna()) - homework_tree})
    if not better:
        why = ("Not tested yet: the results hold only the homework's tree and variants of it "
               "(no builder aimed at trace quality, such as SAH).")
        sa = frames.get("split_axis")
        if sa is not None:
            ht = by_n(frames, "split_axis", "BM_Trace", builder="homework")
            lt = by_n(frames, "split_axis", "BM_Trace", builder="longest_axis")
            hb = by_n(frames, "split_axis", "BM_Build", builder="homework", mode="cold")
            lb = by_n(frames, "split_axis", "BM_Build", builder="longest_axis", mode="cold")
            n = int(ht["n"].max())
            saved = stats.median(ht.loc[ht["n"] == n, "seconds"]) - \
                stats.median(lt.loc[lt["n"] == n, "seconds"])
            extra = stats.median(lb.loc[lb["n"] == n, "seconds"]) - \
                stats.median(hb.loc[hb["n"] == n, "seconds"])
            if saved > 0 and extra > 0:
                why += (f" What the data can show: at N = {fmt.count(n)} longest-axis cuts save "
                        f"{fmt.seconds(saved)} of trace per 512x512 image for {fmt.seconds(extra)} "
                        f"more build, repaid after {fmt.sig(extra / saved)} images' worth of rays.")
        return untested("i", exps, why)
    return untested("i", ("scene_families",), f"Not tested: builders {', '.join(better)} are "
                    "in the results, but no render with secondary rays (scene_families' "
                    f"{tr.FAMILY}) to judge them on.")
