"""Wiring: a plant (front axle, or castered wheel test machine) + rim adapters + tyre model
-> one Drake ``Diagram``."""

import dataclasses

from pydrake.systems.framework import Context, Diagram, DiagramBuilder, LeafSystem

from shimmy_drake.adapters import RimForceApplier, RimMotionSensor, SteeringMoments
from shimmy_drake.parameters.castered import CasteredWheelSystem
from shimmy_drake.parameters.derived import steered_body
from shimmy_drake.plants.castered_wheel import add_castered_wheel
from shimmy_drake.plants.front_axle import add_front_axle, kingpin_width
from shimmy_drake.tyres import tyre_class


@dataclasses.dataclass
class FrontAxleModel:
    """A plant with a tyre model, and the handles to set its parameters.

    ``axle`` is the plant's handle object (:class:`~shimmy_drake.plants.front_axle.FrontAxle`
    or :class:`~shimmy_drake.plants.castered_wheel.CasteredWheel`). The diagram's continuous
    state is ``state_names``: the plant's ([y_a, psi_a, dy_a, dpsi_a], or [psi_a, dpsi_a]
    for the castered wheel) followed by the tyre model's own states.
    """

    system: object
    tyre_name: str
    diagram: Diagram
    axle: object
    tyre: LeafSystem
    state_names: tuple[str, ...]
    # Kingpin friction, free play and a steering moment pulse (zero unless set).
    moments: LeafSystem = None

    def create_context(self, system=None) -> Context:
        """A Context at zero state with the parameters of ``system`` (default: as built)."""
        context = self.diagram.CreateDefaultContext()
        self.set_parameters(context, self.system if system is None else system)
        return context

    def set_parameters(self, context: Context, system) -> None:
        """Write every parameter of ``system`` into ``context``: no rebuild for a sweep.

        Only the tyre model and the Pade order (which set the state dimension) are fixed
        by the build.
        """
        plant_context = self.axle.plant.GetMyMutableContextFromRoot(context)
        self.axle.configure(plant_context, system, self.tyre.rigid_wheel)
        self.tyre.set_parameters(self.tyre.GetMyMutableContextFromRoot(context), system)
        axle = getattr(system, "axle", None)
        if axle is not None:
            if axle.kingpin_friction > 0.0:
                kingpin_width(axle)  # the error for a zero width, before any evaluation
            self.moments.set_values(
                self.moments.GetMyMutableContextFromRoot(context),
                kingpin_friction=axle.kingpin_friction,
                kingpin_friction_width=axle.kingpin_friction_width,
                free_play=axle.free_play, yaw_stiffness=axle.yaw_stiffness)

    def set_speed(self, context: Context, speed: float) -> None:
        """Set the forward speed V [m/s] in ``context``."""
        self.tyre.set_speed(self.tyre.GetMyMutableContextFromRoot(context), speed)


def build_front_axle(system, tyre: str = "straight_tangent") -> FrontAxleModel:
    """The plant of ``system`` with the tyre model named ``tyre``: the front axle of a
    :class:`~shimmy_drake.parameters.System`, the test machine of a
    :class:`~shimmy_drake.parameters.castered.CasteredWheelSystem`."""
    tyre_type = tyre_class(tyre, system)
    builder = DiagramBuilder()
    plant = add_plant(builder, system, tyre_type.rigid_wheel)
    tyre_system = builder.AddNamedSystem(tyre, tyre_type.from_system(system))
    connect_tyre(builder, plant.plant, int(plant.wheel.index()), tyre_system)
    steering = plant.plant.num_positions() - 1  # psi_a, the last joint (y_a first if any)
    moments = builder.AddNamedSystem("steering_moments",
                                     SteeringMoments(plant.plant.num_positions(), steering))
    builder.Connect(plant.plant.get_state_output_port(), moments.get_input_port(0))
    builder.Connect(moments.get_output_port(0),
                    plant.plant.get_applied_generalized_force_input_port())
    diagram = builder.Build()
    diagram.set_name(f"{plant.plant.get_name()} with {tyre} tyre")
    names = tuple(plant.state_names) + tuple(tyre_system.state_names)
    if len(names) != diagram.num_continuous_states():
        raise AssertionError("state names do not cover the diagram state")
    model = FrontAxleModel(system, tyre, diagram, plant, tyre_system, names, moments)
    return model


def add_plant(builder: DiagramBuilder, system, rigid_wheel: bool,
              force_elements: bool = True):
    """The plant of ``system`` (front axle or castered wheel test machine), its steered body
    rim + belt for a ``rigid_wheel`` tyre model; without springs and joint dampers for
    ``force_elements=False``."""
    if isinstance(system, CasteredWheelSystem):
        return add_castered_wheel(builder, system, force_elements=force_elements)
    if system.axle.kingpin_friction > 0.0:
        kingpin_width(system.axle)  # a clear error now rather than at the first step
    return add_front_axle(builder, system.axle, steered_body(system, include_belt=rigid_wheel),
                          force_elements=force_elements)


def connect_tyre(builder: DiagramBuilder, plant, body_index: int, tyre: LeafSystem) -> None:
    """Close the loop plant -> rim motion -> tyre -> rim force -> plant for one body."""
    sensor = builder.AddNamedSystem("rim_motion_sensor", RimMotionSensor(body_index))
    applier = builder.AddNamedSystem("rim_force_applier", RimForceApplier(body_index))
    builder.Connect(plant.get_body_poses_output_port(), sensor.get_input_port(0))
    builder.Connect(plant.get_body_spatial_velocities_output_port(), sensor.get_input_port(1))
    builder.Connect(sensor.get_output_port(0), tyre.GetInputPort("rim_motion"))
    builder.Connect(tyre.GetOutputPort("rim_force"), applier.get_input_port(0))
    builder.Connect(applier.get_output_port(0), plant.get_applied_spatial_force_input_port())
