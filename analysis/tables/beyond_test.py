"""The tables beyond the homework, from fixtures: Embree ratios and goals, today's trees and their ranking,
thread speedups, break-even; numbers checked against an independent reading of the JSON."""
from __future__ import annotations

import json
import math

import pandas as pd
import pytest

from analysis.claims.structure import claim_i
from analysis.conftest import QUICK
from analysis.load.benchmark_file import load_file
from analysis.stats import goals
from analysis.stats.verdicts import OUTCOMES
from analysis.tables import break_even as table_break_even
from analysis.tables import embree as table_embree
from analysis.tables import expected
from analysis.tables import modern_trees as table_modern_trees
from analysis.tables import threads as table_threads


def _loaded(name: str):
    return load_file(QUICK / f"{name}.json")


def _frame(name: str):
    return _loaded(name).frame


def _runs(name: str, run: str) -> expected.Runs:
    return expected.runs(QUICK / f"{name}.json", run)


def _med(name: str, run: str) -> float:
    """The process-level estimate: the geometric mean of the per-process medians."""
    return expected.estimate(_runs(name, run))[0]


def test_embree_ratios_trace_to_the_fixture():
    t = table_embree.table(_frame("embree"), _frame("modern_trees"))
    n = 10000
    hw = t[(t["what"] == "build") & (t["config"] == "homework") & (t["n"] == n)].iloc[0]
    want = expected.ratio(_runs("embree", f"BM_Build/builder:homework/n:{n}/manual_time"),
                          _runs("embree", f"BM_Build/builder:embree_medium/n:{n}/manual_time"))
    assert hw.ratio == pytest.approx(want)
    modes = {m: _runs("embree", f"BM_Trace/builder:embree_medium/traversal:{m}/slab:embree/n:{n}")
             for m in ("rtcIntersect1", "rtcIntersect16")}
    fastest = min(modes.values(), key=lambda r: expected.estimate(r)[0])
    rec = t[(t["config"] == "homework / recursive") & (t["n"] == n)].iloc[0]
    assert rec.ratio == pytest.approx(expected.ratio(
        _runs("embree", f"BM_Trace/builder:homework/traversal:recursive/slab:williams/n:{n}"), fastest))
    assert rec.agreement == 1.0
    assert t["config"].str.startswith("best of modern_trees").sum() == 2


def test_embree_goals_met_missed_or_not_measured():
    t = table_embree.table(_frame("embree"), _frame("modern_trees"))
    assert [g.status for g in table_embree.goals_of(t)] == [goals.UNMEASURED] * 4
    big = t.copy()
    big.loc[big["n"] == big["n"].max(), "n"] = 10**6
    got = table_embree.goals_of(big)
    assert got[1].status == goals.UNMEASURED
    # The trace goal is judged on Embree's own run: its fastest bvhlab row, packets here.
    same = big[(big["what"] == "trace") & (big["n"] == 10**6) & (big["source"] == "embree")
               & ~big["config"].str.startswith("embree")]
    fastest = same.loc[same["ratio"].idxmin()]
    assert "packet16" in fastest.config and got[0].value == pytest.approx(fastest.ratio)
    limit = table_embree.TRACE_GOAL
    assert got[0].status == (goals.MET if fastest.ratio_hi <= limit else
                             goals.MISSED if fastest.ratio_lo > limit else goals.UNDECIDED)
    best = got[3]  # sah_hybrid's build, timed in Embree's run, so no cross-run caveat
    assert best.status in (goals.MET, goals.MISSED, goals.UNDECIDED) and "different runs" not in best.note
    no_bvh = _frame("embree")
    no_bvh = no_bvh[~no_bvh["builder"].isin(["sah_binned", "sah_sweep", "sah_hybrid"])]
    alone = table_embree.goals_of(table_embree.table(no_bvh))
    assert "Needs sah_hybrid in embree.json or modern_trees.json" in alone[3].note


def test_goal_lines():
    met = goals.check("x <= 1", __import__("analysis.stats").stats.Estimate(0.5, 0.4, 0.6), 1.0)
    assert goals.line(met) == "- [x] x <= 1 — **met**: 0.500× [0.400, 0.600]."
    assert goals.line(goals.check("y", None, 1.0)) == "- [ ] y — **not measured**."


