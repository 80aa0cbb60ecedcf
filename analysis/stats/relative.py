"""A table of variants against a named baseline: each variant's median with its interval, its
ratio to the baseline's median with a bootstrap interval, and the Mann-Whitney p."""
from __future__ import annotations

import numpy as np
import pandas as pd

from analysis.stats.hypothesis_tests import mann_whitney
from analysis.stats.intervals import median_ci, ratio_ci


def relative(df: pd.DataFrame, by: list[str], variant: str, baseline: object,
             value: str = "seconds") -> pd.DataFrame:
    """For each group of `by` and each value of column `variant`: the median of `value` with its
    interval, and its ratio to the baseline's median (interval, Mann-Whitney p)."""
    rows = []
    groups = df.groupby(by if len(by) > 1 else by[0], sort=True) if by else [((), df)]
    for key, group in groups:
        key = key if isinstance(key, tuple) else (key,)
        base = group.loc[group[variant] == baseline, value]
        for name, sub in group.groupby(variant, sort=True):
            m = median_ci(sub[value])
            row = dict(zip(by, key))
            row.update({variant: name, "median": m.value, "lo": m.lo, "hi": m.hi,
                        "reps": int(sub[value].size)})
            if base.empty:
                row.update(ratio=np.nan, ratio_lo=np.nan, ratio_hi=np.nan, p=np.nan)
            else:
                r = ratio_ci(sub[value], base)
                row.update(ratio=r.value, ratio_lo=r.lo, ratio_hi=r.hi, p=mann_whitney(sub[value], base))
            rows.append(row)
    return pd.DataFrame(rows)
