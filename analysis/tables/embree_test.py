"""The Embree table's account of the builds' memory."""

from __future__ import annotations

import pandas as pd

from analysis.tables import embree as table_embree


def _builds(rows: list[tuple[str, int, float, float]]) -> pd.DataFrame:
    return pd.DataFrame([{"family": "BM_Build", "builder": b, "n": n, "host_minor_faults": f,
                          "host_fresh_pages_mib": m} for b, n, f, m in rows])


def test_build_memory_gives_each_builders_median_at_the_largest_n() -> None:
    df = _builds([("embree_medium", 10, 900, 0), ("embree_medium", 100, 3, 0),
                  ("embree_medium", 100, 17, 0), ("embree_medium", 100, 5, 0),
                  ("sah_hybrid", 100, 0, 0), ("sah_hybrid", 100, 80, 250),
                  ("sah_hybrid", 100, 2, 0)])
    assert table_embree.build_memory(df) == (
        "median page faults a build repetition at N = 100: embree_medium 5, "
        "sah_hybrid 2 (0 MiB fresh)")


def test_build_memory_is_empty_without_fault_counts() -> None:
    assert table_embree.build_memory(None) == ""
    no_faults = _builds([("sah_hybrid", 100, 0, 0)]).drop(columns="host_minor_faults")
    assert table_embree.build_memory(no_faults) == ""
