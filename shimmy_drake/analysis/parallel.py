"""Threads for the batched eigenvalue work of maps and sweeps.

LAPACK's eigenvalue routines and numpy's array loops release the GIL, so a stack of state
matrices split into one contiguous part per thread is computed on all cores in one process;
each matrix's result does not depend on the part it is computed in.
"""

import os
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import ThreadPoolExecutor
from typing import Any

import numpy as np


def available_cores() -> int:
    """Cores this process may run on (the default number of threads)."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


class Workers:
    """A pool of ``threads`` threads (default: every available core); use with ``with``."""

    def __init__(self, threads: int | None = None):
        self.count = available_cores() if threads is None else max(1, int(threads))
        self._pool = ThreadPoolExecutor(self.count) if self.count > 1 else None

    def over(self, function: Callable[[np.ndarray], Any], items: Sequence | np.ndarray
             ) -> list:
        """``function`` of each of (at most) ``count`` contiguous parts of ``items``, in
        order."""
        parts = [part for part in np.array_split(np.asarray(items), self.count) if part.size]
        if self._pool is None or len(parts) < 2:
            return [function(part) for part in parts]
        return list(self._pool.map(function, parts))

    def each(self, function: Callable[[Any], Any], items: Sequence) -> Iterator:
        """``function`` of each item, in order, as the results come: every thread busy until
        the last item (no wait for the slowest part of a block)."""
        if self._pool is None:
            return (function(item) for item in items)
        return self._pool.map(function, items)

    def close(self) -> None:
        """Stop the threads (items not yet started are dropped)."""
        if self._pool is not None:
            self._pool.shutdown(cancel_futures=True)

    def __enter__(self) -> "Workers":
        return self

    def __exit__(self, *exception) -> None:
        self.close()
