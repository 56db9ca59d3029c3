"""The freely castered wheel with the stretched string in the frequency domain (Collins 1971,
sec. IV-V): the exact delay exp(-2hs/V), Smiley's truncated series, and amplitude ratios.

Per unit steering angle psi (the wheel centre at y_r = -L psi, the drive of the leading
point d = sigma + h - L with sigma = 1/c_v; Collins eq. 16-18, the thesis's eq. 2.6)::

    y_1 = d psi / (1 + s sigma / V),    y_2 = D(s) y_1,    D = exp(-s 2h/V)
    Delta = (y_1 + y_2)/2 + L,          psi_t = (y_1 - y_2)/(2h) - 1
    chi(s) = I s^2 + C_D s + L (k_1 + c_L s) Delta - U_2 psi_t = 0    (Collins eq. 19)

(moments about the pivot: I psidd = -C_D psid - L F + M, F = k_1 Delta + c_L dDelta/dt,
M = U_2 psi_t, eq. 1-2, 13-15). With D replaced by a polynomial or rational approximant,
chi times (1 + s sigma/V) and D's denominator is a polynomial whose roots are the
eigenvalues.
"""

import dataclasses

import numpy as np
from numpy.polynomial import Polynomial
from scipy.optimize import fsolve

from shimmy_drake.analysis.maps import StabilityMap
from shimmy_drake.parameters import with_values
from shimmy_drake.parameters.castered import CasteredWheelSystem, string_constants
from shimmy_drake.tyres.pade import pade_coefficients


def amplitude_ratio(eigenvalue: complex) -> float:
    """Ratio of successive (half a period apart) peaks |A_{m+1}/A_m| = exp(pi n / omega) of
    a root s = n + i omega (Collins sec. VI)."""
    return float(np.exp(np.pi * eigenvalue.real / abs(eigenvalue.imag)))


def _terms(system: CasteredWheelSystem) -> dict:
    k = string_constants(system)
    tyre, machine = system.tyre, system.machine
    sigma = 1.0 / k["c_v"]
    h, L = tyre.half_contact_length, machine.trail
    return {"I": machine.inertia, "C_D": machine.pivot_damping, "L": L, "h": h,
            "k_1": tyre.lateral_stiffness, "c_L": tyre.lateral_damping, "U_2": k["U_2"],
            "sigma": sigma, "d": sigma + h - L, "tau": 2.0 * h / system.speed,
            "V": system.speed}


def characteristic(system: CasteredWheelSystem, s: np.ndarray) -> np.ndarray:
    """chi(s) with the exact delay (Collins eq. 19), divided by I."""
    t = _terms(system)
    s = np.asarray(s, dtype=complex)
    lead = t["d"] / (1.0 + s * t["sigma"] / t["V"])
    delay = np.exp(-s * t["tau"])
    delta = lead * (1.0 + delay) / 2.0 + t["L"]
    twist = lead * (1.0 - delay) / (2.0 * t["h"]) - 1.0
    chi = (t["I"] * s**2 + t["C_D"] * s + t["L"] * (t["k_1"] + t["c_L"] * s) * delta
           - t["U_2"] * twist)
    return chi / t["I"]


def characteristic_polynomial(system: CasteredWheelSystem, numerator: Polynomial,
                              denominator: Polynomial) -> Polynomial:
    """chi (1 + s sigma/V) Q_D, for the delay approximant D = N_D / Q_D in powers of s."""
    t = _terms(system)
    s = Polynomial([0.0, 1.0])
    lag = 1.0 + s * t["sigma"] / t["V"]
    inertia = (t["I"] * s**2 + t["C_D"] * s) * lag * denominator
    delta = t["d"] * (denominator + numerator) / 2.0 + t["L"] * lag * denominator
    twist = t["d"] * (denominator - numerator) / (2.0 * t["h"]) - lag * denominator
    return inertia + t["L"] * (t["k_1"] + t["c_L"] * s) * delta - t["U_2"] * twist


def pade_polynomials(order: int, tau: float) -> tuple[Polynomial, Polynomial]:
    """(N_D, Q_D) of the [n/n] Pade approximant of exp(-s tau)."""
    c = pade_coefficients(order) * tau ** np.arange(order + 1)
    return Polynomial(c * (-1.0) ** np.arange(order + 1)), Polynomial(c)


def smiley_polynomials(tau: float, order: int = 3) -> tuple[Polynomial, Polynomial]:
    """(N_D, 1): Smiley's Taylor series of exp(-s tau) truncated after s^order (eq. 25)."""
    k = np.arange(order + 1)
    factorial = np.cumprod(np.concatenate([[1.0], np.arange(1, order + 1)]))
    return Polynomial((-tau) ** k / factorial), Polynomial([1.0])


@dataclasses.dataclass(frozen=True)
class SmileyRoots:
    """Roots of Smiley's fourth-order characteristic polynomial, false root removed."""

    roots: np.ndarray  # the three that approximate the delay system
    false_root: complex | None  # the large positive real root of the truncation (B4 < 0)
    leading_coefficient: float  # B4 (negative when c-bar > 0, Collins sec. V)


