#!/usr/bin/python3
"""Runs experiments as their declarative files say, each as several processes interleaved across experiments, and writes each one's results atomically.

    experiments/run.py experiments/NAME.json... --profile full|quick --bin build/release/bin
        --results results/MACHINE [--only-stale]

Each experiment runs as its profile's number of separate processes, pinned to its CPUs, in
round robin across the experiments (experiments/processes.py); a process the host disturbed too
much runs again later, within a budget (experiments/host_rule.py). An experiment's results file
is written when its last process ends. With --only-stale it runs only the experiments whose results are missing or older than their
experiment file or binary (process_times: or its module). It holds a lock on the machine's
measurements for the whole run; a second run waits for it. A results file is replaced, atomically,
only by a run that completed and wrote Google Benchmark JSON with the declared repetitions and
sound numbers; a failed or interrupted run leaves the previous file byte for byte and no
temporary file. SIGINT and SIGTERM are passed on to the binary, which the runner waits for.
Every error is one line, "run.py: ...", and the exit status says which kind: 2 bad input,
5 I/O, 128+N a signal, or the binary's own (3: a failed verification).
"""
from __future__ import annotations

import argparse
import json
import os
import shlex
import signal
import sys
import time
from pathlib import Path
from typing import NoReturn

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent))
from analysis.util.atomic import write_atomic  # noqa: E402
import children  # noqa: E402
from measure_lock import DEFAULT_LOCK, measuring  # noqa: E402
from progress import RunProgress  # noqa: E402
from processes import (ExperimentRuns, Job, available_cpus, cpus_for, interleaved, next_index,  # noqa: E402
                       now_iso, parse_process, probed, runner_aside)
from spec import MIN_REPETITIONS, Experiment, ExperimentError, load_experiment  # noqa: E402
import process_times  # noqa: E402
import temps  # noqa: E402


def command(exp: Experiment, profile: str, binary: Path, out: str) -> list[str]:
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
    bench_embree and bench_secondary without Embree)."""
    if not bin_dir.is_dir():
        raise ExperimentError(f"{bin_dir}: no such folder of binaries (run make build)")
    try:
        built = json.loads((bin_dir / "bvhlab_build.json").read_text())
    except FileNotFoundError:
        return {}
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise ExperimentError(f"{bin_dir / 'bvhlab_build.json'}: not readable JSON ({e})") from None
    skipped = built.get("skipped_binaries", {}) if isinstance(built, dict) else None
    if not isinstance(skipped, dict):
        raise ExperimentError(f"{bin_dir / 'bvhlab_build.json'}: 'skipped_binaries' is not an object")
    return {str(k): str(v) for k, v in skipped.items()}


def binary_of(exp: Experiment, path: Path, bin_dir: Path) -> Path:
    """The experiment's binary: an executable file of the bin folder, not a link out of it."""
    binary = bin_dir / exp.binary
    if not binary.is_file():
        what = "is not a file" if binary.exists() else "not found"
        raise ExperimentError(f"{path}: binary '{exp.binary}' {what} in {bin_dir} (run make build)")
    if not binary.resolve().is_relative_to(bin_dir.resolve()):
        raise ExperimentError(f"{binary}: a link out of {bin_dir}, which the runner does not follow")
    if not os.access(binary, os.X_OK):
        raise ExperimentError(f"{binary}: not executable (run make build)")
    return binary


def check_results_folder(results: Path) -> None:
    if results.is_symlink() and not results.exists():
        raise ExperimentError(f"{results}: a symbolic link to nothing, not a results folder")
    if results.exists() and not results.is_dir():
        raise ExperimentError(f"{results}: not a folder, so it cannot hold results")


def make_results_folder(results: Path) -> None:
    try:
        results.mkdir(parents=True, exist_ok=True)
    except (FileExistsError, NotADirectoryError):
        raise ExperimentError(f"{results}: cannot be made a folder (a part of its path is a file)") from None


def measure(exp: Experiment, profile: str, binary: Path, cpus: list[int],
            progress: RunProgress) -> bytes | str:
    """One process's results as text: through a pipe, so it writes no file of its own."""
    if exp.kind == "process":
        return process_times.measure(exp, profile, binary, progress.line, cpus)
    done = children.run(command(exp, profile, binary, children.OUTPUT), on_line=progress.line,
                        on_tick=progress.tick, cpus=cpus)
    if done.status != 0:
        raise ExperimentError(f"{exp.binary} failed with exit status {done.status}", done.status)
    return done.output


def run_job(job: Job, runs: ExperimentRuns, args: argparse.Namespace, progress: RunProgress) -> bool:
    """Runs one process of an experiment and adds it to the experiment's runs; True when the host
    disturbed it so much that it is to run again."""
    exp = job.exp
    binary = binary_of(exp, job.path, args.bin)
    cpus = cpus_for(exp, args.profile, available_cpus())
    progress.start(f"{job.label} ({args.profile}, CPU {','.join(map(str, cpus))}): {exp.description}")
    final = args.results / exp.output
    started, clock = now_iso(), time.monotonic()
    try:
        try:
            with runner_aside(cpus):
                text = measure(exp, args.profile, binary, cpus, progress)
            process = parse_process(text, exp, args.profile, f"{binary}'s results",
                                    len(runs.processes), cpus, started, time.monotonic() - clock)
        except ExperimentError as e:
            raise ExperimentError(f"{e}; {final} left as it was", e.exit_status) from None
    except BaseException:
        progress.clear()
        raise
    again = runs.add(process)
    judged = (f"{process.disturbed} of {len(process.entries)} repetitions disturbed"
              if probed(process.entries) else "no host probe in its repetitions")
    progress.finish(judged + ("; the host disturbed it too much: it will run again" if again else ""))
    return again


