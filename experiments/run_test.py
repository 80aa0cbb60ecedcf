"""The runner with a stand-in binary: one measuring run at a time, only stale experiments,
progress counted from the binary's lines, and only complete results put in place."""
from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap
import time
from pathlib import Path


HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from results_check import check_results  # noqa: E402
from spec import load_experiment  # noqa: E402

# Writes Google Benchmark JSON with two benchmarks and --benchmark_repetitions of each, and
# prints the progress lines cpp/bench/progress_reporter.cpp prints. With $FAKE_PROBE naming a
# file, each repetition carries the host probe's counters, and the first run (the file not yet
# there) saw another process on its CPU all along.
FAKE_BINARY = textwrap.dedent("""\
    #!/usr/bin/python3
    import json, os, sys
    flags = dict(a[2:].split("=", 1) for a in sys.argv[1:])
    reps = int(flags["benchmark_repetitions"])
    probe, host = os.environ.get("FAKE_PROBE"), {}
    if probe:
        first = not os.path.exists(probe)
        open(probe, "a").write("ran\\n")
        # FAKE_SLOW: the first process runs through a slow spell (its calibration twice the
        # others'), not another process on its CPU.
        slow = os.environ.get("FAKE_SLOW") == "1"
        host = {"host_started_s": 0.1, "host_wall_s": 0.02, "host_calibration_compute_ns": 100.0,
                "host_calibration_cache_ns": 50.0, "host_calibration_memory_ns": 90.0,
                "host_calibration_branch_ns": 60.0 if first and slow else 30.0,
                "host_calibration_together_ratio": 1.0,
                "host_steal_s": 0.0, "host_idle_s": 0.0,
                "host_involuntary_switches": 500 if first and not slow else 0}
    names = ["BM_Build/n:10", "BM_Build/n:100"]
    print(f"timing {len(names)} benchmarks x {reps} repetitions, in random order", file=sys.stderr)
    entries = []
    for i, name in enumerate(names):
        for r in range(reps):
            entries.append({"name": name, "run_name": name, "run_type": "iteration",
                            "repetitions": reps, "repetition_index": r, "iterations": 1,
                            "real_time": 1.0, "cpu_time": 1.0, "time_unit": "ms", **host})
            done = i * reps + r + 1
            print(f"  [{done}/{len(names) * reps} repetitions, {i + (r + 1 == reps)}/{len(names)}"
                  " benchmarks done]", file=sys.stderr, flush=True)
        for aggregate, value in (("mean", 1.0), ("median", 1.0), ("stddev", 0.0), ("cv", 0.0)):
            entries.append({"name": f"{name}_{aggregate}", "run_name": name, "run_type": "aggregate",
                            "aggregate_name": aggregate, "repetitions": reps, "iterations": reps,
                            "real_time": value, "cpu_time": value, "time_unit": "ms"})
    own = {k: v.split(",") for k, v in flags.items() if not k.startswith("benchmark")}
    doc = {"context": {"bvhlab_experiment": "EXPERIMENT", "bvhlab_args": json.dumps(own)},
           "benchmarks": entries}
    open(flags["benchmark_out"], "w").write(json.dumps(doc))
    """)


def experiment(tmp_path: Path, name: str) -> Path:
    binary = tmp_path / "bin" / f"bench_{name}"
    binary.parent.mkdir(exist_ok=True)
    binary.write_text(FAKE_BINARY.replace("EXPERIMENT", name))
    binary.chmod(0o755)
    path = tmp_path / f"{name}.json"
    profile = {"processes": 2, "repetitions": 3, "min_time": 0.01, "args": {"spheres": [10, 100]}}
    path.write_text(json.dumps({"name": name, "binary": binary.name, "description": f"{name} test",
                                "output": f"{name}.json",
                                "profiles": {"full": profile | {"processes": 4}, "quick": profile}}))
    return path


def run_args(tmp_path: Path, *args: str | Path) -> list[str]:
    return ["/usr/bin/python3", str(HERE / "run.py"), *map(str, args), "--profile", "quick",
            "--bin", str(tmp_path / "bin"), "--results", str(tmp_path / "results"),
            "--lock", str(tmp_path / "measure.lock")]


def run_py(tmp_path: Path, *args: str | Path,
           env: dict[str, str] | None = None) -> subprocess.CompletedProcess:
    return subprocess.run(run_args(tmp_path, *args), capture_output=True, text=True, timeout=60,
                          env=None if env is None else {**os.environ, **env})


