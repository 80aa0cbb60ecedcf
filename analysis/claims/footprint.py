"""Claim (k): at 1,000,000 spheres "there would have been so much thrashing the times would have
been way off" on a machine "equipped with 128 MB of main memory".

Decided by footprint, from process_times (bvhlab-render's whole runs under /usr/bin/time, peak
resident memory `max_rss_kb` per run), each process's median at each N one observation:

- the whole process's peak is reported, not judged: it holds the shared libraries the tool links
  (image I/O, Embree), resident from before main and no part of the problem; where they alone
  approach 128 MiB, the whole process would call N = 1 thrashing too;
- judged: the memory that grows with N, D = peak(1,000,000) − peak(smallest N), paired per
  process, as a ratio to 128 MiB (MB taken as 2^20 bytes, as memory was sold).

Margin: supported when D's interval lies above 128 MiB (more than all of main memory: it cannot
fit); refuted when it lies below FITS × 128 MiB (it fits in half, the other half left for the
OS, the program itself and other users of a shared machine); inconclusive in between, where it
depends on what the OS left. Bytes per sphere and the largest N that fits come from the line
peak = c + s·N over every N. Thrashing itself is not measured: the runs record peak resident
memory, not paging. The footprint is bvhlab's layout, not the homework's program's."""
from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pandas as pd
from statsmodels.stats.weightstats import DescrStatsW

from analysis import stats
from analysis.claims.claim import HYPOTHESES, Claim, Frames, missing, untested
from analysis.stats import growth
from analysis.stats.process_level import process_medians
from analysis.util import fmt

KEY = "k"
EXPERIMENT = "process_times"
MIB = 2 ** 20
MEMORY = 128 * MIB    # the homework machine's main memory
FITS = 0.5            # at most this share of it: fits with room for everything else
AT_N = 1_000_000      # the run the homework could not make
MARGIN = (f"memory growing with N at N = {AT_N:,} ÷ 128 MiB: > 1 supported (more than all of "
          f"main memory), < {FITS:g} refuted (fits in half of it); in between inconclusive")


def peaks(df: pd.DataFrame) -> growth.Samples:
    """N -> each run's peak resident bytes (indexed by process)."""
    return {int(n): g["max_rss_kb"] * 1024.0 for n, g in df.groupby("n")}


def verdict(lo: float, hi: float) -> str:
    """From the interval of footprint ÷ 128 MiB."""
    if math.isnan(lo) or math.isnan(hi):
        return stats.INCONCLUSIVE
    if lo > 1:
        return stats.SUPPORTED
    if hi < FITS:
        return stats.REFUTED
    return stats.INCONCLUSIVE


def growing(p: growth.Samples, n: int, level: float = stats.LEVEL) -> stats.Estimate:
    """peak(n) − peak(smallest N): the mean over the processes both have of each one's
    difference of medians, with the t interval of those differences (df = P − 1; plain, not on
    logs, since a difference near none may be negative). NaN interval for one process."""
    a, b = process_medians(p[n]), process_medians(p[min(p)])
    common = a.index.intersection(b.index)
    if common.empty:
        return stats.Estimate(math.nan, math.nan, math.nan)
    d = a[common].to_numpy() - b[common].to_numpy()
    mean = float(d.mean())
    if d.size < 2:
        return stats.Estimate(mean, math.nan, math.nan)
    if float(np.ptp(d)) == 0.0:
        return stats.Estimate(mean, mean, mean)
    lo, hi = DescrStatsW(d).tconfint_mean(alpha=1.0 - level)
    return stats.Estimate(mean, float(lo), float(hi))


def mib(x: float) -> str:
    return f"{fmt.sig(x / MIB)} MiB"


def mib_ci(e: stats.Estimate) -> str:
    return f"{fmt.sig(e.value / MIB)} MiB [{fmt.sig(e.lo / MIB)}, {fmt.sig(e.hi / MIB)}]"


def largest_fitting(line: growth.LinearFit, room: float) -> tuple[float, float, float]:
    """N = room / s with the interval from s's (inf where s may be 0 or less)."""
    def n(s: float) -> float:
        return math.inf if not s > 0 else room / s
    return n(line.slope), n(line.slope_hi), n(line.slope_lo)


