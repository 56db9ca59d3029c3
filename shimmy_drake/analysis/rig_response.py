"""Step and frequency responses of a tyre on the rig (thesis sec. 3.2-3.3, figs 3.1-3.11).

Step responses come from Drake's ``Simulator`` on the tyre driven by the prescribed rim
motion; frequency responses from Drake's linearization of the rig diagram.
"""

import dataclasses

import numpy as np
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder, LeafSystem
from pydrake.systems.primitives import Linearize

from shimmy_drake.io.rig_inputs import check_input
from shimmy_drake.parameters import System
from shimmy_drake.rig import build_rig, input_displacement, input_motion
from shimmy_drake.tyres import tyre_class
from shimmy_drake.tyres.von_schlippe import string_transfer

OUTPUTS = ("Fy", "Mx", "Mz")  # [N], [N m], [N m]


@dataclasses.dataclass(frozen=True)
class StepResponse:
    """Tyre force and moments on the rim after a step of ``amplitude`` at distance 0."""

    tyre: str
    input: str
    speed: float  # [m/s]
    amplitude: float  # [rad] or [1/m]
    distance: np.ndarray  # travelled distance s = V t [m]
    loads: np.ndarray  # (3, samples): F_y [N], M_x [N m], M_z [N m]


@dataclasses.dataclass(frozen=True)
class FrequencyResponse:
    """Mounting-point load per unit input: complex, shape (3, frequencies)."""

    tyre: str
    input: str
    speed: float  # [m/s]
    frequency_hz: np.ndarray
    response: np.ndarray

    def magnitude(self) -> np.ndarray:
        return np.abs(self.response)

    def phase_deg(self) -> np.ndarray:
        """Phase [deg], unwrapped along frequency from a start in (-175, 185], so that a
        response that starts in opposition (M_z to side slip) starts at +180 deg."""
        phase = np.degrees(np.unwrap(np.angle(self.response), axis=1))
        start = phase[:, :1]
        return phase - start + (start + 175.0) % 360.0 - 175.0


class _PrescribedRimMotion(LeafSystem):
    """``rim_motion`` after a step in a rig input at t = 0 (see :func:`input_motion`)."""

    def __init__(self, name: str, amplitude: float, speed: float):
        LeafSystem.__init__(self)
        self.DeclareVectorOutputPort("rim_motion", 6, lambda c, o: o.SetFromVector(
            input_motion(name, amplitude, speed, c.get_time())))


def step_response(system: System, tyre: str, input_name: str, *, amplitude: float,
                  speed: float, distance: float, samples: int = 401,
                  distances: np.ndarray | None = None) -> StepResponse:
    """Simulate a step of ``amplitude`` in ``input_name`` at ``speed``, out to ``distance``
    (``samples`` points), or at the travelled ``distances`` [m] given (increasing, >= 0:
    those of a measurement).

    As in the thesis (sec. 2.6, 3.2) the output is the tyre's load on the rim without the
    wheel's inertia terms. A step in a rim position (the yaw step) carries an impulse in its
    rate, which moves the state at t = 0+ by the rate's input matrix times the step
    (x(0+) = B_rate du); the Dirac in the output itself is left out. Integrated with error
    control (Runge-Kutta 3, accuracy 1e-7).
    """
    check_input(input_name)
    if distances is None:
        distances = np.linspace(0.0, distance, samples)
    distances = np.asarray(distances, dtype=float)
    distance = float(distances[-1])
    builder = DiagramBuilder()
    source = builder.AddSystem(_PrescribedRimMotion(input_name, amplitude, speed))
    tyre_system = builder.AddSystem(tyre_class(tyre).from_system(system))
    builder.Connect(source.get_output_port(0), tyre_system.GetInputPort("rim_motion"))
    simulator = Simulator(builder.Build())
    integrator = simulator.get_mutable_integrator()
    integrator.set_target_accuracy(1e-7)
    integrator.set_maximum_step_size(0.05 * distance / speed)
    integrator.request_initial_step_size_target(0.005 * distance / speed)
    context = simulator.get_mutable_context()
    tyre_context = tyre_system.GetMyMutableContextFromRoot(context)
    tyre_system.set_speed(tyre_context, speed)
    tyre_context.SetContinuousState(_impulse_response_start(tyre_system, tyre_context,
                                                            input_name, amplitude, speed))
    loads = np.empty((3, distances.size))
    for i, s in enumerate(distances):
        simulator.AdvanceTo(s / speed)
        loads[:, i] = tyre_system.GetOutputPort("rim_force").Eval(tyre_context)
    return StepResponse(tyre, input_name, speed, amplitude, distances, loads)


