"""Process-level estimates (Kalibera & Jones, ISMM 2013): each OS process that ran a benchmark
is one observation, summarised by the median of its repetitions; repetitions within a process
are never pooled, since the variance between processes is real and must be in the interval.

Samples are pandas Series indexed by "process" (labels "<results file>#<k>"); anything else
raises TypeError rather than silently treating repetitions as independent. Intervals are
Student's t on the logs of the per-process values (statsmodels), paired where two samples share
processes, Welch where they share none, and a percentile bootstrap over processes (scipy) for
combined statistics whose samples do not all share their processes."""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, Sequence

import numpy as np
import pandas as pd
from scipy import stats as sps
from statsmodels.stats.weightstats import CompareMeans, DescrStatsW

PROCESS = "process"
SEED = 12345
RESAMPLES = 2000
LEVEL = 0.95
NAN = float("nan")


@dataclass(frozen=True)
class Estimate:
    """A point estimate with its confidence interval (NaN where it cannot be computed)."""
    value: float
    lo: float
    hi: float


@dataclass(frozen=True)
class Result:
    """An estimate, the two-sided p-value of 'no effect' (log of the statistic = 0) where the
    method gives one, and the method used."""
    estimate: Estimate
    p: float
    method: str


def by_process(values_per_process: Sequence[Sequence[float]], file: str = "x",
               name: str = "seconds") -> pd.Series:
    """A sample as the loader gives it: the repetitions of process k labelled '<file>#<k>'."""
    labels = [f"{file}#{k}" for k, vals in enumerate(values_per_process) for _ in vals]
    values = [float(v) for vals in values_per_process for v in vals]
    return pd.Series(values, index=pd.Index(labels, name=PROCESS), name=name, dtype=float)


def process_medians(x: object) -> pd.Series:
    """The median of each process's repetitions, indexed by process (sorted)."""
    if not isinstance(x, pd.Series):
        raise TypeError(f"expected a pandas Series indexed by '{PROCESS}', got "
                        f"{type(x).__name__}: pooled repetitions are not process-level samples")
    if PROCESS not in x.index.names:
        raise TypeError(f"expected a Series indexed by '{PROCESS}', got index "
                        f"{list(x.index.names)}: the index that says which process ran each "
                        "repetition was lost")
    if x.empty:
        raise ValueError("no samples")
    if x.isna().any():
        raise ValueError("a sample holds NaN")
    if (x <= 0).any():
        raise ValueError("process-level intervals are on logs: every value must be > 0")
    return x.astype(float).groupby(level=PROCESS, sort=True).median()


def _constant(a: np.ndarray) -> bool:
    return bool(np.ptp(a) <= 1e-12 * max(1.0, float(np.max(np.abs(a)))))


def t_on_logs(logs: np.ndarray, level: float) -> tuple[float, float, float, float]:
    """Mean of `logs`, Student's t interval at `level` (df = n - 1) and the p-value of mean 0;
    NaN interval and p for a single value."""
    mean = float(np.mean(logs))
    if logs.size < 2:
        return mean, NAN, NAN, NAN
    if _constant(logs):
        return mean, mean, mean, 1.0 if mean == 0.0 else 0.0
    d = DescrStatsW(logs)
    lo, hi = d.tconfint_mean(alpha=1.0 - level)
    return mean, float(lo), float(hi), float(d.ttest_mean(0.0)[1])


def welch_on_logs(x: np.ndarray, y: np.ndarray, level: float) -> tuple[float, float, float, float]:
    """mean(x) - mean(y), the Welch t interval and p-value; NaN when a side has one value."""
    diff = float(np.mean(x) - np.mean(y))
    if x.size < 2 or y.size < 2:
        return diff, NAN, NAN, NAN
    if _constant(x) and _constant(y):
        return diff, diff, diff, 1.0 if diff == 0.0 else 0.0
    cm = CompareMeans(DescrStatsW(x), DescrStatsW(y))
    lo, hi = cm.tconfint_diff(alpha=1.0 - level, usevar="unequal")
    return diff, float(lo), float(hi), float(cm.ttest_ind(usevar="unequal")[1])


