"""Whole-process times of bvhlab-render under /usr/bin/time, as the homework measured its table
("times as reported by the standard UNIX time command"), beside the in-process ones."""
from __future__ import annotations

import datetime
import json
import random
import socket
import subprocess
import tempfile
from pathlib import Path

from spec import Experiment, ExperimentError

TIME_FORMAT = "%e %U %S %M"  # wall, user and system seconds, peak resident kB


def _context(exp: Experiment, profile: str, repo: Path) -> dict:
    def git(*args: str) -> str:
        out = subprocess.run(["git", "-C", str(repo), *args], capture_output=True, text=True)
        return out.stdout.strip() if out.returncode == 0 else ""

    sha = git("rev-parse", "HEAD") or "unknown"
    dirty = git("status", "--porcelain", "--untracked-files=no", "--", ".", ":!results", ":!reports")
    cpu = next((line.split(":", 1)[1].strip() for line in Path("/proc/cpuinfo").read_text().splitlines()
                if line.startswith("model name")), "unknown")
    return {
        "bvhlab_experiment": exp.name,
        "bvhlab_profile": profile,
        "git_commit": sha + ("-dirty" if dirty else ""),
        "cpu_model": cpu,
        "host_name": socket.gethostname(),
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "command": f"/usr/bin/time -f '{TIME_FORMAT}' {exp.binary} --spheres N --no-counts --out render.png",
    }


def _one_run(binary: Path, n: int) -> dict:
    """One render as the homework's program did it: build, trace, write the image; no counting."""
    with tempfile.NamedTemporaryFile("r", suffix=".time") as timing, \
            tempfile.TemporaryDirectory() as images:
        proc = subprocess.run(["/usr/bin/time", "-f", TIME_FORMAT, "-o", timing.name, str(binary),
                               "--spheres", str(n), "--no-counts", "--out", f"{images}/render.png"],
                              capture_output=True, text=True)
        if proc.returncode != 0:
            raise ExperimentError(f"{binary.name} --spheres {n} failed: {proc.stderr.strip()}")
        wall, user, sys_, rss = timing.read().split()[-4:]
    tool = json.loads(proc.stdout)
    return {"n": n, "wall_seconds": float(wall), "user_seconds": float(user),
            "sys_seconds": float(sys_), "max_rss_kb": int(rss),
            "build_seconds": tool["build_seconds"], "trace_seconds": tool["trace_seconds"],
            "checksum": tool["checksum"]}


def measure(exp: Experiment, profile: str, binary: Path, out: Path) -> None:
    """Runs every N `repetitions` times in a shuffled (seeded) order and writes the JSON to out."""
    p = exp.profiles[profile]
    sizes = [int(n) for n in p.args.get("spheres", [])]
    if not sizes:
        raise ExperimentError(f"experiments/{exp.name}.json: profiles.{profile}: missing field 'args.spheres'")
    order = [(rep, n) for rep in range(p.repetitions) for n in sizes]
    random.Random(12345).shuffle(order)
    runs = []
    for k, (rep, n) in enumerate(order, 1):
        run = _one_run(binary, n) | {"repetition": rep}
        runs.append(run)
        print(f"  [{k}/{len(order)}] N={n}  wall {run['wall_seconds']:.2f} s", flush=True)
    result = {"bvhlab_schema": "1", "kind": "process_times",
              "context": _context(exp, profile, Path(__file__).resolve().parent.parent),
              "runs": sorted(runs, key=lambda r: (r["n"], r["repetition"]))}
    out.write_text(json.dumps(result, indent=1) + "\n")
