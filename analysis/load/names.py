"""Benchmark names: 'BM_Build/builder:homework/n:10/manual_time' <-> a family and its fields."""
from __future__ import annotations

TIMING_SUFFIXES = ("manual_time", "real_time", "process_time")


def _number(text: str) -> int | float | str:
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def parse_name(name: str) -> tuple[str, dict[str, int | float | str]]:
    """'BM_Build/builder:homework/n:10/manual_time' -> ('BM_Build', {'builder': 'homework', 'n': 10})."""
    family, *parts = name.split("/")
    fields: dict[str, int | float | str] = {}
    for part in parts:
        if part in TIMING_SUFFIXES:
            continue
        key, sep, value = part.partition(":")
        if not sep:
            raise ValueError(f"segment '{part}' is not key:value")
        fields[key] = _number(value)
    return family, fields


def strip_timing(name: str) -> str:
    for suffix in TIMING_SUFFIXES:
        name = name.removesuffix(f"/{suffix}")
    return name


def field_text(value: object) -> str:
    """A field's value as it is written in a name: 1000, not 1000.0 (a column mixing families
    holds NaN for the family without the field, so its numbers are floats)."""
    if isinstance(value, float) and value.is_integer():
        return str(int(value))
    return str(value)


def name_with(template: str, values: dict) -> str:
    """The template's name with some fields replaced: names a benchmark that is missing."""
    family, fields = parse_name(template)
    fields.update({k: field_text(v) for k, v in values.items()})
    return "/".join([family] + [f"{k}:{v}" for k, v in fields.items()])
