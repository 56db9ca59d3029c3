"""Roots of the Von Schlippe front axle with the exact delay exp(-s 2a/V) (thesis sec. 2.2).

The string's trailing point follows the leading one with the delay tau = 2a/V (eq. 2.7-2.8);
the state matrix holds it only through a Pade approximant (eq. 2.16-2.19). In the frequency
domain the delay is exact: with the axle coordinates q = [y_a, psi_a], the rim motion J q
(J from the plant, see :mod:`~shimmy_drake.analysis.state_space`) and the string's transfer
H(s) from rim motion [y_r, psi_r, gamma_r] to rim force [F_y, M_x, M_z]
(:func:`~shimmy_drake.tyres.von_schlippe.string_transfer`, eq. 2.6-2.12, contact at
y_c = y_r + R gamma_r, psi_c = psi_r, eq. 2.46, and M_x = R F_y), the axle's roots solve

    det D(s) = 0,   D(s) = M s^2 + K s + C_s - J_F^T H(s) J.

Newton's method from each Pade root finds the exact root it approximates; the residual is
|det D| / prod_i |D_i| (Hadamard's bound, so 0 <= residual <= 1 whatever the units).
"""

import dataclasses

import numpy as np

from shimmy_drake.analysis.modes import ModalAnalysis
from shimmy_drake.analysis.state_space import StateMatrixGrid
from shimmy_drake.diagrams import FrontAxleModel
from shimmy_drake.errors import ShimmyError
from shimmy_drake.parameters import System
from shimmy_drake.tyres.von_schlippe import string_transfer

# Newton stops at this relative step, and gives up after this many iterations.
_STEP_TOLERANCE = 1e-14
_MAX_ITERATIONS = 60
# A root is accepted below this residual (issue 14: 1e-10).
ACCEPTED_RESIDUAL = 1e-10
# Rows of the rim force [F_y, M_x, M_z] in rim-motion order [y, psi, gamma] (state_space).
_FORCE_ORDER = [0, 2, 1]


@dataclasses.dataclass(frozen=True)
class ExactRoot:
    """An exact-delay root [1/s] and the Pade root Newton's method started from."""

    kind: str  # the Pade mode's kind: "suspension", "tyre" or "real"
    pade: complex
    exact: complex
    residual: float  # |det D| / prod |D_i| at the exact root
    amplitude_ratio: float  # eta = |psi_a / y_a| [rad/m] of the null vector of D
    phase_deg: float  # xi [deg], positive: yaw leads lateral

    @property
    def shift(self) -> complex:
        """exact - Pade [1/s]."""
        return self.exact - self.pade


def rim_transfer(system: System, s: complex, delay_order: int | None = None) -> np.ndarray:
    """H(s): rim force [F_y, M_x, M_z] per rim motion [y_r, psi_r, gamma_r], exact delay
    (``delay_order=None``) or its Pade approximant."""
    t = {k: v[0] for k, v in string_transfer(np.array([s]), system,
                                              delay_order=delay_order).items()}
    R = system.tyre.loaded_radius
    force = np.array([t["Fy_y"], t["Fy_psi"], R * t["Fy_y"]])  # per y_c, psi_c, R gamma
    moment = np.array([t["Mz_y"], t["Mz_psi"], R * t["Mz_y"]])
    return np.array([force, R * force, moment])


class CharacteristicMatrix:
    """D(s) of a Von Schlippe front axle with the parameters of ``system``."""

    def __init__(self, model: FrontAxleModel, system: System):
        grid = StateMatrixGrid(model)
        self.system = system
        self.M, self.J = grid.body(system)
        self.C_s, self.K = grid.springs(system)

    def __call__(self, s: complex, delay_order: int | None = None) -> np.ndarray:
        H = rim_transfer(self.system, s, delay_order)
        return (self.M * s**2 + self.K * s + self.C_s
                - self.J[_FORCE_ORDER].T @ H @ self.J)

    def residual(self, s: complex, delay_order: int | None = None) -> float:
        """|det D(s)| / prod_i |row i of D(s)|, in [0, 1]."""
        D = self(s, delay_order)
        return float(abs(np.linalg.det(D)) / np.prod(np.linalg.norm(D, axis=1)))

    def root_from(self, start: complex) -> complex | None:
        """Newton's method on det D from ``start``; None if it does not converge."""
        s = complex(start)
        for _ in range(_MAX_ITERATIONS):
            h = 1e-7 * max(abs(s), 1.0)
            derivative = (np.linalg.det(self(s + h)) - np.linalg.det(self(s - h))) / (2 * h)
            if derivative == 0.0 or not np.isfinite(derivative):
                return None
            step = np.linalg.det(self(s)) / derivative
            s -= step
            if abs(step) <= _STEP_TOLERANCE * max(abs(s), 1.0):
                return s if self.residual(s) < ACCEPTED_RESIDUAL else None
        return s if self.residual(s) < ACCEPTED_RESIDUAL else None


def check_exact_delay(system, tyre: str) -> None:
    """The exact delay is for the Von Schlippe tyre on a front axle."""
    if tyre != "von_schlippe" or not isinstance(system, System):
        raise ShimmyError(f"--delay exact --tyre {tyre}: the exact delay is for --tyre "
                          "von_schlippe on a front axle system (e.g. passenger_car, truck)")


def exact_delay_roots(model: FrontAxleModel, pade: ModalAnalysis,
                      system: System | None = None) -> list[ExactRoot]:
    """The exact-delay root continuing each Pade root (Im >= 0) of ``pade``, the modal
    analysis of ``model`` with the parameters of ``system`` (default: the model's)."""
    check_exact_delay(model.system, model.tyre_name)
    system = model.system if system is None else system
    D = CharacteristicMatrix(model, system)
    kinds = {m.eigenvalue: m.kind for m in pade.modes}
    floor = 1e-9 * np.abs(pade.eigenvalues)
    roots = []
    for value, small in zip(pade.eigenvalues, floor, strict=True):
        if value.imag < -small:
            continue
        exact = D.root_from(value)
        if exact is None or any(abs(exact - r.exact) <= 1e-8 * abs(exact) for r in roots):
            continue
        if abs(exact.imag) <= 1e-9 * abs(exact):
            exact = complex(exact.real, 0.0)
        ratio = _null_ratio(D(exact))
        phase = float(np.degrees(np.angle(ratio))) if np.isfinite(ratio) else float("nan")
        roots.append(ExactRoot(kinds.get(value, "real"), complex(value), exact,
                               D.residual(exact), abs(ratio), phase))
    return roots


def _null_ratio(D: np.ndarray) -> complex:
    """psi_a / y_a of the null vector of the (numerically singular) 2 x 2 matrix D."""
    _, _, vh = np.linalg.svd(D)
    y, psi = vh[-1].conj()
    return psi / y if abs(y) > 1e-12 * abs(psi) else complex(np.nan, np.nan)
