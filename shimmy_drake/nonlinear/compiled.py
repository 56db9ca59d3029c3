"""The compiled simulation path: the same front axle (or castered wheel) as
:func:`~shimmy_drake.diagrams.build_front_axle`, with only Drake's C++ systems on the hot
path (issue 19).

The diagram::

    MultibodyPlant (double; bodies and joints only) --state [q; v]--> SymbolicVectorSystem
        state: the tyre model's states; input [q; v]; Context parameters:
        the tyre's (speed included), stiffness c and damping k per joint, SteeringMoments'
        output [tau; F]: tau = J(q)^T F + springs, dampers, kingpin moments; F the rim force
    --tau--> the plant's applied_generalized_force input;  F --> exported ``rim_force``

Why this design (measured in one process on this machine, ratios to the Python diagram):

- The plant stays a ``MultibodyPlant`` in double, so the rigid-body dynamics are Drake's,
  exact at every angle; its derivatives equal the Python diagram's to rounding at any state,
  not only in a small-angle range as a Lur'e form (LinearSystem + slip law) would.
- The plant's own springs and joint dampers cost two thirds of its evaluation (a
  ``LinearBushingRollPitchYaw``, a ``RevoluteSpring``, joint damping: 41 against 14 us per
  evaluation under load), so the compiled plant has none and the symbolic system applies
  -c q - k v, as the force elements do (a prismatic bushing's force is -c_ay y_a).
- The symbolic system is made from the existing systems' ``Expression`` conversions: the
  plant's kinematics (``ToSymbolic``: body pose and velocity in q, v), the rim motion sensor,
  the tyre model (``ToSymbolic``), the rim force applier, and :func:`steering_moment`; the
  generalized force is J^T of the applier's spatial force, J the plant's Jacobian. One
  system, not a chain: Drake's stateless ``SymbolicVectorSystem`` cannot sit in a continuous
  diagram (its time derivatives assert a non-empty state), and the framework's cost per
  system exceeds the cost of the repeated subexpressions.
- The whole right-hand side as one ``SymbolicVectorSystem`` (mass matrix and bias term in
  ``Expression``, solved in closed form) evaluates slower than the double plant (2 x).

Parameters: the tyre's, the joint springs and dampers, kingpin friction, free play and the
pulse are the symbolic system's Context parameters; masses and inertias the plant's. The
geometry of the kinematics (the plant's frame poses: caster, steering axis offset, trail)
is compiled into the expressions, and a system with other geometry gets its own build
(cached per model; about 30 ms, printed by ``benchmarks/bench_simulate.py``).
"""

import dataclasses
import time
import weakref
from typing import Any, NamedTuple

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform_
from pydrake.multibody.tree import FixedOffsetFrame_, FrameIndex, JacobianWrtVariable
from pydrake.symbolic import Expression, MakeVectorVariable, Variable
from pydrake.systems.framework import Context, Diagram, DiagramBuilder
from pydrake.systems.primitives import Demultiplexer, SymbolicVectorSystem

from shimmy_drake.adapters import (
    RimForceApplier_,
    RimMotionSensor_,
    SteeringMoments,
    steering_moment,
)
from shimmy_drake.diagrams import FrontAxleModel, add_plant
from shimmy_drake.nonlinear.integration import Run, Setup, integrate

# Builds kept per model: one per structure (a map over caster makes one each).
_MAX_BUILDS = 8
_BUILDS: dict[int, dict["Structure", "CompiledModel"]] = {}


class Structure(NamedTuple):
    """What a build compiles in: the plant's frame poses (3 x 4 entries each: caster,
    steering axis offset, trail), and which piecewise terms the symbolic system has. The
    terms are left out where they do not act because Drake differentiates neither a clip
    at zero free play nor an ``if_then_else`` (the pulse): without them the compiled
    diagram converts to AutoDiff for ``Linearize``."""

    geometry: tuple[float, ...]
    kingpin_friction: bool
    free_play: bool
    pulse: bool


def structure_of(model: FrontAxleModel, system, pulse: bool = False) -> Structure:
    """The :class:`Structure` of ``model`` for ``system``, with a pulse term or not."""
    plant = model.axle.plant
    context = plant.CreateDefaultContext()
    model.axle.configure(context, system, model.tyre.rigid_wheel)
    geometry = tuple(float(v) for frame in _fixed_frames(plant)
                     for v in frame.GetPoseInParentFrame(context).GetAsMatrix34().ravel())
    axle = getattr(system, "axle", None)  # none for a castered wheel
    return Structure(geometry, axle is not None and axle.kingpin_friction > 0.0,
                     axle is not None and axle.free_play > 0.0, bool(pulse))


