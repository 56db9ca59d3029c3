"""Two-parameter continuation of a Hopf point: the exact linear stability boundary as a
curve in (p_1, p_2), with its change of criticality (Bautin or generalised Hopf points,
Kuznetsov 2004 sec. 8.3) marked. The fold of cycles in two parameters is fold_curve.py.

The curve g(p_1, p_2) = Re(lambda_critical) = 0 is followed by pseudo-arclength in the
scaled plane (each parameter in units of its range): the tangent is normal to grad g
(central differences), the corrector Newton's method on [g; tau . (v - v_predicted)]. The
first Lyapunov coefficient (hopf.py) is computed at every point; a sign change of the
leading coefficient between two points is a Bautin point, interpolated linearly.
"""

import dataclasses
from collections.abc import Sequence

import numpy as np

from shimmy_drake.errors import ShimmyError
from shimmy_drake.nonlinear.hopf import (
    DEGENERATE,
    HopfPoint,
    growth,
    hopf_point,
)
from shimmy_drake.nonlinear.vector_field import Slice, VectorField

_DIFFERENCE = 1e-6  # relative to each parameter's range


@dataclasses.dataclass(frozen=True)
class HopfCurve:
    """Points (p_1, p_2) of the Hopf curve with omega [rad/s], l1, a_2 / omega; Bautin
    points where the criticality changes."""

    keys: tuple[str, str]
    points: np.ndarray  # (N, 2)
    hopf: list[HopfPoint]
    bautin: list[tuple[float, float]]


def _leading(h: HopfPoint) -> float:
    """The coefficient that decides the criticality (as :attr:`HopfPoint.criticality`)."""
    return h.quadratic if abs(h.quadratic) > DEGENERATE else h.l1


def hopf_curve(field: VectorField, keys: tuple[str, str], start: tuple[float, float],
               bounds: Sequence[tuple[float, float]], *, steps: int = 40,
               ds: float = 0.04) -> HopfCurve:
    """The Hopf curve of ``field`` (in two parameters) through ``start`` (a Hopf point),
    both ways until it leaves ``bounds`` or after ``steps`` points each way."""
    scale = np.array([abs(b[1] - b[0]) for b in bounds])

    def g(v: np.ndarray) -> float:
        return growth(field, tuple(v * scale))

    def gradient(v: np.ndarray) -> np.ndarray:
        h = _DIFFERENCE
        return np.array([(g(v + h * e) - g(v - h * e)) / (2 * h) for e in np.eye(2)])

    v0 = _correct(g, gradient, np.asarray(start, float) / scale, None)
    halves = []
    for direction in (1.0, -1.0):
        points, v = [], v0
        normal = gradient(v)
        tangent = direction * np.array([-normal[1], normal[0]]) / np.linalg.norm(normal)
        for _ in range(steps):
            predicted = v + ds * tangent
            v_new = _correct(g, gradient, predicted, tangent)
            if v_new is None or not all(min(b) <= x <= max(b) for x, b in
                                        zip(v_new * scale, bounds, strict=True)):
                break
            normal = gradient(v_new)
            new_tangent = np.array([-normal[1], normal[0]]) / np.linalg.norm(normal)
            tangent = new_tangent if new_tangent @ tangent > 0 else -new_tangent
            v = v_new
            points.append(v)
        halves.append(points)
    ordered = [*reversed(halves[1]), v0, *halves[0]]
    points = np.array(ordered) * scale
    hopf = [hopf_point(Slice(field, point, 0), point[0]) for point in points]
    bautin = []
    for k in range(len(points) - 1):
        (a, ha), (b, hb) = (points[k], hopf[k]), (points[k + 1], hopf[k + 1])
        la, lb = _leading(ha), _leading(hb)
        if la * lb < 0:
            t = la / (la - lb)
            bautin.append(tuple(float(x) for x in a + t * (b - a)))
    return HopfCurve(tuple(keys), points, hopf, bautin)


def _correct(g, gradient, v: np.ndarray, tangent: np.ndarray | None):
    """Newton on g = 0 (and tangent . (v - v_predicted) = 0 when given); None when it
    fails or steps where a parameter breaks its rule (a negative friction, say)."""
    predicted = v.copy()
    for _ in range(20):
        try:
            value, grad = g(v), gradient(v)
        except (ShimmyError, ArithmeticError):
            return None
        if tangent is None:  # along the gradient only
            step = -value * grad / (grad @ grad)
        else:
            step = -np.linalg.solve(np.array([grad, tangent]),
                                    [value, tangent @ (v - predicted)])
        v = v + step
        if np.linalg.norm(step) < 1e-12:
            return v
    return None