def smiley_roots(system: CasteredWheelSystem) -> SmileyRoots:
    """Smiley's approximation (Collins eq. 25). With B4 < 0 and B0 > 0 the quartic has a
    positive real root that the truncated series introduces; it is discarded: the real
    root of largest modulus when B4 < 0 (Collins sec. V-VI)."""
    t = _terms(system)
    polynomial = characteristic_polynomial(system, *smiley_polynomials(t["tau"]))
    roots = polynomial.roots()
    leading = float(polynomial.coef[-1])
    real = np.flatnonzero(np.abs(roots.imag) <= 1e-9 * np.abs(roots))
    if leading >= 0.0 or real.size == 0:
        return SmileyRoots(roots, None, leading)
    false = real[np.argmax(np.abs(roots[real]))]
    return SmileyRoots(np.delete(roots, false), complex(roots[false]), leading)


def prominent_root(roots: np.ndarray) -> complex | None:
    """The least damped oscillatory root (largest real part among Im > 0), or None."""
    oscillatory = roots[roots.imag > 1e-9 * np.abs(roots)]
    return None if oscillatory.size == 0 else complex(oscillatory[np.argmax(oscillatory.real)])


def smiley_map(system: CasteredWheelSystem, x: tuple[str, np.ndarray],
               y: tuple[str, np.ndarray]) -> tuple[StabilityMap, int]:
    """The map of Smiley's approximation over ``x`` and ``y`` = (key, values), and how many
    grid points had the truncation's false positive root (B4 < 0), which is discarded:
    largest real part, amplitude ratio and frequency of the prominent root (NaN where
    no root oscillates)."""
    shape = (1, len(y[1]), len(x[1]))
    max_real, ratio, frequency = (np.full(shape, np.nan) for _ in range(3))
    discarded = 0
    for j, i in np.ndindex(shape[1:]):
        point = with_values(system, {y[0]: float(y[1][j]), x[0]: float(x[1][i])})
        result = smiley_roots(point)
        discarded += result.false_root is not None and result.false_root.real > 0.0
        max_real[0, j, i] = np.max(result.roots.real)
        root = prominent_root(result.roots)
        if root is not None:
            ratio[0, j, i], frequency[0, j, i] = amplitude_ratio(root), root.imag / (2 * np.pi)
    speeds = np.array([system.speed])
    monotonic = np.zeros(shape, dtype=bool)
    return StabilityMap("stretched_string_smiley", system.name, x[0], np.asarray(x[1]), y[0],
                        np.asarray(y[1]), speeds, max_real, monotonic, ratio,
                        frequency), int(discarded)


def exact_boundary(system: CasteredWheelSystem, trail: float, speed: float,
                   frequency_hz: float) -> tuple[float, float] | None:
    """The speed [m/s] and frequency [Hz] where chi(i omega) = 0 (Collins eq. 20) at
    ``trail``, by Newton iteration from a guess (e.g. an approximant's boundary);
    None when it does not converge."""
    scale = np.array([speed, 2.0 * np.pi * frequency_hz])  # unknowns relative to the guess

    def residual(x: np.ndarray) -> list[float]:
        v, omega = x * scale
        if v <= 0.0 or omega <= 0.0:
            return [1e6, 1e6]
        point = with_values(system, {"speed": float(v), "machine.trail": trail})
        value = characteristic(point, np.array([1j * omega]))[0] / omega**2
        return [value.real, value.imag]

    solution, _, converged, _ = fsolve(residual, np.ones(2), full_output=True, xtol=1e-12)
    v, omega = solution * scale
    if converged != 1 or not 0.5 < solution[0] < 2.0 or not 0.5 < solution[1] < 2.0:
        return None
    return float(v), float(omega / (2.0 * np.pi))


def boundary_crossings(ratio: np.ndarray, frequency: np.ndarray, trails: np.ndarray,
                       speeds: np.ndarray) -> list[tuple[float, float, float]]:
    """(trail, speed, frequency [Hz]) where the amplitude ratio over (speed, trail) crosses
    1 along the speed axis, linearly interpolated between grid speeds."""
    points = []
    for i, trail in enumerate(trails):
        excess = ratio[:, i] - 1.0
        for j in np.flatnonzero(np.sign(excess[:-1]) * np.sign(excess[1:]) < 0):
            w = excess[j] / (excess[j] - excess[j + 1])
            points.append((float(trail), float(speeds[j] + w * (speeds[j + 1] - speeds[j])),
                           float(frequency[j, i] + w * (frequency[j + 1, i] - frequency[j, i]))))
    return points


def exact_boundary_points(system: CasteredWheelSystem,
                          guesses: list[tuple[float, float, float]]) -> list[tuple]:
    """The exact delay system's boundary (Collins eq. 20) refined from approximate
    (trail, speed, frequency) points; points that do not converge are left out."""
    found = []
    for trail, speed, frequency in guesses:
        exact = exact_boundary(system, trail, speed, frequency)
        if exact is not None:
            found.append((trail, *exact))
    return found