def test_modern_trees_table_and_ranking():
    t = table_modern_trees.table(_frame("modern_trees"))
    r = t[(t["builder"] == "sah_sweep") & (t["traversal"] == "wide8_avx2") & (t["n"] == 10000)].iloc[0]
    assert r.trace == pytest.approx(
        _med("modern_trees", "BM_Trace/builder:sah_sweep/traversal:wide8_avx2/slab:williams/n:10000"))
    data = json.loads((QUICK / "modern_trees.json").read_text())
    leaves = {b["run_name"].split("leaf:")[1].split("/")[0] for b in data["benchmarks"]
              if b["run_name"].startswith("BM_Build/builder:sah_sweep/")}
    assert not math.isnan(r.collapse) and [str(r.leaf)] == sorted(leaves)
    rank = table_modern_trees.ranking(t)
    # The trees with boxes, so an SAH cost: the P-k-d tree has none.
    traced = {b["run_name"].split("builder:")[1].split("/")[0] for b in data["benchmarks"]
              if b["run_name"].startswith("BM_Trace/") and b["run_name"].endswith("/n:100000")
              and "sah_cost" in b}
    assert rank.points == len(traced) >= 4 and rank.n == 100000
    b = table_modern_trees.trees(t)
    assert rank.epo_rho == pytest.approx(b["epo"].rank().corr(b["trace"].rank()))
    assert rank.sah_rho == pytest.approx(b["sah_cost"].rank().corr(b["trace"].rank()))
    x = pd.Series([1.0, 2.0, 3.0, 4.0])  # the same order: 1 of the 24 orders is as extreme each way
    assert table_modern_trees.exact_p(x, x * 10) == pytest.approx((1.0, 2 / 24))
    assert table_modern_trees.smallest_p(4) == pytest.approx(1 / 12)


def test_thread_speedup():
    t = table_threads.table(_frame("threads"))
    r = t[(t["config"] == "homework / recursive") & (t["threads"] == 2)].iloc[0]
    base = "BM_Trace/builder:homework/traversal:recursive/slab:williams/threads:{}/n:100000/real_time"
    assert r.speedup == pytest.approx(expected.ratio(_runs("threads", base.format(1)),
                                                     _runs("threads", base.format(2))))
    assert r.speedup_lo <= r.speedup <= r.speedup_hi
    d = t[(t["what"] == "secondary trace") & (t["threads"] == 2)]
    assert set(d["config"]) == {"homework / recursive, 1 spp",
                                "sah_binned / packet16_avx512, 1 spp"}
    base = ("BM_Secondary/builder:sah_binned/traversal:packet16_avx512/slab:williams/spp:1/"
            "threads:{}/n:100000/real_time")
    r = d[d["config"].str.startswith("sah_binned")].iloc[0]
    assert r.speedup == pytest.approx(expected.ratio(_runs("threads", base.format(1)),
                                                     _runs("threads", base.format(2))))
    assert list(dict.fromkeys(t["what"])) == ["build", "trace", "secondary trace"]
    assert [g.text.split(" speedup")[0] for g in table_threads.goals_of(t)].count(
        "secondary trace") == 2


def test_break_even_table_and_cases():
    loaded = _loaded("scene_families")
    families = loaded.registries.scene_families
    t = table_break_even.table(loaded.frame, families)
    assert list(dict.fromkeys(t["scene"])) == list(families)  # registry order
    assert table_break_even.families(t, ("ground", "uniform")) == ["ground", "uniform", "clustered",
                                                                     "mixed_radii"]
    g = t[(t["scene"] == "ground") & (t["builder"] == "lbvh")]
    assert g["k_star"].map(math.isinf).all()
    u = t[(t["scene"] == "uniform") & (t["builder"] == "sah_binned") & (t["n"] == 10000)].iloc[0]
    # B + 16·T per process, so close to, not exactly, the sum of the two estimates
    assert u.total_16 == pytest.approx(u.build + 16 * u.trace, rel=1e-3)
    assert table_break_even.k_text(0.0).startswith("0")


def test_every_tree_at_one_traversal_against_the_homework_tree_as_a_bvh():
    loaded = _loaded("scene_families")
    traversals = table_break_even.same_traversals(loaded.frame)
    assert traversals  # the quick run traces homework_bvh by packets
    t = table_break_even.table(loaded.frame, loaded.registries.scene_families,
                               traversal=traversals[0])
    assert set(t["traversal"]) == {traversals[0]} and set(t["baseline"]) == {"homework_bvh"}
    assert "homework" not in set(t["builder"])  # the homework layout has no BVH traversal
    base = t[t["builder"] == "homework_bvh"]
    assert (base["trace_ratio"] == 1.0).all() and base["k_star"].isna().all()
    for at in table_break_even.largest(t).values():
        assert not at["builder"].map(table_break_even.is_homework_tree).any()
    assert table_break_even.is_homework_tree("homework_bvh + collapse")
    assert not table_break_even.is_homework_tree("sah_binned + collapse")
    assert "homework_bvh" in table_break_even.markdown(t).splitlines()[0]


