"""Tyre test rig: prescribed rim motion in, force and moments at the rim's mounting point out
(thesis sec. 2.6 and chapter 3; the flat-bed rig of Blundell and Harty, sec. 5.7).

The rim is held at zero camber and moved laterally and in yaw while the road moves under it
at V. Three inputs (thesis eq. 2.50-2.52), each defined by the rim displacement it needs per
unit input, ``(Y, Psi)`` as functions of the Laplace variable s:

- ``side_slip`` alpha [rad]: lateral velocity dy_r/dt = -V alpha, no yaw: (-V/s, 0);
- ``yaw`` psi [rad]: pure yaw of the rim, no lateral motion: (0, 1);
- ``turn_slip`` phi [1/m]: yaw rate dpsi_r/dt = -V phi with dy_r/dt = V psi_r, so that the
  side slip (eq. 2.2) stays zero: (-V^2/s^2, -V/s), which is eq. 2.52.

The rig diagram integrates a rim acceleration input [ydd_r, psidd_r, gammadd_r] into the rim
motion that drives the tyre, and outputs both the tyre's ``rim_force`` and the
``mounting_load``: the load the wheel passes to the mount, rim_force minus the inertia of
the wheel (ST, VS: rim + belt) or of the rim (RR), gyroscopic terms included (eq. 2.47-2.49).
It is signed so that in a steady state it equals the tyre force (F_y = C_Falpha alpha).
"""

import dataclasses

import numpy as np
from pydrake.systems.framework import BasicVector_, Diagram, DiagramBuilder, LeafSystem_
from pydrake.systems.scalar_conversion import TemplateSystem

from shimmy_drake.io.rig_inputs import check_input
from shimmy_drake.parameters import System
from shimmy_drake.parameters.derived import steered_body
from shimmy_drake.plants.drake_templates import faster_template_scopes
from shimmy_drake.tyres import tyre_class

faster_template_scopes()  # before any TemplateSystem is defined or instantiated


def input_displacement(name: str, s, speed: float) -> tuple:
    """Rim displacement (Y, Psi) per unit of input ``name`` at Laplace variable(s) ``s``."""
    s = np.asarray(s, dtype=complex)
    V, zero, one = speed, np.zeros_like(s), np.ones_like(s)
    table = {"side_slip": (-V / s, zero), "yaw": (zero, one), "turn_slip": (-(V**2) / s**2, -V / s)}
    return table[check_input(name)]


def input_motion(name: str, amplitude: float, speed: float, t: float) -> np.ndarray:
    """Rim motion [y, psi, gamma, dy, dpsi, dgamma] at time t >= 0 after a step of
    ``amplitude`` in input ``name`` at t = 0 (the time-domain form of
    :func:`input_displacement`)."""
    V, A = speed, amplitude
    if check_input(name) == "side_slip":
        return np.array([-V * A * t, 0.0, 0.0, -V * A, 0.0, 0.0])
    if name == "yaw":
        return np.array([0.0, A, 0.0, 0.0, 0.0, 0.0])
    return np.array([-(V**2) * A * t**2 / 2, -V * A * t, 0.0, -(V**2) * A * t, -V * A, 0.0])


@TemplateSystem.define("RimKinematics_")
def RimKinematics_(T):
    class Impl(LeafSystem_[T]):
        """Double integrator from ``rim_acceleration`` [ydd_r, psidd_r, gammadd_r] to
        ``rim_motion`` [y_r, psi_r, gamma_r, dy_r, dpsi_r, dgamma_r] (its state)."""

        def _construct(self, converter=None):
            LeafSystem_[T].__init__(self, converter)
            self.DeclareVectorInputPort("rim_acceleration", 3)
            self.DeclareContinuousState(3, 3, 0)
            self.DeclareVectorOutputPort(
                "rim_motion", 6, lambda c, o: o.SetFromVector(
                    c.get_continuous_state_vector().CopyToVector()),
                prerequisites_of_calc={self.xc_ticket()})

        def _construct_copy(self, other, converter=None):
            Impl._construct(self, converter=converter)

        def DoCalcTimeDerivatives(self, context, derivatives):
            x = context.get_continuous_state_vector().CopyToVector()
            a = self.get_input_port(0).Eval(context)
            derivatives.get_mutable_vector().SetFromVector(np.concatenate([x[3:], a]))

    return Impl