def _fixed_frames(plant) -> list:
    frames = (plant.get_frame(FrameIndex(i)) for i in range(plant.num_frames()))
    return [f for f in frames if isinstance(f, FixedOffsetFrame_[float])]


@dataclasses.dataclass
class CompiledModel:
    """The compiled diagram of a model for one geometry, and the handles to set it up.

    ``state_names`` are the model's: the compiled diagram has the same state, in order.
    """

    diagram: Diagram
    plant: Any  # the plant handle (FrontAxle or CasteredWheel) without force elements
    forces: SymbolicVectorSystem
    tyre: Any  # the model's tyre system: parameter values and ``rigid_wheel``
    state_names: tuple[str, ...]
    structure: Structure
    build_seconds: float  # [s] wall time of the build

    def parameter_values(self, system, pulse=None) -> list[float]:
        """The symbolic system's parameters: the tyre's, stiffness and damping per joint,
        and :class:`~shimmy_drake.adapters.SteeringMoments`' (moment, start, stop, M_f, w,
        delta, c_apsi)."""
        stiffness, damping = self.plant.joint_springs(system)
        moments = dict.fromkeys(SteeringMoments.PARAMETERS, 0.0)
        moments["kingpin_friction_width"] = 1.0
        axle = getattr(system, "axle", None)
        if axle is not None:
            moments.update(kingpin_friction=axle.kingpin_friction, free_play=axle.free_play,
                           yaw_stiffness=axle.yaw_stiffness)
            if axle.kingpin_friction > 0.0:
                moments["kingpin_friction_width"] = axle.kingpin_friction_width
        if pulse is not None:
            moments.update(moment=pulse.moment, start=pulse.start, stop=pulse.stop)
        return [*self.tyre.parameter_values(system), *stiffness, *damping, *moments.values()]

    def set_parameters(self, context: Context, system, pulse=None) -> None:
        """Write the parameters of ``system`` (and a steering ``pulse``) into ``context``;
        ``system`` must have this build's :class:`Structure` (:func:`compiled_model` picks
        the build)."""
        if pulse is not None and not self.structure.pulse:
            raise ValueError("a pulse needs a build with the pulse term: "
                             "compiled_model(model, system, pulse=True)")
        self.plant.configure(self.plant.plant.GetMyMutableContextFromRoot(context), system,
                             self.tyre.rigid_wheel)
        self.forces.GetMyMutableContextFromRoot(context).get_mutable_numeric_parameter(
            0).SetFromVector(self.parameter_values(system, pulse))

    def create_context(self, system, pulse=None) -> Context:
        """A Context at zero state with the parameters of ``system``."""
        context = self.diagram.CreateDefaultContext()
        self.set_parameters(context, system, pulse)
        return context

    def setup(self, system, pulse=None) -> Setup:
        """This diagram as a simulation path (:mod:`~shimmy_drake.nonlinear.integration`)."""
        port = self.diagram.GetOutputPort("rim_force")
        return Setup(self.diagram, lambda context: self.set_parameters(context, system, pulse),
                     port.Eval)

    def derivatives(self, state, system, time: float = 0.0, pulse=None) -> np.ndarray:
        """The time derivatives of the state (in ``state_names`` order) for ``system``."""
        context = self.create_context(system, pulse)
        context.SetTime(time)
        context.SetContinuousState(np.asarray(state, dtype=float))
        return self.diagram.EvalTimeDerivatives(context).CopyToVector()

    def simulate(self, system, initial_state, *, duration: float, samples: int = 1001,
                 pulse=None, integrator: str = "runge_kutta3", accuracy: float = 1e-6) -> Run:
        """Integrate from ``initial_state`` (full state vector) with Drake's Simulator."""
        return integrate(self.setup(system, pulse), initial_state, duration=duration,
                         samples=samples, steering=self.state_names.index("psi_a"),
                         integrator=integrator, accuracy=accuracy)


def compiled_model(model: FrontAxleModel, system=None, pulse: bool = False) -> CompiledModel:
    """The compiled diagram of ``model`` for the structure of ``system`` (default: the
    model's; ``pulse``: with the steering pulse term), built once per model and structure.
    """
    system = model.system if system is None else system
    builds = _BUILDS.get(id(model))
    if builds is None:
        builds = _BUILDS[id(model)] = {}
        weakref.finalize(model, _BUILDS.pop, id(model), None)
    structure = structure_of(model, system, pulse)
    if structure not in builds:
        if len(builds) >= _MAX_BUILDS:
            builds.pop(next(iter(builds)))
        builds[structure] = build_compiled(model, system, pulse)
    return builds[structure]