def _better(frame, family: str):
    return (frame["family"] == family) & ~frame["builder"].map(table_break_even.is_homework_tree)


def test_claim_i_follows_the_numbers():
    loaded = _loaded("scene_families")
    sf, registries = loaded.frame, loaded.registries
    c = claim_i({"scene_families": sf}, registries)
    # Three times over the homework tree at its own traversal, but under twice over it as a
    # BVH: the claim must hold against both, so the second refutes it.
    assert c.verdict == "refuted", c.sentence
    assert "homework ÷ sah_binned" in c.sentence and "homework_bvh ÷ sah_binned" in c.sentence
    assert c.effect.startswith("homework_bvh ÷ sah_binned render total")
    fast = sf.copy()
    fast.loc[_better(fast, "BM_Secondary"), "seconds"] *= 0.2
    assert claim_i({"scene_families": fast}, registries).verdict == "supported"
    slow = sf.copy()
    slow.loc[_better(slow, "BM_Secondary"), "seconds"] *= 5
    assert claim_i({"scene_families": slow}, registries).verdict == "refuted"


def test_claim_i_names_a_family_it_could_not_judge():
    loaded = _loaded("scene_families")
    sf = loaded.frame
    fast = sf.copy()
    fast.loc[_better(fast, "BM_Secondary"), "seconds"] *= 0.2
    fast = fast[~((fast["family"] == "BM_Secondary") & (fast["builder"] == "homework_bvh")
                  & (fast["scene"] == "ground"))]
    c = claim_i({"scene_families": fast}, loaded.registries)
    assert c.verdict == "inconclusive", c.sentence
    assert "not judged: ground (no N with both baselines rendered)" in c.sentence
    assert "Bonferroni over 12 comparisons" in c.sentence  # 3 families, 2 better trees, 2 bases


def test_claim_i_with_no_family_judged_says_why():
    loaded = _loaded("scene_families")
    sf = loaded.frame
    no_base = sf[~((sf["family"] == "BM_Secondary") & (sf["builder"] == "homework_bvh"))]
    c = claim_i({"scene_families": no_base}, loaded.registries)
    assert c.verdict == "inconclusive" and c.sentence.startswith("The render was measured, but ")
    assert "uniform (no N with both baselines rendered)" in c.sentence
    alone = sf[~((sf["family"] == "BM_Secondary") & ~sf["builder"].map(
        table_break_even.is_homework_tree))]
    assert "(no better tree rendered)" in claim_i({"scene_families": alone},
                                                  loaded.registries).sentence


def test_claim_i_needs_the_render_with_secondary_rays():
    loaded = _loaded("scene_families")
    primary = loaded.frame[loaded.frame["family"] != "BM_Secondary"]
    c = claim_i({"scene_families": primary}, loaded.registries)
    assert c.verdict == "not tested yet" and "no render with secondary rays" in c.sentence


def test_claim_i_without_break_even_names_builders_beyond_the_homework_tree():
    """Which builders count as better structures comes from the registries the run recorded."""
    loaded = _loaded("embree")
    split = load_file(QUICK / "split_axis.json").frame
    frames = {"split_axis": split, "embree": loaded.frame}
    c = claim_i(frames, loaded.registries)
    assert "embree_medium, sah_binned, sah_hybrid, sah_sweep are in the results" in c.sentence
    assert "homework" not in c.sentence.split("are in the results")[0]
    c = claim_i({"split_axis": split}, loaded.registries)
    assert c.sentence.startswith("Not tested yet: the results hold only the homework's tree")


def test_embree_table_without_builds_at_the_largest_n():
    """The full profile times builds only up to 10^6 and traces up to 10^7."""
    e = _frame("embree")
    n = e["n"].max()
    t = table_embree.table(e[~((e["family"] == "BM_Build") & (e["n"] == n))])
    assert t[(t["n"] == n) & (t["what"] == "build")].empty
    assert not t[(t["n"] == n) & (t["what"] == "trace")].empty


def test_a_goal_is_met_or_missed_only_by_its_whole_interval():
    est = __import__("analysis.stats").stats.Estimate
    assert goals.check("x >= 1.8", est(2.56, 1.67, 2.67), 1.8, at_most=False).status == goals.UNDECIDED
    assert goals.check("x >= 1.8", est(1.9, 1.81, 2.0), 1.8, at_most=False).status == goals.MET
    assert goals.check("x >= 1.8", est(1.5, 1.4, 1.79), 1.8, at_most=False).status == goals.MISSED
    assert goals.check("x <= 1", est(0.9, 0.8, 1.2), 1.0).status == goals.UNDECIDED
    assert goals.check("x <= 1", est(1.68, 1.42, 1.85), 1.0).status == goals.MISSED
