"""Results files: the quick profile's, as `make test` just wrote them (complete, with their
context, names that parse into columns, and every repetition of every kept process), and the
committed ones, which the runner would accept and Google Benchmark's compare.py reads."""
from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from collections import Counter
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from host_rule import PROBE_COUNTERS, TOGETHER  # noqa: E402
from results_check import check_results  # noqa: E402
from spec import load_experiment  # noqa: E402

RESULTS = os.environ.get("BVHLAB_QUICK_RESULTS")
COMMITTED = HERE.parent / "results" / "vm"
EXPERIMENTS = [load_experiment(p) for p in sorted(HERE.glob("*.json"))]
CONTEXT_KEYS = {"bvhlab_experiment", "bvhlab_profile", "bvhlab_schema", "bvhlab_version",
                "git_commit", "compiler", "build_type", "cxx_flags", "cpu_model", "seed",
                "radius_rule", "image", "scene", "camera"}
FIELD = re.compile(r"^[a-z_]+:[A-Za-z0-9_.]+$")
COMPARE = Path("/usr/share/benchmark/compare.py")

quick_results = pytest.mark.skipif(not RESULTS, reason="set BVHLAB_QUICK_RESULTS (make test does)")
needs_compare = pytest.mark.skipif(not COMPARE.is_file(), reason="needs libbenchmark-tools")


def results_of(exp) -> dict:
    path = Path(RESULTS) / exp.output
    assert path.is_file(), f"{path} was not written"
    return json.loads(path.read_text())


@quick_results
@pytest.mark.parametrize("exp", [e for e in EXPERIMENTS if e.kind == "benchmark"], ids=lambda e: e.name)
def test_benchmark_results_follow_the_schema(exp) -> None:
    check_results(Path(RESULTS) / exp.output, exp, "quick")
    data = results_of(exp)
    context = data["context"]
    assert CONTEXT_KEYS <= context.keys() and context["bvhlab_schema"] == "2"
    assert context["bvhlab_experiment"] == exp.name and context["bvhlab_profile"] == "quick"
    assert context["build_type"] == "Release" and context["git_commit"] != "unknown"
    runs = [b for b in data["benchmarks"] if b["run_type"] == "iteration"]
    assert runs
    for b in runs:
        base, *fields = b["run_name"].split("/")
        assert base.startswith("BM_")
        fields = [f for f in fields if f not in ("manual_time", "real_time")]
        assert fields and all(FIELD.match(f) for f in fields), b["run_name"]
        if any(f.startswith("n:") for f in fields):
            assert int(dict(f.split(":") for f in fields)["n"]) >= 1
    quick = exp.profiles["quick"]
    kept = {p["index"] for p in data["bvhlab_processes"] if p["status"] == "kept"}
    assert len(kept) == quick.processes
    per_name = Counter((b["bvhlab_process"], b["run_name"]) for b in runs if b["bvhlab_process"] in kept)
    assert set(per_name.values()) == {quick.repetitions}
    assert len(per_name) == quick.processes * len({name for _, name in per_name})
    indices = Counter((b["bvhlab_process"], b["run_name"], b["repetition_index"]) for b in runs)
    assert all(v == 1 for v in indices.values())
    assert all(b["run_type"] == "iteration" for b in data["benchmarks"]), "no aggregates of a process"
    for b in runs:  # the host probe's counters, which the rule of disturbed repetitions reads
        assert all(k in b for k in (*PROBE_COUNTERS, TOGETHER)), b["name"]


SECONDS = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}


@quick_results
def test_process_times_follow_the_schema() -> None:
    exp = next(e for e in EXPERIMENTS if e.kind == "process")
    check_results(Path(RESULTS) / exp.output, exp, "quick")
    runs = [b for b in results_of(exp)["benchmarks"] if b["run_type"] == "iteration"]
    for b in runs:
        wall = b["real_time"] * SECONDS[b["time_unit"]]
        assert wall >= b.get("build_seconds", 0) + b.get("trace_seconds", 0), b["name"]


@quick_results
@needs_compare
def test_google_benchmark_compare_reads_our_json(tmp_path: Path) -> None:
    """compare.py's U-test on two cutoffs in one file, and on two runs of one experiment."""
    path = Path(RESULTS) / "insertion_cutoff.json"
    a = "BM_Build/builder:homework/cutoff:4/mode:warm/n:10000"
    b = "BM_Build/builder:homework/cutoff:8/mode:warm/n:10000"
    out = subprocess.run(["/usr/bin/python3", str(COMPARE), "-d", str(tmp_path / "f.json"),
                          "filters", str(path), a, b], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert "U Test" in out.stdout
    assert json.loads((tmp_path / "f.json").read_text())
    copy = tmp_path / "again.json"
    copy.write_text(path.read_text())
    out = subprocess.run(["/usr/bin/python3", str(COMPARE), "benchmarks", str(path), str(copy)],
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert "OVERALL_GEOMEAN" in out.stdout


def old_schema(path: Path) -> str | None:
    """Why a committed file cannot be checked as the runner writes results now, or None."""
    data = json.loads(path.read_text())
    if data.get("kind") == "process_times":
        return "in its own old schema, not Google Benchmark's"
    if "bvhlab_processes" not in data and data.get("context", {}).get("bvhlab_schema") == "1":
        return "from one process, before the runner merged several (schema 1)"
    return None


@needs_compare
@pytest.mark.parametrize("exp", EXPERIMENTS, ids=lambda e: e.name)
def test_committed_results_are_accepted_and_open_in_compare(exp) -> None:
    path = COMMITTED / exp.output
    if (why := old_schema(path)) is not None:
        pytest.skip(f"{path} is {why}, until measured again")
    check_results(path, exp, "full")
    out = subprocess.run(["/usr/bin/python3", str(COMPARE), "benchmarks", str(path), str(path)],
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert "OVERALL_GEOMEAN" in out.stdout


def test_every_committed_file_is_an_experiments_results_or_the_tuned_setting() -> None:
    outputs = {e.output for e in EXPERIMENTS} | {"tuned.json"}
    assert {p.name for p in COMMITTED.glob("*.json")} <= outputs
