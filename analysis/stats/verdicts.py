"""Verdicts from intervals: a claim counts only when the whole interval of its effect lies on one
side of the threshold."""
from __future__ import annotations

from typing import Iterable

SUPPORTED, REFUTED, UNCLEAR, UNTESTED = ("supported", "refuted", "not distinguishable",
                                         "not tested yet")


def verdict(lo: float, hi: float, predicted: str, threshold: float = 1.0) -> str:
    """Given an effect's interval and the side of `threshold` a claim predicts ('<' or '>'):
    supported if the whole interval is on that side, refuted if on the other, else unclear."""
    if predicted not in ("<", ">"):
        raise ValueError("predicted must be '<' or '>'")
    below, above = hi < threshold, lo > threshold
    if predicted == "<":
        return SUPPORTED if below else REFUTED if above else UNCLEAR
    return SUPPORTED if above else REFUTED if below else UNCLEAR


def combine(verdicts: Iterable[str]) -> str:
    """One verdict for several conditions: unanimous, or else not distinguishable."""
    vs = list(verdicts)
    if not vs:
        return UNTESTED
    return vs[0] if all(v == vs[0] for v in vs) else UNCLEAR
