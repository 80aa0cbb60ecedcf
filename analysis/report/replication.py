"""Section 4.1 of the report: the replicate against the first run. The homework tree's trace
times in both, with the ratio replicate ÷ first and the replication goal (every ratio within
[0.97, 1.03], its interval included), and the speed goals met or missed in each run."""
from __future__ import annotations

import math
from dataclasses import dataclass

import pandas as pd

from analysis import stats
from analysis.claims.claim import level_text
from analysis.load import homework, paths
from analysis.load.machine import MachineResults
from analysis.report.inputs import Inputs
from analysis.report.part import Part
from analysis.stats import goals
from analysis.tables import embree as table_embree
from analysis.tables import pkd as table_pkd
from analysis.tables import secondary as table_secondary
from analysis.tables import threads as table_threads
from analysis.util import fmt

NAME = "replication"
GOAL_LOW, GOAL_HIGH = 0.97, 1.03  # replicate ÷ first of the homework tree's trace times
MIN_N = 10_000  # the homework table's rows the goal covers
IMAGE = homework.IMAGE


@dataclass(frozen=True)
class Row:
    experiment: str
    n: int
    first: stats.Estimate
    again: stats.Estimate
    ratio: stats.Estimate
    status: str


def _traces(res: MachineResults) -> dict[tuple[str, int], pd.Series]:
    """The homework tree's recursive trace times the goal covers, by (experiment, N)."""
    out: dict[tuple[str, int], pd.Series] = {}
    table = res.frame("homework_table")
    if table is not None:
        t = homework.at_homework_image(table[(table["family"] == "BM_Trace")
                                             & (table["n"] >= MIN_N)])
        for n, g in t.groupby("n"):
            out["homework_table", int(n)] = g["seconds"]
    trav = res.frame("traversal")
    if trav is not None:
        t = trav[(trav["family"] == "BM_Trace") & (trav["traversal"] == "recursive")]
        for n, g in t.groupby("n"):
            out["traversal", int(n)] = g["seconds"]
    return out


def status(e: stats.Estimate) -> str:
    """Met: the whole interval within [0.97, 1.03]; missed: wholly outside; else not shown."""
    if math.isnan(e.lo) or math.isnan(e.hi):
        return goals.UNDECIDED
    if GOAL_LOW <= e.lo and e.hi <= GOAL_HIGH:
        return goals.MET
    if e.hi < GOAL_LOW or e.lo > GOAL_HIGH:
        return goals.MISSED
    return goals.UNDECIDED


def rows(first: MachineResults, again: MachineResults) -> tuple[list[Row], float]:
    """One row per trace both runs have; the runs share no processes, so each ratio is Welch's t
    on the two runs' log per-process medians, at the Bonferroni level over the rows."""
    a, b = _traces(first), _traces(again)
    keys = sorted(set(a) & set(b))
    level = stats.bonferroni(len(keys)) if keys else stats.LEVEL
    out = []
    for key in keys:
        r = stats.ratio_ci(b[key], a[key], level)
        out.append(Row(key[0], key[1], stats.median_ci(a[key]), stats.median_ci(b[key]), r,
                       status(r)))
    return out, level


def markdown(table: list[Row], level: float) -> str:
    header = ["experiment", "N", "first run", "replicate",
              f"replicate ÷ first [{level_text(level)}]", f"in [{GOAL_LOW}, {GOAL_HIGH}]"]
    body = [[r.experiment, fmt.count(r.n), fmt.seconds_ci(r.first.value, r.first.lo, r.first.hi),
             fmt.seconds_ci(r.again.value, r.again.lo, r.again.hi),
             fmt.ratio_ci(r.ratio.value, r.ratio.lo, r.ratio.hi), r.status] for r in table]
    return fmt.markdown_table(header, body, align="lrrrrl")


