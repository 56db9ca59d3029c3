"""Analytic stability boundaries of the front axle with the straight tangent tyre
(thesis sec. 4.3, eq. 4.44-4.48), valid for k_ay = k_apsi = n = q = 0.

With m_t = m_a + m_w and the wheel's yaw inertia I_wpsi (rim + belt):

- r2 = c_ay I_wpsi / m_t (eq. 4.45);
- r3 = c_ay I_wpsi / m_t - C_Falpha (R tan eps + t_p) cos^2 eps
       + C_Falpha I_wpsi / (m_t (sigma + a - R tan eps)) (eq. 4.45);
- tan eps = -t_p / R, where the lateral force acts on the steering axis (eq. 4.46).
"""

import math

import numpy as np
from scipy.optimize import brentq

from shimmy_drake.parameters import System
from shimmy_drake.parameters.derived import relaxation_length, steered_body


def _terms(system: System) -> tuple:
    wheel = steered_body(system, include_belt=True)
    tyre = system.tyre
    return (system.axle.mass + wheel.mass, wheel.yaw_inertia, system.axle.lateral_stiffness,
            tyre.cornering_stiffness, tyre.loaded_radius, tyre.pneumatic_trail,
            tyre.half_contact_length, relaxation_length(system))


def applies(system: System) -> bool:
    """The boundaries assume no offsets and no axle damping (thesis sec. 4.3)."""
    axle = system.axle
    return (axle.steering_axis_offset == 0.0 and system.rim.cg_offset == 0.0
            and axle.lateral_damping == 0.0 and axle.yaw_damping == 0.0)


def r2(system: System, caster_rad: np.ndarray) -> np.ndarray:
    """Yaw stiffness boundary r2 [N m/rad] (independent of the caster)."""
    m_t, inertia, c_y, *_ = _terms(system)
    return np.full_like(np.asarray(caster_rad, float), c_y * inertia / m_t)


def r3(system: System, caster_rad: np.ndarray) -> np.ndarray:
    """Yaw stiffness boundary r3 [N m/rad] at each caster [rad]."""
    m_t, inertia, c_y, C, R, t_p, a, sigma = _terms(system)
    eps = np.asarray(caster_rad, float)
    t = np.tan(eps)
    return (c_y * inertia / m_t - C * (R * t + t_p) * np.cos(eps) ** 2
            + C * inertia / (m_t * (sigma + a - R * t)))


def moment_free_caster(system: System) -> float:
    """Caster [rad] with tan eps = -t_p / R (eq. 4.46)."""
    return math.atan(-system.tyre.pneumatic_trail / system.tyre.loaded_radius)


def max_stable_caster(system: System) -> float | None:
    """Caster eps_II [rad] where r2 and r3 meet, right of eps_I (eq. 4.46), i.e. the root of
    eq. 4.48, I_wpsi = m_t cos^2 eps (R tan eps + t_p)(sigma + a - R tan eps): the largest
    caster of the stable area (thesis fig. 4.4, 4.5); None when r3 stays above r2 up to
    where sigma + a - R tan eps vanishes."""
    R = system.tyre.loaded_radius
    _, _, _, _, _, _, a, sigma = _terms(system)
    low, high = moment_free_caster(system), min(math.atan((sigma + a) / R), 0.5 * math.pi)
    grid = np.linspace(low, high, 2001)[1:-1]
    gap = r3(system, grid) - r2(system, grid)
    change = np.flatnonzero(np.sign(gap[:-1]) != np.sign(gap[1:]))
    if change.size == 0:
        return None
    i = change[0]
    return float(brentq(lambda e: float(r3(system, e) - r2(system, e)), grid[i], grid[i + 1],
                        xtol=1e-14))
