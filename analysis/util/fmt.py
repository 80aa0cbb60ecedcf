"""How numbers are written in tables and sentences: one place, so tests can trace them."""
from __future__ import annotations

import math
from typing import Sequence

UNITS = ((1.0, "s"), (1e-3, "ms"), (1e-6, "µs"), (1e-9, "ns"))


def sig(x: float, digits: int = 3) -> str:
    """x to `digits` significant digits, without exponent for everyday magnitudes."""
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "–"
    if x == 0:
        return "0"
    magnitude = math.floor(math.log10(abs(x)))
    if magnitude < -4:
        return f"{x:.{digits - 1}e}"
    decimals = max(0, digits - 1 - magnitude)
    text = f"{x:.{decimals}f}"
    if magnitude >= digits:
        text = f"{round(x, digits - 1 - magnitude):.0f}"
    return text


def unit_for(x: float) -> tuple[float, str]:
    for scale, name in UNITS:
        if abs(x) >= scale:
            return scale, name
    return UNITS[-1]


def seconds(x: float, digits: int = 3) -> str:
    """17.21e-3 -> '17.2 ms'."""
    if x is None or math.isnan(x):
        return "–"
    scale, name = unit_for(x)
    return f"{sig(x / scale, digits)} {name}"


def seconds_ci(value: float, lo: float, hi: float, digits: int = 3) -> str:
    """'17.2 ms [17.1, 17.4]': the interval in the value's unit."""
    if value is None or math.isnan(value):
        return "–"
    scale, name = unit_for(value)
    return f"{sig(value / scale, digits)} {name} [{sig(lo / scale, digits)}, {sig(hi / scale, digits)}]"


def _ratio_text(x: float, near_one: bool, digits: int) -> str:
    if math.isnan(x):
        return "–"
    return f"{x:.{digits}f}" if near_one else sig(x, digits)


def ratio(value: float, digits: int = 3) -> str:
    """Near 1 with three decimals (1.014×), so an interval just clear of 1 never prints as 1.00."""
    if value is None or math.isnan(value):
        return "–"
    return f"{_ratio_text(value, 0.9 <= abs(value) < 1.1, digits)}×"


def ratio_ci(value: float, lo: float, hi: float, digits: int = 3) -> str:
    if value is None or math.isnan(value):
        return "–"
    near = 0.9 <= abs(value) < 1.1
    return (f"{_ratio_text(value, near, digits)}× [{_ratio_text(lo, near, digits)}, "
            f"{_ratio_text(hi, near, digits)}]")


def percent(value: float, digits: int = 3) -> str:
    return "–" if value is None or math.isnan(value) else f"{sig(100.0 * value, digits)}%"


def percent_ci(value: float, lo: float, hi: float, digits: int = 3) -> str:
    if value is None or math.isnan(value):
        return "–"
    return f"{sig(100 * value, digits)}% [{sig(100 * lo, digits)}, {sig(100 * hi, digits)}]"


def number(x: float) -> str:
    """An integral value without decimals (50), else three significant digits."""
    return str(int(x)) if float(x).is_integer() else sig(x)


def count(n: float) -> str:
    """100000 -> '100,000'; 1e7 -> '10,000,000'; NaN (not defined for the row) -> '–'."""
    return "–" if math.isnan(n) else f"{int(n):,}"


def p_value(p: float) -> str:
    if p is None or math.isnan(p):
        return "–"
    return "< 0.001" if p < 0.001 else f"{p:.3f}"


def markdown_table(header: Sequence[str], rows: Sequence[Sequence[str]],
                   align: str | None = None) -> str:
    """A GitHub-flavoured Markdown table; align is one letter per column (l, r)."""
    align = align or "l" + "r" * (len(header) - 1)
    rule = ["---:" if a == "r" else ":---" for a in align]
    lines = ["| " + " | ".join(header) + " |", "| " + " | ".join(rule) + " |"]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines) + "\n"
