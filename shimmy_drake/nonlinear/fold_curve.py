"""Two-parameter continuation of a fold (saddle-node) of cycles: the boundary of the region
where a large disturbance starts shimmy although straight running is stable.

The unknowns are u = (x_0, T, p_1, p_2). A fold of cycles solves the n + 2 equations

    phi_T(x_0; p) - x_0 = 0,   f(x_ref; p) . (x_0 - x_ref) = 0,   g(u) = 0,

with g the minimally augmented fold condition (Govaerts, *Numerical Methods for
Bifurcations of Dynamical Equilibria*, SIAM 2000, sec. 3.3; for cycles Doedel, Govaerts &
Kuznetsov, SIAM J. Numer. Anal. 41 (2003) 401-435, the "LPC" of MatCont): the shooting
system's Jacobian in (x_0, T),

    A(u) = [[M - I, f(phi_T(x_0))], [f(x_ref)^T, 0]]   ((n + 1) x (n + 1), M the monodromy),

is singular exactly where the multiplier 1 is not simple (at a fold of cycles, where a
Jordan block (M - I) v = -f v_T appears), and g is the last component of the solution of
the bordered system

    [[A, b], [c^T, 0]] [v; g] = [0; 1],

b and c the left and right singular vectors of A's smallest singular value at the last
converged point (so the bordered matrix stays regular at the fold and g changes sign
through it). A is scaled first (states in units of the fold cycle's amplitudes, T in its
period) so that its singular vectors do not depend on the units. The curve is followed by
pseudo-arclength in the scaled u, the step adding tau . W (u - u_k) = ds. Newton's matrix

    [[M - I, f(phi_T), dR/dp_1, dR/dp_2], [f(x_ref), 0, 0, 0], [grad g], [tau W]]

(continuation.py's pieces; grad g by forward differences of g, one monodromy each) is the
chord of the last converged point, improved by Broyden's update, so an iteration costs one
flow and one monodromy. The predictor's tangent tau is the null vector of that matrix for
the first step and then the secant of the last two points: the matrix's tangent carries
grad g's difference error (on the truck it pointed up to 75 deg off the next secant, and
its steps failed and shrank to 0.002 near 2.9 deg of caster, where the secant's go on at
full length). On the Hopf normal form with a quintic term the curve is
mu = a^2 / (4 b) (tests/test_bifurcation.py).
"""

import dataclasses
from collections.abc import Callable

import numpy as np

from shimmy_drake.errors import ShimmyError
from shimmy_drake.nonlinear.continuation import Branch, broyden, newton_matrix, unit_tangent
from shimmy_drake.nonlinear.periodic_orbits import Cycle, flow, make_cycle, monodromy
from shimmy_drake.nonlinear.vector_field import Slice, VectorField

# Forward-difference step of grad g in the scaled unknowns (g carries the variational
# equations' ~1e-9 relative error, so the gradient ~1e-4: it only slows Broyden).
_GRADIENT_STEP = 1e-5
# The curve stops where the fold cycle has shrunk below this fraction of its first
# amplitude (the fold curve ends at a Bautin point, on the Hopf curve, with zero amplitude).
_SHRUNK = 0.05


@dataclasses.dataclass(frozen=True)
class FoldCurve:
    """Folds of cycles along the curve in (p_1, p_2): points (N, 2), the fold cycle at
    each (its ``value`` is p_1), and why each end stopped (the end of smaller p_2 first;
    the points run from it to the other)."""

    keys: tuple[str, str]
    points: np.ndarray  # (N, 2)
    cycles: list[Cycle]
    status: tuple[str, str]

    @property
    def periods(self) -> np.ndarray:
        return np.array([c.period for c in self.cycles])

    @property
    def amplitudes(self) -> list[dict[str, float]]:
        return [c.amplitudes for c in self.cycles]


