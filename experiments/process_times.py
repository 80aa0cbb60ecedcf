"""Whole-process times of bvhlab-render under /usr/bin/time, as the homework measured its table
("times as reported by the standard UNIX time command"), beside the in-process ones; and, where
an experiment lists builders and thread counts, each structure's whole-process peak memory.

The results are Google Benchmark JSON, so Google Benchmark's tools read them
(`/usr/share/benchmark/compare.py benchmarks A.json B.json`): a context with the keys a benchmark
binary writes, and one `BM_Process/n:N` benchmark per N (`BM_Process/builder:B/threads:T/n:N`
per configuration where the experiment lists them) with every repetition: real_time the wall
time, cpu_time user + system, and counters for the peak memory, user and system time and the
tool's own numeric fields (build and trace seconds, checksum, ...).
"""
from __future__ import annotations

import datetime
import itertools
import json
import os
import random
import socket
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import children
from spec import Experiment, ExperimentError

TIME_FORMAT = "%e %U %S %M"  # wall, user and system seconds, peak resident kB
FAMILY = "BM_Process"
SCHEMA = "1"
# The tool's output fields that are settings of the run, not measurements: into the context.
SETTINGS = ("scene", "seed", "width", "height", "builder", "cutoff", "cutoff_from", "traversal",
            "slab", "threads")
HOMEWORK_CUTOFF = 8  # the homework's insertion-sort breakpoint, never this machine's tuned one
# The experiment's lists that make configurations, the tool's option each sets, and the field of
# the benchmark name it becomes, in this order. Without them a run is the homework's program (its
# builder and breakpoint); with them the tool's own defaults hold for all else.
RUN_OPTIONS = (("builders", "--builder", "builder"), ("threads", "--threads", "threads"))
Config = tuple[tuple[str, str], ...]  # (field, value) a listed option


def configs(args: dict) -> list[Config]:
    """Every configuration the args list, in their order (one, empty, where they list none)."""
    lists = [[(field, str(v)) for v in args[key]] for key, _, field in RUN_OPTIONS if key in args]
    return [tuple(c) for c in itertools.product(*lists)]


def benchmark_name(config: Config, n: int) -> str:
    return FAMILY + "".join(f"/{field}:{value}" for field, value in config) + f"/n:{n}"


def benchmark_names(args: dict) -> list[str]:
    """The benchmarks a profile's args make, in order: configuration, then N."""
    return [benchmark_name(c, int(n)) for c in configs(args) for n in args.get("spheres", [])]


def _options(config: Config) -> list[str]:
    if not config:
        return ["--cutoff", str(HOMEWORK_CUTOFF)]
    option = {field: flag for _, flag, field in RUN_OPTIONS}
    return [word for field, value in config for word in (option[field], value)]


def _git(repo: Path, *args: str) -> str:
    try:
        out = children.run(["git", "-C", str(repo), *args], capture_stdout=True)
    except ExperimentError:
        return ""  # no git: the commit is unknown
    return out.stdout.strip() if out.status == 0 else ""


def _json_object(text: str, what: str) -> dict:
    try:
        found = json.loads(text)
    except (json.JSONDecodeError, RecursionError):
        found = None
    if not isinstance(found, dict):
        raise ExperimentError(f"{what} printed no JSON object on stdout")
    return found


def _failure(what: str, done: children.Finished) -> ExperimentError:
    last = done.stderr_tail.strip().splitlines()[-1:] or ["no message"]
    return ExperimentError(f"{what} failed with exit status {done.status}: {last[0]}",
                           done.status if done.status > 0 else 1)


def _commit(repo: Path) -> str:
    sha = _git(repo, "rev-parse", "HEAD") or "unknown"
    dirty = _git(repo, "status", "--porcelain", "--untracked-files=no", "--", ".", ":!results", ":!reports")
    return sha + ("-dirty" if dirty else "")


def _cpuinfo(key: str) -> str:
    for line in Path("/proc/cpuinfo").read_text().splitlines():
        if line.startswith(key):
            return line.split(":", 1)[1].strip()
    return ""


