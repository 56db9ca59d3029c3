"""Grids of any number of parameter axes: the linear eigenvalues at every point, as ``map``
computes them for two (largest real part, monotonic instability, amplitude ratio and
frequency of the least damped oscillatory root).

Axes are (speed, *the study's axes*) unless speed is one of them. A chunk is a product
block: fixed values of all axes but the last two, a run of values of the second last and
every value of the last, so that :class:`~shimmy_drake.analysis.state_space.StateMatrixGrid`
evaluates each piece only along the axes that change it.
"""

import dataclasses
import math
from pathlib import Path

import numpy as np

from shimmy_drake.studies.execution import Plan
from shimmy_drake.studies.store import ChunkStore

# Above this many points the result keeps only the summary over the last two axes, and
# neither the CSV of every point nor the JSON arrays are written.
FULL_RESULT_POINTS = 1_000_000
NAMES = ("max_real", "monotonic", "amplitude_ratio", "frequency_hz")


def full_axes(axes: list[tuple[str, np.ndarray]], speeds: np.ndarray) -> list:
    """The axes with speed first, unless speed is already one of them."""
    keys = [key for key, _ in axes]
    return list(axes) if "speed" in keys else [("speed", np.asarray(speeds, float)), *axes]


def _layout(axes: list, chunk: int) -> tuple[int, int]:
    """Rows of the second last axis per chunk, and chunks per value of the leading axes."""
    if len(axes) == 1:
        return chunk, -(-len(axes[0][1]) // chunk)
    rows = max(1, chunk // len(axes[-1][1]))
    return rows, -(-len(axes[-2][1]) // rows)


def plan(axes: list, chunk: int, spec) -> Plan:
    """Product blocks of about ``chunk`` points."""
    rows, per_leading = _layout(axes, chunk)
    leading = [len(values) for _, values in axes[:-2]]
    count = math.prod(leading) * per_leading

    def block(index: int) -> tuple:
        return "grid", _block_axes(axes, index, rows, per_leading)

    sizes = tuple(math.prod(len(v) for _, v in _block_axes(axes, i, rows, per_leading))
                  for i in range(count))
    return Plan(spec, block, sizes, "study grid")


def _block_axes(axes: list, index: int, rows: int, per_leading: int) -> list:
    if len(axes) == 1:
        key, values = axes[0]
        return [(key, values[index * rows:(index + 1) * rows])]
    lead, part = divmod(index, per_leading)
    fixed = np.unravel_index(lead, [len(v) for _, v in axes[:-2]]) if len(axes) > 2 else ()
    result = [(key, values[[i]]) for (key, values), i in zip(axes[:-2], fixed, strict=True)]
    key, values = axes[-2]
    return [*result, (key, values[part * rows:(part + 1) * rows]), axes[-1]]


@dataclasses.dataclass(frozen=True)
class GridResult:
    """Over the grid (axes in order): the map quantities when the grid is small enough, and
    always the fraction of stable points over the last two axes."""

    system_name: str
    tyre: str
    axes: list
    stable_fraction: np.ndarray  # (second last, last) or (last,)
    arrays: dict | None  # name -> full grid array, or None for a huge grid

    @property
    def points(self) -> int:
        return math.prod(len(v) for _, v in self.axes)

    def document(self) -> dict:
        document = {"kind": "grid", "system": self.system_name, "tyre": self.tyre,
                    "axes": [{"key": k, "values": v.tolist()} for k, v in self.axes],
                    "points": self.points, "stable_fraction": self.stable_fraction.tolist()}
        if self.arrays is not None:
            document["max_real"] = self.arrays["max_real"].tolist()
            document["stable"] = (self.arrays["max_real"] < 0.0).tolist()
        return document

    def write(self, out: Path, stem: str) -> list[Path]:
        from shimmy_drake.io.output import write_csv
        from shimmy_drake.plots.studies import plot_grid

        paths = [plot_grid(self, out / f"{stem}.png")]
        if self.arrays is not None:
            grids = np.meshgrid(*(v for _, v in self.axes), indexing="ij")
            columns = [g.ravel() for g in grids] + [self.arrays[n].ravel() for n in NAMES]
            paths.insert(0, write_csv(out / f"{stem}.csv", [k for k, _ in self.axes]
                                      + list(NAMES), np.column_stack(columns).tolist()))
        return paths


def summarize(store: ChunkStore, axes: list, chunk: int, system_name: str,
              tyre: str) -> GridResult:
    """Chunk by chunk: the stable counts over the last two axes, and the full arrays when the
    grid has at most :data:`FULL_RESULT_POINTS` points."""
    rows, per_leading = _layout(axes, chunk)
    shape = tuple(len(v) for _, v in axes)
    full = math.prod(shape) <= FULL_RESULT_POINTS
    arrays = {n: np.empty(shape, bool if n == "monotonic" else float) for n in NAMES} \
        if full else None
    stable = np.zeros(shape[-2:])
    tail = (-1, shape[-1]) if len(shape) > 1 else (-1,)
    for index, data in enumerate(store.chunks()):
        lead, part = divmod(index, per_leading) if len(shape) > 1 else (0, index)
        lead_index = tuple(np.unravel_index(lead, shape[:-2])) if len(shape) > 2 else ()
        values = {name: data[name].reshape(tail) for name in NAMES}
        here = slice(part * rows, part * rows + values["max_real"].shape[0])
        stable[here] += values["max_real"] < 0.0
        if full:
            for name in NAMES:
                arrays[name][(*lead_index, here)] = values[name]
    leading = math.prod(shape[:-2]) if len(shape) > 2 else 1
    return GridResult(system_name, tyre, axes, stable / leading, arrays)
