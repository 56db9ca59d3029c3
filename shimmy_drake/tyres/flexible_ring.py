"""In-plane flexible ring tyre: a thin rotating ring on an elastic foundation around a rigid
wheel (La Paglia et al., sec. 2, fig. 1; Huang and Soedel 1987; Gong 1993), expanded in
circumferential harmonics n = 0..N.

Frame and coordinates. The ring is written in the frame fixed in space (x*, z*): the angle
theta is measured from x* in the direction of rotation, Omega > 0, and u_r = w(theta, t)
(outward) and u_theta = v(theta, t) (in the direction of rotation) are the displacements of
the ring point that is at theta at time t, from its steady circle of radius a. The paper
derives the equations in the frame rotating with the wheel; they are the same equations with
every time derivative there read as the material derivative
``D/Dt = d/dt + Omega d/dtheta`` here, so the fixed-frame equations have constant
coefficients, the wheel's translations x_w, z_w are fixed-frame coordinates, a load fixed in
space (a cleat, the contact) is a fixed input, and Drake's eigenvalues are the frequencies
seen from the fixed frame. A wave ``cos(n theta - omega t)`` travels in the direction of
rotation: a forward wave.

Per unit area of the ring (m = rho h [kg/m^2]; K [N/m] and D [N m] per unit width; k_r,
k_theta [N/m^3]; c_r, c_theta [N s/m^3]; primes are d/dtheta)::

    pretension (steady radial balance of pressure and centrifugal load, paper sec. 2):
        N0 = p0 a + m a^2 Omega^2                                                    (1)
    ring, radial (w) and circumferential (v), from Hamilton's principle with the membrane
    strain (v' + w)/a + beta^2/2, beta = (w' - v)/a, the Love curvature change
    (v' - w'')/a^2, the work of the pressure on the enclosed area and the kinetic energy
    of the rotating ring:
        m (D2w - 2 Omega Dv - Omega^2 w) + K/a^2 (v' + w) + D/a^4 (w'''' - v''')
            - N0/a^2 (w'' - v') - p0/a (w + v') + q_r = f_r                          (2)
        m (D2v + 2 Omega Dw - Omega^2 v) - K/a^2 (v'' + w') + D/a^4 (w''' - v'')
            - (N0/a^2 - p0/a) (w' - v) + q_theta = f_theta                           (3)
    foundation load on the ring, d_r and d_theta the ring's displacement relative to the
    wheel, the dampers turning with the wheel (so they see the material rate D/Dt):
        q_r = k_r d_r + c_r D(d_r),   d_r = w - x_w cos theta - z_w sin theta           (4)
        q_theta = k_theta d_th + c_theta D(d_th),
            d_th = v + x_w sin theta - z_w cos theta - a theta_w                      (5)
    wheel (free support), with the loads F_x, F_z, M_y of the input ``wheel_load``:
        m_w xdd_w = b a Int (q_r cos - q_theta sin) dtheta + F_x
        m_w zdd_w = b a Int (q_r sin + q_theta cos) dtheta + F_z
        I_w thetadd_w = b a^2 Int q_theta dtheta + M_y                               (6)

with Dw = dw/dt + Omega w' and D2w = d2w/dt2 + 2 Omega dw'/dt + Omega^2 w''. The Coriolis
terms (2 Omega) and the centrifugal terms (Omega^2 and N0) are those of the rotating frame.
Inextensibility is not assumed. A rigid translation and a rigid rotation of the free ring
(k_r = k_theta = 0) cost no force at any Omega. Eq. 1 takes the whole inflation load in the
ring's tension (the foundation springs are unstressed in the steady state), as the issue
prescribes: T0 = b N0.

Modal expansion: w = sum_n (w_cn cos n theta + w_sn sin n theta), v likewise, n = 0..N
(no w_s0, v_s0), and Galerkin projection of eq. 2-3 on each harmonic; the point load
[F_r, F_theta] of the input ``ring_load`` at the Context angle ``load_angle`` theta_0 has the
coefficients F cos(n theta_0) / (pi b a), F sin(n theta_0) / (pi b a) (n >= 1) and
F / (2 pi b a) (n = 0). An axisymmetric ring keeps the harmonics apart: the wheel couples
n = 1 (x_w, z_w) and n = 0 (theta_w) only, and the truncation at N changes the response to a
point load, not the frequency of any harmonic n <= N.

State (continuous): positions ``w_c0..w_cN, w_s1..w_sN, v_c0..v_cN, v_s1..v_sN`` [m] and,
with a free wheel, ``x_w, z_w`` [m], ``theta_w`` [rad]; then their rates, named with a
leading ``d``. Ports: input ``ring_load`` [F_r, F_theta] [N] (zero when not connected),
input ``wheel_load`` [F_x, F_z, M_y] [N, N, N m] (free wheel only, zero when not
connected); output ``state`` (the continuous state) and ``wheel_force`` [F_x, F_z, M_y], the
foundation's load on the wheel (with a clamped wheel, the hub load). Context parameters:
:data:`PARAMETERS`, so that a speed sweep sets the Context and does not rebuild.
"""