def goal_line(table: list[Row]) -> str:
    """The replication goal over every row: met when each is, missed when any is."""
    text = (f"the homework tree's trace times replicate: replicate ÷ first within "
            f"[{GOAL_LOW}, {GOAL_HIGH}], interval included, at every row")
    if not table:
        return goals.line(goals.Goal(text, goals.UNMEASURED))
    states = [r.status for r in table]
    overall = goals.MISSED if goals.MISSED in states else \
        goals.MET if set(states) == {goals.MET} else goals.UNDECIDED
    box = "x" if overall == goals.MET else " "
    counts = ", ".join(f"{states.count(s)} {s}" for s in (goals.MET, goals.MISSED,
                                                          goals.UNDECIDED) if s in states)
    return f"- [{box}] {text} — **{overall}** ({counts} of {len(table)} rows)."


def speed_goals(res: MachineResults) -> list[goals.Goal]:
    """The goals the report's checklists hold, from one run."""
    out: list[goals.Goal] = []
    if (e := res.frame("embree")) is not None:
        out += table_embree.goals_of(table_embree.table(e, res.frame("modern_trees")))
    if (m := res.frame("modern_trees")) is not None:
        registries = res.registries("modern_trees")
        out += table_pkd.goals_of(table_pkd.table(m, registries.bvh_builders,
                                                  registries.pkd_builders))
    if (t := res.frame("threads")) is not None:
        out += table_threads.goals_of(table_threads.table(t))
    if (r := res.frame("secondary")) is not None:
        out += table_secondary.goals_of(table_secondary.table(r))
    return out


def _goal_cell(g: goals.Goal | None) -> str:
    if g is None:
        return "–"
    value = "" if math.isnan(g.value) else f": {fmt.ratio_ci(g.value, g.lo, g.hi)}"
    return f"{g.status}{value}"


def goals_markdown(first: list[goals.Goal], again: list[goals.Goal]) -> str:
    by_text = {g.text: g for g in again}
    texts = [g.text for g in first] + [g.text for g in again if g.text not in
                                       {f.text for f in first}]
    mine = {g.text: g for g in first}
    body = [[t, _goal_cell(mine.get(t)), _goal_cell(by_text.get(t)),
             "yes" if t in mine and t in by_text and mine[t].status == by_text[t].status
             else "no"] for t in texts]
    return fmt.markdown_table(["goal", "first run", "replicate", "same"], body, align="llll")


def _run_text(res: MachineResults) -> str:
    commits = sorted({str(f.context.get("git_commit", "?")) for f in res.files.values()})
    dates = sorted(str(f.context.get("date", "?")) for f in res.files.values())
    return (f"commit{'s' if len(commits) > 1 else ''} {', '.join(f'`{c}`' for c in commits)}, "
            f"{dates[0]} to {dates[-1]}")


def replication_section(inp: Inputs) -> Part:
    part = Part(["### 4.1 Replication", ""])
    if inp.replicate is None:
        folder = paths.replicate_dir(inp.results, inp.machine, inp.profile)
        why = ("Not replicated yet" if inp.replicate_stale is None else
               f"Not compared: the replicate there was measured otherwise than the experiment "
               f"files now ask ({inp.replicate_stale})")
        part.add(f"{why}: `make replicate` measures every experiment again into `{folder}/`, "
                 "the second run this section then compares with the first.", "")
        return part
    rep = inp.replicate
    part.add(f"First run: {_run_text(inp.ours)}. Replicate (`{rep.folder}`): "
             f"{_run_text(rep)}. The homework tree's trace times (homework_table at "
             f"{IMAGE}x{IMAGE} for N >= {fmt.count(MIN_N)}, and traversal's recursive rows) in "
             "both runs: medians [95%] and their ratio, Welch's t on the two runs' log "
             "per-process medians (they share no process), at the Bonferroni level over the "
             "rows.", "")
    table, level = rows(inp.ours, rep)
    part.add(part.table(NAME, markdown(table, level)), "", goal_line(table), "")
    first, again = speed_goals(inp.ours), speed_goals(rep)
    if first or again:
        part.add("**Speed goals in both runs**:", "",
                 part.table(f"{NAME}_goals", goals_markdown(first, again)), "")
    return part
