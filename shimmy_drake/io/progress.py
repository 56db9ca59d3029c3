"""A progress line on stderr for long sweeps (never on stdout, which may carry JSON)."""

import sys
import time

# Seconds between two updates of the line.
_INTERVAL = 0.5


# The progress lines left open (written without their newline), to be ended before any
# other message on the same stream.
_OPEN: set["Progress"] = set()


def end_lines() -> None:
    """End an unfinished progress line, so that the next message starts on its own line."""
    for progress in list(_OPEN):
        progress.stream.write("\n")
        progress.stream.flush()
        _OPEN.discard(progress)


class Progress:
    """``label: done/total (percent), elapsed, rate, time left`` rewritten in place on
    stderr, at most every half second, and once more when done (then the line ends).
    ``done``: what a resumed job had finished before (not counted in the rate)."""

    def __init__(self, label: str, total: int, stream=None, done: int = 0):
        self.label, self.total, self.done, self.initial = label, total, done, done
        self.stream = stream if stream is not None else sys.stderr
        self.start = self.last = time.perf_counter()

    def advance(self, count: int = 1) -> None:
        self.done += count
        now = time.perf_counter()
        finished = self.done >= self.total
        if not finished and now - self.last < _INTERVAL:
            return
        self.last = now
        elapsed = now - self.start
        rate = (self.done - self.initial) / elapsed if elapsed > 0.0 else 0.0
        left = f", {(self.total - self.done) / rate:.0f} s left" if rate > 0.0 else ""
        self.stream.write(f"\r{self.label}: {self.done}/{self.total} "
                          f"({100.0 * self.done / self.total:.0f} %), {elapsed:.1f} s, "
                          f"{rate:.3g}/s" + ("" if finished else left)
                          + ("\n" if finished else ""))
        self.stream.flush()
        if finished:
            _OPEN.discard(self)
        else:
            _OPEN.add(self)