def _fixed_part(df: pd.DataFrame, p: growth.Samples) -> str:
    first = min(p)
    whole = stats.median_ci(p[first])
    text = f"{mib_ci(whole)} at N = {fmt.count(first)}"
    if "baseline_rss_bytes" in df and df["baseline_rss_bytes"].notna().all():
        start = stats.median(df.loc[df["n"] == first, "baseline_rss_bytes"])
        text += f", {mib(start)} of it resident when main starts (the shared libraries it links)"
    return text


def _fit_text(df: pd.DataFrame, line: growth.LinearFit) -> str:
    n, n_lo, n_hi = largest_fitting(line, MEMORY)
    fmt_n = (lambda x: "∞" if math.isinf(x) else fmt.count(x))  # noqa: E731
    text = (f"The line peak = c + s·N over N = {fmt.count(df['n'].min())} to "
            f"{fmt.count(df['n'].max())}: s = {fmt.sig(line.slope)} bytes per sphere "
            f"[{fmt.sig(line.slope_lo)}, {fmt.sig(line.slope_hi)}]")
    if not line.slope_lo > 0:
        return text + ": the peak does not grow measurably over these N."
    if "bytes" in df and df["bytes"].notna().all():
        big = df[df["n"] == df["n"].max()]
        tree = float(big["bytes"].median()) / float(big["n"].iloc[0])
        text += f" ({fmt.number(round(tree, 1))} of them the tree's)"
    text += (f", so the memory that grows with N fits in 128 MiB up to N = {fmt_n(n)} "
             f"[{fmt_n(n_lo)}, {fmt_n(n_hi)}]")
    if line.intercept >= MEMORY:
        return text + (f"; the whole process fits at no N, its fixed part c = "
                       f"{mib(line.intercept)} alone exceeding 128 MiB.")
    whole, _, _ = largest_fitting(line, MEMORY - line.intercept)
    return text + f"; the whole process (c = {mib(line.intercept)}) up to N = {fmt_n(whole)}."


CONCLUSION = {
    stats.SUPPORTED: "more than the whole of the homework machine's memory: it would have thrashed",
    stats.REFUTED: f"it fits in under {FITS:.0%} of 128 MiB, with room for the rest",
    stats.INCONCLUSIVE: "whether it fits depends on what the OS left of 128 MiB",
}
CAVEAT = (" This is bvhlab's footprint, not the homework program's, whose layout we do not know. "
          "Thrashing itself is not measured: the runs record peak resident memory, not paging.")


def claim_k(frames: Frames) -> Claim:
    exps = (EXPERIMENT,)
    if (c := missing(frames, KEY, exps)):
        return c
    df = frames[EXPERIMENT]
    p = peaks(df)
    line = growth.linear_fit(p) if len(p) >= 2 else None
    if AT_N not in p or len(p) < 2:
        why = (f"Not tested: {EXPERIMENT} has no run at N = {fmt.count(AT_N)} (its largest is "
               f"{fmt.count(max(p))}).")
        if line is not None:
            why += " " + _fit_text(df, line)
        return replace(untested(KEY, exps, why + CAVEAT), margin=MARGIN)
    whole = stats.median_ci(p[AT_N])
    d = growing(p, AT_N)
    r = stats.Estimate(d.value / MEMORY, d.lo / MEMORY, d.hi / MEMORY)
    v = verdict(r.lo, r.hi)
    above = [n for n in sorted(p) if stats.median(p[n]) > MEMORY]
    whole_text = (f"so the whole process is over 128 MiB at {len(above)} of {len(p)} N, N = "
                  f"{fmt.count(min(p))} too, and cannot tell" if min(p) in above else
                  f"the whole process over 128 MiB at {len(above)} of {len(p)} N")
    sentence = (
        f"bvhlab-render's peak resident memory (whole process, /usr/bin/time) is {mib_ci(whole)} "
        f"at N = {fmt.count(AT_N)}, {_fixed_part(df, p)}: {whole_text}. The memory that grows "
        f"with N, the peak above the N = {fmt.count(min(p))} runs (paired per process, 95% t "
        f"interval), is {mib_ci(d)} at N = {fmt.count(AT_N)}, "
        f"{fmt.ratio_ci(r.value, r.lo, r.hi)} of 128 MiB: {CONCLUSION[v]}. "
        f"{_fit_text(df, line)}{CAVEAT}")
    return Claim(KEY, HYPOTHESES[KEY], v,
                 f"memory growing with N ÷ 128 MiB, N = {fmt.count(AT_N)}", r.value, r.lo, r.hi,
                 sentence, exps, margin=MARGIN)
