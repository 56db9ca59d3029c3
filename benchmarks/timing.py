"""Timing helpers shared by the benchmarks: the best of several runs, in one process."""

import time
from collections.abc import Callable, Sequence


def best_each(functions: Sequence[Callable[[], object]], repeat: int) -> list[float]:
    """The shortest wall time [s] of each function over ``repeat`` rounds, the functions
    taking turns within a round so that a change of machine load affects them alike."""
    times = [[] for _ in functions]
    for _ in range(repeat):
        for function, taken in zip(functions, times, strict=True):
            start = time.perf_counter()
            function()
            taken.append(time.perf_counter() - start)
    return [min(taken) for taken in times]


def best(function: Callable[[], object], repeat: int) -> float:
    """The shortest wall time [s] of ``repeat`` calls of ``function``."""
    return best_each([function], repeat)[0]
