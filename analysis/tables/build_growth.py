"""reports/tables/build_growth.md: the homework's build in each memory mode against N: median
[95% CI], the time per N·lg2 N, and the ratio to that mode's fit t = a·N lg2 N + b·N (weights
1/t², fitted at N >= claims.scaling.N_FIT_MIN; below it in parentheses, the fit extrapolated)."""
from __future__ import annotations

import math

import pandas as pd

from analysis import stats
from analysis.claims.scaling import N_FIT_MIN, fit_range, samples
from analysis.stats import growth
from analysis.util import fmt

NAME = "build_growth"
MODES = ("cold", "warm")


def table(df: pd.DataFrame) -> pd.DataFrame:
    """One row per mode and N: n, mode, median, lo, hi, per_nlogn (seconds per N lg2 N; NaN at
    N = 1), ratio (t / fit; NaN without a fit), fitted (N in the fit), a, b (the mode's fit)."""
    rows = []
    for mode in (m for m in MODES if (df["mode"] == m).any()):
        s = samples(df, mode)
        over = fit_range(s)
        fit = growth.nlogn_fit(s, over=over) if len(over) >= 2 else None
        for n in sorted(s):
            e = stats.median_ci(s[n])
            rows.append({"n": n, "mode": mode, "median": e.value, "lo": e.lo, "hi": e.hi,
                         "per_nlogn": e.value / float(growth.nlogn(n)) if n >= 2 else math.nan,
                         "ratio": fit.ratios[n] if fit else math.nan, "fitted": n in over,
                         "a": fit.a if fit else math.nan, "b": fit.b if fit else math.nan})
    return pd.DataFrame(rows)


def _ratio(r) -> str:
    if math.isnan(r.ratio):
        return "–"
    return fmt.ratio(r.ratio) if r.fitted else f"({fmt.ratio(r.ratio)})"


def _per(r) -> str:
    return "–" if math.isnan(r.per_nlogn) else f"{fmt.sig(r.per_nlogn * 1e9)} ns"


def markdown(t: pd.DataFrame) -> str:
    modes = [m for m in MODES if m in set(t["mode"])]
    header = ["N"]
    for m in modes:
        header += [f"{m} build", f"{m} ÷ (N lg N)", f"{m} ÷ fit"]
    rows = []
    for n, g in t.groupby("n", sort=True):
        by = {r.mode: r for r in g.itertuples()}
        row = [fmt.count(n)]
        for m in modes:
            r = by.get(m)
            row += ["–"] * 3 if r is None else [fmt.seconds_ci(r.median, r.lo, r.hi), _per(r),
                                                _ratio(r)]
        rows.append(row)
    note = (f"\nFit at N >= {fmt.count(N_FIT_MIN)}; in parentheses, the fit extrapolated below "
            "it (not judged).\n")
    return fmt.markdown_table(header, rows) + note
