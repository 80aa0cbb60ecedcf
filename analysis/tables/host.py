"""reports/tables/host.md: what the host did to each experiment's measurement. Per experiment:
its processes (and how many ran again because the host disturbed them), the share of
repetitions left out as disturbed, the spread of the repetitions that count (the median over
its benchmarks of their coefficient of variation, within a process and between the processes'
medians), the host speed index (the branch-predictor calibration, experiments/host_rule.py)
at its best and at its median, and the greatest ratio of the kernel of multiplies and adds on
all the process's CPUs at once to each alone (1 for one CPU; 0.74-1.04 in quick runs here, more
where the CPUs slowed each other), of the ratios measured."""
from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pandas as pd

from analysis.load.benchmark_file import Loaded
from analysis.load.runner_module import runner_module
from analysis.util import fmt

NAME = "host"


def _cv(x: pd.Series) -> float:
    return float(x.std(ddof=1) / x.mean()) if len(x) > 1 and x.mean() > 0 else float("nan")


def spreads(rows: pd.DataFrame) -> tuple[float, float]:
    """The median over benchmarks of the within-process CV, and of the between-process CV of the
    processes' medians."""
    within, between = [], []
    for _, bench in rows.groupby("name"):
        by_process = bench.groupby(level="process")["seconds"]
        within.extend(by_process.apply(_cv).dropna())
        between.append(_cv(by_process.median()))
    med = lambda xs: float(np.nanmedian(xs)) if len(xs) and not np.all(np.isnan(xs)) else float("nan")  # noqa: E731
    return med(within), med(between)


def _greatest_measured(ratios: pd.Series) -> float:
    """The greatest ratio measured (0 is none, NaN a repetition without it); NaN when none was."""
    measured = ratios[ratios > 0]
    return float(measured.max()) if len(measured) else float("nan")


def row(loaded: Loaded) -> dict:
    host = loaded.host
    kept = host[host["left_out"] != "replaced"]
    processes = loaded.processes
    within, between = spreads(loaded.frame)
    rule = runner_module("host_rule")
    probe = rule.CALIBRATION
    has_probe = rule.has_probe(kept.columns)
    has_together = rule.TOGETHER in kept.columns
    return {"experiment": loaded.experiment,
            "processes": sum(p["status"] == "kept" for p in processes),
            "run_again": sum(p["status"] == "replaced" for p in processes),
            "repetitions": int(len(kept)),
            "disturbed": float((kept["left_out"] == "disturbed").mean()) if has_probe else float("nan"),
            "cv_within": within, "cv_between": between,
            "calibration_best_ns": float(kept[probe].quantile(0.1)) if has_probe else float("nan"),
            "calibration_median_ns": float(kept[probe].median()) if has_probe else float("nan"),
            "together_greatest": _greatest_measured(kept[rule.TOGETHER]) if has_together
            else float("nan")}


def table(files: Mapping[str, Loaded]) -> pd.DataFrame:
    return pd.DataFrame([row(files[e]) for e in sorted(files)])


def _percent(x: float) -> str:
    return "–" if np.isnan(x) else f"{100 * x:.1f}%"


def markdown(t: pd.DataFrame) -> str:
    lines = ["| experiment | processes (run again) | repetitions | disturbed, left out | "
             "CV within a process | CV between processes | calibration best / median | "
             "CPUs at once / alone, greatest |",
             "|---|---:|---:|---:|---:|---:|---:|---:|"]
    for r in t.itertuples():
        calibration = "no probe" if np.isnan(r.calibration_best_ns) else \
            f"{fmt.seconds(r.calibration_best_ns * 1e-9)} / {fmt.seconds(r.calibration_median_ns * 1e-9)}"
        together = "–" if np.isnan(r.together_greatest) else f"{r.together_greatest:.2f}"
        lines.append(f"| {r.experiment} | {r.processes} ({r.run_again}) | {r.repetitions} | "
                     f"{_percent(r.disturbed)} | {_percent(r.cv_within)} | "
                     f"{_percent(r.cv_between)} | {calibration} | {together} |")
    return "\n".join(lines) + "\n"