@TemplateSystem.define("MountingLoad_")
def MountingLoad_(T):
    class Impl(LeafSystem_[T]):
        """``mounting_load`` = ``rim_force`` minus the inertia load of the body on the
        mount (eq. 2.47-2.49): with H = I_gamma w_x x + I_omega Omega y + I_psi w_z z,
        dH/dt = [I_gamma gammadd - I_omega Omega psid, ., I_psi psidd + I_omega Omega gammad]
        (right-handed camber about x, spin Omega = V/R_e about +y for forward rolling).
        Parameters: V, R_e, mass, yaw, camber and spin inertia of the body."""

        PARAMETERS = ("speed", "effective_radius", "mass", "yaw_inertia", "camber_inertia",
                      "spin_inertia")

        def _construct(self, parameters=None, converter=None):
            LeafSystem_[T].__init__(self, converter)
            self._defaults = np.asarray(parameters, dtype=float)
            self.DeclareNumericParameter(BasicVector_[T](self._defaults))
            self.DeclareVectorInputPort("rim_force", 3)
            self.DeclareVectorInputPort("rim_motion", 6)
            self.DeclareVectorInputPort("rim_acceleration", 3)
            self.DeclareVectorOutputPort("mounting_load", 3, self._calc)

        def _construct_copy(self, other, converter=None):
            Impl._construct(self, other._defaults, converter=converter)

        def _calc(self, context, output):
            p = dict(zip(self.PARAMETERS, context.get_numeric_parameter(0).CopyToVector(),
                         strict=True))
            force = self.get_input_port(0).Eval(context)
            motion = self.get_input_port(1).Eval(context)
            ydd, psidd, gammadd = self.get_input_port(2).Eval(context)
            spin_momentum = p["spin_inertia"] * p["speed"] / p["effective_radius"]
            inertia = [
                p["mass"] * ydd,
                p["camber_inertia"] * gammadd - spin_momentum * motion[4],
                p["yaw_inertia"] * psidd + spin_momentum * motion[5],
            ]
            output.SetFromVector([force[i] - inertia[i] for i in range(3)])

    return Impl


def mounting_parameters(system: System, rigid_wheel: bool) -> list[float]:
    """[V, R_e, m, I_psi, I_gamma, I_omega] of the body on the mount (ST, VS: rim + belt)."""
    body = steered_body(system, include_belt=rigid_wheel)
    return [system.speed, system.tyre.effective_radius, body.mass, body.yaw_inertia,
            body.camber_inertia, body.spin_inertia]


@dataclasses.dataclass
class Rig:
    """A tyre model on the rig, and the handles to set its speed."""

    system: System
    tyre_name: str
    diagram: Diagram
    tyre: LeafSystem_
    load: LeafSystem_

    def set_speed(self, context, speed: float) -> None:
        """Forward speed V [m/s] of the road under the tyre, in ``context``."""
        self.tyre.set_speed(self.tyre.GetMyMutableContextFromRoot(context), speed)
        self.load.GetMyMutableContextFromRoot(context).get_mutable_numeric_parameter(0)[0] = speed

    def set_system(self, context, system: System) -> None:
        """Every numeric parameter of tyre and mount from ``system`` (speed included); the
        structure (slip law, Pade order) stays that of the system the rig was built for."""
        self.tyre.set_parameters(self.tyre.GetMyMutableContextFromRoot(context), system)
        self.load.GetMyMutableContextFromRoot(context).get_mutable_numeric_parameter(
            0).SetFromVector(mounting_parameters(system, self.tyre.rigid_wheel))


def build_rig(system: System, tyre: str) -> Rig:
    """The rig diagram: input ``rim_acceleration``, outputs ``rim_force``, ``mounting_load``."""
    tyre_type = tyre_class(tyre)
    builder = DiagramBuilder()
    kinematics = builder.AddNamedSystem("rim_kinematics", RimKinematics_[None]())
    tyre_system = builder.AddNamedSystem(tyre, tyre_type.from_system(system))
    load = builder.AddNamedSystem(
        "mounting_load", MountingLoad_[None](mounting_parameters(system, tyre_type.rigid_wheel)))
    builder.Connect(kinematics.get_output_port(0), tyre_system.GetInputPort("rim_motion"))
    builder.Connect(tyre_system.GetOutputPort("rim_force"), load.GetInputPort("rim_force"))
    builder.Connect(kinematics.get_output_port(0), load.GetInputPort("rim_motion"))
    builder.ExportInput(kinematics.get_input_port(0), "rim_acceleration")
    builder.ConnectInput("rim_acceleration", load.GetInputPort("rim_acceleration"))
    builder.ExportOutput(tyre_system.GetOutputPort("rim_force"), "rim_force")
    builder.ExportOutput(load.get_output_port(0), "mounting_load")
    diagram = builder.Build()
    diagram.set_name(f"tyre rig with {tyre} tyre")
    return Rig(system, tyre, diagram, tyre_system, load)
