"""Verdicts from intervals, with practical margins.

A claim names the effects it predicts: an open range of the effect (a time ratio, a share)
beyond a threshold that is a practical margin, not "any difference at all". From the effect's
interval (two-sided, at 95%, or at 1 - 0.05/k for a family of k comparisons):

- supported: the whole interval inside the claimed range (beyond its threshold);
- equivalent within the margin: the whole interval inside the equivalence band
  [1/(1+m), 1+m] around a ratio of 1 (m = EQUIVALENCE). This is the interval form of the
  two one-sided tests (TOST); with the same two-sided interval as the other outcomes it is a
  TOST at 2.5% (0.025/k for a family), more cautious than the usual 90% interval's 5%;
- refuted: the whole interval outside the claimed range, but not inside the band;
- inconclusive: anything else, including an interval that cannot be computed (one process).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Iterable

SUPPORTED, REFUTED = "supported", "refuted"
EQUIVALENT, INCONCLUSIVE = "equivalent within the margin", "inconclusive"
UNTESTED = "not tested yet"
OUTCOMES = (SUPPORTED, REFUTED, EQUIVALENT, INCONCLUSIVE)

EQUIVALENCE = 0.02  # m: time ratios within [1/1.02, 1.02] are no difference in practice
FASTER = 1.02       # "faster": at least 2% less time, a time ratio below 1/1.02 = 0.980
MUCH_FASTER = 1.5   # "much faster": at least 1.5x, a time ratio below 1/1.5 = 0.667
EXCITING = 1.2      # "not by enough to get excited about": less than 1.2x
DOMINATES = 1.02    # one part "dominates" another: at least 2% more time
MORE = 1.02         # a count or share "grows": by at least 2%
BOTTLENECK = 0.5    # "the bottleneck": more than half of the time
MANY_TIMES = 2.0    # "pay off many times over": the whole job in at most half the time
INF = math.inf


@dataclass(frozen=True)
class Claimed:
    """The effects a claim predicts: the open range (low, high); the equivalence band around no
    effect (None where the effect has no such point, e.g. a share); and the range in words."""
    low: float
    high: float
    band: tuple[float, float] | None
    text: str


def band(m: float = EQUIVALENCE) -> tuple[float, float]:
    return 1.0 / (1.0 + m), 1.0 + m


def below(x: float, text: str) -> Claimed:
    """A ratio predicted below x (e.g. the variant takes less time)."""
    return Claimed(0.0, x, band(), text)


def above(x: float, text: str) -> Claimed:
    """A ratio predicted above x."""
    return Claimed(x, INF, band(), text)


def between(low: float, high: float, text: str) -> Claimed:
    """A ratio predicted above low but below high (a small effect)."""
    return Claimed(low, high, band(), text)


def share_above(x: float, text: str) -> Claimed:
    """A share of a whole predicted above x; a share has no 'no effect' band."""
    return Claimed(x, 1.0, None, text)


def faster(by: float = FASTER) -> Claimed:
    """The variant's time ratio to the baseline below 1/by."""
    return below(1.0 / by, f"ratio < 1/{by:g} = {1.0 / by:.3f}")


def slower(by: float = FASTER) -> Claimed:
    """The variant's time ratio to the baseline above by (the baseline is faster)."""
    return above(by, f"ratio > {by:g}")


def verdict(lo: float, hi: float, claimed: Claimed) -> str:
    """One of OUTCOMES from the interval [lo, hi] of the effect."""
    if math.isnan(lo) or math.isnan(hi):
        return INCONCLUSIVE
    if claimed.low < lo and hi < claimed.high:
        return SUPPORTED
    if claimed.band is not None and claimed.band[0] <= lo and hi <= claimed.band[1]:
        return EQUIVALENT
    if hi <= claimed.low or lo >= claimed.high:
        return REFUTED
    return INCONCLUSIVE


def every(verdicts: Iterable[str]) -> str:
    """One verdict for a claim that must hold in every comparison of a family (at every N, in
    every scene family, for both parts), their intervals simultaneous (Bonferroni): supported
    or equivalent when every comparison is; refuted when any one excludes the claimed effect
    (refuted or equivalent there), since that one alone makes the claim false; inconclusive
    otherwise. No comparisons: not tested."""
    vs = set(verdicts)
    if not vs:
        return UNTESTED
    if len(vs) == 1:
        return vs.pop()
    return REFUTED if vs & {REFUTED, EQUIVALENT} else INCONCLUSIVE


def some(verdicts: Iterable[str]) -> str:
    """One verdict for a claim that holds when any comparison of a family shows it (one of
    several traversals): supported when any one is; equivalent when every one is; refuted when
    every one excludes the claimed effect; inconclusive otherwise. No comparisons: not tested."""
    vs = set(verdicts)
    if not vs:
        return UNTESTED
    if SUPPORTED in vs:
        return SUPPORTED
    if len(vs) == 1:
        return vs.pop()
    return REFUTED if vs <= {REFUTED, EQUIVALENT} else INCONCLUSIVE