def starts(stderr: str) -> list[str]:
    """The processes in the order the run started them: "alpha #1", ..."""
    return [line.split(", ", 1)[1].split(" (")[0] for line in stderr.splitlines()
            if line.startswith("== experiment ") and " (quick, CPU " in line]


def test_a_run_interleaves_the_processes_and_counts_them_to_the_end(tmp_path: Path) -> None:
    a, b = experiment(tmp_path, "alpha"), experiment(tmp_path, "beta")
    result = run_py(tmp_path, a, b)
    assert result.returncode == 0, result.stderr
    assert starts(result.stderr) == ["alpha #1", "beta #1", "alpha #2", "beta #2"]
    assert "== experiment 1 of 4, alpha #1 (quick, CPU " in result.stderr
    assert "== experiment 4 of 4, beta #2: 6/6 repetitions, 2/2 benchmarks" in result.stderr
    assert "[6/6 repetitions" not in result.stderr, "the binary's own lines are not passed on"
    assert result.stdout == ""
    lines = result.stderr.splitlines()
    results = tmp_path / "results"
    wrote = lines.index(f"run.py: wrote {results / 'alpha.json'} (2 processes, 0 run again)")
    fourth = next(k for k, line in enumerate(lines)
                  if line.startswith("== experiment 4 of 4, beta #2 ("))
    assert wrote < fourth, "an experiment's file is written when its last process ends"
    assert f"run.py: wrote {tmp_path / 'results' / 'beta.json'} (2 processes, 0 run again)" in lines
    assert sorted(p.name for p in (tmp_path / "results").iterdir()) == ["alpha.json", "beta.json"]
    for name, path in (("alpha", a), ("beta", b)):
        check_results(tmp_path / "results" / f"{name}.json", load_experiment(path), "quick")


def test_a_process_the_host_disturbed_runs_again_and_stays_in_the_file(tmp_path: Path) -> None:
    a = experiment(tmp_path, "alpha")
    result = run_py(tmp_path, a, env={"FAKE_PROBE": str(tmp_path / "probe.log")})
    assert result.returncode == 0, result.stderr
    assert starts(result.stderr) == ["alpha #1", "alpha #2", "alpha #3"]
    assert ("6 of 6 repetitions disturbed; the host disturbed it too much: it will run again"
            in result.stderr)
    assert "== experiment 3 of 3, alpha #3: " in result.stderr
    assert f"wrote {tmp_path / 'results' / 'alpha.json'} (2 processes, 1 run again)" in result.stderr
    written = tmp_path / "results" / "alpha.json"
    check_results(written, load_experiment(a), "quick")
    listed = json.loads(written.read_text())["bvhlab_processes"]
    assert [(p["index"], p["status"], p["disturbed"]) for p in listed] == \
        [(0, "replaced", 6), (1, "kept", 0), (2, "kept", 0)]


def test_a_process_slow_throughout_runs_again_once_the_others_show_the_host_faster(
        tmp_path: Path) -> None:
    a = experiment(tmp_path, "alpha")
    result = run_py(tmp_path, a, env={"FAKE_PROBE": str(tmp_path / "probe.log"), "FAKE_SLOW": "1"})
    assert result.returncode == 0, result.stderr
    assert "== experiment 1 of 2, alpha #1: 6/6 repetitions, 2/2 benchmarks, 0:00; 0 of 6" \
        in result.stderr  # against its own best, nothing was disturbed
    assert "alpha: 1 of its processes disturbed against the best of all: run again" in result.stderr
    assert starts(result.stderr) == ["alpha #1", "alpha #2", "alpha #3"]
    written = tmp_path / "results" / "alpha.json"
    check_results(written, load_experiment(a), "quick")
    listed = json.loads(written.read_text())["bvhlab_processes"]
    assert [(p["index"], p["status"], p["disturbed"]) for p in listed] == \
        [(0, "replaced", 6), (1, "kept", 0), (2, "kept", 0)]


