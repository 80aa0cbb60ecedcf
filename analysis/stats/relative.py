"""A table of variants against a named baseline: each variant's process-level estimate with its
interval, its ratio to the baseline with its interval, and the p-value of the same test."""
from __future__ import annotations

import numpy as np
import pandas as pd

from analysis.stats.process_level import one, process_medians, ratio


def relative(df: pd.DataFrame, by: list[str], variant: str, baseline: object,
             value: str = "seconds") -> pd.DataFrame:
    """For each group of `by` and each value of column `variant`: the estimate of `value` with
    its interval, and its ratio to the baseline (interval, p); `reps` counts repetitions and
    `processes` the processes they came from."""
    rows = []
    groups = df.groupby(by if len(by) > 1 else by[0], sort=True) if by else [((), df)]
    for key, group in groups:
        key = key if isinstance(key, tuple) else (key,)
        base = group.loc[group[variant] == baseline, value]
        for name, sub in group.groupby(variant, sort=True):
            m = one(sub[value]).estimate
            row = dict(zip(by, key))
            row.update({variant: name, "median": m.value, "lo": m.lo, "hi": m.hi,
                        "reps": int(sub[value].size),
                        "processes": int(process_medians(sub[value]).size)})
            if base.empty:
                row.update(ratio=np.nan, ratio_lo=np.nan, ratio_hi=np.nan, p=np.nan)
            else:
                r = ratio(sub[value], base)
                row.update(ratio=r.estimate.value, ratio_lo=r.estimate.lo,
                           ratio_hi=r.estimate.hi, p=r.p)
            rows.append(row)
    return pd.DataFrame(rows)