@dataclasses.dataclass
class _Problem:
    field: VectorField
    weights: np.ndarray  # W of u = (x_0, T, p_1, p_2)
    borders: tuple[np.ndarray, np.ndarray] = None  # b, c

    @property
    def n(self) -> int:
        return self.field.size

    def scaled_A(self, M, end, f_ref, u) -> np.ndarray:
        """A with its rows and columns scaled (states by W_x, T by W_T, phase row unit)."""
        n, w = self.n, self.weights
        A = np.zeros((n + 1, n + 1))
        A[:n, :n] = M - np.eye(n)
        A[:n, n] = self.field.f(end, tuple(u[n + 1:]))
        A[n, :n] = f_ref
        columns = np.concatenate([1.0 / w[:n], [1.0 / w[n]]])
        rows = np.concatenate([w[:n], [1.0 / np.linalg.norm(f_ref / w[:n])]])
        return rows[:, None] * A * columns[None, :]

    def sliced(self, u) -> tuple[Slice, float]:
        """The field in p_1 at u's p_2, and u's p_1 (flow and monodromy take one p)."""
        return Slice(self.field, u[self.n + 1:], 0), float(u[self.n + 1])

    def fold_function(self, u, f_ref):
        """(g, M, orbit) at u."""
        n = self.n
        sliced, p = self.sliced(u)
        M, orbit = monodromy(sliced, u[:n], u[n], p)
        b, c = self.borders
        bordered = np.zeros((n + 2, n + 2))
        bordered[:n + 1, :n + 1] = self.scaled_A(M, orbit(u[n]), f_ref, u)
        bordered[:n + 1, -1], bordered[-1, :n + 1] = b, c
        rhs = np.zeros(n + 2)
        rhs[-1] = 1.0
        return float(np.linalg.solve(bordered, rhs)[-1]), M, orbit

    def rebordered(self, u, f_ref, M, orbit) -> None:
        """b, c from the smallest singular value of A at u."""
        U, _, Vt = np.linalg.svd(self.scaled_A(M, orbit(u[self.n]), f_ref, u))
        self.borders = (U[:, -1], Vt[-1])

    def matrix(self, u, x_ref, M) -> np.ndarray:
        """Newton's matrix at u (its last row left for the caller)."""
        n, w, p = self.n, self.weights, u[self.n + 1:]
        end = flow(self.sliced(u)[0], u[:n], u[n], p[0])
        matrix = np.zeros((n + 3, n + 3))
        for k in (0, 1):
            sliced = Slice(self.field, p, k)
            part = newton_matrix(sliced, np.concatenate([u[:n + 1], [p[k]]]), M, x_ref, end)
            matrix[:n + 1, :n + 1] = part[:n + 1, :n + 1]
            matrix[:n, n + 1 + k] = part[:n, -1]
        f_ref = matrix[n, :n]
        g0 = self.fold_function(u, f_ref)[0]
        for k in range(n + 3):
            h = _GRADIENT_STEP / w[k]
            shifted = u.copy()
            shifted[k] += h
            matrix[n + 1, k] = (self.fold_function(shifted, f_ref)[0] - g0) / h
        return matrix

    def correct(self, v0, matrix, row, anchor, length, tolerance):
        """Broyden from v0 on [R; phase; g; row . (v - anchor) - length]: (v, (M, orbit),
        iterations) or None."""
        n, w = self.n, self.weights
        x_ref = v0[:n].copy()
        f_ref = self.field.f(x_ref, tuple(v0[n + 1:]))
        matrix = matrix.copy()
        matrix[n, :n], matrix[n, n:] = f_ref, 0.0
        matrix[-1] = row

        def residual(v):
            try:
                end = flow(self.sliced(v)[0], v[:n], v[n], v[n + 1])
                g, M, orbit = self.fold_function(v, f_ref)
            except (ArithmeticError, np.linalg.LinAlgError, ShimmyError):
                return None  # a failed flow, or a parameter beyond its rule
            values = np.concatenate([end - v[:n], [f_ref @ (v[:n] - x_ref)], [g],
                                     [row @ (v - anchor) - length]])
            phase = values[n] / np.linalg.norm(f_ref / w[:n])
            norm = max(np.max(np.abs(w[:n] * values[:n])), abs(phase), abs(g))
            return values, norm, (M, orbit, f_ref)

        return broyden(residual, v0, matrix, tolerance)


