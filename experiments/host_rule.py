"""When the host disturbed a repetition: one rule, for the runner (which replaces a process the
host disturbed too much) and for the analysis (which leaves disturbed repetitions out).

Each repetition carries the host probe's counters (cpp/bench/host_probe.h). On this shared VM the
host's slow spells show in the branch-predictor calibration (a loop whose branch follows the same
random bits each time, timed just before and just after the repetition on every CPU the process is
pinned to, the greatest: the host can slow one vCPU of two, and a two-thread repetition then runs
at the slower one's pace): in two quick runs of homework_table and traversal, the repetitions more
than 1.2 times their benchmark's best had it at 1.95 times its best (median; a quarter under
1.85), the others at 1.02 (three quarters under 1.07). The shared-cache chase does not follow the
spells (1.09 times its best in those repetitions, 1.06 in the others), nor does the arithmetic
chain: both are recorded, neither judged. Nor does any calibration on one CPU at a time see a host
that runs both vCPUs on one core (in turns without steal, or as SMT siblings): each vCPU alone
runs at full speed, both at once slower. One process of threads at 10^6 ran every two-thread line
as if so (sah_hybrid 157-161 ms against 95-106 in the seven processes around it, its one-thread
lines and every calibration as in the others). So a kernel of independent multiplies and adds,
bound by the core's throughput, about 4.5 ms, is timed on every CPU at once (each from the moment
all are released) and on each alone, once each; the lesser of its ratios just before and just
after a repetition is kept, as a thread that wakes while both CPUs run the kernel raises one (an
alone run slowed so lowers one). It was 0.74-1.04 in quick runs of threads and secondary (168
repetitions) and 0.72-1.19 in the two full runs of each (1,376 repetitions, 1.00 at the median);
two threads taking turns on one vCPU made it 1.90-2.07 (20 samples); a busy SMT sibling, which
shares the units the kernel is bound by, is expected to raise it too, not yet seen here. 0 is a
ratio not measured (no thread could be started, or the affinity mask not read), and files measured
before the ratio was recorded lack it: neither is judged by it. It judges a process's one-thread
lines as well as its two-thread ones: a speedup compares the two within a process. Another process
on the same CPU shows in the involuntary context switches; a hypervisor that takes the CPU away,
in the steal time. A repetition is disturbed when any of these says so.
"""
from __future__ import annotations

import math
from collections.abc import Collection, Mapping, Sequence

CALIBRATION = "host_calibration_branch_ns"
SWITCHES = "host_involuntary_switches"
STEAL = "host_steal_s"
WALL = "host_wall_s"
PROBE_COUNTERS = ("host_started_s", WALL, "host_calibration_compute_ns",
                  "host_calibration_cache_ns", "host_calibration_memory_ns", CALIBRATION, STEAL,
                  "host_idle_s", SWITCHES)  # what a repetition needs to be judged
# Judged where recorded and measured (not 0); the rest of the rule judges the repetition anyway.
TOGETHER = "host_calibration_together_ratio"

CALIBRATION_MARGIN = 1.5  # disturbed above 1.5 times the run's best calibration
BEST_QUANTILE = 0.10  # the run's best: its 10th percentile, not one lucky minimum
TOGETHER_MARGIN = 1.25  # above this the CPUs slowed each other; full runs here: at most 1.19
SWITCHES_PER_SECOND = 50.0  # undisturbed runs here see 0 to 10 a second; a CPU shared, 100 or more
MIN_SWITCHES = 10  # a two-thread repetition of 30 ms can see 7 with nothing else running
STEAL_SHARE = 0.01
REPLACE_SHARE = 0.5  # a process with more of its repetitions disturbed is run again

RULE_TEXT = (f"a repetition is disturbed when the branch-predictor calibration just before or "
             f"just after it, on any CPU its process is pinned to, took more than "
             f"{CALIBRATION_MARGIN:g} times the run's best (its {BEST_QUANTILE:.0%} quantile), or "
             f"a kernel of multiplies and adds on all those CPUs at once took more than "
             f"{TOGETHER_MARGIN:g} times as long as on each alone both before and after it (or on "
             f"the one side measured, where the results record it), or it "
             f"saw more than {SWITCHES_PER_SECOND:g} involuntary context switches a second "
             f"(and at least {MIN_SWITCHES}), or steal time above {STEAL_SHARE:.0%} of it; a "
             f"process with more than {REPLACE_SHARE:.0%} of its repetitions disturbed is run "
             f"again, within the budget, judged once more against the best of all the "
             f"experiment's processes when they have all run")


def quantile(values: Sequence[float], q: float) -> float:
    """The q-quantile by linear interpolation (numpy's default), without numpy."""
    ordered = sorted(values)
    if not ordered:
        return math.nan
    at = q * (len(ordered) - 1)
    low = math.floor(at)
    high = min(low + 1, len(ordered) - 1)
    return ordered[low] + (ordered[high] - ordered[low]) * (at - low)


def has_probe(names: Collection[str]) -> bool:
    """Whether a repetition, or a frame by its columns, has what the rule needs to judge it."""
    return all(c in names for c in PROBE_COUNTERS)


def judged_counters(names: Collection[str]) -> list[str]:
    """The counters of `names` the rule reads: the probe's, and the ratio where recorded."""
    return [*PROBE_COUNTERS, *([TOGETHER] if TOGETHER in names else [])]


def best_calibration(reps: Sequence[Mapping[str, float]]) -> float:
    return quantile([float(r[CALIBRATION]) for r in reps], BEST_QUANTILE)


def is_disturbed(rep: Mapping[str, float], best: float) -> bool:
    wall = max(float(rep[WALL]), 1e-9)
    switches = float(rep[SWITCHES])
    return (float(rep[CALIBRATION]) > CALIBRATION_MARGIN * best
            or float(rep.get(TOGETHER, 1.0)) > TOGETHER_MARGIN
            or (switches >= MIN_SWITCHES and switches / wall > SWITCHES_PER_SECOND)
            or float(rep[STEAL]) > STEAL_SHARE * wall)


def disturbed(reps: Sequence[Mapping[str, float]], best: float | None = None) -> list[bool]:
    """For each repetition (a mapping with the probe's counters), whether the host disturbed it,
    against `best` (default: the best calibration of `reps` themselves)."""
    reference = best_calibration(reps) if best is None else best
    return [is_disturbed(r, reference) for r in reps]


def replace_budget(processes: int) -> int:
    """How many processes of an experiment may be run again: half as many as it has, rounded up."""
    return (processes + 1) // 2
