"""For the tests: an independent reading of a results file, straight from its JSON, and the
process-level numbers a table should show, computed apart from analysis.stats (scipy's t).
Only the repetitions the loader keeps count; which ones it keeps is tested with the loader."""
from __future__ import annotations

import json
import math
import statistics
from pathlib import Path

from scipy import stats as sps

from analysis.load.benchmark_file import load_file
from analysis.load.names import strip_timing

SCALE = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
Runs = dict[int, list[float]]


def runs(path: Path, run: str) -> Runs:
    """Seconds of each kept repetition of `run` (its run_name), by process."""
    frame = load_file(path, with_registries=False).frame
    kept = set(zip(frame["name"], frame["process_index"], frame["repetition"]))
    out: Runs = {}
    for b in json.loads(Path(path).read_text())["benchmarks"]:
        if b.get("run_type") != "iteration" or b["run_name"] != run:
            continue
        process = int(b["bvhlab_process"])
        if (strip_timing(run), process, int(b["repetition_index"])) in kept:
            out.setdefault(process, []).append(b["real_time"] * SCALE[b["time_unit"]])
    return out


def medians(by: Runs) -> dict[int, float]:
    return {p: statistics.median(v) for p, v in sorted(by.items())}


def estimate(by: Runs, level: float = 0.95) -> tuple[float, float, float]:
    """The geometric mean of per-process medians and the t interval of their logs."""
    logs = [math.log(m) for m in medians(by).values()]
    mean = statistics.fmean(logs)
    if len(logs) < 2:
        return math.exp(mean), math.nan, math.nan
    lo, hi = sps.t.interval(level, len(logs) - 1, loc=mean, scale=sps.sem(logs))
    return math.exp(mean), math.exp(lo), math.exp(hi)


def ratio(variant: Runs, baseline: Runs) -> float:
    """variant / baseline: paired over two or more shared processes, else of the estimates."""
    mv, mb = medians(variant), medians(baseline)
    common = sorted(set(mv) & set(mb))
    if len(common) >= 2:
        return math.exp(statistics.fmean(math.log(mv[p] / mb[p]) for p in common))
    return estimate(variant)[0] / estimate(baseline)[0]


def total(*parts: Runs) -> float:
    """The sum of medians per process over the processes all parts share (two or more)."""
    ms = [medians(p) for p in parts]
    common = sorted(set.intersection(*(set(m) for m in ms)))
    assert len(common) >= 2, "the parts share fewer than two processes"
    return math.exp(statistics.fmean(math.log(sum(m[p] for m in ms)) for p in common))