def _impulse_response_start(tyre_system, tyre_context, input_name: str, amplitude: float,
                            speed: float) -> np.ndarray:
    """State at t = 0+ after the rate impulse that a step in rim position carries."""
    jump = input_motion(input_name, amplitude, speed, 0.0)[:3]
    probe = tyre_system.CreateDefaultContext()
    probe.SetTimeStateAndParametersFrom(tyre_context)
    probe.SetContinuousState(np.zeros(tyre_system.num_continuous_states()))
    tyre_system.GetInputPort("rim_motion").FixValue(probe, np.concatenate([np.zeros(3), jump]))
    return tyre_system.EvalTimeDerivatives(probe).CopyToVector()


class RigLinearization:
    """The rig of one tyre model, built once, linearized for any numeric parameter values
    of the same system (what a fit or a speed sweep changes): no rebuild per evaluation.

    The rig is linearized from ``rim_acceleration`` to ``mounting_load`` (``rim_force``
    when ``inertia`` is False); the acceleration a unit input needs is s^2 (Y, Psi)
    (:func:`~shimmy_drake.rig.input_displacement`).
    """

    def __init__(self, system: System, tyre: str):
        self.rig = build_rig(system, tyre)
        self.context = self.rig.diagram.CreateDefaultContext()
        self.rig.diagram.get_input_port(0).FixValue(self.context, np.zeros(3))

    def response(self, system: System, input_name: str, *, speed: float,
                 frequency_hz: np.ndarray, inertia: bool = True) -> FrequencyResponse:
        """Load per unit ``input_name`` at ``speed`` with the numeric values of ``system``."""
        self.rig.set_system(self.context, dataclasses.replace(system, speed=speed))
        diagram = self.rig.diagram
        output = diagram.GetOutputPort("mounting_load" if inertia else "rim_force")
        linear = Linearize(diagram, self.context,
                           input_port_index=diagram.get_input_port(0).get_index(),
                           output_port_index=output.get_index())
        A, B, C, D = linear.A(), linear.B(), linear.C(), linear.D()
        s = 2j * np.pi * np.asarray(frequency_hz, dtype=float)
        Y, Psi = input_displacement(input_name, s, speed)
        acceleration = s**2 * np.array([Y, Psi, np.zeros_like(s)])  # (3, frequencies)
        identity = np.eye(A.shape[0])
        response = np.empty((3, s.size), dtype=complex)
        for k, sk in enumerate(s):
            response[:, k] = (C @ np.linalg.solve(sk * identity - A, B) + D) @ acceleration[:, k]
        return FrequencyResponse(self.rig.tyre_name, input_name, speed,
                                 np.asarray(frequency_hz, float), response)


def frequency_response(system: System, tyre: str, input_name: str, *, speed: float,
                       frequency_hz: np.ndarray, inertia: bool = True,
                       exact_delay: bool = False) -> FrequencyResponse:
    """Load per unit input at the rim's mounting point, from Drake's linearization
    (:class:`RigLinearization`). ``exact_delay`` (Von Schlippe only) replaces the Pade
    delay by exp(-s tau) in the string's contact forces.
    """
    check_input(input_name)
    result = RigLinearization(system, tyre).response(system, input_name, speed=speed,
                                                     frequency_hz=frequency_hz,
                                                     inertia=inertia)
    if exact_delay:
        s = 2j * np.pi * result.frequency_hz
        Y, Psi = input_displacement(input_name, s, speed)
        correction = _exact_delay_correction(system, speed, s, Y, Psi)
        result = dataclasses.replace(result, response=result.response + correction)
    return result


def _exact_delay_correction(system: System, speed: float, s, Y, Psi) -> np.ndarray:
    """Exact-delay minus Pade string forces for contact motion (Y, Psi) (rigid wheel,
    no camber: y_c = Y, psi_c = Psi), as [F_y, M_x = R F_y, M_z]."""
    at_speed = dataclasses.replace(system, speed=speed)
    exact = string_transfer(s, at_speed)
    pade = string_transfer(s, at_speed, delay_order=system.tyre.pade_order)
    F_y = (exact["Fy_y"] - pade["Fy_y"]) * Y + (exact["Fy_psi"] - pade["Fy_psi"]) * Psi
    M_z = (exact["Mz_y"] - pade["Mz_y"]) * Y + (exact["Mz_psi"] - pade["Mz_psi"]) * Psi
    return np.vstack([F_y, system.tyre.loaded_radius * F_y, M_z])
