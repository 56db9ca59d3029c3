"""A progress line on stderr for long sweeps (never on stdout, which may carry JSON)."""

import sys
import time

# Seconds between two updates of the line.
_INTERVAL = 0.5


class Progress:
    """``label: done/total (percent), elapsed`` rewritten in place on stderr, at most every
    half second, and once more when done."""

    def __init__(self, label: str, total: int, stream=None):
        self.label, self.total, self.done = label, total, 0
        self.stream = stream if stream is not None else sys.stderr
        self.start = self.last = time.perf_counter()

    def advance(self, count: int = 1) -> None:
        self.done += count
        now = time.perf_counter()
        finished = self.done >= self.total
        if not finished and now - self.last < _INTERVAL:
            return
        self.last = now
        self.stream.write(f"\r{self.label}: {self.done}/{self.total} "
                          f"({100.0 * self.done / self.total:.0f} %), {now - self.start:.1f} s"
                          + ("\n" if finished else ""))
        self.stream.flush()
