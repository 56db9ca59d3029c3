"""Wiring: front axle plant + rim adapters + tyre model -> one Drake ``Diagram``."""

import dataclasses

from pydrake.systems.framework import Context, Diagram, DiagramBuilder, LeafSystem

from shimmy_drake.adapters import RimForceApplier, RimMotionSensor
from shimmy_drake.derived import steered_body
from shimmy_drake.parameters import System
from shimmy_drake.plants.front_axle import FrontAxle, add_front_axle
from shimmy_drake.tyres import tyre_class


@dataclasses.dataclass
class FrontAxleModel:
    """A front axle with a tyre model, and the handles to set its parameters.

    The diagram's continuous state is ``state_names``: the plant's
    [y_a, psi_a, dy_a, dpsi_a] followed by the tyre model's own states.
    """

    system: System
    tyre_name: str
    diagram: Diagram
    axle: FrontAxle
    tyre: LeafSystem
    state_names: tuple[str, ...]

    def create_context(self, system: System | None = None) -> Context:
        """A Context at zero state with the parameters of ``system`` (default: as built)."""
        context = self.diagram.CreateDefaultContext()
        if system is not None:
            self.set_parameters(context, system)
        return context

    def set_parameters(self, context: Context, system: System) -> None:
        """Write every parameter of ``system`` into ``context``: no rebuild for a sweep.

        Only the tyre model and the Pade order (which set the state dimension) are fixed
        by the build.
        """
        plant_context = self.axle.plant.GetMyMutableContextFromRoot(context)
        body = steered_body(system, include_belt=self.tyre.rigid_wheel)
        self.axle.set_parameters(plant_context, system.axle, body)
        self.tyre.set_parameters(self.tyre.GetMyMutableContextFromRoot(context), system)

    def set_speed(self, context: Context, speed: float) -> None:
        """Set the forward speed V [m/s] in ``context``."""
        self.tyre.set_speed(self.tyre.GetMyMutableContextFromRoot(context), speed)


def build_front_axle(system: System, tyre: str = "straight_tangent") -> FrontAxleModel:
    """The front axle of ``system`` with the tyre model named ``tyre``."""
    tyre_type = tyre_class(tyre)
    builder = DiagramBuilder()
    body = steered_body(system, include_belt=tyre_type.rigid_wheel)
    axle = add_front_axle(builder, system.axle, body)
    tyre_system = builder.AddNamedSystem(tyre, tyre_type.from_system(system))
    connect_tyre(builder, axle.plant, int(axle.wheel.index()), tyre_system)
    diagram = builder.Build()
    diagram.set_name(f"front axle with {tyre} tyre")
    names = tuple(axle.state_names) + tuple(tyre_system.state_names)
    if len(names) != diagram.num_continuous_states():
        raise AssertionError("state names do not cover the diagram state")
    return FrontAxleModel(system, tyre, diagram, axle, tyre_system, names)


def connect_tyre(builder: DiagramBuilder, plant, body_index: int, tyre: LeafSystem) -> None:
    """Close the loop plant -> rim motion -> tyre -> rim force -> plant for one body."""
    sensor = builder.AddNamedSystem("rim_motion_sensor", RimMotionSensor(body_index))
    applier = builder.AddNamedSystem("rim_force_applier", RimForceApplier(body_index))
    builder.Connect(plant.get_body_poses_output_port(), sensor.get_input_port(0))
    builder.Connect(plant.get_body_spatial_velocities_output_port(), sensor.get_input_port(1))
    builder.Connect(sensor.get_output_port(0), tyre.GetInputPort("rim_motion"))
    builder.Connect(tyre.GetOutputPort("rim_force"), applier.get_input_port(0))
    builder.Connect(applier.get_output_port(0), plant.get_applied_spatial_force_input_port())
