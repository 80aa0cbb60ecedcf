"""tables.rendering on the hand-made scene_families fixture: each part and total traces to the
JSON (the diffuse rays' time scaled by the whole render's rays over the timed ones), and the
ratios against both baselines."""
from __future__ import annotations

import json
import math

import pytest

from analysis.conftest import QUICK
from analysis.load.benchmark_file import load_file
from analysis.tables import expected
from analysis.tables import rendering as tr

FILE = QUICK / "scene_families.json"


def _table():
    loaded = load_file(FILE)
    return tr.table(loaded.frame, loaded.registries.scene_families)


def _scale(run: str) -> float:
    b = next(b for b in json.loads(FILE.read_text())["benchmarks"] if b["run_name"] == run)
    return b["image_rays"] / b["rays"]


def _render(builder: str, traversal: str, scene: str, n: int) -> float:
    secondary = (f"BM_Secondary/builder:{builder}/traversal:{traversal}/slab:williams/"
                 f"scene:{scene}/spp:16/row_stride:32/n:{n}/real_time")
    s = {p: [x * _scale(secondary) for x in v]
         for p, v in expected.runs(FILE, secondary).items()}
    b = expected.runs(FILE, f"BM_Build/builder:{builder}/scene:{scene}/n:{n}/manual_time")
    t = expected.runs(FILE, f"BM_Trace/builder:{builder}/traversal:{traversal}/slab:williams/"
                            f"scene:{scene}/n:{n}")
    return expected.total(b, t, s)


def test_totals_and_ratios_trace_to_the_fixture():
    t = _table()
    assert list(dict.fromkeys(t["scene"])) == ["uniform", "clustered", "mixed_radii", "ground"]
    r = t[(t["scene"] == "ground") & (t["builder"] == "sah_binned") & (t["n"] == 10000)].iloc[0]
    sah = _render("sah_binned", "packet16_avx512", "ground", 10000)
    assert r.total == pytest.approx(sah, rel=1e-9)
    assert r.spp == 16 and r.row_stride == 32
    assert r.secondary > 20 * r.trace  # the render is the diffuse rays' time, scaled up
    homework = _render("homework", "ordered_axis", "ground", 10000)
    # The ratio of totals per process, so close to, not exactly, the ratio of the two estimates.
    assert r.over_homework == pytest.approx(homework / sah, rel=1e-2)
    assert r.over_homework_lo < r.over_homework < r.over_homework_hi
    base = t[t["builder"] == "homework"]
    assert (base["over_homework"] == 1.0).all()


def test_the_best_better_tree_is_never_the_homework_tree():
    best = tr.best_better(_table())
    assert set(best) == {"uniform", "clustered", "mixed_radii", "ground"}
    assert {r["builder"] for r in best.values()} == {"sah_binned"}
    assert all(r["n"] == 10000 for r in best.values())


def test_markdown_and_verdict():
    t = _table()
    head = tr.markdown(t).splitlines()[0]
    assert "diffuse S (16 spp)" in head and "homework_bvh ÷ this" in head
    v = tr.verdict(t)
    assert "homework ÷ sah_binned" in v and "one row in 32" in v
    assert tr.verdict(t.iloc[0:0]) == "No render with secondary rays was measured."


def test_a_tree_missing_a_part_has_no_row():
    loaded = load_file(FILE)
    df = loaded.frame
    df = df[~((df["family"] == tr.FAMILY) & (df["builder"] == "lbvh"))]
    t = tr.table(df, loaded.registries.scene_families)
    assert "lbvh" not in set(t["builder"]) and not t.empty
    assert not math.isnan(t["over_homework_bvh"].iloc[0])


def test_a_family_is_judged_at_its_largest_n_with_both_baselines():
    loaded = load_file(FILE)
    df = loaded.frame
    no_base = (df["family"] == tr.FAMILY) & (df["builder"] == "homework_bvh")
    df = df[~(no_base & (df["scene"] == "uniform") & (df["n"] == 10000))
            & ~(no_base & (df["scene"] == "ground"))]
    judged = tr.judged(tr.table(df, loaded.registries.scene_families))
    assert set(judged) == {"uniform", "clustered", "mixed_radii"}
    assert set(judged["uniform"]["n"]) == {1000} and set(judged["clustered"]["n"]) == {10000}


def test_a_tree_traced_two_ways_is_refused():
    loaded = load_file(FILE)
    df = loaded.frame.copy()
    odd = (df["family"] == tr.FAMILY) & (df["builder"] == "lbvh") & (df["scene"] == "uniform")
    df.loc[odd, "traversal"] = "stack"
    with pytest.raises(ValueError,
                       match="lbvh, uniform, N = 1000: traced by packet16_avx512, stack"):
        tr.table(df, loaded.registries.scene_families)
