"""The project's speed goals as a checklist: each goal met or missed by a measured ratio (or not
measured in this run), generated from the numbers."""
from __future__ import annotations

import math
from dataclasses import dataclass

from analysis.stats.intervals import Estimate
from analysis.util import fmt

MET, MISSED, UNMEASURED = "met", "missed", "not measured"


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
    """Met when the median is on the goal's side of `limit` (the interval is shown beside)."""
    if est is None:
        return Goal(text, UNMEASURED, note=note)
    ok = est.value <= limit if at_most else est.value >= limit
    return Goal(text, MET if ok else MISSED, est.value, est.lo, est.hi, note)


def line(g: Goal) -> str:
    box = "x" if g.status == MET else " "
    measured = "" if math.isnan(g.value) else \
        f": {fmt.ratio_ci(g.value, g.lo, g.hi)}"
    note = f" {g.note}" if g.note else ""
    return f"- [{box}] {g.text} — **{g.status}**{measured}.{note}"


def checklist(goals: list[Goal]) -> str:
    return "\n".join(line(g) for g in goals) + "\n"
