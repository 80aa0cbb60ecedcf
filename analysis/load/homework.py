"""The homework's own numbers (../shared/homework.txt): its table and its machine. These are the
only typed-in numbers of the analysis; everything else comes from a results file."""
from __future__ import annotations

import pandas as pd

MACHINE = "jacoby"
MACHINE_DESCRIPTION = "MIPS R4400, 128 MB of main memory, gcc -O2 (the grad lab's \"jacoby\")"
TIMING = "whole-process times from the UNIX time command"

# spheres, preprocessing, ray tracing, total: as printed in the homework (seconds).
TABLE_TEXT = (
    (1, "0.001", "0.700", "0.701"),
    (10, "0.001", "1.443", "1.444"),
    (100, "0.002", "4.153", "4.155"),
    (1000, "0.011", "8.869", "8.880"),
    (10000, "0.123", "22.78", "22.90"),
    (100000, "1.430", "45.46", "46.89"),
    (500000, "9.168", "74.23", "83.40"),
)


def table() -> pd.DataFrame:
    """One row per N: n, build_seconds, trace_seconds, total_seconds (floats) and their texts."""
    rows = []
    for n, build, trace, total in TABLE_TEXT:
        rows.append({"n": n, "build_seconds": float(build), "trace_seconds": float(trace),
                     "total_seconds": float(total), "build_text": build, "trace_text": trace,
                     "total_text": total})
    return pd.DataFrame(rows)


# The homework does not say its image size; 512 x 512 is our assumption, the size its table is
# reproduced at. homework_table also traces other sizes (an `image` field).
IMAGE = 512


def at_homework_image(df: pd.DataFrame) -> pd.DataFrame:
    """The rows at the assumed image size: traces of IMAGE x IMAGE, and rows with no image."""
    if "image" not in df.columns:
        return df
    return df[df["image"].isna() | (df["image"] == IMAGE)]
