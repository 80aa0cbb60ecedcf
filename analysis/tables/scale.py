"""reports/tables/scale.md: how far each structure scales on this machine. From scale.json
(bvhlab-render's whole runs under /usr/bin/time, on the threads it names): each structure's
whole-process peak at its largest N, the bytes a sphere that grow with N (the slope s of
peak = c + s·N over every process's median, with its interval), its build there, and the largest
N this machine's memory holds by that line, (MemTotal − c) / s, at most the tool's own limit;
beside the homework's 500,000 spheres on 128 MB. The largest N is an extrapolation along a line
measured at smaller N: it assumes nothing else grows, and leaves nothing for the OS."""
from __future__ import annotations

import math

import pandas as pd

from analysis import stats
from analysis.claims.footprint import MEMORY, largest_fitting, peaks
from analysis.stats import growth
from analysis.util import fmt

NAME = "scale"
HOMEWORK_N = 500_000  # "Notice I only went to 500,000 spheres", on 128 MB


def _number(context: dict, key: str) -> float:
    try:
        return float(context.get(key, "nan") or "nan")
    except (TypeError, ValueError):
        return math.nan


def limits(context: dict) -> tuple[float, float]:
    """The machine's memory in bytes and the most spheres the tool takes, as the run recorded
    them (NaN where it did not)."""
    return _number(context, "memory_total_kb") * 1024.0, _number(context, "render_max_spheres")


def table(df: pd.DataFrame, memory_bytes: float, max_spheres: float) -> pd.DataFrame:
    """One row per builder and thread count (the order of the file): peak and build at the largest N, the slope s
    [95% CI] and the largest N the memory holds [from s's interval], capped at max_spheres."""
    rows = []
    for builder, threads in dict.fromkeys(zip(df["builder"], df["threads"])):
        g = df[(df["builder"] == builder) & (df["threads"] == threads)]
        p = peaks(g)
        top = max(p)
        peak = stats.median_ci(p[top])
        build = stats.median_ci(g.loc[g["n"] == top, "build_seconds"])
        line = growth.linear_fit(p) if len(p) >= 2 else None
        room = memory_bytes - (line.intercept if line else math.nan)
        # Only where the line grows measurably: a slope whose interval reaches 0 holds any N.
        grows = line is not None and line.slope_lo > 0
        n, n_lo, n_hi = largest_fitting(line, room) if grows else (math.nan,) * 3
        cap = (lambda x: min(x, max_spheres) if not math.isnan(max_spheres) else x)  # noqa: E731
        rows.append({"builder": builder, "threads": int(threads), "n": top,
                     "peak": peak.value, "peak_lo": peak.lo, "peak_hi": peak.hi,
                     "peak_per_sphere": peak.value / top,
                     "slope": line.slope if line else math.nan,
                     "slope_lo": line.slope_lo if line else math.nan,
                     "slope_hi": line.slope_hi if line else math.nan,
                     "fixed": line.intercept if line else math.nan,
                     "build": build.value, "build_lo": build.lo, "build_hi": build.hi,
                     "largest": cap(n), "largest_lo": cap(n_lo), "largest_hi": cap(n_hi),
                     "capped": not math.isnan(max_spheres) and n > max_spheres,
                     "grows": grows,
                     "on_128_mib": MEMORY / line.slope if grows else math.nan})
    return pd.DataFrame(rows)


def _n(x: float) -> str:
    return "∞" if math.isinf(x) else fmt.count(x)


def markdown(t: pd.DataFrame) -> str:
    header = ["structure", "threads", "largest N measured", "whole peak (MiB)",
              "peak ÷ N (B)", "grows a sphere (B) [95% CI]", "build there",
              "largest N this machine holds", "on 128 MiB (growth alone)"]
    rows = [[r.builder, str(r.threads), fmt.count(r.n),
             f"{fmt.sig(r.peak / 2**20)} [{fmt.sig(r.peak_lo / 2**20)}, {fmt.sig(r.peak_hi / 2**20)}]",
             fmt.sig(r.peak_per_sphere),
             f"{fmt.sig(r.slope)} [{fmt.sig(r.slope_lo)}, {fmt.sig(r.slope_hi)}]",
             fmt.seconds_ci(r.build, r.build_lo, r.build_hi),
             ("– (s's interval reaches 0)" if not r.grows else
              f"{_n(r.largest)} (the tool's limit)" if r.capped else
              f"{_n(r.largest)} [{_n(r.largest_lo)}, {_n(r.largest_hi)}]"),
             _n(r.on_128_mib) if not math.isnan(r.on_128_mib) else "–"]
            for r in t.itertuples()]
    return fmt.markdown_table(header, rows, align="lrrrrrrrr")


def verdict(t: pd.DataFrame, memory_bytes: float) -> str:
    grown = t[t["grows"]] if len(t) else t
    if grown.empty:
        return "No structure's peak grows measurably with N over the N measured."
    most = grown.loc[grown["slope"].idxmin()]
    least = grown.loc[grown["slope"].idxmax()]
    return (f"On this machine's {fmt.sig(memory_bytes / 2**30)} GiB, {most.builder} grows by "
            f"{fmt.sig(most.slope)} bytes a sphere and would hold about {_n(most.largest)} "
            f"spheres{' (the tool takes no more)' if most.capped else ''}; {least.builder}, at "
            f"{fmt.sig(least.slope)} bytes a sphere, about {_n(least.largest)}. The homework "
            f"stopped at {fmt.count(HOMEWORK_N)} on 128 MB, where {most.builder}'s growth alone "
            f"would hold {_n(most.on_128_mib)}. These largest N follow the line measured up to "
            f"N = {fmt.count(t['n'].max())}: an extrapolation, with nothing left for the OS.")
