"""Moreland's point contact tyre (Collins 1971, sec. III, eq. 3-6).

The footprint's reference point is deflected by Delta from the wheel centre and its footprint
twisted by psi_t from the wheel plane. In the road frame (y left, yaw counter-clockwise; Collins's
lateral axis X points the other way, X = -y) his equations read::

    F_y = k_1 Delta + c_L dDelta/dt                       (eq. 3, force on the wheel)
    M_z = mu_1 psi_t                                       (eq. 4)
    -c F_y = psi_t + c_1 dpsi_t/dt,  c_1 = c_1,0 + c_1,v V   (eq. 5)
    dy_r/dt + dDelta/dt = V (psi_r + psi_t)                (eq. 6, rolling without slip)

With c_1 = 0 (de Carbon's tyre) psi_t = -c F_y is algebraic and Delta the only state.
"""

from pydrake.systems.framework import LeafSystem_
from pydrake.systems.scalar_conversion import TemplateSystem

from shimmy_drake.tyres.interface import TyreSystem


def point_contact_parameter_values(system) -> list[float]:
    tyre = system.tyre
    return [system.speed, tyre.lateral_stiffness, tyre.lateral_damping,
            tyre.torsional_stiffness, tyre.yaw_coefficient, tyre.time_constant,
            tyre.time_constant_per_speed]


@TemplateSystem.define("PointContactTyre_")
def PointContactTyre_(T):
    class Impl(TyreSystem, LeafSystem_[T]):
        """Point contact tyre with the common ports; state [Delta, psi_t], or [Delta] when
        built without a time constant. Context parameters: V [m/s], k_1 [N/m],
        c_L [N s/m], mu_1 [N m/rad], c [rad/N], c_1,0 [s], c_1,v [s^2/m]."""

        PARAMETERS = ("speed", "lateral_stiffness", "lateral_damping", "torsional_stiffness",
                      "yaw_coefficient", "time_constant", "time_constant_per_speed")
        parameter_values = staticmethod(point_contact_parameter_values)
        rigid_wheel = True

        @classmethod
        def from_system(cls, system):
            tyre = system.tyre
            lag = tyre.time_constant > 0.0 or tyre.time_constant_per_speed > 0.0
            return cls(cls.parameter_values(system), lag)

        def _construct(self, parameters=None, lag: bool = True, converter=None):
            LeafSystem_[T].__init__(self, converter)
            self._lag = bool(lag)
            self.state_names = ("Delta", "psi_t") if self._lag else ("Delta",)
            self.declare_tyre_interface(T, parameters, len(self.state_names),
                                         self._calc_rim_force, feedthrough=True)

        def _construct_copy(self, other, converter=None):
            Impl._construct(self, other._defaults, other._lag, converter=converter)

        def _rates(self, context) -> tuple:
            """(dDelta/dt, dpsi_t/dt or None, F_y, psi_t) at the current state and input."""
            p = self.parameters(context)
            x = context.get_continuous_state_vector().CopyToVector()
            _, psi_r, _, dy_r, _, _ = self._rim_motion.Eval(context).tolist()
            V, k_1, c_L, c = (p["speed"], p["lateral_stiffness"], p["lateral_damping"],
                              p["yaw_coefficient"])
            if self._lag:
                delta, psi_t = x
                d_delta = V * (psi_r + psi_t) - dy_r
                force = k_1 * delta + c_L * d_delta
                c_1 = p["time_constant"] + p["time_constant_per_speed"] * V
                return d_delta, (-c * force - psi_t) / c_1, force, psi_t
            (delta,) = x
            d_delta = (V * psi_r - dy_r - V * c * k_1 * delta) / (1.0 + V * c * c_L)
            force = k_1 * delta + c_L * d_delta
            return d_delta, None, force, -c * force

        def DoCalcTimeDerivatives(self, context, derivatives):
            d_delta, d_psi_t, _, _ = self._rates(context)
            rates = [d_delta] if d_psi_t is None else [d_delta, d_psi_t]
            derivatives.get_mutable_vector().SetFromVector(rates)

        def _calc_rim_force(self, context, output):
            _, _, force, psi_t = self._rates(context)
            moment = self.parameters(context)["torsional_stiffness"] * psi_t
            output.SetFromVector([force, 0.0 * force, moment])

    return Impl


PointContactTyre = PointContactTyre_[None]
