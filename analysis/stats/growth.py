"""Growth laws against N, from per-process medians (analysis.stats.process_level): each process
is one observation at each N, never a pooled repetition.

- per_decade: how much t / (N·log2 N) changes per tenfold N, 10^s with s the least-squares slope
  of log10(t / (N log2 N)) on log10 N. It is computed in each process over the N given, then
  combined over the processes (geometric mean, t interval of the logs, df = P − 1). 1 for
  t ∝ N lg N; below 1 for slower growth (t ∝ N gives about 0.85 at N ~ 10^5); above 1 for
  faster.
- nlogn_fit: t = a·N·log2 N + b·N by weighted least squares (statsmodels WLS) with weights
  1/t², i.e. on relative residuals, so times that span decades count alike; every process's
  median at every N is one observation. With the F test of the N lg N term against t = b·N alone
  and, at each N, t / fit (the geometric mean over processes).
- linear_fit: y = c + s·N by ordinary least squares on per-process medians (peak memory, say).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd
import statsmodels.api as sm

from analysis.stats.process_level import LEVEL, Result, combined, process_medians

Samples = dict[int, pd.Series]  # N -> the repetitions at N, indexed by process


def _centred_weights(x: np.ndarray) -> np.ndarray:
    """w such that w · y is the least-squares slope of y on x."""
    d = x - x.mean()
    return d / float(d @ d)


def nlogn(n: np.ndarray | float) -> np.ndarray:
    n = np.asarray(n, dtype=float)
    return n * np.log2(n)


def nlogn_slope(ns: list[int]) -> float:
    """The slope of log10(N lg N) on log10 N over these N: the power law N lg N mimics there."""
    x = np.log10(np.asarray(ns, dtype=float))
    return float(_centred_weights(x) @ np.log10(nlogn(ns)))


def linear_per_decade(ns: list[int]) -> float:
    """per_decade of t ∝ N over these N: what a linear build would show."""
    x = np.log10(np.asarray(ns, dtype=float))
    return float(10 ** (_centred_weights(x) @ -np.log10(np.log2(np.asarray(ns, dtype=float)))))


def per_decade(samples: Samples, level: float = LEVEL) -> Result:
    """The factor per tenfold N of t / (N log2 N) over the N in `samples` (at least two, all
    >= 2), per process and combined over the processes they share."""
    ns = sorted(samples)
    if len(ns) < 2 or ns[0] < 2:
        raise ValueError("a slope needs two or more N, each at least 2")
    x = np.log10(np.asarray(ns, dtype=float))
    w = _centred_weights(x)
    g = np.log10(nlogn(ns))

    def factor(*ts: np.ndarray) -> np.ndarray:
        s = sum(wi * (np.log10(t) - gi) for wi, t, gi in zip(w, ts, g))
        return np.power(10.0, s)

    return combined([samples[n] for n in ns], factor, level)


def _observations(samples: Samples) -> tuple[np.ndarray, np.ndarray]:
    """Every process's median at every N, as (N, value) arrays."""
    ns, ys = [], []
    for n in sorted(samples):
        m = process_medians(samples[n])
        ns += [float(n)] * len(m)
        ys += list(m.to_numpy())
    return np.asarray(ns), np.asarray(ys)


@dataclass(frozen=True)
class NLogNFit:
    a: float       # seconds per N lg2 N
    a_lo: float
    a_hi: float
    b: float       # seconds per N
    b_lo: float
    b_hi: float
    f_p: float     # F test of the a term against t = b·N alone
    ratios: dict[int, float]  # N -> t / fit (geometric mean over processes); NaN where fit <= 0

    def at(self, n: float) -> float:
        return float(self.a * nlogn(n) + self.b * n)


def nlogn_fit(samples: Samples, level: float = LEVEL, over: list[int] | None = None) -> NLogNFit:
    """The fit on the N in `over` (default: all); ratios at every N in `samples`."""
    fit_ns = sorted(over if over is not None else samples)
    if len(fit_ns) < 2:
        raise ValueError("the fit needs two or more N")
    n, t = _observations({k: samples[k] for k in fit_ns})
    w = 1.0 / t ** 2
    full = sm.WLS(t, np.column_stack([nlogn(n), n]), weights=w).fit()
    alone = sm.WLS(t, n[:, None], weights=w).fit()
    ci = full.conf_int(alpha=1.0 - level)
    p = float(full.compare_f_test(alone)[1]) if full.df_resid > 0 else math.nan
    a, b = (float(v) for v in full.params)
    ratios = {}
    for k in sorted(samples):
        fitted = a * float(nlogn(k)) + b * k
        m = process_medians(samples[k]).to_numpy()
        ratios[k] = float(np.exp(np.mean(np.log(m / fitted)))) if fitted > 0 else math.nan
    return NLogNFit(a, float(ci[0][0]), float(ci[0][1]), b, float(ci[1][0]), float(ci[1][1]),
                    p, ratios)


@dataclass(frozen=True)
class LinearFit:
    intercept: float
    intercept_lo: float
    intercept_hi: float
    slope: float
    slope_lo: float
    slope_hi: float


def linear_fit(samples: Samples, level: float = LEVEL) -> LinearFit:
    """y = c + s·N over every process's median at every N (two or more N)."""
    if len(samples) < 2:
        raise ValueError("a line needs two or more N")
    n, y = _observations(samples)
    fit = sm.OLS(y, sm.add_constant(n)).fit()
    c, s = (float(v) for v in fit.params)
    if fit.df_resid > 0:
        ci = fit.conf_int(alpha=1.0 - level)
        return LinearFit(c, float(ci[0][0]), float(ci[0][1]), s, float(ci[1][0]),
                         float(ci[1][1]))
    return LinearFit(c, math.nan, math.nan, s, math.nan, math.nan)
