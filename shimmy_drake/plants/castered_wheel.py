"""Freely castered wheel on a test machine ``MultibodyPlant`` (Collins 1971, fig. 1, eq. 1-2).

world -> revolute joint about the vertical pivot axis (``psi_a``) -> the machine's frame
with the wheel, whose centre lies the trail L behind the pivot. The pivot moves at V along x
with the road frame, so it is fixed in the plant's world. With the wheel centre as the body
origin the pivot frame sits at (L, 0, 0) on the body, a ``FixedOffsetFrame`` whose pose is a
Context parameter, so a map over the trail needs no rebuild: for small angles
y_r = -L psi_a, psi_r = psi_a (Collins eq. 16 with x = L psi). The body's centre of mass is
placed on the pivot with the machine's inertia I about it, so that I is the moment of
inertia about the pivot whatever the trail (Collins treats I as given). Pivot damping C_D is
joint damping (eq. 2). Gravity is off.
"""

import dataclasses

import numpy as np
from pydrake.math import RigidTransform
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import (
    FixedOffsetFrame,
    RevoluteJoint,
    RigidBody,
    RotationalInertia,
    SpatialInertia,
)
from pydrake.systems.framework import Context, DiagramBuilder

from shimmy_drake.parameters.castered import CasteredWheelSystem, Machine
from shimmy_drake.plants.illustration import connect_scene_graph, register_illustration

# Names of the plant's continuous state: the steering angle about the pivot and its rate.
STATE_NAMES = ("psi_a", "dpsi_a")
# Mass given to the machine's body [kg]: it sits on the pivot, so it does not enter.
_BODY_MASS = 1.0


def machine_spatial_inertia(machine: Machine) -> SpatialInertia:
    """Centre of mass on the pivot, L ahead of the wheel centre, inertia I about z there."""
    inertia = machine.inertia
    return SpatialInertia.MakeFromCentralInertia(
        _BODY_MASS, np.array([machine.trail, 0.0, 0.0]),
        RotationalInertia(inertia, inertia, inertia))


@dataclasses.dataclass
class CasteredWheel:
    """The test machine plant and the handles that set its parameters in a Context."""

    plant: MultibodyPlant
    wheel: RigidBody
    pivot: RevoluteJoint
    pivot_on_wheel: FixedOffsetFrame
    # False for a plant built without its pivot damper (``force_elements=False``).
    force_elements: bool = True

    state_names = STATE_NAMES

    @staticmethod
    def joint_springs(system: CasteredWheelSystem) -> tuple[list[float], list[float]]:
        """No stiffness on the pivot; its damping C_D, as the joint damper applies it."""
        return [0.0], [system.machine.pivot_damping]

    @staticmethod
    def springs(system: CasteredWheelSystem) -> tuple[np.ndarray, np.ndarray]:
        """No spring on the pivot; its damper C_D."""
        return np.zeros((1, 1)), np.array([[system.machine.pivot_damping]])

    def configure(self, context: Context, system: CasteredWheelSystem, rigid_wheel: bool) -> None:
        """Write the machine's parameters into the plant's Context."""
        self.configure_body(context, system, rigid_wheel)
        if self.force_elements:
            self.pivot.SetDampingVector(context, [system.machine.pivot_damping])

    def configure_body(self, context: Context, system: CasteredWheelSystem,
                       rigid_wheel: bool) -> None:
        """Only what the mass matrix and the Jacobian depend on: inertia and trail."""
        machine = system.machine
        self.wheel.SetSpatialInertiaInBodyFrame(context, machine_spatial_inertia(machine))
        self.pivot_on_wheel.SetPoseInParentFrame(
            context, RigidTransform([machine.trail, 0.0, 0.0]))


def add_castered_wheel(builder: DiagramBuilder, system: CasteredWheelSystem,
                       scene_graph=None, wheel_radius: float = 0.23,
                       force_elements: bool = True) -> CasteredWheel:
    """Add the finalized test machine plant to ``builder`` (with illustration geometry when
    a ``scene_graph`` is given); without its pivot damper for ``force_elements=False``."""
    machine = system.machine
    plant = builder.AddSystem(MultibodyPlant(time_step=0.0))
    plant.set_name("castered_wheel")
    if scene_graph is not None:
        plant.RegisterAsSourceForSceneGraph(scene_graph)
    plant.mutable_gravity_field().set_gravity_vector([0.0, 0.0, 0.0])
    wheel = plant.AddRigidBody("wheel", machine_spatial_inertia(machine))
    pivot_frame = plant.AddFrame(FixedOffsetFrame(
        "pivot_on_wheel", wheel.body_frame(), RigidTransform([machine.trail, 0.0, 0.0])))
    pivot = plant.AddJoint(RevoluteJoint("psi_a", plant.world_frame(), pivot_frame,
                                         [0.0, 0.0, 1.0],
                                         damping=machine.pivot_damping if force_elements
                                         else 0.0))
    if scene_graph is not None:
        register_illustration(plant, wheel, wheel_radius, None,
                              RigidTransform([machine.trail, 0.0, 0.0]))
    plant.Finalize()
    if scene_graph is not None:
        connect_scene_graph(builder, plant, scene_graph)
    return CasteredWheel(plant, wheel, pivot, pivot_frame, force_elements)
