"""analysis.tune_cutoff: the cutoff choice and the tuned.json it writes."""
from __future__ import annotations

import json

import numpy as np
import pandas as pd

from analysis import tune_cutoff
from analysis.conftest import QUICK


def _frame(centres: dict[int, float], reps: int = 9, spread: float = 0.001) -> pd.DataFrame:
    rng = np.random.Generator(np.random.PCG64(7))
    rows = []
    for n, scale in ((10000, 1.0), (100000, 12.0)):
        for c, centre in centres.items():
            for r in range(reps):
                rows.append({"family": "BM_Build", "n": n, "cutoff": c,
                             "seconds": scale * centre * (1 + spread * rng.standard_normal())})
    return pd.DataFrame(rows)


def test_a_clear_winner_stands_alone():
    choice = tune_cutoff.choose_cutoff(_frame({4: 1.10, 8: 1.00, 16: 1.05, 32: 1.20}))
    assert choice["cutoff"] == 8
    assert choice["indistinguishable"] == [8]
    assert choice["n"] == [10000, 100000]
    assert all(not e["indistinguishable"] for e in choice["evidence"])


def test_equal_cutoffs_are_indistinguishable():
    choice = tune_cutoff.choose_cutoff(_frame({8: 1.0, 12: 1.0, 64: 1.5}, spread=0.02))
    assert choice["cutoff"] in (8, 12)
    assert choice["indistinguishable"] == [8, 12]


def test_main_writes_tuned_json(tmp_path, capsys):
    out = tmp_path / "tuned.json"
    assert tune_cutoff.main([str(QUICK / "insertion_cutoff.json"), "--out", str(out)]) == 0
    data = json.loads(out.read_text())
    assert data["bvhlab_schema"] == "1" and data["kind"] == "tuned_cutoff"
    assert isinstance(data["cutoff"], int) and data["cutoff"] in data["indistinguishable"]
    assert "cutoff" in capsys.readouterr().out
    assert [p.name for p in tmp_path.iterdir()] == ["tuned.json"]


def test_main_on_a_bad_file_writes_nothing(tmp_path, capsys):
    bad = tmp_path / "insertion_cutoff.json"
    bad.write_text("{")
    assert tune_cutoff.main([str(bad)]) == 1
    assert not (tmp_path / "tuned.json").exists()
    err = capsys.readouterr().err.strip()
    assert err.startswith("tune_cutoff: ") and str(bad) in err and "\n" not in err
