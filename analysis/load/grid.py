"""Checks a results file against its experiment file: every N and every named value the run
asked for was measured.

A run's arguments are the experiment file's profile and, for every list the profile leaves out,
the binary's default (every registered variant, usually), which the binary records in its
results' context as `bvhlab_args`. They hold `spheres` (the N) and value lists (`builders`,
`cutoffs`, `slabs`, ...; field `cutoff` for `cutoffs`). `<value>_max_spheres: [L]` measures the
configurations holding `<value>` only up to L; `<list>_max_spheres: [L]`, for a value list
`<list>` of the arguments, measures those holding any of its values but the first only up to L
(`images`: the first size at every N); another `..._up_to: [L]` lets any configuration stop at
L. Every other configuration is measured at every N. A family that holds only the first value
of a list (BM_BoxTestTwice: the homework's box test) is one fixed configuration of it; every
other family holding the field has every value asked.
"""
from __future__ import annotations

from pathlib import Path

import pandas as pd

from analysis.load.errors import LoadError
from analysis.load.names import field_text, name_with, parse_name

SIZES = "spheres"
NAMED_LIMIT = "_max_spheres"
ANY_LIMIT = "_up_to"


def field_of(arg: str, columns: set[str]) -> str | None:
    if arg in columns:
        return arg
    if arg.endswith("s") and arg[:-1] in columns:
        return arg[:-1]
    return None


def _limits(args: dict) -> tuple[dict[str, int], list[int]]:
    named: dict[str, int] = {}
    for key, limit in args.items():
        if not key.endswith(NAMED_LIMIT):
            continue
        value = key.removesuffix(NAMED_LIMIT)
        listed = args.get(value)
        if value != SIZES and isinstance(listed, list) and len(listed) > 1:
            named.update({str(v): int(limit[0]) for v in listed[1:]})
        else:
            named[value] = int(limit[0])
    anywhere = [int(v[0]) for k, v in args.items() if k.endswith(ANY_LIMIT)]
    return named, anywhere


def _allowed(values: set[str], sizes: list[int], named: dict[str, int],
             anywhere: list[int]) -> list[list[int]]:
    """The N lists a configuration holding these field values may have been measured at."""
    bounds = [limit for value, limit in named.items() if value in values]
    if bounds:
        return [[s for s in sizes if s <= min(bounds)]]
    return [sizes] + [[s for s in sizes if s <= limit] for limit in anywhere]


def _check_sizes(path: Path, df: pd.DataFrame, args: dict) -> None:
    sizes = sorted(int(s) for s in args[SIZES])
    named, anywhere = _limits(args)
    with_n = df[df["n"].notna()] if "n" in df else df.iloc[0:0]
    extra = sorted(set(int(n) for n in with_n["n"]) - set(sizes))
    if extra:
        name = with_n.loc[with_n["n"] == extra[0], "name"].iloc[0]
        raise LoadError(f"{path}: benchmark {name} measures N = {extra[0]}, which the experiment "
                        f"file's {SIZES} do not list")
    for name, group in with_n.groupby(with_n["name"].map(lambda x: name_with(x, {"n": "*"})), sort=False):
        have = sorted(set(int(n) for n in group["n"]))
        _, fields = parse_name(group["name"].iloc[0])
        values = {field_text(v) for k, v in fields.items() if k != "n"}
        allowed = _allowed(values, sizes, named, anywhere)
        if have in allowed:
            continue
        want = min(allowed, key=lambda a: len(set(a) ^ set(have)))
        missing = [s for s in want if s not in have]
        template = group["name"].iloc[0]
        if missing:
            raise LoadError(f"{path}: benchmark {name_with(template, {'n': missing[0]})} missing")
        raise LoadError(f"{path}: benchmark {name_with(template, {'n': have[-1]})} is measured "
                        "beyond the N its experiment file allows")


def _check_values(path: Path, df: pd.DataFrame, args: dict) -> None:
    columns = set(df.columns)
    for arg, wanted in args.items():
        field = field_of(arg, columns - {"n"}) if arg != SIZES else None
        if field is None:
            continue
        for family, group in df[df[field].notna()].groupby("family", sort=False):
            have = {field_text(v) for v in group[field]}
            if len(have) == 1 and len(wanted) > 1 and str(wanted[0]) in have:
                continue  # a family at the first value only: one fixed configuration of it
            for value in wanted:
                if str(value) not in have:
                    template = group["name"].iloc[0]
                    raise LoadError(f"{path}: benchmark {name_with(template, {field: value})} missing")


def check_grid(path: Path, df: pd.DataFrame, args: dict) -> None:
    """Raises LoadError naming the first benchmark the experiment file asks for and lacks."""
    _check_values(path, df, args)
    if SIZES in args:
        _check_sizes(path, df, args)
