"""Shared test helpers: the checked-in fixtures, copied where a test may change them."""
from __future__ import annotations

import shutil
from pathlib import Path

import pytest

FIXTURES = Path(__file__).resolve().parent / "fixtures"
RESULTS = FIXTURES / "results"
QUICK = RESULTS / "vm" / "quick"
TINY = FIXTURES / "tiny"
# The experiment files cut to what the trimmed fixtures hold (make_fixtures.py writes them).
EXPERIMENTS = FIXTURES / "experiments"


@pytest.fixture
def results_copy(tmp_path: Path) -> Path:
    """A writable copy of fixtures/results."""
    dst = tmp_path / "results"
    shutil.copytree(RESULTS, dst)
    return dst
