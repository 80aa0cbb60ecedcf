"""A throw-away setting for experiments/run.py: a bin folder with a stand-in binary, an
experiment file, a results folder holding a previous good file, and a lock of its own; and the
checks every fault test makes of the runner's outcome."""
from __future__ import annotations

import ast
import hashlib
import json
import os
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

from faults import fake_bench, sandbox

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "experiments"))
from results_check import check_results  # noqa: E402
from spec import load_experiment  # noqa: E402

RUN_PY = REPO / "experiments" / "run.py"
PREVIOUS = b'{"previous": "results", "kept": "byte for byte"}\n'
NAME = "alpha"
REPETITIONS = 3  # the quick profile's, in each process
PROCESSES = 2  # the quick profile's: the stand-in runs this many times
# The runner's lines that are news, not errors.
NOTES = ("run.py: waiting: ", "run.py: the other measuring run ended", "run.py: removed ",
         "run.py: measuring ")


def quick_profile(args: dict) -> dict:
    return {"processes": PROCESSES, "repetitions": REPETITIONS, "min_time": 0.01, "args": args}


@dataclass(frozen=True)
class Lab:
    root: Path

    @property
    def bin(self) -> Path:
        return self.root / "bin"

    @property
    def results(self) -> Path:
        return self.root / "results"

    @property
    def experiment(self) -> Path:
        return self.root / "experiments" / f"{NAME}.json"

    @property
    def seen(self) -> Path:
        """What the stand-in binary logged: one dict (argv, pid, ppid) a line."""
        return self.root / "seen.log"

    def command(self, *extra: str | Path, results: Path | None = None) -> list[str]:
        return [sandbox.PYTHON, str(RUN_PY), str(self.experiment), "--profile", "quick",
                "--bin", str(self.bin), "--results", str(results or self.results),
                "--lock", str(self.root / "measure.lock"), *map(str, extra)]

    def env(self) -> dict[str, str]:
        return {**os.environ, "FAKE_SEEN": str(self.seen), "BVHLAB_CALLER": "fault test"}

    def fake(self, payload: bytes | None, status: int = 0, mode: str = "write",
             later: tuple[bytes | None, str] | None = None) -> Path:
        return fake_bench.install(self.bin, f"bench_{NAME}", payload, status, mode, later)

    def good(self) -> bytes:
        return fake_bench.text(fake_bench.document(NAME, REPETITIONS))

    def write_experiment(self, **changes: object) -> Path:
        profile = quick_profile(fake_bench.ARGS)
        obj: dict = {"name": NAME, "binary": f"bench_{NAME}", "description": "a fault test",
                     "output": f"{NAME}.json",
                     "profiles": {"full": profile | {"processes": 4}, "quick": profile}}
        for key, value in changes.items():
            if value is None:
                obj.pop(key, None)
            else:
                obj[key] = value
        self.experiment.parent.mkdir(exist_ok=True)
        self.experiment.write_text(json.dumps(obj))
        return self.experiment

    def written(self) -> dict:
        """The results file the runner wrote, checked: the runner's own check accepts it, and it
        merges PROCESSES runs of the stand-in's good output, every repetition of each, kept."""
        path = self.results / f"{NAME}.json"
        check_results(path, load_experiment(self.experiment), "quick")
        data = json.loads(path.read_bytes())
        good = json.loads(self.good())
        runs = [e for e in good["benchmarks"] if e["run_type"] == "iteration"]
        assert data["benchmarks"] == [e | {"bvhlab_process": k}
                                      for k in range(PROCESSES) for e in runs]
        assert [(p["index"], p["status"]) for p in data["bvhlab_processes"]] == \
            [(k, "kept") for k in range(PROCESSES)]
        assert data["context"] == good["context"] | {"bvhlab_schema": "2"}
        return data

    def logged(self) -> list[dict]:
        if not self.seen.exists():
            return []
        return [ast.literal_eval(line) for line in self.seen.read_text().splitlines()]


def make_lab(root: Path) -> Lab:
    lab = Lab(root)
    lab.results.mkdir()
    (lab.results / f"{NAME}.json").write_bytes(PREVIOUS)
    lab.write_experiment()
    lab.fake(lab.good())
    return lab


def run(lab: Lab, *extra: str | Path, timeout: float = 120) -> sandbox.Outcome:
    done = subprocess.run(lab.command(*extra), capture_output=True, text=True, env=lab.env(),
                          timeout=timeout)
    return sandbox.Outcome(done.returncode, done.stdout, done.stderr)


def refused(outcome: sandbox.Outcome, status: int, *words: str) -> str:
    """The runner's one error line, checked: its exit status, its words, no traceback."""
    assert outcome.status == status, outcome.stderr
    assert "Traceback" not in outcome.stderr, outcome.stderr
    errors = [line for line in outcome.message_lines
              if line.startswith("run.py: ") and not line.startswith(NOTES)]
    assert len(errors) == 1, outcome.stderr
    assert all(w in errors[0] for w in words), errors[0]
    assert outcome.message_lines[-1] == errors[0], "the error is the last word"
    return errors[0]


def previous_kept(lab: Lab, files: dict[str, str] | None = None) -> None:
    """The previous results file is there byte for byte, and nothing else (no temporary)."""
    digest = hashlib.sha256(PREVIOUS).hexdigest()
    assert (files if files is not None else sandbox.listing(lab.results)) == {f"{NAME}.json": digest}
    if files is None:
        assert sorted(os.listdir(lab.results)) == [f"{NAME}.json"]


def dead(pid: int) -> bool:
    """Ended and reaped, or a zombie about to be."""
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(") ", 1)[1][0]
    except (FileNotFoundError, ProcessLookupError):
        return True
    return state in "ZX"


def gone(pid: int, seconds: float = 30) -> bool:
    """Dead, or dead within `seconds`: a SIGKILL is sent before it lands."""
    deadline = time.monotonic() + seconds
    while not dead(pid):
        if time.monotonic() > deadline:
            return False
        time.sleep(0.02)
    return True
