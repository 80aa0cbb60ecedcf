"""Claim (i): for realistic ray tracing a better structure pays off, judged by the break-even
of the better builders against the homework tree."""
from __future__ import annotations

from analysis import stats
from analysis.claims import margins
from analysis.claims.claim import HYPOTHESES, Claim, Frames, by_n, family_text, untested
from analysis.claims.margins import REALISTIC_SPP
from analysis.load.registries import Registries
from analysis.tables import break_even as tb
from analysis.util import fmt


def _scene_verdict(at, level: float) -> tuple[str, str, object]:
    """One scene family at its largest N: the verdict, its words, and the row reported."""
    vs = [stats.verdict(r.trace_ratio_lo, r.trace_ratio_hi, margins.I) for r in at.itertuples()]
    ok = at[[v == stats.SUPPORTED for v in vs]]
    best = ok.loc[ok["k_star"].idxmin()] if len(ok) else at.loc[at["trace_ratio"].idxmin()]
    if len(ok) and best.k_star <= REALISTIC_SPP:
        k = "the first image" if best.k_star <= 1 else f"k >= {fmt.sig(best.k_star, 2)} spp"
        return stats.SUPPORTED, f"{best.builder} pays off at {k}", best
    if len(ok):
        return stats.REFUTED, f"only after {fmt.sig(best.k_star, 2)} spp ({best.builder})", best
    v = stats.combine(vs)
    return (v if v in (stats.REFUTED, stats.EQUIVALENT) else stats.INCONCLUSIVE,
            f"no better builder traces at least {fmt.percent(stats.FASTER - 1, 2)} faster", best)


def _claim_i_measured(frames: Frames, scene_families: tuple[str, ...]) -> Claim | None:
    """(i) from the break-even of scene_families, else of modern_trees (uniform only). The
    family: every better builder against the homework tree at each scene's largest N."""
    if frames.get("scene_families") is not None:
        exps, df = ("scene_families",), frames["scene_families"]
        source = "scene_families (cold builds)"
    elif frames.get("modern_trees") is not None:
        exps, df = ("modern_trees",), tb.from_modern_trees(frames["modern_trees"])
        source = "modern_trees (the uniform scene only; build + collapse for wide trees)"
    else:
        return None
    k = sum(len(at) for at in tb.largest(tb.table(df, scene_families)).values())
    if not k:
        return None
    level = stats.bonferroni(k)
    per, parts, first = [], [], None
    for scene, at in tb.largest(tb.table(df, scene_families, level)).items():
        verdict, words, best = _scene_verdict(at, level)
        first = first if first is not None else (scene, best)
        per.append(verdict)
        parts.append(f"{scene}: {words}")
    scene, r = first
    sentence = (f"From {source}, at each family's largest N, the better builder that pays off "
                f"soonest: {'; '.join(parts)} (k* = (B_x − B_homework) / (T_homework − T_x) "
                f"images; 'realistic' taken as at most {REALISTIC_SPP} samples per pixel, and "
                f"k images of primary rays as k times one; trace ratios at {family_text(k)}).")
    return Claim("i", HYPOTHESES["i"], stats.combine(per),
                 f"{r.builder} ÷ homework trace, {scene}, N = {fmt.count(r.n)}", r.trace_ratio,
                 r.trace_ratio_lo, r.trace_ratio_hi, sentence, exps, margin=margins.I.text,
                 level=level)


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
