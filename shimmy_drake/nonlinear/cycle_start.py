"""Branches of cycles started from a simulation that settled on a limit cycle, instead of
from a Hopf point: the one way to reach a stable cycle that is not connected to a Hopf
point in the range, or the large cycle of a bistable speed range (Seydel 2010, sec. 7.3:
a simulated orbit as the initial guess of shooting).

The record's last half is interpolated by a cubic spline; its upward crossings of the
Poincare section {x_k = mean of x_k} (x_k the ``section`` state) give the period estimate
(the time between the last two crossings) and the start state (the state at the last
crossing). Newton's method on the shooting equations at the fixed parameter,

    phi_T(x_0; p) - x_0 = 0,   f(x_ref; p) . (x_0 - x_ref) = 0,

with the matrix [M - I, f(phi_T); f(x_ref), 0] (M the monodromy, recomputed each
iteration) converges the cycle; the branch then leaves it both ways along the null vector
of [M - I, f(phi_T), dR/dp; f(x_ref), 0, 0] (continuation.py's pieces).
"""

import numpy as np
import scipy.interpolate
import scipy.optimize

from shimmy_drake.errors import ShimmyError
from shimmy_drake.nonlinear.continuation import Branch, newton_matrix, unit_tangent
from shimmy_drake.nonlinear.hopf import equilibrium
from shimmy_drake.nonlinear.periodic_orbits import Cycle, flow, make_cycle, monodromy
from shimmy_drake.nonlinear.vector_field import VectorField

# A record whose section state keeps less than this fraction of its largest excursion in
# its last half has decayed to the equilibrium (no cycle to start from).
_DECAYED = 1e-3
_NEWTON_ITERATIONS = 20


def section_estimate(time: np.ndarray, states: np.ndarray,
                     section: int) -> tuple[np.ndarray, float]:
    """(x_0, T): the state at the last upward crossing of the section in the record's last
    half and the time since the crossing before it; ``states`` is (n, samples)."""
    time, states = np.asarray(time, float), np.asarray(states, float)
    tail = time >= time[0] + 0.5 * (time[-1] - time[0])
    x = states[section, tail]
    largest = np.max(np.abs(states[section] - states[section, -1]))
    if not largest > 0 or 0.5 * (x.max() - x.min()) < _DECAYED * largest:
        raise ShimmyError("the simulation decayed to the equilibrium: no cycle to start "
                          "from (start with a larger disturbance, or where the equilibrium "
                          "is unstable)")
    spline = scipy.interpolate.CubicSpline(time[tail], states[:, tail], axis=1)
    level = float(np.mean(x))
    t = time[tail]
    upward = np.flatnonzero((x[:-1] < level) & (x[1:] >= level))
    if len(upward) < 2:
        raise ShimmyError(f"the simulation crossed its Poincare section {len(upward)} "
                          "times in its last half: simulate more periods")
    crossings = [scipy.optimize.brentq(lambda s: spline(s)[section] - level, t[k], t[k + 1],
                                       xtol=1e-14 * max(1.0, abs(t[k]))) for k in upward[-2:]]
    return spline(crossings[1]), float(crossings[1] - crossings[0])


def converge_cycle(field: VectorField, x0: np.ndarray, period: float, p: float,
                   tolerance: float = 1e-8) -> Cycle:
    """The cycle through (near) ``x0`` of period (near) ``period`` at ``p``, by Newton's
    method (residual below ``tolerance`` of the orbit's size, as continuation.py)."""
    n = field.size
    x, T = np.array(x0, float), float(period)
    x_ref, f_ref = x.copy(), field.f(x, p)
    centre = _centre(field, p, x)
    for _ in range(_NEWTON_ITERATIONS):
        M, orbit = monodromy(field, x, T, p)
        end = flow(field, x, T, p)
        residual = np.concatenate([end - x, [f_ref @ (x - x_ref)]])
        if np.max(np.abs(residual[:n])) < tolerance * np.max(np.abs(x - centre)):
            return make_cycle(field, x, T, p, M, orbit)
        matrix = np.zeros((n + 1, n + 1))
        matrix[:n, :n], matrix[:n, n], matrix[n, :n] = M - np.eye(n), field.f(end, p), f_ref
        step = np.linalg.solve(matrix, -residual)
        x, T = x + step[:n], T + step[n]
        if not (T > 0 and np.all(np.isfinite(x))):
            break
    raise ShimmyError(f"the simulated cycle at {p:g} did not converge: the simulation had "
                      "not settled on a periodic orbit; simulate more periods")


def cycle_from_simulation(field: VectorField, p: float, time: np.ndarray,
                          states: np.ndarray, section: str | None = None,
                          tolerance: float = 1e-8) -> Cycle:
    """The cycle a simulation at ``p`` settled on (``states`` (n, samples) in the field's
    state order, ``section`` the state whose mean is the Poincare section, default the
    first state), converged by shooting."""
    index = 0 if section is None else field.state_names.index(section)
    x0, period = section_estimate(time, states, index)
    return converge_cycle(field, x0, period, p, tolerance)


def branches_from_cycle(field: VectorField, cycle: Cycle, bounds: tuple[float, float],
                        relative_step: float, ds: float) -> list[Branch]:
    """Two branches from ``cycle``, towards larger and smaller parameter values, for
    :func:`~shimmy_drake.nonlinear.continuation.continue_branch`; a unit of scaled
    arclength changes the amplitudes by ``relative_step`` of the cycle's."""
    n = field.size
    a = np.array([cycle.amplitudes[k] for k in field.state_names])
    weights = np.concatenate([1.0 / (np.maximum(a, 1e-3 * a.max()) * relative_step),
                              [1.0 / cycle.period, 1.0 / abs(bounds[1] - bounds[0])]])
    u = np.concatenate([cycle.state, [cycle.period, cycle.value]])
    matrix = newton_matrix(field, u, monodromy(field, cycle.state, cycle.period,
                                               cycle.value)[0], cycle.state)
    centre = _centre(field, cycle.value, cycle.state)
    branches = []
    for direction in (1.0, -1.0):
        previous = np.zeros(n + 2)
        previous[-1] = direction
        tangent = unit_tangent(matrix, previous, weights)
        branches.append(Branch(None, bounds, weights, [cycle], tangent=tangent, ds=ds,
                               equilibrium=centre))
    return branches


def _centre(field: VectorField, p: float, x: np.ndarray) -> np.ndarray:
    """The equilibrium at ``p`` (from the origin), which the cycle surrounds."""
    try:
        return equilibrium(field, p)
    except (ArithmeticError, np.linalg.LinAlgError):
        return np.zeros_like(x)
