#!/usr/bin/python3
"""Runs one experiment as its declarative file says, and writes its results atomically.

    experiments/run.py experiments/NAME.json --profile full|quick --bin build/release/bin
        --results results/HOST

The results file is replaced only by a run that completed and wrote well-formed JSON with the
declared repetitions; a failed or interrupted run leaves the previous file as it was.
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from spec import MIN_REPETITIONS, Experiment, ExperimentError, load_experiment  # noqa: E402
import process_times  # noqa: E402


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


def check_results(path: Path, exp: Experiment, profile: str) -> None:
    """Raises ExperimentError unless `path` is a complete results file of this experiment."""
    try:
        data = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as e:
        raise ExperimentError(f"{path}: not a complete JSON results file ({e})") from None
    if exp.kind == "process":
        want = exp.profiles[profile].repetitions * len(exp.profiles[profile].args["spheres"])
        if len(data.get("runs", [])) != want:
            raise ExperimentError(f"{path}: {len(data.get('runs', []))} runs, not {want}")
        return
    context = data.get("context", {})
    if context.get("bvhlab_experiment") != exp.name:
        raise ExperimentError(f"{path}: context names experiment {context.get('bvhlab_experiment')!r}")
    runs = [b for b in data.get("benchmarks", []) if b.get("run_type") == "iteration"]
    if not runs:
        raise ExperimentError(f"{path}: no benchmark ran (is the filter '{exp.filter}' right?)")
    want = exp.profiles[profile].repetitions
    short = [b["run_name"] for b in runs if b.get("repetitions") != want]
    if short:
        raise ExperimentError(f"{path}: {short[0]} has not {want} repetitions")


def run(exp: Experiment, profile: str, bin_dir: Path, results: Path) -> Path:
    binary = bin_dir / exp.binary
    if not binary.is_file():
        raise ExperimentError(f"experiments/{exp.name}.json: binary '{exp.binary}' not found in {bin_dir} (run make build)")
    results.mkdir(parents=True, exist_ok=True)
    final = results / exp.output
    temporary = results / f".{exp.output}.tmp{os.getpid()}"
    print(f"== {exp.name} ({profile}): {exp.description}", flush=True)
    try:
        if exp.kind == "process":
            process_times.measure(exp, profile, binary, temporary)
        else:
            status = subprocess.call(command(exp, profile, binary, temporary))
            if status != 0:
                raise ExperimentError(f"{exp.binary} failed with exit status {status}; {final} left as it was")
        check_results(temporary, exp, profile)
        os.replace(temporary, final)
    finally:
        temporary.unlink(missing_ok=True)
    print(f"== {exp.name}: wrote {final}", flush=True)
    return final


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("experiment", type=Path)
    parser.add_argument("--profile", choices=sorted(MIN_REPETITIONS), default="full")
    parser.add_argument("--bin", type=Path, default=Path("build/release/bin"))
    parser.add_argument("--results", type=Path, required=True)
    parser.add_argument("--check", action="store_true", help="only check the experiment file")
    args = parser.parse_args(argv)
    try:
        exp = load_experiment(args.experiment)
        if not args.check:
            run(exp, args.profile, args.bin, args.results)
    except ExperimentError as e:
        print(f"run.py: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("run.py: interrupted; previous results left as they were", file=sys.stderr)
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