def _caches() -> list[dict]:
    """As Google Benchmark reads them from sysfs (empty where the machine has none)."""
    out = []
    for index in sorted(Path("/sys/devices/system/cpu/cpu0/cache").glob("index*")):
        def read(name: str) -> str:
            return (index / name).read_text().strip()
        size = read("size")
        scale = {"K": 1024, "M": 1024 ** 2}.get(size[-1:], 1)
        sharing = sum(len(range(int(a), int(b or a) + 1)) for a, _, b in
                      (part.partition("-") for part in read("shared_cpu_list").split(",")))
        out.append({"type": read("type"), "level": int(read("level")),
                    "size": int(size.rstrip("KM")) * scale, "num_sharing": sharing})
    return out


def registries(listed: dict) -> dict[str, str]:
    """The registry keys a benchmark binary writes, as `bvhlab-render --list` states them."""
    found = listed.get("registries")
    if not isinstance(found, dict) or not all(isinstance(v, str) for v in found.values()):
        raise ExperimentError("bvhlab-render --list states no registries")
    return dict(found)


def _tool_json(binary: Path, *args: str) -> dict:
    done = children.run([str(binary), *args], capture_stdout=True)
    what = f"{binary} {' '.join(args)}"
    if done.status != 0:
        raise _failure(what, done)
    return _json_object(done.stdout, what)


def _memory_total_kb() -> int:
    for line in Path("/proc/meminfo").read_text().splitlines():
        if line.startswith("MemTotal:"):
            return int(line.split()[1])
    return 0


def context(exp: Experiment, profile: str, binary: Path, repo: Path, listed: dict,
            tools: list[dict]) -> dict:
    """The keys a Google Benchmark binary writes, bvhlab's, the machine's memory, the most
    spheres the tool takes, and the tool's settings that every run shared (a benchmark's label
    names those that differ)."""
    listed_options = [f"{flag} {field.upper()}" for key, flag, field in RUN_OPTIONS
                      if key in exp.profiles[profile].args]
    options = " ".join(["--spheres N", *(listed_options or _options(()))])
    return {
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "host_name": socket.gethostname(),
        "executable": str(binary),
        "num_cpus": os.cpu_count() or 1,
        "mhz_per_cpu": int(float(_cpuinfo("cpu MHz") or 0)),
        "caches": _caches(),
        "load_avg": list(os.getloadavg()),
        "library_build_type": "none (not a Google Benchmark binary)",
        "bvhlab_experiment": exp.name,
        "bvhlab_profile": profile,
        "bvhlab_schema": SCHEMA,
        "git_commit": _commit(repo),
        "cpu_model": _cpuinfo("model name") or "unknown",
        "command": f"/usr/bin/time -f '{TIME_FORMAT}' {exp.binary} {options} --no-counts --out render.png",
        "memory_total_kb": _memory_total_kb(),
        "render_max_spheres": str(listed.get("max_spheres", "")),
        # What the run set out to measure, as a benchmark binary records its flags.
        "bvhlab_args": json.dumps({k: [str(v) for v in vs]
                                   for k, vs in exp.profiles[profile].args.items()}),
        **registries(listed),
        **{f"render_{k}": str(v) for k, v in _shared_settings(tools).items()},
    }


def _shared_settings(tools: list[dict]) -> dict:
    return {k: tools[0][k] for k in SETTINGS
            if k in tools[0] and all(t.get(k) == tools[0][k] for t in tools)}


