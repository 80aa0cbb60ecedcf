"""Claim (c): "8 is the best insertion-sort breakpoint".

Decided by 8 against every other breakpoint measured, each at the Bonferroni level over those
comparisons, never against a winner picked from the same data (whose lead the pick inflates):
refuted when some breakpoint beats 8 by more than the margin, supported when every other is
slower than 8 by more than the margin, equivalent when the ones not slower are within the margin
of 8, inconclusive otherwise. Where `make tune-cutoff` left a confirmation run (fresh
processes), the sentence says what it shows too."""
from __future__ import annotations

import pandas as pd

from analysis import stats
from analysis.claims.claim import HYPOTHESES, Claim, Frames, family_text, missing, untested
from analysis.stats.cutoff import DEFAULT, beats, inside_band, versus
from analysis.stats.intervals import Estimate
from analysis.stats.verdicts import FASTER
from analysis.util import fmt

# The frames' key of the confirmation run (results/MACHINE/confirm/insertion_cutoff.json).
CONFIRM_FRAME = "insertion_cutoff/confirm"
MARGIN = (f"build at {DEFAULT} ÷ at every other breakpoint < 1/{FASTER:g} = {1 / FASTER:.3f} "
          f"(none beats it by {FASTER - 1:.0%})")
PCT = f"{FASTER - 1:.0%}"


def _slower_by_margin(e: Estimate) -> bool:
    """build(8) ÷ build(c) wholly below 1/1.02: c is slower than 8 by more than the margin."""
    return beats(e)


def _beats_8(e: Estimate) -> bool:
    """build(8) ÷ build(c) wholly above 1.02: c beats 8 by more than the margin."""
    return bool(e.lo > FASTER)


def _list(cutoffs: list[int]) -> str:
    return ", ".join(map(str, cutoffs)) if cutoffs else "none"


class Judged:
    """8 against every other breakpoint of one run: each comparison's class and the verdict."""

    def __init__(self, build: pd.DataFrame) -> None:
        self.rows, self.level, self.ns = versus(build, DEFAULT)
        self.beaten_by = [c for c, e in self.rows if _beats_8(e)]
        self.slower = [c for c, e in self.rows if _slower_by_margin(e)]
        self.equivalent = [c for c, e in self.rows if inside_band(e)]
        self.unclear = [c for c, _ in self.rows
                        if c not in self.beaten_by + self.slower + self.equivalent]
        self.rival, self.ratio = max(self.rows, key=lambda r: (r[1].value, -r[0]))
        if self.beaten_by:
            self.verdict = stats.REFUTED
        elif not self.equivalent and not self.unclear:
            self.verdict = stats.SUPPORTED
        elif not self.unclear:
            self.verdict = stats.EQUIVALENT
        else:
            self.verdict = stats.INCONCLUSIVE

    def words(self) -> str:
        return {stats.REFUTED: f"{_list(self.beaten_by)} beat {DEFAULT} by more than the {PCT} "
                               "margin",
                stats.SUPPORTED: f"every other breakpoint is slower than {DEFAULT} by more than "
                                 f"the {PCT} margin",
                stats.EQUIVALENT: f"none beats {DEFAULT} by the margin and {_list(self.equivalent)}"
                                  f" {'is' if len(self.equivalent) == 1 else 'are'} equivalent to "
                                  f"it within the margin: {DEFAULT} is among the best, not the "
                                  "best",
                stats.INCONCLUSIVE: f"none beats {DEFAULT} by the margin, but the intervals of "
                                    f"{_list(self.unclear)} neither separate them from {DEFAULT} "
                                    "nor show them equivalent to it"}[self.verdict]

    def ratio_text(self) -> str:
        e = self.ratio
        return f"{DEFAULT} ÷ {self.rival} = {fmt.ratio_ci(e.value, e.lo, e.hi)}"

    def same_set(self) -> str:
        return "{" + ", ".join(map(str, sorted([DEFAULT, *self.equivalent]))) + "}"


def _confirm_text(frames: Frames, first: Judged) -> str:
    confirm = frames.get(CONFIRM_FRAME)
    if confirm is None:
        return ""
    try:
        again = Judged(confirm[confirm["family"] == "BM_Build"])
    except ValueError as e:
        return f" The confirmation run of `make tune-cutoff` cannot be compared: {e}."
    agree = "the same verdict" if again.verdict == first.verdict else \
        f"*{again.verdict}*, not *{first.verdict}*"
    return (f" On the confirmation run of `make tune-cutoff` (fresh processes): {agree}; "
            f"the largest ratio {again.ratio_text()}; {again.words()}; equivalent "
            f"to {DEFAULT}: {again.same_set()}.")


def claim_c(frames: Frames) -> Claim:
    exps = ("insertion_cutoff",)
    if (c := missing(frames, "c", exps)):
        return c
    build = frames["insertion_cutoff"]
    build = build[build["family"] == "BM_Build"]
    cutoffs = set(build["cutoff"])
    if DEFAULT not in cutoffs or len(cutoffs) < 2:
        return untested("c", exps, f"Not tested: breakpoint {DEFAULT} and another were not "
                                   "measured.")
    j = Judged(build)
    ns = ", ".join(fmt.count(n) for n in j.ns)
    sentence = (f"{DEFAULT} against each of the {len(j.rows)} other breakpoints by the mean "
                f"over N = {ns} of the build-time ratio ({family_text(len(j.rows))}); the "
                f"largest is {j.ratio_text()}: {j.words()}. "
                f"Slower than {DEFAULT} by the margin: {_list(j.slower)}; equivalent to "
                f"{DEFAULT} within it: {j.same_set()}.{_confirm_text(frames, j)}")
    e = j.ratio
    return Claim("c", HYPOTHESES["c"], j.verdict, f"build at {DEFAULT} ÷ build at {j.rival}",
                 e.value, e.lo, e.hi, sentence, exps, margin=MARGIN, level=j.level)
