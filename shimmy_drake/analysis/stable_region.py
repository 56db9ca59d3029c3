"""Stability alone over a map's grid (``map --stable-only``), below the eigenvalue floor, and
its boundary refined by bisection on the eigenvalues of the boundary cells only.

1. Flags: the Routh-Hurwitz criterion on the batched characteristic polynomial
   (:mod:`.routh_hurwitz`) for models of at most ``ROUTH_HURWITZ_MAX_STATES`` states; the
   points where it is uncertain (a Routh entry within rounding of zero) by the eigenvalues.
   Above that size it does not pay (the Faddeev-LeVerrier recursion costs n matrix products
   a matrix, O(n^4), and its rounding bound leaves most points of the 20-state rigid ring
   uncertain): there the flags are the eigenvalues' (``numpy.linalg.eigvals``).
   Where one axis changes a single spring or damper (one entry of C_s or K: one column of
   A), the characteristic polynomial is affine in that entry, and only the two ends of each
   line of the grid along it go through the recursion; the points between are their exact
   affine combination (the caster x yaw stiffness maps of 201^2 then cost 0.16x
   (straight tangent) and 0.11x (Von Schlippe) their eigenvalues, everything included:
   ``benchmarks/bench_map_paths.py``, one run at load average 4 on 2 cores).
2. Check: every point with a neighbour of the other flag, and the grid's corners, are
   decided again by the eigenvalues, until no flag changes; so a wrong flag could only
   survive inside a region of wrong flags without any boundary to the right ones.
3. Refinement (``refine``, a fraction of a grid step): between two neighbours of different
   flags, bisection along their axis on the sign of the largest real eigenvalue, the
   parameter pieces of the state matrix (:mod:`.state_space`) evaluated at each midpoint.
   Its cost grows with the boundary's length and log2(1 / refine), not the grid's area.
"""

import dataclasses
import functools
import math

import numpy as np

from shimmy_drake.analysis.maps import MapGrid, block_pieces, map_axes
from shimmy_drake.analysis.parallel import Workers
from shimmy_drake.analysis.routh_hurwitz import (
    characteristic_polynomial,
    hurwitz_stable,
    routh_stable,
)
from shimmy_drake.analysis.state_space import StateMatrixGrid, assemble, pieces_of
from shimmy_drake.diagrams import FrontAxleModel
from shimmy_drake.parameters import with_values

# Largest model [states] whose flags come from the Routh-Hurwitz criterion: measured on this
# project's maps (benchmarks/bench_map_paths.py) it costs 0.2-0.3x eigvals at 5 and 7
# states, and more than eigvals at 20.
ROUTH_HURWITZ_MAX_STATES = 10
# Matrices per block of the first pass [-].
_BLOCK = 4096
# Neighbour offsets (speed, y, x) along y and along x.
_ALONG = {"y": (0, 1, 0), "x": (0, 0, 1)}


@dataclasses.dataclass(frozen=True)
class StableRegion(MapGrid):
    """Stability flags over (speed, y, x) and, when refined, the boundary points between
    neighbours of different flags: ``boundary`` rows (speed [m/s], y, x), ``along`` the axis
    bisected for each ("x" or "y")."""

    stable: np.ndarray  # (speeds, y, x) bool
    method: str  # "routh_hurwitz" or "eigenvalues": how the flags away from the boundary
    eigenvalue_points: int  # points whose flag the eigenvalues decided
    refine: float | None  # the bisection's accuracy, a fraction of a grid step
    boundary: np.ndarray  # (k, 3)
    along: np.ndarray  # (k,) str

    def document(self) -> dict:
        """The JSON of ``map --stable-only --json``."""
        return {
            "tyre": self.tyre, "system": self.system_name,
            "x": {"key": self.x_key, "values": self.x_values.tolist()},
            "y": {"key": self.y_key, "values": self.y_values.tolist()},
            "speeds": self.speeds.tolist(), "stable": self.stable, "method": self.method,
            "eigenvalue_points": self.eigenvalue_points, "refine": self.refine,
            "boundary": {"speed": self.boundary[:, 0], "y": self.boundary[:, 1],
                         "x": self.boundary[:, 2], "along": self.along.tolist()},
        }


def stable_region(model: FrontAxleModel, x: tuple[str, np.ndarray], y: tuple[str, np.ndarray],
                  speeds: np.ndarray | None = None, *, refine: float | None = None,
                  threads: int | None = None) -> StableRegion:
    """The stability flags of ``model`` over ``x`` and ``y`` = (key, values) at each of
    ``speeds`` (as :func:`~shimmy_drake.analysis.maps.stability_map` takes them), and with
    ``refine`` (0 < refine < 1) the boundary to that fraction of a grid step."""
    axes = map_axes(model, x, y, speeds)
    grid = StateMatrixGrid(model)
    pieces = grid.pieces(axes)
    shape = tuple(len(values) for _, values in axes)
    by_hurwitz = len(model.state_names) <= ROUTH_HURWITZ_MAX_STATES
    with Workers(threads) as workers:
        stable, decided = _flags(pieces, shape, by_hurwitz, workers)
        _check_boundary(pieces, stable, decided, workers)
        boundary, along = (_refine(grid, pieces, axes, stable, refine) if refine
                           else (np.empty((0, 3)), np.empty(0, str)))
    return StableRegion(model.tyre_name, model.system.name, x[0], axes[2][1], y[0], axes[1][1],
                        axes[0][1], stable, "routh_hurwitz" if by_hurwitz else "eigenvalues",
                        int(decided.sum()), refine, boundary, along)


