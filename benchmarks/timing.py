"""Timing helper shared by the benchmarks: the best of several runs, in one process."""

import time
from collections.abc import Callable


def best(function: Callable[[], object], repeat: int) -> float:
    """The shortest wall time [s] of ``repeat`` calls of ``function``."""
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return min(times)
