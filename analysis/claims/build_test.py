"""Claims (a) and (h) on made-up frames: the build's share at the homework's image and under the
other images and page sizes; longest-axis cuts "somewhat" faster and "slightly" worse in total,
and whether the intervals can resolve that."""
from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from analysis import stats
from analysis.claims import margins
from analysis.claims.build import claim_a, claim_h, half_width
from analysis.tables import build_share

NS = (10_000, 100_000)


def _frame(times: dict[tuple, float], processes: int = 4, reps: int = 3, noise: float = 0.002,
           seed: int = 11) -> pd.DataFrame:
    """(family, {fields}) as a tuple of pairs -> seconds at every N, with each process's own
    speed shared by all it runs."""
    rng = np.random.Generator(np.random.PCG64(seed))
    rows, labels = [], []
    for p in range(processes):
        speed = 1 + 0.1 * rng.standard_normal()
        for n in NS:
            for (family, *fields), t in times.items():
                for r in range(reps):
                    rows.append({"family": family, "n": n, "repetition": r, **dict(fields),
                                 "seconds": t * speed * (1 + noise * rng.standard_normal())})
                    labels.append(f"h.json#{p}")
    return pd.DataFrame(rows, index=pd.Index(labels, name="process"))


def _homework(build: float, trace512: float, trace256: float, cold4k: float | None = None):
    times = {("BM_Build", ("mode", "cold")): build, ("BM_Build", ("mode", "warm")): build / 2,
             ("BM_Trace", ("image", 512.0)): trace512, ("BM_Trace", ("image", 256.0)): trace256}
    if cold4k is not None:
        times[("BM_Build", ("mode", "cold4k"))] = cold4k
    return {"homework_table": _frame(times)}


def test_a_is_judged_at_512_cold_and_says_where_the_verdict_changes():
    a = claim_a(_homework(build=1.0, trace512=2.0, trace256=0.5))
    assert a.verdict == stats.REFUTED and a.value == pytest.approx(1 / 3, rel=0.01)
    assert "The verdict changes for 256×256, cold" in a.sentence and ": supported" in a.sentence
    same = claim_a(_homework(build=1.0, trace512=2.0, trace256=1.9, cold4k=1.2))
    assert same.verdict == stats.REFUTED
    assert "The verdict is the same for every other image size and cold build" in same.sentence
    assert "512×512, cold4k" in same.sentence and "256×256, cold4k" in same.sentence


def test_the_share_table_has_every_image_and_cold_build():
    df = _homework(build=1.0, trace512=2.0, trace256=0.5, cold4k=3.0)["homework_table"]
    t = build_share.table(df, margins.A)
    assert list(zip(t["image"], t["mode"])) == [(512, "cold"), (512, "cold4k"), (256, "cold"),
                                                (256, "cold4k")]
    by = {(r.image, r.mode): r for r in t.itertuples()}
    assert by[(512, "cold")].share == pytest.approx(1 / 3, rel=0.01)
    assert by[(512, "cold4k")].share == pytest.approx(0.6, rel=0.01)
    assert by[(256, "cold4k")].verdict == stats.SUPPORTED
    assert by[(512, "cold")].verdict == stats.REFUTED
    assert list(t["level"]) == pytest.approx([1 - 0.05 / len(NS)] * 4)
    assert "(the homework table's)" in build_share.markdown(t)


def _split(trace: float, build: float, noise: float = 0.002, processes: int = 4):
    """Longest-axis trace `trace` times the cycling one (1 s), its build `build` s (cycling's
    0.1 s)."""
    times = {("BM_Build", ("builder", "homework"), ("mode", "cold")): 0.1,
             ("BM_Build", ("builder", "longest_axis"), ("mode", "cold")): build,
             ("BM_Trace", ("builder", "homework")): 1.0,
             ("BM_Trace", ("builder", "longest_axis")): trace}
    return {"split_axis": _frame(times, noise=noise, processes=processes)}


def test_somewhat_faster_and_slightly_worse_is_supported_and_resolved():
    h = claim_h(_split(trace=0.90, build=0.25))  # total 1.15 / 1.1 = 1.045
    assert h.verdict == stats.SUPPORTED and h.value == pytest.approx(1.15 / 1.1, rel=0.01)
    assert h.level == pytest.approx(1 - 0.05 / 4)
    assert "are below the 2.0% margin: the experiment resolves the claim" in h.sentence
    assert "0.667" in h.margin and "1.1" in h.margin


def test_much_faster_is_more_than_somewhat():
    h = claim_h(_split(trace=0.5, build=0.7))  # total 1.2 / 1.1 = 1.09
    assert h.verdict == stats.REFUTED
    assert 'faster by more than "somewhat"' in h.sentence


def test_much_worse_is_more_than_slightly():
    h = claim_h(_split(trace=0.90, build=0.5))  # total 1.4 / 1.1 = 1.27
    assert h.verdict == stats.REFUTED and 'worse by more than "slightly"' in h.sentence


def test_intervals_wider_than_the_margin_cannot_resolve_it():
    h = claim_h(_split(trace=0.97, build=0.15, noise=0.03, processes=3))
    assert h.verdict == stats.INCONCLUSIVE
    assert "with 3 processes the experiment cannot resolve" in h.sentence


def test_half_width():
    assert half_width(stats.Estimate(1.0, 0.98, 1.0 / 0.98)) == pytest.approx(1 / 0.98 - 1)
    assert np.isnan(half_width(stats.Estimate(1.0, float("nan"), float("nan"))))
