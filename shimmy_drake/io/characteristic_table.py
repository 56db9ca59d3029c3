"""Blundell's Interpolation tyre model (Blundell and Harty, sec. 5.8 (i)): the steady lateral
force F_y and aligning moment M_z read from a measured table over slip angle and vertical
load, instead of a formula.

The table is a CSV-with-units file (:mod:`shimmy_drake.io.measurements`), one row per
measured point, signs as this package's (F_y = C_Falpha alpha and M_z = -t_p C_Falpha alpha
at small slip)::

    # source: ...
    slip_angle [deg],vertical_load [kg],Fy [N],Mz [N m]
    -10,200,-1650.2,-3.1
    ...

(vertical load in [kg], as Blundell's SPLINE arrays, or [N]). At each measured load, F_y and
M_z are piecewise cubic Hermite in slip angle with Fritsch-Carlson slopes (scipy's PCHIP):
they pass through every node exactly, are monotone wherever the nodes are, and have a
continuous slope. Between loads the curves are linear in load; beyond the measured slip
range they hold the end values (a saturated tyre). The curves evaluate for float,
AutoDiffXd (so that Drake's linearization takes the slope at zero slip from the table) and
symbolic Expression (nested ``if_then_else``).
"""

import dataclasses
from pathlib import Path
from typing import Any

import numpy as np
from pydrake.autodiffutils import AutoDiffXd
from pydrake.symbolic import Expression, Variable, if_then_else
from scipy.interpolate import PchipInterpolator

from shimmy_drake.errors import ShimmyError

GRAVITY = 9.80665  # standard gravity [m/s^2], kg of load -> N


@dataclasses.dataclass(frozen=True)
class PiecewiseCubic:
    """y(x) = sum_j c[j, k] (x - x_k)^(3 - j) on [x_k, x_k+1], constant beyond the ends."""

    breaks: np.ndarray  # x_0 < ... < x_m
    coefficients: np.ndarray  # (4, m), highest power first

    @classmethod
    def monotone(cls, x: np.ndarray, y: np.ndarray) -> "PiecewiseCubic":
        """The PCHIP interpolant of the nodes (x, y)."""
        interpolant = PchipInterpolator(x, y)
        return cls(np.asarray(interpolant.x, float), np.asarray(interpolant.c, float))

    def _piece(self, x: Any, k: int) -> Any:
        c, dx = self.coefficients[:, k], x - self.breaks[k]
        return ((c[0] * dx + c[1]) * dx + c[2]) * dx + c[3]

    def __call__(self, x: Any) -> Any:
        last = self.breaks.size - 2
        ends = (self._piece(self.breaks[0], 0), self._piece(self.breaks[-1], last))
        if isinstance(x, Variable):
            x = Expression(x)
        if isinstance(x, Expression):
            result = Expression(float(ends[1]))
            for k in reversed(range(self.breaks.size - 1)):
                result = if_then_else(x < self.breaks[k + 1], self._piece(x, k), result)
            return if_then_else(x < self.breaks[0], Expression(float(ends[0])), result)
        value = x.value() if isinstance(x, AutoDiffXd) else float(x)
        if value < self.breaks[0] or value >= self.breaks[-1]:
            constant = ends[0] if value < self.breaks[0] else ends[1]
            return 0.0 * x + constant
        k = int(np.searchsorted(self.breaks, value, side="right")) - 1
        return self._piece(x, k)


@dataclasses.dataclass(frozen=True)
class TableCurve:
    """One quantity at one vertical load: a blend of the measured loads' curves."""

    parts: tuple[tuple[float, PiecewiseCubic], ...]  # (weight, curve)

    def __call__(self, slip: Any) -> Any:
        """The value at slip angle ``slip`` [rad]."""
        total = 0.0 * slip
        for weight, curve in self.parts:
            total = total + weight * curve(slip)
        return total


@dataclasses.dataclass(frozen=True)
class CharacteristicTable:
    """F_y [N] and M_z [N m] measured over slip angle at several vertical loads."""

    path: Path
    loads: np.ndarray  # vertical loads F_z [N], increasing
    force: tuple[PiecewiseCubic, ...]  # F_y(alpha [rad]) per load
    moment: tuple[PiecewiseCubic, ...]  # M_z(alpha [rad]) per load
    nodes: tuple[tuple[np.ndarray, np.ndarray, np.ndarray], ...]  # (alpha, F_y, M_z) per load

    def _weights(self, load: float, key: str) -> list[tuple[int, float]]:
        loads = self.loads
        if not loads[0] - 1e-9 * loads[0] <= load <= loads[-1] * (1 + 1e-9):
            raise ShimmyError(f"{key} = {load:g} N ({load / GRAVITY:g} kg): outside the loads "
                              f"of {self.path} ({loads[0]:g} to {loads[-1]:g} N); the table "
                              "interpolates between measured loads, it does not extrapolate")
        if loads.size == 1:
            return [(0, 1.0)]
        i = int(np.clip(np.searchsorted(loads, load) - 1, 0, loads.size - 2))
        w = (load - loads[i]) / (loads[i + 1] - loads[i])
        return [(i, 1.0 - w), (i + 1, w)]

    def at_load(self, load: float, key: str = "tyre.vertical_load") -> tuple[TableCurve,
                                                                             TableCurve]:
        """(F_y, M_z) as functions of slip angle [rad] at vertical load ``load`` [N],
        linear between the measured loads."""
        weights = self._weights(load, key)
        return (TableCurve(tuple((w, self.force[i]) for i, w in weights if w != 0.0)),
                TableCurve(tuple((w, self.moment[i]) for i, w in weights if w != 0.0)))


def read_characteristic_table(path: str | Path) -> CharacteristicTable:
    """A characteristic table file (module docstring); errors name line and column."""
    from shimmy_drake.io.measurements import normalized_unit, read_unit_csv

    table = read_unit_csv(path)
    slip = np.radians(table.require("slip_angle", ("deg",)))
    load = table.require("vertical_load", ("kg", "N"))
    if normalized_unit(table.units["vertical_load"]) == "kg":
        load = load * GRAVITY
    force, moment = table.require("Fy", ("N",)), table.require("Mz", ("N m",))
    for row in np.flatnonzero(load <= 0.0):
        raise ShimmyError(f"{table.where('vertical_load', row)}: must be positive")
    curves, nodes = ([], []), []
    for value in np.unique(load):
        rows = np.flatnonzero(load == value)
        rows = rows[np.argsort(slip[rows], kind="stable")]
        for a, b in zip(rows[:-1], rows[1:], strict=True):
            if slip[a] == slip[b]:
                raise ShimmyError(f"{table.where('slip_angle', b)}: slip angle "
                                  f"{np.degrees(slip[b]):g} deg appears twice at load "
                                  f"{value:g} N (also line {table.lines[a]})")
        if rows.size < 2:
            raise ShimmyError(f"{table.path}: load {value:g} N has {rows.size} slip angle; "
                              "each load needs at least two")
        curves[0].append(PiecewiseCubic.monotone(slip[rows], force[rows]))
        curves[1].append(PiecewiseCubic.monotone(slip[rows], moment[rows]))
        nodes.append((slip[rows], force[rows], moment[rows]))
    return CharacteristicTable(table.path, np.unique(load), tuple(curves[0]),
                               tuple(curves[1]), tuple(nodes))


def table_path(name: str) -> Path:
    """A table path as given, or a ``.csv`` shipped in ``shimmy_drake/io/data``."""
    from shimmy_drake.io.tir import shipped_file

    return shipped_file(name, ".csv", "tyre.table_file")