def test_only_stale_experiments_are_measured_again(tmp_path: Path) -> None:
    a, b = experiment(tmp_path, "alpha"), experiment(tmp_path, "beta")
    assert run_py(tmp_path, "--only-stale", a, b).returncode == 0
    again = run_py(tmp_path, "--only-stale", a, b)
    assert again.returncode == 0 and "nothing to measure" in again.stderr
    assert "== experiment" not in again.stderr
    later = time.time() + 5
    os.utime(tmp_path / "bin" / "bench_beta", (later, later))
    third = run_py(tmp_path, "--only-stale", a, b)
    assert "measuring 1 of 2 experiments (1 up to date): beta" in third.stderr
    assert starts(third.stderr) == ["beta #1", "beta #2"]


def test_a_results_file_without_every_repetition_is_refused(tmp_path: Path) -> None:
    path = experiment(tmp_path, "alpha")
    binary = tmp_path / "bin" / "bench_alpha"
    binary.write_text(binary.read_text().replace("for r in range(reps)", "for r in range(reps - 1)"))
    (tmp_path / "results").mkdir()
    (tmp_path / "results" / "alpha.json").write_text('{"previous": true}')
    result = run_py(tmp_path, path)
    assert result.returncode == 2
    assert "BM_Build/n:10 has 2 repetitions, not 3" in result.stderr
    assert json.loads((tmp_path / "results" / "alpha.json").read_text()) == {"previous": True}
    assert [p.name for p in (tmp_path / "results").iterdir()] == ["alpha.json"]


HOLDER = textwrap.dedent("""\
    import sys
    sys.path.insert(0, sys.argv[2])
    from measure_lock import measuring
    with measuring(__import__("pathlib").Path(sys.argv[1]), "make report (the holder)", print):
        print("held", flush=True)
        sys.stdin.read()
    """)


def test_a_second_measuring_run_waits_saying_who_holds_the_lock(tmp_path: Path) -> None:
    path = experiment(tmp_path, "alpha")
    holder = subprocess.Popen(["/usr/bin/python3", "-c", HOLDER, str(tmp_path / "measure.lock"), str(HERE)],
                              stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline() == "held\n"
        second = subprocess.Popen(run_args(tmp_path, path), stderr=subprocess.PIPE, text=True)
        # However slowly the second run starts on a loaded machine, it must say it waits, and
        # measure nothing while the holder holds the lock.
        said = [second.stderr.readline()]
        while said[-1] and "waiting" not in said[-1]:
            said.append(second.stderr.readline())
        assert second.poll() is None, "".join(said)
        assert not (tmp_path / "results" / "alpha.json").exists()
    finally:
        holder.communicate("", timeout=10)
    _, rest = second.communicate(timeout=30)
    stderr = "".join(said) + rest
    assert second.returncode == 0, stderr
    waiting = [line for line in stderr.splitlines() if "waiting" in line]
    assert len(waiting) == 1
    assert f"pid {holder.pid}, since " in waiting[0] and "make report (the holder)" in waiting[0]
    assert (tmp_path / "results" / "alpha.json").exists()
    assert (tmp_path / "measure.lock").read_text() == "", "the lock names no holder once free"


def test_a_binary_the_build_left_out_is_skipped_saying_why(tmp_path: Path) -> None:
    a, b = experiment(tmp_path, "alpha"), experiment(tmp_path, "beta")
    (tmp_path / "bin" / "bvhlab_build.json").write_text(json.dumps(
        {"with_embree": False, "skipped_binaries": {"bench_beta": "Embree was not built"}}))
    proc = run_py(tmp_path, a, b)
    assert proc.returncode == 0, proc.stderr
    assert "beta: skipped: Embree was not built" in proc.stderr
    assert (tmp_path / "results" / "alpha.json").exists()
    assert not (tmp_path / "results" / "beta.json").exists()


def test_a_failed_verification_keeps_its_exit_status(tmp_path: Path) -> None:
    a = experiment(tmp_path, "alpha")
    (tmp_path / "bin" / "bench_alpha").write_text("#!/bin/sh\necho 'variant disagrees' >&2\nexit 3\n")
    proc = run_py(tmp_path, a)
    assert proc.returncode == 3, proc.stderr
    assert "failed with exit status 3" in proc.stderr


def test_a_command_run_under_the_lock_keeps_its_status(tmp_path: Path) -> None:
    lock = ["/usr/bin/python3", str(HERE / "measure_lock.py")]
    assert subprocess.run([*lock, "sh", "-c", "exit 7"], capture_output=True).returncode == 7
    usage = subprocess.run(lock, capture_output=True, text=True)
    assert usage.returncode == 2 and "usage" in usage.stderr
