"""reports/tables/homework.md: the homework's table with the original times ("jacoby") beside
ours: preprocessing (the cold build), ray tracing, total, for every N either measured."""
from __future__ import annotations

import pandas as pd

from analysis import stats
from analysis.load import homework
from analysis.util import fmt

NAME = "homework"
BUILD_MODE = "cold"  # the homework's preprocessing met fresh memory, as a whole process does


def machine_rows(df: pd.DataFrame, machine: str) -> pd.DataFrame:
    """Our homework_table rows -> one row per N: medians and intervals of build and trace."""
    build = df[(df["family"] == "BM_Build") & (df["mode"] == BUILD_MODE)]
    trace = homework.at_homework_image(df[df["family"] == "BM_Trace"])
    rows = []
    for n in sorted(set(build["n"]) & set(trace["n"])):
        b = stats.median_ci(build.loc[build["n"] == n, "seconds"])
        t = stats.median_ci(trace.loc[trace["n"] == n, "seconds"])
        rows.append({"machine": machine, "n": int(n), "build_seconds": b.value, "build_lo": b.lo,
                     "build_hi": b.hi, "trace_seconds": t.value, "trace_lo": t.lo,
                     "trace_hi": t.hi, "total_seconds": b.value + t.value})
    return pd.DataFrame(rows)


def table(ours: dict[str, pd.DataFrame]) -> pd.DataFrame:
    """Tidy: one row per machine and N; the homework's machine first, then ours in order given."""
    hw = homework.table()
    hw_rows = hw[["n", "build_seconds", "trace_seconds", "total_seconds"]].copy()
    hw_rows.insert(0, "machine", homework.MACHINE)
    for col in ("build_lo", "build_hi", "trace_lo", "trace_hi"):
        hw_rows[col] = float("nan")
    frames = [hw_rows] + [machine_rows(df, m) for m, df in ours.items()]
    return pd.concat(frames, ignore_index=True)[
        ["machine", "n", "build_seconds", "build_lo", "build_hi", "trace_seconds", "trace_lo",
         "trace_hi", "total_seconds"]]


def markdown(t: pd.DataFrame) -> str:
    """Wide: N, then preprocessing / ray tracing / total for each machine."""
    machines = list(dict.fromkeys(t["machine"]))
    texts = {int(r.n): r for r in homework.table().itertuples()}
    header = ["N"]
    for m in machines:
        header += [f"{m}: preprocessing", f"{m}: ray tracing", f"{m}: total"]
    rows = []
    for n in sorted(set(t["n"])):
        row = [fmt.count(n)]
        for m in machines:
            r = t[(t["machine"] == m) & (t["n"] == n)]
            if r.empty:
                row += ["not run"] * 3
            elif m == homework.MACHINE:
                h = texts[int(n)]
                row += [f"{h.build_text} s", f"{h.trace_text} s", f"{h.total_text} s"]
            else:
                r = r.iloc[0]
                row += [fmt.seconds_ci(r.build_seconds, r.build_lo, r.build_hi),
                        fmt.seconds_ci(r.trace_seconds, r.trace_lo, r.trace_hi),
                        fmt.seconds(r.total_seconds)]
        rows.append(row)
    return fmt.markdown_table(header, rows)
