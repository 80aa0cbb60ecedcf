"""Progress: the binary's lines parsed, estimates of the time left, and how often a log gets a line."""
from __future__ import annotations

import io
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
from progress import (LINE_INTERVAL, QUIET_LIMIT, Counts, RunProgress, clock, parse_counts,  # noqa: E402
                      run_seconds_left, seconds_left)


@pytest.mark.parametrize("line, counts", [
    ("timing 32 benchmarks x 3 repetitions, in random order\n", Counts(0, 96, 0, 32)),
    ("  [17/96 repetitions, 4/32 benchmarks done]\n", Counts(17, 96, 4, 32)),
    ("insertion_cutoff: verifying every variant before timing\n", None),
    ("  [17/96 repetitions]\n", None),
])
def test_the_binarys_lines_are_parsed(line: str, counts: Counts | None) -> None:
    assert parse_counts(line) == counts


def test_clock() -> None:
    assert [clock(s) for s in (0, 65.4, 3723)] == ["0:00", "1:05", "1:02:03"]


def test_the_time_left_follows_the_rate_so_far() -> None:
    assert seconds_left(Counts(0, 96, 0, 32), 10.0) is None
    assert seconds_left(Counts(24, 96, 0, 32), 30.0) == pytest.approx(90.0)
    # Current: 30 s gone, 90 left; one done in 60 s; two pending at the mean of 60 and 120.
    assert run_seconds_left(90.0, 30.0, [60.0], 2) == pytest.approx(90.0 + 2 * 90.0)
    assert run_seconds_left(None, 5.0, [], 3) is None
    assert run_seconds_left(None, 5.0, [60.0], 1) == pytest.approx(60.0)


class Clock:
    def __init__(self) -> None:
        self.t = 1000.0

    def __call__(self) -> float:
        return self.t


def test_a_log_gets_a_line_every_few_seconds_at_most_and_when_quiet() -> None:
    clock_, out = Clock(), io.StringIO()
    progress = RunProgress(["alpha", "beta"], out, now=clock_)
    progress.start("alpha (quick): a test")
    progress.line("timing 2 benchmarks x 50 repetitions, in random order\n")
    for done in range(1, 101):
        clock_.t += 0.1
        progress.line(f"  [{done}/100 repetitions, {done // 50}/2 benchmarks done]\n")
    status = [line for line in out.getvalue().splitlines() if line.startswith("   experiment")]
    assert len(status) == 1 + int(100 * 0.1 // LINE_INTERVAL)
    assert "\r" not in out.getvalue()
    clock_.t += QUIET_LIMIT
    progress.tick()
    assert out.getvalue().splitlines()[-1].startswith("   experiment 1 of 2, alpha: 100/100 repetitions")
    assert "(an estimate)" in out.getvalue().splitlines()[-1]
    progress.finish("wrote alpha.json")
    assert out.getvalue().splitlines()[-1].startswith(
        "== experiment 1 of 2, alpha: 100/100 repetitions, 2/2 benchmarks, 0:40; wrote alpha.json")
