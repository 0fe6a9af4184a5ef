"""Progress of a long campaign on stderr: a tqdm bar on a terminal, plain periodic lines elsewhere.

A bar redrawn with carriage returns turns a CI log into one enormous line, so when stderr is not a
terminal the same figures (done, rate, time left) come as a line when the first item is done, then
at most every ``every`` seconds, and at the end. ``quiet`` says nothing at all.
"""
from __future__ import annotations

import sys
import time
from typing import TextIO


class Progress:
    """A ``progress(done, total)`` callback for campaigns (one per campaign step).

    Parameters
    ----------
    what : str
        What is counted ("episodes", "demos").
    quiet : bool
        Say nothing.
    stream : file, optional
        Where to write (stderr by default).
    every : float
        Seconds between lines when ``stream`` is not a terminal.
    """

    def __init__(self, what: str = "episodes", quiet: bool = False, stream: TextIO | None = None, every: float = 30.0):
        self.what = what
        self.quiet = quiet
        self.stream = stream or sys.stderr
        self.every = every
        self._bar = None
        self._start = self._last = time.perf_counter()  # the campaign step starts when its progress is made

    @property
    def terminal(self) -> bool:
        return bool(getattr(self.stream, "isatty", lambda: False)())

    def __call__(self, done: int, total: int) -> None:
        if self.quiet or total <= 0:
            return
        now = time.perf_counter()
        if self.terminal:
            self._tick_bar(done, total)
        elif done == 1 or done >= total or now - self._last >= self.every:  # the first says it has begun
            self._last = now
            self.stream.write(self.line(done, total, now - self._start) + "\n")
            self.stream.flush()

    def _tick_bar(self, done: int, total: int) -> None:
        from tqdm import tqdm

        if self._bar is None or self._bar.total != total:
            self.close()
            self._bar = tqdm(total=total, unit=self.what.rstrip("s") or self.what, desc=self.what, file=self.stream,
                             dynamic_ncols=True)
        self._bar.update(done - self._bar.n)
        if done >= total:
            self.close()

    def line(self, done: int, total: int, elapsed: float) -> str:
        """``"37/120 episodes, 1.9 per min, 19 min so far, 44 min left"`` (the rate over the run so far)."""
        per_second = done / elapsed if elapsed > 0 else 0.0
        tail = "done" if done >= total else (f"{_duration((total - done) / per_second)} left" if per_second else "starting")
        return f"{done}/{total} {self.what}, {60 * per_second:.1f} per min, {_duration(elapsed)} so far, {tail}"

    def close(self) -> None:
        if self._bar is not None:
            self._bar.close()
            self._bar = None


def _duration(seconds: float) -> str:
    return f"{seconds / 60:.0f} min" if seconds >= 90 else f"{seconds:.0f} s"
