"""Claim (i): for realistic ray tracing a better structure pays off, judged by the break-even
of the better builders against the homework tree: each tree at its fastest traversal (the
homework tree one ray at a time, the others by packets), and every tree at the same traversal
(the homework tree laid out as a BVH, homework_bvh, traced as the others are)."""
from __future__ import annotations

from analysis import stats
from analysis.claims import margins
from analysis.claims.claim import HYPOTHESES, Claim, Frames, by_n, family_text, untested
from analysis.claims.margins import REALISTIC_SPP
from analysis.load.registries import Registries
from analysis.tables import break_even as tb
from analysis.util import fmt


def _k(r) -> str:
    return "the first image" if r.k_star_hi <= 1 else f"k* = {tb.k_ci_text(r)} spp"


def _scene_verdict(at) -> tuple[str, str, object]:
    """One scene family at its largest N: the verdict, its words, and the row reported. A better
    tree that traces faster by the margin pays off when the whole interval of its k* is within
    the realistic spp, and does not when the whole interval is beyond it."""
    vs = [stats.verdict(r.trace_ratio_lo, r.trace_ratio_hi, margins.I) for r in at.itertuples()]
    ok = at[[v == stats.SUPPORTED for v in vs]]
    if not len(ok):
        best = at.loc[at["trace_ratio"].idxmin()]
        v = stats.combine(vs)
        return (v if v in (stats.REFUTED, stats.EQUIVALENT) else stats.INCONCLUSIVE,
                f"no better builder traces at least {fmt.percent(stats.FASTER - 1, 2)} faster "
                f"({best.builder} ÷ {best.baseline} "
                f"{fmt.ratio_ci(best.trace_ratio, best.trace_ratio_lo, best.trace_ratio_hi)})",
                best)
    best = ok.loc[ok["k_star"].idxmin()]
    paid = ok[ok["k_star_hi"] <= REALISTIC_SPP]
    if len(paid):
        r = paid.loc[paid["k_star_hi"].idxmin()]
        return stats.SUPPORTED, f"{r.builder} pays off by {_k(r)}", r
    others_excluded = all(v in (stats.SUPPORTED, stats.REFUTED, stats.EQUIVALENT) for v in vs)
    if (ok["k_star_lo"] > REALISTIC_SPP).all() and others_excluded:
        return stats.REFUTED, f"only after {REALISTIC_SPP} spp ({best.builder}: {_k(best)})", best
    return (stats.INCONCLUSIVE, f"{best.builder} traces faster, but its k* = {tb.k_ci_text(best)} "
            f"spp is not wholly within {REALISTIC_SPP}", best)


def _views(frames: Frames) -> list[tuple[str, object, str | None]]:
    """(source, rows, traversal): each tree at its fastest traversal (from scene_families, else
    modern_trees as the uniform family), then every tree at each traversal the homework tree as
    a BVH was traced by (scene_families' packets, and modern_trees' single rays and packets
    beside them)."""
    views: list[tuple[str, object, str | None]] = []
    if frames.get("scene_families") is not None:
        sf = frames["scene_families"]
        views.append(("scene_families (cold builds)", sf, None))
        views += [("scene_families (cold builds)", sf, t) for t in tb.same_traversals(sf)]
    if frames.get("modern_trees") is not None:
        source = "modern_trees (the uniform scene only; build + collapse for wide trees)"
        mt = tb.from_modern_trees(frames["modern_trees"])
        if not views:
            views.append((source, mt, None))
        covered = {t for _, _, t in views}
        views += [(source, mt, t) for t in tb.same_traversals(mt) if t not in covered]
    return views


def _view_text(source: str, traversal: str | None) -> str:
    if traversal is None:
        return f"each tree at its fastest traversal against the homework tree at its own, {source}"
    return f"every tree at {traversal} against the homework tree as a BVH, {source}"


def _claim_i_measured(frames: Frames, scene_families: tuple[str, ...]) -> Claim | None:
    """(i) over every view (each tree at its fastest; every tree at one traversal), at each
    scene family's largest N: supported only when every view and family says so."""
    views = [(src, df, t, tb.largest(tb.table(df, scene_families, traversal=t)))
             for src, df, t in _views(frames)]
    # Two intervals a row (its trace ratio and its k*), both needed for "supported".
    k = 2 * sum(len(at) for *_, at_largest in views for at in at_largest.values())
    if not k:
        return None
    level = stats.bonferroni(k)
    per, parts, first, exps = [], [], None, []
    for source, df, traversal, _ in views:
        scenes = []
        for scene, at in tb.largest(tb.table(df, scene_families, level, traversal)).items():
            verdict, words, best = _scene_verdict(at)
            first = first if first is not None else (scene, best)
            per.append(verdict)
            scenes.append(f"{scene}: {words}")
        if scenes:
            parts.append(f"{_view_text(source, traversal)}: {'; '.join(scenes)}")
            exps.append(source.split(" ")[0])
    scene, r = first
    sentence = (f"At each family's largest N, the better builder that pays off soonest, "
                f"{' — '.join(parts)} (k* = (B_x − B_base) / (T_base − T_x) images, with "
                f"Fieller's interval; 'realistic' taken as at most {REALISTIC_SPP} samples per "
                f"pixel, and k images of primary rays as k times one; trace ratios and k* at "
                f"{family_text(k)}).")
    return Claim("i", HYPOTHESES["i"], stats.combine(per),
                 f"{r.builder} ÷ {r.baseline} trace, {scene}, N = {fmt.count(r.n)}",
                 r.trace_ratio, r.trace_ratio_lo, r.trace_ratio_hi, sentence,
                 tuple(dict.fromkeys(exps)), margin=margins.I.text, level=level)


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
