"""Claim (l): made-up builds and traces, where the winner at one sample per pixel is known."""
from __future__ import annotations

import numpy as np
import pandas as pd

from analysis import stats
from analysis.claims.one_sample import claim_l

N = 10_000


def _scenes(trees: dict[str, tuple[float, float]], scenes=("uniform", "ground"),
            processes: int = 3, reps: int = 3, drift: float = 0.003) -> pd.DataFrame:
    """trees: builder -> (build seconds, trace seconds), the same in every scene family."""
    rng = np.random.Generator(np.random.PCG64(9))
    rows, labels = [], []
    for p in range(processes):
        for scene in scenes:
            for builder, (build, trace) in trees.items():
                trav = "ordered_axis" if builder == "homework" else "wide8"
                for family, t in (("BM_Build", build), ("BM_Trace", trace)):
                    offset = 1 + drift * rng.standard_normal()
                    for r in range(reps):
                        rows.append({"family": family, "scene": scene, "n": N, "builder": builder,
                                     "traversal": None if family == "BM_Build" else trav,
                                     "repetition": r, "seconds": t * offset})
                        labels.append(f"s.json#{p}")
    return pd.DataFrame(rows, index=pd.Index(labels, name="process"))


HOMEWORK = (0.001, 0.050)


def test_a_costly_tree_that_loses_at_one_sample_supports_it():
    l = claim_l({"scene_families": _scenes({"homework": HOMEWORK, "sah": (0.060, 0.030)})}, None)
    assert l.verdict == stats.SUPPORTED and l.lo > 1
    assert "k* = 2.9" in l.sentence or "k* = 3.0" in l.sentence  # (0.060-0.001)/(0.050-0.030)


def test_a_tree_faster_in_total_from_the_first_image_refutes_it():
    l = claim_l({"scene_families": _scenes({"homework": HOMEWORK, "sah": (0.060, 0.030),
                                            "lbvh": (0.0005, 0.038)})}, None)
    assert l.verdict == stats.REFUTED and l.hi < 1 / 1.02
    assert "lbvh (builds faster) beats it at the first image" in l.sentence
    assert "Counting only the trees that spend longer on preprocessing (sah): none" in l.sentence


def test_the_same_total_is_agreement_within_the_band():
    l = claim_l({"scene_families": _scenes({"homework": HOMEWORK, "x": (0.011, 0.040)})}, None)
    assert l.verdict == stats.SUPPORTED and "no difference beyond" in l.sentence


def test_bonferroni_over_every_comparison():
    l = claim_l({"scene_families": _scenes({"homework": HOMEWORK, "sah": (0.060, 0.030),
                                            "lbvh": (0.020, 0.040)})}, None)
    assert l.level == stats.bonferroni(4) and "Bonferroni over 4" in l.sentence


def test_one_process_decides_nothing():
    df = _scenes({"homework": HOMEWORK, "sah": (0.060, 0.030)}, processes=1)
    assert claim_l({"scene_families": df}, None).verdict == stats.INCONCLUSIVE


def test_nothing_run_is_not_tested():
    assert claim_l({}, None).verdict == stats.UNTESTED
    only = _scenes({"homework": HOMEWORK})
    assert claim_l({"scene_families": only}, None).verdict == stats.UNTESTED


def test_the_row_shown_is_one_that_decides_the_verdict():
    refutes = _scenes({"homework": HOMEWORK, "lbvh": (0.0005, 0.038)}, scenes=("uniform",))
    cannot_tell = _scenes({"homework": HOMEWORK, "lbvh": (0.0001, 0.020)}, scenes=("ground",),
                          processes=1)  # one process: no interval, though its total is lower
    l = claim_l({"scene_families": pd.concat([refutes, cannot_tell])}, None)
    assert l.verdict == stats.REFUTED and l.hi < 1 / 1.02
    assert "uniform" in l.effect
