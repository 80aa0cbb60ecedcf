"""What the report's fault tests share: a small results folder made of the analysis fixtures (real
quick-profile runs), one report run as its own process, and a folder's every file and folder
with its digest, to tell that a failed run left the previous report as it was."""
from __future__ import annotations

import hashlib
import json
import os
import shutil
import subprocess
from pathlib import Path
from typing import Callable

from faults.sandbox import PYTHON, Outcome

REPO = Path(__file__).resolve().parent.parent
FIXTURES = REPO / "analysis" / "fixtures"
EXPERIMENTS = FIXTURES / "experiments"
# Few experiments, so that a report that is written takes seconds; every kind of file among
# them: one with counters, the whole-process times, the tuned cutoff, a second machine.
KEPT = ("homework_table", "partition_vs_sort", "power_of_two", "process_times")
PROG = "analysis.report: "
TEMPORARY = (".report-tmp", ".tmp")
LOCK = ".quick.report.lock"


def craft_results(dst: Path) -> Path:
    """dst/results: COMMITTED, vm's tuned cutoff and KEPT results, lab's homework table."""
    src = FIXTURES / "results"
    results = dst / "results"
    (results / "vm" / "quick").mkdir(parents=True)
    (results / "lab" / "quick").mkdir(parents=True)
    shutil.copy2(src / "COMMITTED", results / "COMMITTED")
    shutil.copy2(src / "vm" / "tuned.json", results / "vm" / "tuned.json")
    for name in KEPT:
        shutil.copy2(src / "vm" / "quick" / f"{name}.json", results / "vm" / "quick")
    shutil.copy2(src / "lab" / "quick" / "homework_table.json", results / "lab" / "quick")
    return results


def results_file(results: Path, experiment: str, machine: str = "vm") -> Path:
    return results / machine / "quick" / f"{experiment}.json"


def edit_runs(path: Path, change: Callable[[dict], None], every: bool = False) -> str:
    """Applies `change` to the first repetition in `path` (or every one); returns its name."""
    data = json.loads(path.read_text())
    runs = [b for b in data["benchmarks"] if b.get("run_type") == "iteration"]
    for run in runs if every else runs[:1]:
        change(run)
    path.write_text(json.dumps(data, indent=1))  # NaN and Infinity as Google Benchmark writes
    return runs[0]["run_name"]


def command(results: Path, out: Path, experiments: Path = EXPERIMENTS,
            images: Path | None = None) -> list[str]:
    return [PYTHON, "-m", "analysis.report", "--results", str(results), "--machine", "vm",
            "--profile", "quick", "--out", str(out), "--images",
            str(images or out.parent / "no-images"), "--experiments", str(experiments)]


def environment(**extra: str) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k != "BVHLAB_CALLER"}
    env.update(extra)
    return env


def run(cmd: list[str], env: dict[str, str] | None = None, timeout: float = 600) -> Outcome:
    done = subprocess.run(cmd, cwd=REPO, env=env or environment(), capture_output=True,
                          text=True, timeout=timeout)
    return Outcome(done.returncode, done.stdout, done.stderr)


def tree(folder: Path) -> dict[str, str]:
    """Every file (by SHA-256) and folder under `folder`, by path relative to it."""
    found = {}
    for path in sorted(folder.rglob("*")):
        key = str(path.relative_to(folder))
        found[key] = "folder" if path.is_dir() else hashlib.sha256(path.read_bytes()).hexdigest()
    return found


# The same, as a script for a command that runs where the test cannot look (a private mount).
TREE_SCRIPT = """
import hashlib, json, pathlib, sys
folder = pathlib.Path(sys.argv[1])
print(json.dumps({str(p.relative_to(folder)): "folder" if p.is_dir() else
                  hashlib.sha256(p.read_bytes()).hexdigest()
                  for p in sorted(folder.rglob("*")) if p.name != ".filler"}))
"""


def temporaries(found: dict[str, str]) -> list[str]:
    return [p for p in found if any(t in Path(p).name for t in TEMPORARY)]


def without_lock(found: dict[str, str]) -> dict[str, str]:
    """The lock file stays, empty, as results/.measure.lock does; the rest must not change."""
    empty = hashlib.sha256(b"").hexdigest()
    assert found.get(LOCK, empty) == empty, "the lock still names a holder"
    return {p: d for p, d in found.items() if p != LOCK}


def assert_one_line(outcome: Outcome, status: int, *named: str) -> str:
    """The run failed with `status` and said so in one line naming each of `named`."""
    lines = outcome.message_lines
    assert outcome.status == status, (outcome.status, outcome.stderr)
    assert len(lines) == 1, outcome.stderr
    assert lines[0].startswith(PROG), lines[0]
    for text in named:
        assert text in lines[0], (text, lines[0])
    assert "Traceback" not in outcome.stderr
    return lines[0]