def _stable_by_eigenvalues(A: np.ndarray) -> np.ndarray:
    return np.max(np.linalg.eigvals(A).real, axis=-1) < 0.0


def _at(pieces: dict, index: np.ndarray) -> np.ndarray:
    """The state matrices at grid points ``index`` (k x 3: speed, y, x), shape (k, n, n)."""
    def pick(array: np.ndarray) -> np.ndarray:
        return array[tuple(np.minimum(index[:, d], array.shape[d] - 1) for d in range(3))]
    return assemble({name: [pick(a) for a in arrays] for name, arrays in pieces.items()})


def _flags(pieces: dict, shape: tuple, by_hurwitz: bool, workers: Workers
           ) -> tuple[np.ndarray, np.ndarray]:
    """First pass over the grid, a block of rows at a time as the map's: the flags, and
    which of them the eigenvalues decided."""
    stable = np.zeros(shape, bool)
    decided = np.zeros(shape, bool)
    affine = _affine_axis(pieces, shape) if by_hurwitz else None

    def part(s: int, ends: tuple | None, rows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        if ends is not None:
            flags, certain = routh_stable(*_interpolated(ends, rows))
            index = np.argwhere(~certain)
            index = np.column_stack([np.full(len(index), s), rows[index[:, 0]], index[:, 1]])
            flags[~certain] = _stable_by_eigenvalues(_at(pieces, index))
            return flags, ~certain
        block = assemble(block_pieces(pieces, s, rows))
        A = np.broadcast_to(block, (rows.size, shape[2]) + block.shape[-2:])
        if not by_hurwitz:
            return _stable_by_eigenvalues(A), np.ones(A.shape[:2], bool)
        flags, certain = hurwitz_stable(A)
        if not certain.all():
            flags[~certain] = _stable_by_eigenvalues(A[~certain])
        return flags, ~certain

    rows_per_block = workers.count * max(1, _BLOCK // shape[2])
    for s in range(shape[0]):
        ends = None if affine is None else _ends(pieces, shape, s, *affine)
        for start in range(0, shape[1], rows_per_block):
            rows = np.arange(start, min(start + rows_per_block, shape[1]))
            flags, by_eigenvalues = (np.concatenate(c) for c in zip(
                *workers.over(functools.partial(part, s, ends), rows), strict=True))
            stable[s, rows], decided[s, rows] = flags, by_eigenvalues
    return stable, decided


def _affine_axis(pieces: dict, shape: tuple) -> tuple[int, np.ndarray] | None:
    """The grid axis (1: y, 2: x) along which only one entry e of the springs' C_s or K
    changes, and e along it; None without one.

    That entry multiplies one column of A (the spring's -M^-1 column), and the determinant
    is linear in each column: det(s I - A) is affine in e. Its coefficients at every e
    follow exactly from those at the smallest and the largest e (:func:`_ends`): the
    Faddeev-LeVerrier recursion runs on two matrices per line of the grid, not on every
    point."""
    for axis in (1, 2):
        if shape[axis] < 3 or any(a.shape[axis] > 1 for name in ("body", "tyre")
                                  for a in pieces[name]):
            continue
        springs = pieces["springs"]
        if any(a.shape[other] > 1 for a in springs for other in range(3) if other != axis):
            continue
        if not any(a.shape[axis] > 1 for a in springs):
            continue
        changing = []
        for a in springs:
            along = a.reshape((a.shape[axis],) + a.shape[3:])
            changing += [along[(slice(None), *entry)]
                         for entry in np.argwhere(np.any(along != along[:1], axis=0))]
        if len(changing) == 1:
            return axis, changing[0]
    return None


def _ends(pieces: dict, shape: tuple, s: int, axis: int, entry: np.ndarray) -> tuple:
    """The characteristic polynomials at the smallest and the largest spring entry along
    ``axis`` for every line of the grid at speed ``s`` (the other axis), each scaled to the
    larger of the two matrices' scales so that they combine; their rounding magnitudes
    alike; and the position of each point between the two, 0-1 along ``axis``."""
    low, high = int(np.argmin(entry)), int(np.argmax(entry))
    other = 3 - axis
    lines = np.arange(shape[other])
    index = np.zeros((2 * shape[other], 3), int)
    index[:, 0] = s
    index[:, other] = np.concatenate([lines, lines])
    index[:, axis] = np.repeat([low, high], shape[other])
    c, bound, scale = characteristic_polynomial(_at(pieces, index))
    common = np.maximum(scale[:shape[other]], scale[shape[other]:])
    powers = np.arange(c.shape[-1])
    ratio = (scale / np.concatenate([common, common]))[:, None] ** powers
    c, bound = c * ratio, bound * ratio
    position = (entry - entry[low]) / (entry[high] - entry[low])
    return axis, c[:shape[other]], c[shape[other]:], bound[:shape[other]], \
        bound[shape[other]:], position


def _interpolated(ends: tuple, rows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The polynomials and their rounding magnitudes at grid rows ``rows`` (every x), as
    (rows, x, n + 1): the affine combination of the two ends (exact for the polynomials; the
    rounding of the ends combined alike, and the combination's own, a few units of the
    magnitude, is inside the factor :data:`~.routh_hurwitz._SAFETY`)."""
    axis, c_low, c_high, b_low, b_high, position = ends
    if axis == 1:  # along y: one position per row, the ends per x
        t = position[rows][:, None, None]
        c_low, c_high, b_low, b_high = (a[None] for a in (c_low, c_high, b_low, b_high))
    else:  # along x: the ends per row, one position per x
        t = position[None, :, None]
        c_low, c_high, b_low, b_high = (a[rows][:, None] for a in (c_low, c_high, b_low,
                                                                   b_high))
    return (1.0 - t) * c_low + t * c_high, (1.0 - t) * b_low + t * b_high


def _differs(stable: np.ndarray) -> np.ndarray:
    """Points with a neighbour along y or x of the other flag."""
    mark = np.zeros_like(stable)
    for axis in (1, 2):
        change = np.diff(stable, axis=axis) != 0
        low = [slice(None)] * 3
        high = [slice(None)] * 3
        low[axis], high[axis] = slice(None, -1), slice(1, None)
        mark[tuple(low)] |= change
        mark[tuple(high)] |= change
    return mark


def _check_boundary(pieces: dict, stable: np.ndarray, decided: np.ndarray,
                    workers: Workers) -> None:
    """Decide by the eigenvalues every point next to a flag change (and the corners), in
    place, until no flag changes."""
    todo = np.zeros_like(stable)
    todo[:, [0, 0, -1, -1], [0, -1, 0, -1]] = True
    while True:
        todo = (todo | _differs(stable)) & ~decided
        if not todo.any():
            return
        index = np.argwhere(todo)
        flags = np.concatenate(workers.over(
            lambda part, index=index: _stable_by_eigenvalues(_at(pieces, index[part])),
            np.arange(len(index))))
        stable[tuple(index.T)] = flags
        decided |= todo
        todo[:] = False


def _refine(grid: StateMatrixGrid, pieces: dict, axes: list, stable: np.ndarray,
            refine: float) -> tuple[np.ndarray, np.ndarray]:
    """Boundary points between neighbours of different flags, by bisection to ``refine`` of
    a grid step along the neighbours' axis."""
    rigid = grid.model.tyre.rigid_wheel
    evaluate = {"body": grid.body, "springs": grid.springs, "tyre": grid.tyre}
    points, alongs = [], []
    for name, offset in _ALONG.items():
        dimension = offset.index(1)
        key, values = axes[dimension]
        changed = np.diff(stable, axis=dimension) != 0
        index = np.argwhere(changed)
        if index.size == 0:
            continue
        low = values[index[:, dimension]]
        high = values[index[:, dimension] + 1]
        stable_low = stable[tuple(index.T)]
        varying = [piece for piece in evaluate if piece in pieces_of(key, rigid)]
        for _ in range(math.ceil(math.log2(1.0 / refine))):
            middle = 0.5 * (low + high)
            fixed = {piece: [a[tuple(np.minimum(index[:, d], a.shape[d] - 1)
                                     for d in range(3))] for a in arrays]
                     for piece, arrays in pieces.items() if piece not in varying}
            moved = [_point_pieces(grid.model.system, evaluate, varying, axes, row, dimension,
                                   value)
                     for row, value in zip(index, middle, strict=True)]
            for piece in varying:
                fixed[piece] = [np.array(parts) for parts in zip(*(m[piece] for m in moved),
                                                                 strict=True)]
            same = _stable_by_eigenvalues(assemble(fixed)) == stable_low
            low, high = np.where(same, middle, low), np.where(same, high, middle)
        at = np.array([[axes[d][1][row[d]] for d in range(3)] for row in index])
        at[:, dimension] = 0.5 * (low + high)
        points.append(at)
        alongs += [name] * len(index)
    if not points:
        return np.empty((0, 3)), np.empty(0, str)
    return np.concatenate(points), np.array(alongs)


def _point_pieces(system, evaluate: dict, varying: list[str], axes: list, row: np.ndarray,
                  dimension: int, value: float) -> dict:
    """The pieces that depend on axis ``dimension`` at grid point ``row`` with that axis's
    value replaced by ``value``."""
    values = {axes[d][0]: float(axes[d][1][row[d]]) for d in range(3)}
    values[axes[dimension][0]] = float(value)
    point = with_values(system, values)
    return {piece: evaluate[piece](point) for piece in varying}
