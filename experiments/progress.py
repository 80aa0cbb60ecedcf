"""Progress of a whole measuring run on stderr: experiment k of n, the repetitions and
benchmarks its binary reports done, elapsed time and estimates of the time left.

The binary prints "timing B benchmarks x R repetitions" and then "[r/T repetitions, b/B
benchmarks done]" as each repetition ends (cpp/bench/progress_reporter.h). On a terminal one
status line is redrawn; elsewhere a line is written when the counts changed and a few seconds
have passed, or when nothing was said for a while, so a log stays short.
"""
from __future__ import annotations

import re
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from statistics import fmean
from typing import TextIO

TOTALS = re.compile(r"^timing (\d+) benchmarks x (\d+) repetitions\b")
COUNTS = re.compile(r"^\s*\[(\d+)/(\d+) repetitions, (\d+)/(\d+) benchmarks done\]\s*$")
LINE_INTERVAL = 5.0  # seconds between progress lines in a log
QUIET_LIMIT = 30.0  # seconds after which a log gets a line even if no count changed
REDRAW_INTERVAL = 1.0  # seconds between redraws of a terminal's status line


@dataclass(frozen=True)
class Counts:
    repetitions_done: int
    repetitions_total: int
    benchmarks_done: int
    benchmarks_total: int


def parse_counts(line: str) -> Counts | None:
    """The counts a line of the binary's stderr states, or None if it states none."""
    if m := COUNTS.match(line):
        return Counts(*(int(g) for g in m.groups()))
    if m := TOTALS.match(line):
        benchmarks, repetitions = int(m.group(1)), int(m.group(2))
        return Counts(0, benchmarks * repetitions, 0, benchmarks)
    return None


def clock(seconds: float) -> str:
    """1:05, or 1:02:03 past an hour."""
    minutes, secs = divmod(int(round(seconds)), 60)
    hours, minutes = divmod(minutes, 60)
    return f"{hours}:{minutes:02d}:{secs:02d}" if hours else f"{minutes}:{secs:02d}"


def seconds_left(counts: Counts, timing_seconds: float) -> float | None:
    """The experiment's time left at the rate its repetitions have finished so far."""
    if counts.repetitions_done == 0 or timing_seconds <= 0:
        return None
    rate = counts.repetitions_done / timing_seconds
    return (counts.repetitions_total - counts.repetitions_done) / rate


def run_seconds_left(current_left: float | None, current_elapsed: float,
                     done_durations: list[float], pending: int) -> float | None:
    """The whole run's time left: the current experiment's, and each pending one taking as long
    as the experiments so far took on average (the current one by its own estimate)."""
    durations = list(done_durations)
    if current_left is not None:
        durations.append(current_elapsed + current_left)
    if not durations or (current_left is None and pending == 0):
        return None
    return (current_left or 0.0) + pending * fmean(durations)


@dataclass
class RunProgress:
    names: list[str]
    stream: TextIO
    now: Callable[[], float] = time.monotonic
    run_start: float = field(init=False)
    index: int = field(default=0, init=False)
    durations: list[float] = field(default_factory=list, init=False)
    counts: Counts | None = field(default=None, init=False)
    experiment_start: float = field(default=0.0, init=False)
    timing_start: float | None = field(default=None, init=False)
    last_said: float = field(default=0.0, init=False)
    last_progress: float = field(default=float("-inf"), init=False)
    said_counts: Counts | None = field(default=None, init=False)
    status_shown: bool = field(default=False, init=False)

    def __post_init__(self) -> None:
        self.run_start = self.now()
        self.last_said = self.run_start

    @property
    def terminal(self) -> bool:
        return self.stream.isatty()

    def say(self, text: str) -> None:
        """A line of its own, above the status line on a terminal."""
        self._clear_status()
        self.stream.write(text.rstrip("\n") + "\n")
        self.stream.flush()
        self.last_said = self.now()
        if self.terminal and self.counts is not None:
            self._draw(self.last_said)

    def start(self, description: str) -> None:
        self.index += 1
        self.counts, self.timing_start, self.said_counts = None, None, None
        self.experiment_start = self.now()
        self.say(f"== experiment {self.index} of {len(self.names)}, {description}")

    def line(self, text: str) -> None:
        """A line of the binary's stderr: counts update the status, anything else is passed on."""
        counts = parse_counts(text)
        if counts is None:
            self.say(text)
            return
        if self.timing_start is None:
            self.timing_start = self.now()
        self.counts = counts
        self.tick()

    def tick(self) -> None:
        """Called every second or so, and on each count: writes the status if it is due."""
        t = self.now()
        if self.terminal:
            if self.counts is not None and t - self.last_progress >= REDRAW_INTERVAL:
                self._draw(t)
        elif (self.counts != self.said_counts and t - self.last_progress >= LINE_INTERVAL) or \
                t - self.last_said >= QUIET_LIMIT:
            self.say(self.status(t))
            self.last_progress, self.said_counts = t, self.counts

    def finish(self, outcome: str) -> None:
        elapsed = self.now() - self.experiment_start
        self.durations.append(elapsed)
        done = ""
        if self.counts is not None:
            c = self.counts
            done = (f"{c.repetitions_done}/{c.repetitions_total} repetitions, "
                    f"{c.benchmarks_done}/{c.benchmarks_total} benchmarks, ")
        self.counts = None
        self.say(f"== experiment {self.index} of {len(self.names)}, {self.names[self.index - 1]}: "
                 f"{done}{clock(elapsed)}; {outcome}")

    def status(self, t: float) -> str:
        name = self.names[self.index - 1]
        elapsed = t - self.experiment_start
        head = f"   experiment {self.index} of {len(self.names)}, {name}: "
        left = None
        if self.counts is None:
            head += "preparing"
        else:
            c = self.counts
            left = seconds_left(c, t - (self.timing_start or t))
            head += (f"{c.repetitions_done}/{c.repetitions_total} repetitions, "
                     f"{c.benchmarks_done}/{c.benchmarks_total} benchmarks")
        head += f"; {clock(elapsed)} elapsed" + (f", about {clock(left)} left" if left is not None else "")
        whole = run_seconds_left(left, elapsed, self.durations, len(self.names) - self.index)
        tail = f"; whole run {clock(t - self.run_start)} elapsed"
        if whole is not None:
            tail += f", about {clock(whole)} left (an estimate)"
        return head + tail

    def _draw(self, t: float) -> None:
        self.stream.write("\r\033[K" + self.status(t))
        self.stream.flush()
        self.status_shown, self.last_progress = True, t

    def clear(self) -> None:
        """Takes a terminal's status line away, before a message that ends the run."""
        self._clear_status()

    def _clear_status(self) -> None:
        if self.status_shown:
            self.stream.write("\r\033[K")
            self.status_shown = False
