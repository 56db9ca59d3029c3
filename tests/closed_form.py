"""The thesis's closed-form results for the front axle with the straight tangent tyre,
written out from the equations (J.W.L.H. Maas, 2009), independently of the package's code.

Symbols: m_a axle mass, m_w wheel mass (rim + belt), I the wheel's yaw inertia, N = q + n,
eps caster, R loaded radius, t_p pneumatic trail, C = C_Falpha, a half contact length,
sigma relaxation length, V speed, c_y = c_ay, c_psi = c_apsi, k_y = k_ay, k_psi = k_apsi.
"""

import dataclasses
import math

import numpy as np


@dataclasses.dataclass(frozen=True)
class AxleSymbols:
    m_a: float
    m_w: float
    I: float
    q: float
    n: float
    eps: float  # [rad]
    R: float
    t_p: float
    C: float
    a: float
    sigma: float
    V: float
    c_y: float
    c_psi: float
    k_y: float = 0.0
    k_psi: float = 0.0


def state_matrix(s: AxleSymbols) -> np.ndarray:
    """A of eq. 4.22 from M, K, C, F (eq. 4.16-4.21) and W_v, W_p (eq. 4.23).

    States [y_a, psi_a, dy_a, dpsi_a, alpha'].
    """
    m_t = s.m_a + s.m_w  # eq. 4.18
    N = s.q + s.n  # eq. 4.10
    ce = math.cos(s.eps)
    M = np.array([[m_t, -s.m_w * N * ce], [-s.m_w * N * ce, s.m_w * N**2 * ce**2 + s.I]])
    K = np.diag([s.k_y, s.k_psi])  # eq. 4.19
    Cs = np.diag([s.c_y, s.c_psi])  # eq. 4.20
    F = np.array([s.C, -s.C * (s.R * math.tan(s.eps) + s.n + s.t_p) * ce])  # eq. 4.21
    W_v = np.array([-1.0, (s.R * math.sin(s.eps) + s.n * ce - s.a * ce)]) / s.sigma  # eq. 4.23
    W_p = np.array([0.0, s.V * ce / s.sigma])
    Minv = np.linalg.inv(M)
    A = np.zeros((5, 5))
    A[0:2, 2:4] = np.eye(2)
    A[2:4, 0:2] = -Minv @ Cs
    A[2:4, 2:4] = -Minv @ K
    A[2:4, 4] = Minv @ F
    A[4, 0:2] = W_p
    A[4, 2:4] = W_v
    A[4, 4] = -s.V / s.sigma
    return A


def characteristic_coefficients(s: AxleSymbols) -> list[float]:
    """[a_0, ..., a_5] of eq. 4.42-4.43 (k_ay = k_apsi = n = q = 0), a_0 = 1.

    With m_t = m_a + m_w and e = R tan(eps) + t_p (the lever of the lateral force about the
    steering axis, divided by cos eps)::

      a1 = V / sigma
      a2 = C e cos^2(eps) (R tan eps - a) / (sigma I) + c_y / m_t + c_psi / I + C / (sigma m_t)
      a3 = C V e cos^2(eps) / (sigma I) + V c_y / (sigma m_t) + V c_psi / (sigma I)
      a4 = C c_y (R tan eps - a) e cos^2(eps) / (sigma m_t I) + C c_psi / (sigma m_t I)
           + c_y c_psi / (m_t I)
      a5 = C c_y V e cos^2(eps) / (sigma m_t I) + c_y c_psi V / (sigma m_t I)
    """
    m_t = s.m_a + s.m_w
    t = math.tan(s.eps)
    c2 = math.cos(s.eps) ** 2
    e = s.R * t + s.t_p
    C, V, sig, I, cy, cp = s.C, s.V, s.sigma, s.I, s.c_y, s.c_psi
    return [
        1.0,
        V / sig,
        C * e * c2 * (s.R * t - s.a) / (sig * I) + cy / m_t + cp / I + C / (sig * m_t),
        C * V * e * c2 / (sig * I) + V * cy / (sig * m_t) + V * cp / (sig * I),
        C * cy * (s.R * t - s.a) * e * c2 / (sig * m_t * I) + C * cp / (sig * m_t * I)
        + cy * cp / (m_t * I),
        C * cy * V * e * c2 / (sig * m_t * I) + cy * cp * V / (sig * m_t * I),
    ]


def hurwitz_stable(s: AxleSymbols) -> bool:
    """All Hurwitz determinants H1..H5 of the quintic positive (eq. 4.44)."""
    a0, a1, a2, a3, a4, a5 = characteristic_coefficients(s)
    H = np.array([
        [a1, a3, a5, 0, 0],
        [a0, a2, a4, 0, 0],
        [0, a1, a3, a5, 0],
        [0, a0, a2, a4, 0],
        [0, 0, a1, a3, a5],
    ])
    return all(np.linalg.det(H[:k, :k]) > 0.0 for k in range(1, 6))


def r2(s: AxleSymbols) -> float:
    """Yaw stiffness boundary r2 = c_ay I / m_t (eq. 4.45)."""
    return s.c_y * s.I / (s.m_a + s.m_w)


def r3(s: AxleSymbols) -> float:
    """Yaw stiffness boundary r3 (eq. 4.45)::

      r3 = c_ay I / m_t - C (R tan eps + t_p) cos^2 eps + C I / (m_t (sigma + a - R tan eps))
    """
    m_t = s.m_a + s.m_w
    t = math.tan(s.eps)
    return (s.c_y * s.I / m_t - s.C * (s.R * t + s.t_p) * math.cos(s.eps) ** 2
            + s.C * s.I / (m_t * (s.sigma + s.a - s.R * t)))


def caster_where_moment_vanishes(s: AxleSymbols) -> float:
    """Caster [rad] where the lateral force acts on the steering axis: tan eps = -t_p / R
    (eq. 4.46)."""
    return math.atan(-s.t_p / s.R)


def caster_where_r2_meets_r3(s: AxleSymbols) -> float:
    """Largest stable caster [rad], point II of fig. 4.4 (eq. 4.47-4.48), the root of
    I = m_t cos^2(eps) (a + sigma - R tan eps)(R tan eps + t_p), the first right of eq. 4.46."""
    from scipy.optimize import brentq

    m_t = s.m_a + s.m_w

    def residual(eps: float) -> float:
        t = math.tan(eps)
        return s.I - m_t * math.cos(eps) ** 2 * (s.a + s.sigma - s.R * t) * (s.R * t + s.t_p)

    grid = np.linspace(caster_where_moment_vanishes(s), math.radians(60.0), 6001)
    first = next(i for i, eps in enumerate(grid) if residual(eps) < 0.0)  # the first root
    return brentq(residual, grid[first - 1], grid[first], xtol=1e-14)
