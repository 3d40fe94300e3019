"""Frames done, from the tasks to the driver's ``progress(n)``, exact across retries.

Tasks send cumulative counts, tagged with their run's id, to a small actor; the driver polls it.
A retried sequence counts its frames again from the start (those found on disk first), so a
sequence's progress is the best of its runs, never their sum: each frame is reported once.
"""

from __future__ import annotations

import time
from collections.abc import Callable


class Tracker:
    """The actor: per sequence, the most frames any run of it has reported, and how many runs began."""

    def __init__(self) -> None:
        self._runs: dict[tuple[int, str], int] = {}
        self._best: dict[int, int] = {}
        self._started: dict[int, int] = {}

    def started(self, index: int) -> None:
        self._started[index] = self._started.get(index, 0) + 1

    def frames(self, index: int, run: str, total: int) -> None:
        key = (index, run)
        self._runs[key] = max(self._runs.get(key, 0), total)  # messages may arrive out of order
        self._best[index] = max(self._best.get(index, 0), self._runs[key])

    def snapshot(self) -> tuple[dict[int, int], dict[int, int]]:
        return dict(self._best), dict(self._started)


class Sender:
    """A task's side: ``report(n)`` for run_sequence, sending at most every ``interval`` seconds."""

    def __init__(self, tracker, index: int, run: str, interval: float = 0.5):
        self._tracker, self._index, self._run, self._interval = tracker, index, run, interval
        self.total = 0
        self._sent_at = 0.0

    def __call__(self, n: int) -> None:
        self.total += n
        now = time.monotonic()
        if now - self._sent_at >= self._interval:
            self.flush()
            self._sent_at = now

    def flush(self) -> None:
        self._tracker.frames.remote(self._index, self._run, self.total)  # fire and forget


class Shown:
    """The driver's side: turns the tracker's per-sequence bests into increments for ``progress``."""

    def __init__(self, report: Callable[[int], None]):
        self._report = report
        self._shown: dict[int, int] = {}

    def update(self, index: int, frames: int) -> None:
        delta = frames - self._shown.get(index, 0)
        if delta > 0:
            self._shown[index] = frames
            self._report(delta)

    def update_all(self, best: dict[int, int]) -> None:
        for index, frames in best.items():
            self.update(index, frames)
