"""The Markdown of a stats.relative() table: variants against a named baseline."""
from __future__ import annotations

from typing import Callable

import pandas as pd

from analysis.util import fmt

Formatter = Callable[[float, float, float], str]


def markdown(rel: pd.DataFrame, by: list[str], variant: str, baseline: object,
             value_label: str = "median [95% CI]", value_fmt: Formatter = fmt.seconds_ci,
             by_fmt: dict[str, Callable[[object], str]] | None = None) -> str:
    """Rows of stats.relative(): the groups, the variant, its median with interval, its ratio to
    the baseline with interval, the p-value of the same process-level t-test, and how many
    processes and repetitions the row has."""
    by_fmt = by_fmt or {}
    header = ["N" if c == "n" else c.replace("_", " ") for c in by] + [variant.replace("_", " "), value_label,
                                                  f"÷ {baseline}", "p (t-test)", "processes", "reps"]
    rows = []
    for r in rel.itertuples(index=False):
        d = r._asdict()
        row = [by_fmt.get(c, _default(c))(d[c]) for c in by]
        is_base = d[variant] == baseline
        row += [str(d[variant]), value_fmt(d["median"], d["lo"], d["hi"]),
                "1 (baseline)" if is_base else fmt.ratio_ci(d["ratio"], d["ratio_lo"], d["ratio_hi"]),
                "" if is_base else fmt.p_value(d["p"]), str(d["processes"]), str(d["reps"])]
        rows.append(row)
    return fmt.markdown_table(header, rows, align="l" * (len(by) + 1) + "rrrrr")


def _default(column: str) -> Callable[[object], str]:
    return fmt.count if column == "n" else str
