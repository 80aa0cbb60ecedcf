#!/usr/bin/python3
"""Runs experiments as their declarative files say, one at a time, and writes each one's results atomically.

    experiments/run.py experiments/NAME.json... --profile full|quick --bin build/release/bin
        --results results/MACHINE [--only-stale]

With --only-stale it runs only the experiments whose results are missing or older than their
experiment file or binary (process_times: or its module). It holds a lock on the machine's
measurements for the whole run; a second run waits for it. A results file is replaced only by
a run that completed and wrote Google Benchmark JSON with the declared repetitions; a failed or
interrupted run leaves the previous file as it was.
"""
from __future__ import annotations

import argparse
import json
import os
import queue
import shlex
import subprocess
import sys
import threading
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent))
from analysis.util.atomic import atomic_path  # noqa: E402
from measure_lock import DEFAULT_LOCK, measuring  # noqa: E402
from progress import RunProgress  # noqa: E402
from results_check import check_results  # noqa: E402
from spec import MIN_REPETITIONS, Experiment, ExperimentError, load_experiment  # noqa: E402
import process_times  # noqa: E402

TICK = 1.0  # seconds between looks at the clock while a binary is quiet


def command(exp: Experiment, profile: str, binary: Path, out: Path) -> list[str]:
    p = exp.profiles[profile]
    cmd = [
        str(binary),
        f"--benchmark_out={out}",
        "--benchmark_out_format=json",
        f"--benchmark_repetitions={p.repetitions}",
        "--benchmark_enable_random_interleaving=true",
        f"--benchmark_min_time={p.min_time}",
        f"--benchmark_filter={exp.filter}",
        f"--benchmark_context=bvhlab_profile={profile}",
    ]
    cmd += [f"--{k}={','.join(str(v) for v in vs)}" for k, vs in p.args.items()]
    return cmd


def inputs(exp: Experiment, path: Path, bin_dir: Path) -> list[Path]:
    """The files an experiment's results are made from: newer ones make the results stale."""
    files = [path, bin_dir / exp.binary]
    if exp.kind == "process":
        files.append(HERE / "process_times.py")
    return files


def is_stale(exp: Experiment, path: Path, bin_dir: Path, results: Path) -> bool:
    try:
        made = (results / exp.output).stat().st_mtime
    except FileNotFoundError:
        return True
    return any(not f.exists() or f.stat().st_mtime > made for f in inputs(exp, path, bin_dir))


def skipped_binaries(bin_dir: Path) -> dict[str, str]:
    """Binaries this build left out on purpose, and why (bin/bvhlab_build.json, written by CMake:
    bench_embree without Embree)."""
    try:
        built = json.loads((bin_dir / "bvhlab_build.json").read_text())
    except FileNotFoundError:
        return {}
    except (OSError, json.JSONDecodeError) as e:
        raise ExperimentError(f"{bin_dir / 'bvhlab_build.json'}: not readable JSON ({e})") from None
    skipped = built.get("skipped_binaries", {}) if isinstance(built, dict) else None
    if not isinstance(skipped, dict):
        raise ExperimentError(f"{bin_dir / 'bvhlab_build.json'}: 'skipped_binaries' is not an object")
    return {str(k): str(v) for k, v in skipped.items()}


def _stream_binary(cmd: list[str], progress: RunProgress) -> int:
    """Runs a binary, its stderr read line by line into the progress; returns its exit status."""
    proc = subprocess.Popen(cmd, stderr=subprocess.PIPE, text=True, errors="replace")
    lines: queue.Queue[str | None] = queue.Queue()

    def read() -> None:
        assert proc.stderr is not None
        for line in proc.stderr:
            lines.put(line)
        lines.put(None)

    threading.Thread(target=read, daemon=True).start()
    try:
        while True:
            try:
                line = lines.get(timeout=TICK)
            except queue.Empty:
                progress.tick()
                continue
            if line is None:
                return proc.wait()
            progress.line(line)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()


def run(exp: Experiment, profile: str, bin_dir: Path, results: Path, progress: RunProgress) -> Path:
    binary = bin_dir / exp.binary
    if not binary.is_file():
        raise ExperimentError(f"experiments/{exp.name}.json: binary '{exp.binary}' not found in {bin_dir} (run make build)")
    results.mkdir(parents=True, exist_ok=True)
    final = results / exp.output
    progress.start(f"{exp.name} ({profile}): {exp.description}")
    try:
        with atomic_path(final) as temporary:
            if exp.kind == "process":
                process_times.measure(exp, profile, binary, temporary, progress.line)
            else:
                status = _stream_binary(command(exp, profile, binary, temporary), progress)
                if status != 0:
                    raise ExperimentError(f"{exp.binary} failed with exit status {status}; {final} left as it was",
                                          status if status > 0 else 128 - status)
            check_results(temporary, exp, profile)
    except BaseException:
        progress.clear()
        raise
    progress.finish(f"wrote {final}")
    return final


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("experiments", type=Path, nargs="+", metavar="experiment")
    parser.add_argument("--profile", choices=sorted(MIN_REPETITIONS), default="full")
    parser.add_argument("--bin", type=Path, default=Path("build/release/bin"))
    parser.add_argument("--results", type=Path, required=True)
    parser.add_argument("--only-stale", action="store_true",
                        help="skip experiments whose results are newer than their file and binary")
    parser.add_argument("--lock", type=Path, default=DEFAULT_LOCK,
                        help=f"the lock that keeps measuring runs apart (default {DEFAULT_LOCK})")
    parser.add_argument("--check", action="store_true", help="only check the experiment files")
    args = parser.parse_args(argv)

    def say(text: str) -> None:
        print(f"run.py: {text}", file=sys.stderr, flush=True)

    try:
        exps = [(load_experiment(p), p) for p in args.experiments]
        if args.check:
            return 0
        caller = os.environ.get("BVHLAB_CALLER") or shlex.join(["experiments/run.py", *argv])
        with measuring(args.lock, caller, say):
            # Decided only now: the run this one waited for may have just measured them.
            skipped = skipped_binaries(args.bin)
            for e, _ in exps:
                if e.binary in skipped:
                    say(f"{e.name}: skipped: {skipped[e.binary]}; its results are left as they were")
            todo = [(e, p) for e, p in exps if e.binary not in skipped and
                    (not args.only_stale or is_stale(e, p, args.bin, args.results))]
            if not todo:
                say(f"every results file in {args.results} is up to date; nothing to measure")
                return 0
            names = ", ".join(e.name for e, _ in todo)
            if len(todo) < len(exps):
                say(f"measuring {len(todo)} of {len(exps)} experiments "
                    f"({len(exps) - len(todo)} up to date): {names}")
            elif len(todo) > 1:
                say(f"measuring {len(todo)} experiments: {names}")
            progress = RunProgress([e.name for e, _ in todo], sys.stderr)
            for exp, _ in todo:
                run(exp, args.profile, args.bin, args.results, progress)
    except ExperimentError as e:
        print(f"run.py: {e}", file=sys.stderr)
        return e.exit_status
    except OSError as e:
        print(f"run.py: {e}", file=sys.stderr)
        return 5
    except KeyboardInterrupt:
        print("run.py: interrupted; previous results left as they were", file=sys.stderr)
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
