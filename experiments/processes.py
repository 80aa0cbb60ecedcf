"""Process-level replication: each experiment runs as several separate processes of its binary
(a fresh address-space layout each, Mytkowicz et al. 2009), interleaved across experiments so a
slow spell of the host falls on different experiments (Kalibera & Jones 2013), each process
pinned to as many CPUs as it runs threads. A process the host disturbed too much
(experiments/host_rule.py) is run again later, within a budget, and kept in the file marked
"replaced". The results file merges them: every repetition of every process, each naming its
process (`bvhlab_process`), and the processes themselves (`bvhlab_processes`).
"""
from __future__ import annotations

import contextlib
import datetime
import json
import os
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import host_rule
from results_check import check_document, check_merged
from spec import Experiment

SCHEMA = "2"
KEPT, REPLACED = "kept", "replaced"


@dataclass(frozen=True)
class Job:
    """One process of one experiment, in the order the run starts them; `index` numbers it for
    the progress lines (a process run again gets a number past the planned ones). Its index in
    the results file is the order its experiment's processes ended in."""
    exp: Experiment
    path: Path
    index: int

    @property
    def label(self) -> str:
        return f"{self.exp.name} #{self.index + 1}"


def interleaved(exps: Sequence[tuple[Experiment, Path]], profile: str) -> list[Job]:
    """Round robin: the first process of every experiment, then the second of each, ..."""
    most = max(e.profiles[profile].processes for e, _ in exps)
    return [Job(e, p, k) for k in range(most) for e, p in exps if k < e.profiles[profile].processes]


def next_index(jobs: Sequence[Job], exp: Experiment) -> int:
    """The number of another process of `exp`: past every one planned or queued so far."""
    return 1 + max(j.index for j in jobs if j.exp.name == exp.name)


def cpus_for(exp: Experiment, profile: str, available: Sequence[int]) -> list[int]:
    """The CPUs a process is pinned to: as many as the most threads it runs (the `threads`
    flag's largest value, else 1), the last ones of those the runner may use (the first CPU
    takes most of the interrupts)."""
    wanted = max((int(t) for t in exp.profiles[profile].args.get("threads", [1])), default=1)
    ordered = sorted(available)
    return ordered[-min(max(wanted, 1), len(ordered)):]


_RUNNER_CPUS = sorted(os.sched_getaffinity(0))  # before the runner moves itself aside


def available_cpus() -> list[int]:
    """The CPUs the runner was started with: its children's to share out."""
    return list(_RUNNER_CPUS)


@contextlib.contextmanager
def runner_aside(child_cpus: Sequence[int]) -> Iterator[None]:
    """While a child runs on `child_cpus`, the runner (reading its pipes, drawing progress) runs
    on the other CPUs, if there are any, so it never takes the child's."""
    others = [c for c in _RUNNER_CPUS if c not in child_cpus]
    if others:
        os.sched_setaffinity(0, others)
    try:
        yield
    finally:
        if others:
            os.sched_setaffinity(0, _RUNNER_CPUS)


@dataclass
class Process:
    index: int
    cpus: list[int]
    started: str
    seconds: float
    context: dict
    entries: list[dict]  # its iteration entries
    status: str = KEPT
    disturbed: int = 0

    def record(self) -> dict:
        return {"index": self.index, "status": self.status, "cpus": self.cpus,
                "started": self.started, "seconds": round(self.seconds, 3),
                "load_avg": self.context.get("load_avg", []), "disturbed": self.disturbed,
                "repetitions": len(self.entries)}


def now_iso() -> str:
    return datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")


def parse_process(text: bytes | str, exp: Experiment, profile: str, where: str, index: int,
                  cpus: list[int], started: str, seconds: float) -> Process:
    """One process's output, checked as a complete single-process results document."""
    check_document(text, exp, profile, where)
    data = json.loads(text)
    entries = [dict(e, bvhlab_process=index) for e in data["benchmarks"]
               if e["run_type"] == "iteration"]
    return Process(index, cpus, started, seconds, data["context"], entries)


def probed(entries: Sequence[dict]) -> bool:
    return bool(entries) and all(host_rule.has_probe(e) for e in entries)


@dataclass
class ExperimentRuns:
    """The processes of one experiment measured so far, and its replacement budget."""
    exp: Experiment
    path: Path
    profile: str
    processes: list[Process] = field(default_factory=list)
    replaced: int = 0

    def kept(self) -> list[Process]:
        return [p for p in self.processes if p.status == KEPT]

    def _budget(self) -> int:
        return host_rule.replace_budget(self.exp.profiles[self.profile].processes)

    def _replace_if_over(self, process: Process) -> bool:
        """Marks the process replaced and returns True when more than the share of its
        repetitions were disturbed (`process.disturbed`) and the budget allows another run."""
        over = process.disturbed > host_rule.REPLACE_SHARE * len(process.entries)
        if over and self.replaced < self._budget():
            process.status = REPLACED
            self.replaced += 1
            return True
        return False

    def _best(self) -> float:
        """Over the kept processes, as the analysis takes it (a replaced one is left out)."""
        return host_rule.best_calibration([e for p in self.kept() if probed(p.entries)
                                           for e in p.entries])

    def add(self, process: Process) -> bool:
        """Adds a finished process; True when it is to be replaced by another run of it."""
        self.processes.append(process)
        if not probed(process.entries):
            return False
        process.disturbed = sum(host_rule.disturbed(process.entries, self._best()))
        return self._replace_if_over(process)

    def rejudge(self) -> int:
        """Once every process has run: judges the kept ones again against the best of all (a
        process that ran through a slow spell of minutes was judged against its own, slow,
        best when it ended); returns how many more are to run."""
        judged = [p for p in self.kept() if probed(p.entries)]
        if not judged:
            return 0
        best = self._best()
        for p in judged:
            p.disturbed = sum(host_rule.disturbed(p.entries, best))
        # The budget left goes to the most disturbed first.
        judged.sort(key=lambda p: -p.disturbed / len(p.entries))
        return sum(self._replace_if_over(p) for p in judged)

    def complete(self) -> bool:
        return len(self.kept()) == self.exp.profiles[self.profile].processes

    def merged(self) -> str:
        """The results file: the first kept process's context, every process's repetitions."""
        first = self.kept()[0]
        context = dict(first.context, bvhlab_schema=SCHEMA)
        doc = {"context": context,
               "bvhlab_processes": [p.record() for p in self.processes],
               "benchmarks": [e for p in self.processes for e in p.entries]}
        text = json.dumps(doc, indent=1) + "\n"
        check_merged(text, self.exp, self.profile, f"{self.exp.name}'s merged results")
        return text
