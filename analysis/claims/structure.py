"""Claim (i): for realistic ray tracing a better structure pays off, judged by the break-even
of the better builders against the homework tree."""
from __future__ import annotations

from analysis import stats
from analysis.claims.claim import HYPOTHESES, Claim, Frames, by_n, untested
from analysis.load.registries import Registries
from analysis.tables import break_even as tb
from analysis.util import fmt

REALISTIC_SPP = 64  # samples per pixel a realistic image takes, at most, for (i)


def _claim_i_measured(frames: Frames, scene_families: tuple[str, ...]) -> Claim | None:
    """(i) from the break-even of scene_families, else of modern_trees (uniform only)."""
    if frames.get("scene_families") is not None:
        exps, t = ("scene_families",), tb.table(frames["scene_families"], scene_families)
        source = "scene_families (cold builds)"
    elif frames.get("modern_trees") is not None:
        exps, t = ("modern_trees",), tb.table(tb.from_modern_trees(frames["modern_trees"]), scene_families)
        source = "modern_trees (the uniform scene only; build + collapse for wide trees)"
    else:
        return None
    per, parts, first = [], [], None
    for scene, at in tb.largest(t).items():
        ok = at[at["trace_ratio_hi"] < 1]
        best = ok.loc[ok["k_star"].idxmin()] if len(ok) else at.loc[at["trace_ratio"].idxmin()]
        first = first if first is not None else (scene, best)
        if len(ok) and best.k_star <= REALISTIC_SPP:
            per.append(stats.SUPPORTED)
            k = "the first image" if best.k_star <= 1 else f"k >= {fmt.sig(best.k_star, 2)} spp"
            parts.append(f"{scene}: {best.builder} pays off at {k}")
        elif len(ok):
            per.append(stats.REFUTED)
            parts.append(f"{scene}: only after {fmt.sig(best.k_star, 2)} spp ({best.builder})")
        else:
            per.append(stats.REFUTED if at["trace_ratio_lo"].min() > 1 else stats.UNCLEAR)
            parts.append(f"{scene}: no better builder traces distinguishably faster")
    scene, r = first
    sentence = (f"From {source}, at each family's largest N, the better builder that pays off "
                f"soonest: {'; '.join(parts)} (k* = (B_x − B_homework) / (T_homework − T_x) "
                f"images; 'realistic' taken as at most {REALISTIC_SPP} samples per pixel, and "
                "k images of primary rays as k times one).")
    return Claim("i", HYPOTHESES["i"], stats.combine(per),
                 f"{r.builder} ÷ homework trace, {scene}, N = {fmt.count(r.n)}", r.trace_ratio,
                 r.trace_ratio_lo, r.trace_ratio_hi, sentence, exps)


def claim_i(frames: Frames, registries: Registries | None) -> Claim:
    """registries: the builders of the homework's tree are not the better structure sought."""
    families = registries.scene_families if registries else ()
    if (measured := _claim_i_measured(frames, families)) is not None:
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
    return untested("i", exps, f"Builders {', '.join(better)} are in the results, but this "
                    "report does not evaluate them yet.")