import numpy as np
from pydrake.systems.framework import BasicVector_, LeafSystem_
from pydrake.systems.scalar_conversion import TemplateSystem

from shimmy_drake.parameters.ring import FlexibleRingSystem

# Context parameters, in order (units in the docstring of ``ring_parameters``).
PARAMETERS = (
    "angular_speed", "mean_radius", "width", "mass_per_area", "axial_stiffness",
    "bending_stiffness", "pressure", "radial_stiffness", "circumferential_stiffness",
    "radial_damping", "circumferential_damping", "wheel_mass", "wheel_spin_inertia",
    "load_angle",
)
WHEEL_STATES = ("x_w", "z_w", "theta_w")


def parameter_values(system: FlexibleRingSystem, load_angle: float = 0.0) -> list[float]:
    """Values of :data:`PARAMETERS` from a system file, with the point load at ``load_angle``
    [rad]."""
    ring, foundation, wheel = system.ring, system.foundation, system.wheel
    return [
        system.angular_speed, ring.mean_radius, ring.width, ring.mass_per_area,
        ring.axial_stiffness, ring.bending_stiffness, ring.pressure,
        foundation.radial_stiffness, foundation.circumferential_stiffness,
        foundation.radial_damping, foundation.circumferential_damping,
        wheel.mass, wheel.spin_inertia, load_angle,
    ]


def position_names(harmonics: int, wheel_free: bool) -> tuple[str, ...]:
    """Names of the position coordinates, in state order."""
    n, m = range(harmonics + 1), range(1, harmonics + 1)
    ring = ([f"w_c{k}" for k in n] + [f"w_s{k}" for k in m]
            + [f"v_c{k}" for k in n] + [f"v_s{k}" for k in m])
    return tuple(ring) + (WHEEL_STATES if wheel_free else ())


def field_matrices(harmonics: int, wheel_free: bool, angles) -> tuple[np.ndarray, np.ndarray]:
    """Matrices W, V with w(angles) = W q and v(angles) = V q for the positions q [m]."""
    angles = np.atleast_1d(np.asarray(angles, dtype=float))[:, None]
    n = np.arange(harmonics + 1)
    cos, sin = np.cos(n * angles), np.sin(n * angles)[:, 1:]
    zero = np.zeros((angles.shape[0], 2 * harmonics + 1 + (3 if wheel_free else 0)))
    W = np.hstack([cos, sin, zero])
    V = np.hstack([zero[:, :2 * harmonics + 1], cos, sin, zero[:, 2 * harmonics + 1:]])
    return W, V


def d_theta(field, n):
    """d/dtheta of a field given as [cos coefficients, sin coefficients] over n."""
    return np.array([n * field[1], -n * field[0]])