def write_results(runs: ExperimentRuns, results: Path, progress: RunProgress) -> Path:
    final = results / runs.exp.output
    try:
        text = runs.merged()
    except ExperimentError as e:
        raise ExperimentError(f"{e}; {final} left as it was", e.exit_status) from None
    try:
        write_atomic(final, text)
    except OSError as e:  # it names the file
        raise ExperimentError(f"{e}; the previous file is left as it was", 5) from None
    progress.say(f"run.py: wrote {final} ({len(runs.kept())} processes, {runs.replaced} run again)")
    return final


def say(text: str) -> None:
    try:
        print(f"run.py: {text}", file=sys.stderr, flush=True)
    except OSError:
        pass  # nowhere left to say it


def os_error(e: OSError) -> str:
    return f"{e.filename}: {e.strerror}" if e.filename and e.strerror else str(e)


class Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:
        self.exit(2, f"run.py: {message} (see run.py --help)\n")


def parse(argv: list[str]) -> argparse.Namespace:
    parser = Parser(description=__doc__.splitlines()[0])
    parser.add_argument("experiments", type=Path, nargs="+", metavar="experiment")
    parser.add_argument("--profile", choices=sorted(MIN_REPETITIONS), default="full")
    parser.add_argument("--bin", type=Path, default=Path("build/release/bin"))
    parser.add_argument("--results", type=Path, required=True)
    parser.add_argument("--only-stale", action="store_true",
                        help="skip experiments whose results are newer than their file and binary")
    parser.add_argument("--lock", type=Path, default=DEFAULT_LOCK,
                        help=f"the lock that keeps measuring runs apart (default {DEFAULT_LOCK})")
    parser.add_argument("--check", action="store_true", help="only check the experiment files")
    return parser.parse_args(argv)


def measure_all(args: argparse.Namespace, exps: list[tuple[Experiment, Path]], caller: str) -> None:
    with measuring(args.lock, caller, say):
        # Decided only now: the run this one waited for may have just measured them.
        temps.remove_stale(args.results, {e.output for e, _ in exps}, say)
        skipped = skipped_binaries(args.bin)
        for e, _ in exps:
            if e.binary in skipped:
                say(f"{e.name}: skipped: {skipped[e.binary]}; its results are left as they were")
        todo = [(e, p) for e, p in exps if e.binary not in skipped and
                (not args.only_stale or is_stale(e, p, args.bin, args.results))]
        if not todo:
            say(f"every results file in {args.results} is up to date; nothing to measure")
            return
        names = ", ".join(e.name for e, _ in todo)
        if len(todo) < len(exps):
            say(f"measuring {len(todo)} of {len(exps)} experiments "
                f"({len(exps) - len(todo)} up to date): {names}")
        elif len(todo) > 1:
            say(f"measuring {len(todo)} experiments: {names}")
        make_results_folder(args.results)
        jobs = interleaved(todo, args.profile)
        runs = {e.name: ExperimentRuns(e, p, args.profile) for e, p in todo}
        progress = RunProgress([j.label for j in jobs], sys.stderr)
        at = 0
        while at < len(jobs):
            job = jobs[at]
            at += 1
            experiment = runs[job.exp.name]
            more = 1 if run_job(job, experiment, args, progress) else 0
            if not more and experiment.complete():
                more = experiment.rejudge()
                if more:
                    progress.say(f"{job.exp.name}: {more} of its processes disturbed against the "
                                 "best of all: run again")
                else:
                    write_results(experiment, args.results, progress)
            for _ in range(more):
                again = Job(job.exp, job.path, next_index(jobs, job.exp))
                jobs.append(again)
                progress.names.append(again.label)


def main(argv: list[str]) -> int:
    args = parse(argv)
    children.install()
    try:
        exps = [(load_experiment(p), p) for p in args.experiments]
        if args.check:
            return 0
        check_results_folder(args.results)
        caller = os.environ.get("BVHLAB_CALLER") or shlex.join(["experiments/run.py", *argv])
        measure_all(args, exps, caller)
    except children.Interrupted as e:
        say(f"interrupted by {e}; every results file left as it was")
        return 128 + e.signum
    except ExperimentError as e:
        say(str(e))
        return e.exit_status
    except OSError as e:
        say(os_error(e))
        return 5
    except Exception as e:  # a fault of the runner's own: still one line
        where = e.__traceback__
        while where is not None and where.tb_next is not None:
            where = where.tb_next
        at = f" at {Path(where.tb_frame.f_code.co_filename).name}:{where.tb_lineno}" if where else ""
        say(f"internal error{at}: {type(e).__name__}: {e}")
        return 1
    finally:
        # Past this point a signal could only cut the cleanup short: hold it off.
        signal.pthread_sigmask(signal.SIG_BLOCK, children.CAUGHT)
        temps.remove_own(args.results)
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except children.Interrupted as e:  # caught past main's own handlers
        say(f"interrupted by {e}; every results file left as it was")
        sys.exit(128 + e.signum)
