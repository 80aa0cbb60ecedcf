"""Intervals for a family of paired comparisons (one per N, say) that share one variance.

With two or three processes a comparison's own t interval has one or two degrees of freedom
(t at 99% is 64 and 10), so on its own it can decide only large effects. The comparisons of a
family are the same measurement at different sizes, timed in the same processes, so they can
borrow strength: the one-way ANOVA of their per-process log ratios (statsmodels OLS, one mean
a comparison) pools their within-comparison variance, with sum(P_j - 1) degrees of freedom.

Pooling is sound only when the comparisons' variances are alike and their processes are
independent of one another, so the family pools only when neither is contradicted at 5%:
Bartlett's test of equal variances (scipy), and the F test of a process effect shared by the
comparisons (the additive model log ratio ~ comparison + process against comparison alone: a
process whose layout favours one variant at every N would make its comparisons move together,
and their pooled degrees of freedom would overstate what is known). Otherwise, and for any
comparison that cannot be paired or whose processes agree exactly (a count), each comparison
keeps its own interval (analysis.stats.process_level)."""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, Sequence

import numpy as np
import pandas as pd
import statsmodels.api as sm
from scipy import stats as sps

from analysis.stats.process_level import (LEVEL, PROCESS, Estimate, Result, Statistic, combined,
                                          combined_logs, is_constant, paired_logs,
                                          process_medians, ratio)

ALPHA = 0.05  # the level at which a check contradicts pooling


@dataclass(frozen=True)
class Paired:
    """One comparison of a family: its statistic's log per process (indexed by process) when
    it is paired over two or more processes, else how to compute its own result at a level."""
    logs: pd.Series | None
    own: Callable[[float], Result]


def paired_ratio(variant: pd.Series, baseline: pd.Series) -> Paired:
    """variant / baseline, paired over the processes they share (process_level.ratio)."""
    return Paired(paired_logs(variant, baseline), lambda level: ratio(variant, baseline, level))


def paired_combined(samples: Sequence[pd.Series], statistic: Statistic) -> Paired:
    """statistic(*samples) per process over the processes all share (process_level.combined)."""
    logs = combined_logs([process_medians(s) for s in samples], statistic)
    if logs is not None and logs.size < 2:
        logs = None
    return Paired(logs, lambda level: combined(samples, statistic, level))


def _poolable(items: Sequence[Paired]) -> list[int]:
    return [i for i, p in enumerate(items)
            if p.logs is not None and not is_constant(p.logs.to_numpy())]


def _long(items: Sequence[Paired], which: list[int]) -> pd.DataFrame:
    return pd.concat([pd.DataFrame({"d": items[i].logs.to_numpy(), "comparison": str(i),
                                    PROCESS: items[i].logs.index.astype(str)}) for i in which],
                     ignore_index=True)


def _process_effect_p(long: pd.DataFrame) -> float:
    """p of 'no process effect shared by the comparisons'; NaN when it cannot be tested."""
    comparisons = pd.get_dummies(long["comparison"], dtype=float)
    processes = pd.get_dummies(long[PROCESS], drop_first=True, dtype=float)
    if processes.empty:
        return math.nan
    alone = sm.OLS(long["d"], comparisons).fit()
    both = sm.OLS(long["d"], pd.concat([comparisons, processes], axis=1)).fit()
    if both.df_resid < 1 or both.ssr <= 0:
        return math.nan
    return float(both.compare_f_test(alone)[1])


def pooling_checks(items: Sequence[Paired]) -> dict[str, float]:
    """The p-values of the checks behind pooling (NaN when a family is too small to check)."""
    which = _poolable(items)
    if len(which) < 2:
        return {"bartlett": math.nan, "process": math.nan}
    long = _long(items, which)
    bartlett = sps.bartlett(*[items[i].logs.to_numpy() for i in which]).pvalue
    return {"bartlett": float(bartlett), "process": _process_effect_p(long)}


def pools(items: Sequence[Paired]) -> bool:
    """Whether the family pools its variance: two or more comparisons to pool and no check
    contradicting it."""
    checks = pooling_checks(items)
    return not math.isnan(checks["bartlett"]) and all(
        math.isnan(p) or p >= ALPHA for p in checks.values())


def results(items: Sequence[Paired], level: float = LEVEL) -> list[Result]:
    """Each comparison's estimate at `level`: from the pooled variance when the family pools,
    else its own."""
    out = [p.own(level) for p in items]
    if not pools(items):
        return out
    which = _poolable(items)
    long = _long(items, which)
    fit = sm.OLS(long["d"], pd.get_dummies(long["comparison"], dtype=float)).fit()
    ci = fit.conf_int(alpha=1.0 - level)
    method = f"paired t over processes, variance pooled over {len(which)} comparisons " \
             f"(df {int(fit.df_resid)})"
    for i in which:
        key = str(i)
        mean, lo, hi = fit.params[key], ci.loc[key, 0], ci.loc[key, 1]
        out[i] = Result(Estimate(math.exp(mean), math.exp(lo), math.exp(hi)),
                        float(fit.pvalues[key]), method)
    return out


def estimates(items: Sequence[Paired], level: float = LEVEL) -> list[Estimate]:
    return [r.estimate for r in results(items, level)]