def continue_fold(field: VectorField, keys: tuple[str, str], branch: Branch,
                  fixed: float, bounds: tuple[tuple[float, float], tuple[float, float]], *,
                  which: int = 0, steps: int = 30, ds: float = 0.05, ds_max: float = 0.2,
                  tolerance: float = 1e-8,
                  on_point: Callable[[], None] | None = None) -> FoldCurve:
    """The fold curve of ``field`` (in two parameters) through fold number ``which`` of
    ``branch`` (a one-parameter branch in p_1 at p_2 = ``fixed``), both ways until it
    leaves ``bounds`` (of p_1, p_2), its cycle shrinks towards a Bautin point, the step
    underflows, or after ``steps`` points each way (``on_point`` is called after each).
    ``ds`` and ``ds_max`` are scaled arclengths: states in units of the fold cycle's
    amplitudes, T in its period, each parameter in its range. Raises ArithmeticError when
    the fold itself does not converge."""
    if not 0 <= which < len(branch.folds):
        raise ValueError(f"the branch has no fold of cycles number {which} to start from")
    fold = branch.folds[which]
    cycle = min(branch.cycles, key=lambda c: sum(
        abs(c.amplitudes[k] - a) for k, a in fold.amplitudes.items()))
    problem = _Problem(field, _weights(cycle, bounds))
    start = _start(problem, np.concatenate([cycle.state, [cycle.period, cycle.value, fixed]]),
                   tolerance)
    halves, status = [], []
    for direction in (-1.0, 1.0):
        points, why = _half(problem, start, direction, bounds, steps, (ds, ds_max),
                            tolerance, on_point)
        halves.append(points)
        status.append(why)
    found = [*reversed(halves[0]), start[:2], *halves[1]]
    n = field.size
    return FoldCurve(tuple(keys), np.array([u[n + 1:] for u, _ in found]),
                     [c for _, c in found], (status[0], status[1]))


def _weights(cycle: Cycle, bounds) -> np.ndarray:
    """W: 1 / amplitude per state (floored at 1e-3 of the largest), 1 / T, 1 / range of
    each parameter."""
    a = np.array(list(cycle.amplitudes.values()))
    return np.concatenate([1.0 / np.maximum(a, 1e-3 * a.max()), [1.0 / cycle.period],
                           [1.0 / abs(b[1] - b[0]) for b in bounds]])


def _cycle(problem: _Problem, u, M, orbit) -> Cycle:
    sliced, p = problem.sliced(u)
    n = problem.n
    return make_cycle(sliced, u[:n], u[n], p, M, orbit)


def _start(problem: _Problem, u0: np.ndarray, tolerance: float):
    """The fold at u0's p_2 (Newton in x_0, T, p_1 from the branch's nearest cycle):
    (u, cycle, Newton matrix, borders)."""
    n = problem.n
    sliced, p = problem.sliced(u0)
    M, orbit = monodromy(sliced, u0[:n], u0[n], p)
    problem.rebordered(u0, sliced.f(u0[:n], p), M, orbit)
    row = np.zeros(n + 3)
    row[-1] = 1.0  # p_2 stays
    result = problem.correct(u0, problem.matrix(u0, u0[:n], M), row, u0, 0.0, tolerance)
    if result is None:
        raise ArithmeticError("the fold of cycles did not converge in two parameters")
    u, (M, orbit, f_ref), _ = result
    problem.rebordered(u, f_ref, M, orbit)
    return u, _cycle(problem, u, M, orbit), problem.matrix(u, u[:n], M), problem.borders


def _half(problem: _Problem, start, direction: float, bounds, steps: int,
          lengths: tuple[float, float], tolerance: float, on_point):
    """The points of the curve from ``start`` with p_2 moving along ``direction``, and why
    it stopped."""
    n, w = problem.n, problem.weights
    (ds, ds_max), (u, first, matrix, problem.borders) = lengths, start
    previous = np.zeros(n + 3)
    previous[-1] = direction
    tangent = unit_tangent(matrix, previous, w)
    size = max(first.amplitudes.values())
    points = []
    for _ in range(steps):
        result = None
        while result is None:
            if ds < 1e-4 * ds_max:
                return points, "step size underflow"
            result = problem.correct(u + ds * tangent / w, matrix, tangent * w, u, ds,
                                     tolerance)
            if result is None:
                ds *= 0.5
        v, (M, orbit, f_ref), iterations = result
        if not all(min(b) <= x <= max(b) for x, b in zip(v[n + 1:], bounds, strict=True)):
            return points, "left the parameter range"
        problem.rebordered(v, f_ref, M, orbit)
        matrix = problem.matrix(v, v[:n], M)
        secant = (v - u) * w  # scaled, as the tangent
        tangent = secant / np.linalg.norm(secant)
        cycle = _cycle(problem, v, M, orbit)
        points.append((v, cycle))
        if on_point is not None:
            on_point()
        u = v
        if iterations <= 4:
            ds = min(ds_max, 1.5 * ds)
        if max(cycle.amplitudes.values()) < _SHRUNK * size:
            return points, "shrank towards a Bautin point"
    return points, "completed the steps"