def build_compiled(model: FrontAxleModel, system, pulse: bool = False) -> CompiledModel:
    """Build the compiled diagram of ``model`` with the structure of ``system``."""
    start = time.perf_counter()
    structure = structure_of(model, system, pulse)
    builder = DiagramBuilder()
    plant = add_plant(builder, system, model.tyre.rigid_wheel, force_elements=False)
    forces = builder.AddNamedSystem("compiled_forces",
                                    _symbolic_forces(model, system, structure))
    nv = plant.plant.num_velocities()
    split = builder.AddSystem(Demultiplexer([nv, 3]))
    builder.Connect(plant.plant.get_state_output_port(), forces.get_input_port(0))
    builder.Connect(forces.get_output_port(0), split.get_input_port(0))
    builder.Connect(split.get_output_port(0),
                    plant.plant.get_applied_generalized_force_input_port())
    builder.ExportOutput(split.get_output_port(1), "rim_force")
    diagram = builder.Build()
    diagram.set_name(f"compiled {model.diagram.get_name()}")
    if diagram.num_continuous_states() != len(model.state_names):
        raise AssertionError("the compiled state differs from the model's")
    return CompiledModel(diagram, plant, forces, model.tyre, model.state_names, structure,
                         time.perf_counter() - start)


def _symbolic_forces(model: FrontAxleModel, system,
                     structure: Structure) -> SymbolicVectorSystem:
    """The tyre, the rim kinematics and the generalized forces as one symbolic system."""
    reference = model.axle.plant
    plant = reference.ToSymbolic()
    context = plant.CreateDefaultContext()
    double_context = reference.CreateDefaultContext()
    model.axle.configure(double_context, system, model.tyre.rigid_wheel)
    for frame in _fixed_frames(reference):
        pose = frame.GetPoseInParentFrame(double_context).GetAsMatrix34()
        plant.get_frame(frame.index()).SetPoseInParentFrame(context,
                                                            RigidTransform_[Expression](pose))
    nq, nv = plant.num_positions(), plant.num_velocities()
    x = MakeVectorVariable(nq + nv, "x")
    plant.SetPositionsAndVelocities(context, x)
    wheel = plant.get_body(model.axle.wheel.index())
    rim_motion = _output(RimMotionSensor_[Expression](int(wheel.index())), [
        AbstractValue.Make(plant.get_body_poses_output_port().Eval(context)),
        AbstractValue.Make(plant.get_body_spatial_velocities_output_port().Eval(context))])

    tyre = model.tyre.ToSymbolic()
    tyre_context = tyre.CreateDefaultContext()
    tyre_state = MakeVectorVariable(tyre.num_continuous_states(), "x_t")
    tyre_parameters = MakeVectorVariable(len(model.tyre.PARAMETERS), "p_t")
    tyre_context.SetContinuousState(tyre_state)
    tyre_context.get_mutable_numeric_parameter(0).SetFromVector(tyre_parameters)
    tyre.GetInputPort("rim_motion").FixValue(tyre_context, rim_motion)
    dynamics = tyre.EvalTimeDerivatives(tyre_context).CopyToVector()
    rim_force = tyre.GetOutputPort("rim_force").Eval(tyre_context)

    (applied,) = _output(RimForceApplier_[Expression](int(wheel.index())), [rim_force])
    jacobian = plant.CalcJacobianSpatialVelocity(
        context, JacobianWrtVariable.kV, wheel.body_frame(), np.zeros(3),
        plant.world_frame(), plant.world_frame())
    stiffness, damping = MakeVectorVariable(nq, "c"), MakeVectorVariable(nv, "k")
    moments = MakeVectorVariable(len(SteeringMoments.PARAMETERS), "m")
    t = Variable("t")
    tau = jacobian.T @ applied.F_Bq_W.get_coeffs() - stiffness * x[:nq] - damping * x[nq:]
    steering = nq - 1  # psi_a, the last joint (as in build_front_axle)
    values = dict(zip(SteeringMoments.PARAMETERS, moments, strict=True))
    if not structure.kingpin_friction:
        values["kingpin_friction"] = 0.0
    if not structure.free_play:
        values["free_play"] = values["yaw_stiffness"] = 0.0
    if not structure.pulse:
        values["moment"] = 0.0
    tau[steering] += steering_moment(Expression(t), Expression(x[steering]),
                                     Expression(x[nq + steering]), list(values.values()))
    return SymbolicVectorSystem(
        time=t, state=tyre_state, input=x,
        parameter=[*tyre_parameters, *stiffness, *damping, *moments],
        dynamics=dynamics, output=[*tau, *rim_force])


def _output(system, inputs: list) -> Any:
    """Output 0 of a symbolic leaf system for fixed inputs (vectors or abstract values)."""
    context = system.CreateDefaultContext()
    for index, value in enumerate(inputs):
        system.get_input_port(index).FixValue(context, value)
    return system.get_output_port(0).Eval(context)
