"""reports/tables/process_times.md: whole-process times of the render tool under /usr/bin/time
(as the homework measured) beside the tool's own build and trace times and Google Benchmark's."""
from __future__ import annotations

import pandas as pd

from analysis import stats
from analysis.util import fmt
from analysis.tables.homework import machine_rows

NAME = "process_times"


def table(process: pd.DataFrame, bench: pd.DataFrame | None) -> pd.DataFrame:
    """One row per N: medians with intervals of wall, user, sys, peak RSS, the tool's build and
    trace; the in-process (Google Benchmark) build + trace median when that N was benchmarked."""
    ours = machine_rows(bench, "ours") if bench is not None else pd.DataFrame(columns=["n"])
    rows = []
    for n, g in process.groupby("n", sort=True):
        row: dict = {"n": int(n), "runs": len(g)}
        for col in ("wall_seconds", "user_seconds", "sys_seconds", "max_rss_kb",
                    "build_seconds", "trace_seconds"):
            vals = g[col].dropna()
            if vals.empty:
                row.update({col: float("nan"), f"{col}_lo": float("nan"), f"{col}_hi": float("nan")})
                continue
            # /usr/bin/time rounds a short sys time to 0, which has no log: then the plain
            # median, without an interval.
            e = stats.median_ci(vals) if (vals > 0).all() else \
                stats.Estimate(float(vals.median()), float("nan"), float("nan"))
            row.update({col: e.value, f"{col}_lo": e.lo, f"{col}_hi": e.hi})
        match = ours[ours["n"] == n]
        row["bench_seconds"] = float(match["total_seconds"].iloc[0]) if not match.empty else float("nan")
        row["overhead_seconds"] = row["wall_seconds"] - row["bench_seconds"]
        rows.append(row)
    return pd.DataFrame(rows)


def markdown(t: pd.DataFrame) -> str:
    header = ["N", "runs", "wall (time)", "user", "sys", "peak RSS", "tool: build", "tool: trace",
              "benchmark: build + trace", "wall − benchmark"]
    rows = []
    for r in t.itertuples():
        rss = "–" if pd.isna(r.max_rss_kb) else f"{fmt.sig(r.max_rss_kb / 1024)} MiB"
        rows.append([fmt.count(r.n), str(r.runs),
                     fmt.seconds_ci(r.wall_seconds, r.wall_seconds_lo, r.wall_seconds_hi),
                     fmt.seconds(r.user_seconds), fmt.seconds(r.sys_seconds), rss,
                     fmt.seconds_ci(r.build_seconds, r.build_seconds_lo, r.build_seconds_hi),
                     fmt.seconds_ci(r.trace_seconds, r.trace_seconds_lo, r.trace_seconds_hi),
                     fmt.seconds(r.bench_seconds), fmt.seconds(r.overhead_seconds)])
    return fmt.markdown_table(header, rows)