def _one_run(binary: Path, n: int, config: Config, cpus: list[int] | None) -> dict:
    """One render as the homework's program did it: build, trace, write the image; no counting.
    The wall time is the runner's clock around /usr/bin/time (whose own %e counts in steps of
    10 ms, 1.4% of the smallest run here). That clock also counts the runner's own start of the
    child (fork, the child's pinning before exec, its reader threads) and /usr/bin/time's:
    /usr/bin/time /bin/true took 20-21 ms so, 3% of the smallest run. Once the child's pipes
    close, children.run waits for its exit by Popen.wait, which polls from 1 ms up, so a prompt
    exit is seen within about a millisecond."""
    with tempfile.NamedTemporaryFile("r", suffix=".time") as timing, \
            tempfile.TemporaryDirectory() as images:
        started = time.perf_counter()
        command = [str(binary), "--spheres", str(n), *_options(config)]
        what = " ".join(command)
        done = children.run(["/usr/bin/time", "-f", TIME_FORMAT, "-o", timing.name, *command,
                             "--no-counts", "--out", f"{images}/render.png"],
                            capture_stdout=True, cpus=cpus)
        wall = time.perf_counter() - started
        if done.status != 0:
            raise _failure(what, done)
        timed = timing.read().split()[-4:]
    try:
        user, sys_, rss = float(timed[1]), float(timed[2]), int(timed[3])
    except (ValueError, IndexError):
        raise ExperimentError(f"/usr/bin/time wrote no times for {what}") from None
    tool = _json_object(done.stdout, what)
    return {"n": n, "config": config, "wall_seconds": wall, "user_seconds": user,
            "sys_seconds": sys_, "max_rss_kb": rss, "tool": tool}


def benchmark(run: dict, index: int, repetitions: int, shared: dict) -> dict:
    """One repetition as Google Benchmark writes it; counters after the standard keys, and a
    label naming the tool's settings that not every run shared."""
    name = benchmark_name(run["config"], run["n"])
    counters = {"max_rss_kb": run["max_rss_kb"], "user_seconds": run["user_seconds"],
                "sys_seconds": run["sys_seconds"]}
    counters.update({k: v for k, v in run["tool"].items()
                     if k not in SETTINGS and k != "spheres" and isinstance(v, (int, float))
                     and not isinstance(v, bool)})
    return {"name": name, "family_index": 0, "per_family_instance_index": index,
            "run_name": name, "run_type": "iteration", "repetitions": repetitions,
            "repetition_index": run["repetition"], "threads": 1, "iterations": 1,
            "real_time": run["wall_seconds"], "cpu_time": run["user_seconds"] + run["sys_seconds"],
            "time_unit": "s", **counters, **_label(run["tool"], shared)}


def _label(tool: dict, shared: dict) -> dict:
    own = [f"{k} {tool[k]}" for k in SETTINGS if k in tool and k not in shared]
    return {"label": ", ".join(own)} if own else {}


def results(ctx: dict, runs: list[dict], names: list[str], repetitions: int) -> dict:
    def index(r: dict) -> int:
        return names.index(benchmark_name(r["config"], r["n"]))
    ordered = sorted(runs, key=lambda r: (index(r), r["repetition"]))
    shared = _shared_settings([r["tool"] for r in runs])
    return {"context": ctx,
            "benchmarks": [benchmark(r, index(r), repetitions, shared) for r in ordered]}


def measure(exp: Experiment, profile: str, binary: Path,
            report: Callable[[str], None] = print, cpus: list[int] | None = None) -> str:
    """Runs every N `repetitions` times in a shuffled (seeded) order and returns the JSON.
    Progress goes to `report` in the benchmark binaries' words (experiments/progress.py), so the
    runner counts these runs as it counts repetitions."""
    p = exp.profiles[profile]
    sizes = [int(n) for n in p.args.get("spheres", [])]
    if not sizes:
        raise ExperimentError(f"experiments/{exp.name}.json: profiles.{profile}: missing field 'args.spheres'")
    listed = _tool_json(binary, "--list")
    grid = [(c, n) for c in configs(p.args) for n in sizes]
    order = [(rep, c, n) for rep in range(p.repetitions) for c, n in grid]
    random.Random(12345).shuffle(order)
    runs = []
    report(f"timing {len(grid)} benchmarks x {p.repetitions} repetitions")
    for k, (rep, c, n) in enumerate(order, 1):
        run = _one_run(binary, n, c, cpus) | {"repetition": rep}
        runs.append(run)
        finished = sum(1 for g in grid
                       if sum((r["config"], r["n"]) == g for r in runs) == p.repetitions)
        report(f"[{k}/{len(order)} repetitions, {finished}/{len(grid)} benchmarks done]")
    ctx = context(exp, profile, binary, Path(__file__).resolve().parent.parent, listed,
                  [r["tool"] for r in runs])
    names = [benchmark_name(c, n) for c, n in grid]
    return json.dumps(results(ctx, runs, names, p.repetitions), indent=1) + "\n"