def _exp(mean: float, lo: float, hi: float, p: float, method: str) -> Result:
    return Result(Estimate(math.exp(mean), math.exp(lo), math.exp(hi)), p, method)


def one(x: pd.Series, level: float = LEVEL) -> Result:
    """The geometric mean of the per-process medians, with the t interval of their logs
    (df = P - 1); one process gives the value with a NaN interval."""
    logs = np.log(process_medians(x).to_numpy())
    return _exp(*t_on_logs(logs, level), "t over processes" if logs.size > 1 else "one process")


def ratio(variant: pd.Series, baseline: pd.Series, level: float = LEVEL) -> Result:
    """variant / baseline. With two or more processes in common: paired, the t interval of
    log(median_v) - log(median_b) over those processes (processes in one sample only are left
    out). Otherwise: Welch's t on the two sets of log per-process medians (NaN interval when
    either has one process)."""
    mv, mb = process_medians(variant), process_medians(baseline)
    common = mv.index.intersection(mb.index)
    if len(common) >= 2:
        d = np.log(mv[common].to_numpy()) - np.log(mb[common].to_numpy())
        return _exp(*t_on_logs(d, level), "paired t over processes")
    return _exp(*welch_on_logs(np.log(mv.to_numpy()), np.log(mb.to_numpy()), level),
                "Welch t over processes")


Statistic = Callable[..., np.ndarray]


def _geomean(a: np.ndarray, axis: int) -> np.ndarray:
    return np.exp(np.mean(np.log(a), axis=axis))


def combined(samples: Sequence[pd.Series], statistic: Statistic, level: float = LEVEL) -> Result:
    """statistic(*values), one value per sample, from per-process medians.

    With two or more processes common to every sample (or all samples from the same single
    process): the statistic per process (paired), its geometric mean over those processes and
    the t interval of its logs (NaN interval for one process); a process missing from some
    sample, e.g. one whose repetitions were all disturbed, is left out. Otherwise: the statistic
    of each sample's geometric mean of per-process medians, with a percentile bootstrap that
    resamples each sample's processes on its own ({RESAMPLES} resamples, seed {SEED}); NaN
    interval when a sample has a single process. A bootstrap over few processes is coarse."""
    medians = [process_medians(s) for s in samples]
    common = medians[0].index
    for m in medians[1:]:
        common = common.intersection(m.index)
    if len(common) >= 2 or all(m.index.equals(common) for m in medians):
        per_process = np.asarray(statistic(*[m[common].to_numpy() for m in medians]), dtype=float)
        if (per_process <= 0).any():
            raise ValueError("process-level intervals are on logs: the statistic must be > 0")
        logs = np.log(per_process)
        method = "paired t over processes" if logs.size > 1 else "one process"
        return _exp(*t_on_logs(logs, level), method)
    arrays = [m.to_numpy() for m in medians]
    value = float(statistic(*[_geomean(a, -1) for a in arrays]))
    method = "percentile bootstrap over processes"
    if any(a.size < 2 for a in arrays):
        return Result(Estimate(value, NAN, NAN), NAN, method)
    if all(_constant(a) for a in arrays):
        return Result(Estimate(value, value, value), NAN, method)
    result = sps.bootstrap(arrays, lambda *xs, axis: statistic(*[_geomean(x, axis) for x in xs]),
                           n_resamples=RESAMPLES, vectorized=True, axis=-1,
                           confidence_level=level, method="percentile",
                           random_state=np.random.Generator(np.random.PCG64(SEED)))
    ci = result.confidence_interval
    return Result(Estimate(value, float(ci.low), float(ci.high)), NAN, method)


combined.__doc__ = (combined.__doc__ or "").format(RESAMPLES=RESAMPLES, SEED=SEED)
