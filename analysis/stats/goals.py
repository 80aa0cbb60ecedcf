"""The project's speed goals as a checklist: each goal met or missed by a measured ratio (or not
measured in this run), generated from the numbers."""
from __future__ import annotations

import math
from dataclasses import dataclass

from analysis.stats.intervals import Estimate
from analysis.util import fmt

# A goal is met or missed only when its whole interval lies on one side of the limit; with one
# process there is no interval (NaN) and nothing is shown.
MET, MISSED, UNDECIDED, UNMEASURED = "met", "missed", "not shown", "not measured"


@dataclass(frozen=True)
class Goal:
    text: str
    status: str
    value: float = math.nan
    lo: float = math.nan
    hi: float = math.nan
    note: str = ""


def check(text: str, est: Estimate | None, limit: float, at_most: bool = True,
          note: str = "") -> Goal:
    """Met when the whole interval is on the goal's side of `limit`, missed when it is all on the
    other side, undecided when it crosses the limit or is NaN (one process): a value alone
    decides nothing."""
    if est is None:
        return Goal(text, UNMEASURED, note=note)
    near, far = (est.hi, est.lo) if at_most else (est.lo, est.hi)
    if (near <= limit) if at_most else (near >= limit):
        status = MET
    elif (far > limit) if at_most else (far < limit):
        status = MISSED
    else:
        status = UNDECIDED
    return Goal(text, status, est.value, est.lo, est.hi, note)


def line(g: Goal) -> str:
    box = "x" if g.status == MET else " "
    measured = "" if math.isnan(g.value) else \
        f": {fmt.ratio_ci(g.value, g.lo, g.hi)}"
    why = ""
    if g.status == UNDECIDED:
        why = (" (one process: no interval)" if math.isnan(g.lo) or math.isnan(g.hi)
               else " (the interval crosses the goal)")
    note = f" {g.note}" if g.note else ""
    return f"- [{box}] {g.text} — **{g.status}**{why}{measured}.{note}"


def checklist(goals: list[Goal]) -> str:
    return "\n".join(line(g) for g in goals) + "\n"
