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


def von_schlippe_state_matrix(s: AxleSymbols) -> np.ndarray:
    """A of the front axle with the Von Schlippe tyre (Pade 2), eq. 4.24-4.34.

    States [y_a, psi_a, dy_a, dpsi_a, z, dz, ddz]. Eq. 4.24::

      sigma a^2/(3V^3) z''' + (a^2 + 3 a sigma)/(3V^2) z'' + (sigma + a)/V z' + z
          = y_a + (sigma + a - R tan eps - n) cos eps psi_a
      F_y = C/(sigma + a) (z + a^2/(3V^2) z'' - y_a + (R tan eps + n) cos eps psi_a)
      M_z = C_Malpha (cos eps psi_a - z'/V),   C_Malpha = -t_p C

    and the axle (eq. 4.27, 4.29):
    M q'' + K q' + C_s q = [F_y, (-F_y (R tan eps + n) + M_z) cos eps].
    """
    m_t, N, ce, te = s.m_a + s.m_w, s.q + s.n, math.cos(s.eps), math.tan(s.eps)
    M = np.array([[m_t, -s.m_w * N * ce], [-s.m_w * N * ce, s.m_w * N**2 * ce**2 + s.I]])
    Minv = np.linalg.inv(M)
    lever = (s.R * te + s.n) * ce
    C_M = -s.t_p * s.C
    sa, V, a = s.sigma + s.a, s.V, s.a
    # F_y and M_z as rows over the state
    F_y = s.C / sa * np.array([-1.0, lever, 0, 0, 1.0, 0, a**2 / (3 * V**2)])
    M_z = C_M * np.array([0, ce, 0, 0, 0, -1.0 / V, 0])
    A = np.zeros((7, 7))
    A[0, 2] = A[1, 3] = A[4, 5] = A[5, 6] = 1.0
    generalized = np.vstack([F_y, -F_y * lever + M_z * ce])
    generalized[0, 0] -= s.c_y
    generalized[1, 1] -= s.c_psi
    generalized[0, 2] -= s.k_y
    generalized[1, 3] -= s.k_psi
    A[2:4, :] = Minv @ generalized
    lead = np.array([1.0, (sa - s.R * te - s.n) * ce, 0, 0, -1.0, -sa / V,
                     -(a**2 + 3 * a * s.sigma) / (3 * V**2)])
    A[6, :] = lead / (s.sigma * a**2 / (3 * V**3))
    return A


@dataclasses.dataclass(frozen=True)
class RingSymbols:
    """Rigid ring parameters (table 3.1 / 5.1 symbols); the axle's steered body is the rim."""

    R_e: float
    C_cF: float  # C_cFalpha from eq. 2.42
    C_cFphi: float
    C_cMphi: float
    m_b: float
    I_bpsi: float
    I_bgamma: float
    I_bomega: float
    c_by: float
    k_by: float
    c_bpsi: float
    k_bpsi: float
    c_bgamma: float
    k_bgamma: float
    m_c: float
    I_cpsi: float
    c_cy: float
    k_cy: float
    c_cpsi: float
    k_cpsi: float


def rigid_ring_state_matrix(s: AxleSymbols, r: RingSymbols) -> np.ndarray:
    """A of the front axle with the rigid ring tyre (eq. 4.35-4.41, 2.23-2.39, appendix E).

    ``s`` carries the rim as the steered body (m_w -> m_r, I -> I_rpsi, eq. 4.36).
    States [y_a, psi_a, y_b, psi_b, gamma_b, y_c, psi_c] (positions), their rates, then
    [alpha', alpha'_t, phi'_c, phi'_F2, phi'_1, phi'_2]. Built column by column from the
    linear right-hand side written below.
    """
    n_q = 7
    size = 2 * n_q + 6
    ce, se = math.cos(s.eps), math.sin(s.eps)
    m_t, N = s.m_a + s.m_w, s.q + s.n
    M_axle = np.array([[m_t, -s.m_w * N * ce], [-s.m_w * N * ce, s.m_w * N**2 * ce**2 + s.I]])
    Omega, V, sc = s.V / r.R_e, s.V, s.a  # sigma_c = a

    def rhs(x: np.ndarray) -> np.ndarray:
        y_a, psi_a, y_b, psi_b, g_b, y_c, psi_c = x[:n_q]
        dy_a, dpsi_a, dy_b, dpsi_b, dg_b, dy_c, dpsi_c = x[n_q:2 * n_q]
        al, al_t, ph_c, ph_F2, ph_1, ph_2 = x[2 * n_q:]
        # rim kinematics, eq. 4.3
        y_r, psi_r, g_r = y_a - s.n * ce * psi_a, ce * psi_a, -se * psi_a
        dy_r, dpsi_r, dg_r = dy_a - s.n * ce * dpsi_a, ce * dpsi_a, -se * dpsi_a
        # rim-belt loads on the rim (eq. 2.20, 4.37-4.38)
        F_b = r.c_by * (y_b - y_r) + r.k_by * (dy_b - dy_r)
        M_bz = r.c_bpsi * (psi_b - psi_r) + r.k_bpsi * (dpsi_b - dpsi_r + Omega * (g_b - g_r))
        M_bx = r.c_bgamma * (g_b - g_r) + r.k_bgamma * (dg_b - dg_r - Omega * (psi_b - psi_r))
        # residual springs, belt to contact patch (eq. 2.22-2.23)
        F_c = r.c_cy * (y_c - y_b - s.R * g_b) + r.k_cy * (dy_c - dy_b - s.R * dg_b)
        M_c = r.c_cpsi * (psi_c - psi_b) + r.k_cpsi * (dpsi_c - dpsi_b)
        # slip model (eq. 2.24-2.39), w1 = 1, w2 = 4
        F_y = r.C_cF * al + r.C_cFphi * (2 * ph_c - ph_F2)
        M_z = -s.t_p * r.C_cF * (2 * al - al_t) + r.C_cMphi * (ph_c + 4.0 * (ph_1 - ph_2))
        slip = [(V * psi_c - dy_c - V * al) / sc, (V * psi_c - dy_c - V * al_t) / (sc / 2),
                (-dpsi_c - V * ph_c) / sc, (-dpsi_c - V * ph_F2) / (sc / 2),
                (-dpsi_c - V * ph_1) / (sc / 2), (-dpsi_c - V * ph_2) / (sc / 1.5)]
        # axle, eq. 4.40-4.41 via the generalized forces of the rim loads (eq. 4.39)
        Q = np.array([
            -s.c_y * y_a - s.k_y * dy_a + F_b,
            -s.c_psi * psi_a - s.k_psi * dpsi_a - s.n * ce * F_b + ce * M_bz - se * M_bx,
        ])
        dd_axle = np.linalg.solve(M_axle, Q)
        dd_belt = [(-F_b + F_c) / r.m_b,
                   (-r.I_bomega * Omega * dg_b - M_bz + M_c) / r.I_bpsi,
                   (r.I_bomega * Omega * dpsi_b - M_bx + s.R * F_c) / r.I_bgamma]
        dd_patch = [(-F_c + F_y) / r.m_c, (-M_c + M_z) / r.I_cpsi]
        return np.concatenate([x[n_q:2 * n_q], dd_axle, dd_belt, dd_patch, slip])

    return np.column_stack([rhs(column) for column in np.eye(size)])