@TemplateSystem.define("FlexibleRingTyre_")
def FlexibleRingTyre_(T):
    class Impl(LeafSystem_[T]):
        """A rotating flexible ring on an elastic foundation around a rigid wheel, eq. 1-6 of
        the module docstring, in harmonics n = 0..``harmonics``."""

        def _construct(self, parameters=None, harmonics=16, wheel_free=False,
                       converter=None):
            LeafSystem_[T].__init__(self, converter)
            if len(parameters) != len(PARAMETERS):
                raise ValueError(f"expected {len(PARAMETERS)} parameters")
            self._defaults = np.asarray(parameters, dtype=float)
            self.harmonics, self.wheel_free = int(harmonics), bool(wheel_free)
            self._n = np.arange(self.harmonics + 1)
            self.state_names = position_names(self.harmonics, self.wheel_free)
            self.state_names += tuple("d" + name for name in self.state_names)
            self._float = T is float
            self.DeclareNumericParameter(BasicVector_[T](self._defaults))
            self.DeclareVectorInputPort("ring_load", 2)
            if self.wheel_free:
                self.DeclareVectorInputPort("wheel_load", 3)
            size = len(self.state_names)
            self.DeclareContinuousState(size // 2, size // 2, 0)
            self.DeclareVectorOutputPort(
                "state", size, lambda context, output: output.SetFromVector(
                    context.get_continuous_state_vector().CopyToVector()),
                prerequisites_of_calc={self.xc_ticket()})
            self.DeclareVectorOutputPort(
                "wheel_force", 3, self._calc_wheel_force,
                prerequisites_of_calc={self.xc_ticket(), self.all_parameters_ticket()})

        def _construct_copy(self, other, converter=None):
            Impl._construct(self, other._defaults, other.harmonics, other.wheel_free,
                            converter=converter)

        @classmethod
        def from_system(cls, system: FlexibleRingSystem, harmonics: int | None = None):
            """The ring of a system file, truncated at ``harmonics`` (default: the file's N)."""
            return cls(parameter_values(system), harmonics or system.harmonics,
                       system.wheel.support == "free")

        def parameters(self, context) -> dict:
            """The Context parameters by name (:data:`PARAMETERS`)."""
            vector = context.get_numeric_parameter(0)
            values = vector.value() if self._float else vector.CopyToVector()
            return dict(zip(PARAMETERS, values, strict=True))

        def set_parameters(self, context, system: FlexibleRingSystem,
                           load_angle: float = 0.0) -> None:
            """Write a system's parameters (Omega included) into this ring's Context."""
            context.get_mutable_numeric_parameter(0).SetFromVector(
                parameter_values(system, load_angle))

        def set_speed(self, context, angular_speed: float) -> None:
            """Set the angular speed Omega [rad/s] in the Context."""
            context.get_mutable_numeric_parameter(0)[0] = angular_speed

        def fields(self, vector):
            """The ring fields w, v of a position (or rate) vector as [cos, sin] x n
            coefficient arrays (the sin row starting with a zero for n = 0), and the
            wheel's coordinates [x_w, z_w, theta_w] (empty when clamped)."""
            N = self.harmonics
            zero = np.zeros(1, dtype=vector.dtype)
            w = np.array([vector[:N + 1], np.concatenate([zero, vector[N + 1:2 * N + 1]])])
            v = np.array([vector[2 * N + 1:3 * N + 2],
                          np.concatenate([zero, vector[3 * N + 2:4 * N + 2]])])
            return w, v, vector[4 * N + 2:]

        def _wheel_fields(self, wheel, a):
            """The wheel's rigid motion as fields at the foundation's inner end, eq. 4-5."""
            w_h = np.zeros((2, self.harmonics + 1), dtype=wheel.dtype)
            v_h = np.zeros_like(w_h)
            if self.wheel_free:
                x, z, theta = wheel
                w_h[0, 1], w_h[1, 1] = x, z
                v_h[0, 1], v_h[1, 1], v_h[0, 0] = z, -x, a * theta
            return w_h, v_h

        def _foundation_loads(self, context, p):
            """q_r, q_theta of eq. 4-5 and the ring fields, material rates included."""
            state = context.get_continuous_state_vector().CopyToVector()
            half = state.size // 2
            (w, v, wheel), (dw, dv, dwheel) = self.fields(state[:half]), \
                self.fields(state[half:])
            Omega, a, n = p["angular_speed"], p["mean_radius"], self._n
            (w_h, v_h), (dw_h, dv_h) = self._wheel_fields(wheel, a), \
                self._wheel_fields(dwheel, a)
            Dw, Dv = dw + Omega * d_theta(w, n), dv + Omega * d_theta(v, n)
            D_d_r = Dw - dw_h - Omega * d_theta(w_h, n)
            D_d_th = Dv - dv_h - Omega * d_theta(v_h, n)
            q_r = p["radial_stiffness"] * (w - w_h) + p["radial_damping"] * D_d_r
            q_th = (p["circumferential_stiffness"] * (v - v_h)
                    + p["circumferential_damping"] * D_d_th)
            return q_r, q_th, (w, v, dw, dv, Dw, Dv)

        def _wheel_load_of(self, q_r, q_th, p):
            """The foundation's load on the wheel [F_x, F_z, M_y], eq. 6."""
            b, a = p["width"], p["mean_radius"]
            return [np.pi * b * a * (q_r[0, 1] - q_th[1, 1]),
                    np.pi * b * a * (q_r[1, 1] + q_th[0, 1]),
                    2.0 * np.pi * b * a**2 * q_th[0, 0]]

        def _calc_wheel_force(self, context, output):
            p = self.parameters(context)
            q_r, q_th, _ = self._foundation_loads(context, p)
            output.SetFromVector(self._wheel_load_of(q_r, q_th, p))

        def _point_load(self, context, p):
            """Coefficients [cos, sin] x n of the point load per unit area, f_r and f_theta."""
            port = self.get_input_port(0)
            load = port.Eval(context) if port.HasValue(context) else np.zeros(2)
            n, angle = self._n, p["load_angle"]
            shape = np.array([np.cos(n * angle), np.sin(n * angle)])
            shape[:, 0] *= 0.5
            scale = 1.0 / (np.pi * p["width"] * p["mean_radius"])
            return load[0] * scale * shape, load[1] * scale * shape

        def DoCalcTimeDerivatives(self, context, derivatives):
            p = self.parameters(context)
            Omega, a, m, n = p["angular_speed"], p["mean_radius"], p["mass_per_area"], self._n
            K, D, p0 = p["axial_stiffness"], p["bending_stiffness"], p["pressure"]
            q_r, q_th, (w, v, dw, dv, Dw, Dv) = self._foundation_loads(context, p)
            f_r, f_th = self._point_load(context, p)
            N0 = p0 * a + m * a**2 * Omega**2  # eq. 1

            def d(field, times=1):
                for _ in range(times):
                    field = d_theta(field, n)
                return field

            ring_r = (K / a**2 * (d(v) + w) + D / a**4 * (d(w, 4) - d(v, 3))
                      - N0 / a**2 * (d(w, 2) - d(v)) - p0 / a * (w + d(v)))  # eq. 2
            ring_th = (-K / a**2 * (d(v, 2) + d(w)) + D / a**4 * (d(w, 3) - d(v, 2))
                       - (N0 / a**2 - p0 / a) * (d(w) - v))  # eq. 3
            # Material accelerations D2w, D2v from eq. 2-3, then d2/dt2 = D2 - 2 Omega
            # d/dtheta d/dt - Omega^2 d2/dtheta2.
            D2w = (f_r - ring_r - q_r) / m + 2.0 * Omega * Dv + Omega**2 * w
            D2v = (f_th - ring_th - q_th) / m - 2.0 * Omega * Dw + Omega**2 * v
            ddw = D2w - 2.0 * Omega * d(dw) - Omega**2 * d(w, 2)
            ddv = D2v - 2.0 * Omega * d(dv) - Omega**2 * d(v, 2)
            accelerations = [ddw[0], ddw[1, 1:], ddv[0], ddv[1, 1:]]
            if self.wheel_free:
                port = self.get_input_port(1)
                external = port.Eval(context) if port.HasValue(context) else np.zeros(3)
                load = self._wheel_load_of(q_r, q_th, p)
                mass, inertia = p["wheel_mass"], p["wheel_spin_inertia"]
                accelerations.append([(load[0] + external[0]) / mass,
                                      (load[1] + external[1]) / mass,
                                      (load[2] + external[2]) / inertia])
            velocities = context.get_continuous_state_vector().CopyToVector()
            velocities = velocities[velocities.size // 2:]
            derivatives.get_mutable_vector().SetFromVector(
                np.concatenate([velocities, *accelerations]))

    return Impl


FlexibleRingTyre = FlexibleRingTyre_[None]
