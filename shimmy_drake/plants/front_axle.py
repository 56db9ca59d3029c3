"""Front axle ``MultibodyPlant`` (thesis sec. 4.2, fig. 4.1).

world -> prismatic joint along y (``y_a``) -> axle body (m_a) -> revolute joint about the
steering axis (``psi_a``) -> steered body (whole wheel, or rim alone for the rigid ring).

Geometry, in the road frame (x forward, y left, z up) at zero deflection, with the wheel
centre at the origin of both bodies:

- The steering axis passes through the point n ahead of the wheel centre at wheel-centre
  height and is tilted backwards at the top by the caster angle epsilon, direction
  (-sin eps, 0, cos eps). It meets the road R tan(eps) + n / cos(eps)... ahead of the
  contact centre; for small steering angles this gives eq. 4.3:
  y_r = y_a - n cos(eps) psi_a, psi_r = cos(eps) psi_a, gamma_r = -sin(eps) psi_a.
- The steered body's centre of gravity is q behind the wheel centre (eq. 4.10: N = q + n).

Every numeric parameter lives in the Context, so a sweep needs no rebuild: body masses and
inertias (``RigidBody.SetSpatialInertiaInBodyFrame``), caster and n (the two steering-axis
frames, ``FixedOffsetFrame.SetPoseInParentFrame``), yaw stiffness (``RevoluteSpring``),
dampers (``Joint.SetDampingVector``), and the lateral stiffness. ``PrismaticSpring`` has no
Context setter, so the lateral spring c_ay is a ``LinearBushingRollPitchYaw`` between world
and axle with force stiffness (0, c_ay, 0), whose constants are Context parameters.

Gravity is off: the thesis neglects the vertical load moment of eq. 4.2.
"""

import dataclasses
import functools

import numpy as np
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import (
    FixedOffsetFrame,
    LinearBushingRollPitchYaw,
    PrismaticJoint,
    RevoluteJoint,
    RevoluteSpring,
    RigidBody,
    RotationalInertia,
    SpatialInertia,
    UnitInertia,
)
from pydrake.systems.framework import Context, DiagramBuilder

from shimmy_drake.errors import ShimmyError
from shimmy_drake.parameters import Axle
from shimmy_drake.parameters.derived import SteeredBody, steered_body
from shimmy_drake.plants.illustration import connect_scene_graph, register_illustration

# Names of the plant's continuous state, in Drake's order [q; v].
STATE_NAMES = ("y_a", "psi_a", "dy_a", "dpsi_a")

# Rotational inertia [kg m^2] given to the axle body, which only translates: it does not
# enter the dynamics but Drake needs a valid inertia.
_AXLE_ROTATIONAL_INERTIA = 1.0


def kingpin_width(axle: Axle) -> float:
    """The smoothing width w [rad/s] of a non-zero kingpin friction, which must be positive."""
    if axle.kingpin_friction_width <= 0.0:
        raise ShimmyError(f"axle.kingpin_friction = {axle.kingpin_friction:g} N m needs "
                          "axle.kingpin_friction_width > 0 (rad/s): unsmoothed Coulomb "
                          "friction has no linearization or smooth simulation")
    return axle.kingpin_friction_width


def steered_spatial_inertia(body: SteeredBody) -> SpatialInertia:
    """Spatial inertia of the steered body about the wheel centre, in the wheel frame.

    Body axes: x forward (camber), y the spin axis, z up (yaw). The thesis's wheel inertias
    break the triangle inequality (passenger car, table 4.1 + 3.1: I_x + I_z = 0.696 + 0.696
    < I_y = 1.411 kg m^2), which Drake refuses as unphysical. A wheel that only steers turns
    about an axis in its x-z plane: its angular velocity has no y component, so I_y never
    enters the kinetic energy (and the gyroscopic term w x I w lies along y, reacted by the
    joint). The spin inertia used here is therefore clipped to the nearest valid value,
    |I_x - I_z| <= I_y <= I_x + I_z; the eigenvalues do not depend on it (tested).
    """
    i_x, i_z = body.camber_inertia, body.yaw_inertia
    i_y = float(np.clip(body.spin_inertia, abs(i_x - i_z), i_x + i_z))
    p_cg = np.array([-body.cg_offset, 0.0, 0.0])
    return SpatialInertia.MakeFromCentralInertia(body.mass, p_cg, RotationalInertia(i_x, i_y, i_z))


@functools.lru_cache(maxsize=64)
def _cached_spatial_inertia(body: SteeredBody) -> SpatialInertia:
    """:func:`steered_spatial_inertia`, once per steered body (a map over the caster or the
    axle's keys sets the same body at every point); Drake copies it into the Context."""
    return steered_spatial_inertia(body)


def steering_axis_pose(axle: Axle) -> RigidTransform:
    """Pose of the steering-axis frame (z along the axis) in the axle and wheel frames.

    At the point n ahead of the wheel centre, z rotated about y by -eps so that it points
    along (-sin eps, 0, cos eps): top of the axis tilted backwards for positive caster.
    """
    return RigidTransform(RotationMatrix.MakeYRotation(-axle.caster),
                          [axle.steering_axis_offset, 0.0, 0.0])


@dataclasses.dataclass
class FrontAxle:
    """The front axle plant and the handles that set its parameters in a Context."""

    plant: MultibodyPlant
    axle: RigidBody
    wheel: RigidBody
    lateral_joint: PrismaticJoint
    steering_joint: RevoluteJoint
    # None in a plant built without force elements (``add_front_axle(force_elements=False)``).
    steering_spring: RevoluteSpring | None
    lateral_spring: LinearBushingRollPitchYaw | None
    axis_on_axle: FixedOffsetFrame
    axis_on_wheel: FixedOffsetFrame

    state_names = STATE_NAMES

    def configure(self, context: Context, system, rigid_wheel: bool) -> None:
        """Write the axle and steered-body parameters of ``system`` into the plant's Context;
        the steered body is rim + belt for a rigid-wheel tyre model, else the rim."""
        self.set_parameters(context, system.axle, steered_body(system, include_belt=rigid_wheel))

    @staticmethod
    def joint_springs(system) -> tuple[list[float], list[float]]:
        """Stiffness [c_ay, c_apsi] and damping [k_ay, k_apsi] on [y_a, psi_a] as the force
        elements and joint dampers apply them (the free play acts in ``SteeringMoments``)."""
        axle = system.axle
        return ([axle.lateral_stiffness, axle.yaw_stiffness],
                [axle.lateral_damping, axle.yaw_damping])

    @staticmethod
    def springs(system) -> tuple[np.ndarray, np.ndarray]:
        """C_s = diag(c_ay, c_apsi) and K = diag(k_ay, k_apsi) on [y_a, psi_a], linearized
        at zero: inside the free play the yaw spring does not act, and the smoothed kingpin
        friction M_f tanh(dpsi/w) adds the damping M_f / w."""
        axle = system.axle
        yaw_stiffness = 0.0 if axle.free_play > 0.0 else axle.yaw_stiffness
        friction = 0.0 if axle.kingpin_friction == 0.0 else (
            axle.kingpin_friction / kingpin_width(axle))
        return (np.diag([axle.lateral_stiffness, yaw_stiffness]),
                np.diag([axle.lateral_damping, axle.yaw_damping + friction]))

    def configure_body(self, context: Context, system, rigid_wheel: bool) -> None:
        """Only what the mass matrix and the rim's Jacobian depend on (masses, inertia, the
        steering axis): :class:`~shimmy_drake.analysis.state_space.StateMatrixGrid` reads
        the springs from the parameters."""
        self.set_body(context, system.axle, steered_body(system, include_belt=rigid_wheel))

    def set_body(self, context: Context, axle: Axle, body: SteeredBody) -> None:
        """Write the masses, the steered body's inertia and the steering axis's pose."""
        self.axle.SetMass(context, axle.mass)
        self.wheel.SetSpatialInertiaInBodyFrame(context, _cached_spatial_inertia(body))
        pose = steering_axis_pose(axle)
        self.axis_on_axle.SetPoseInParentFrame(context, pose)
        self.axis_on_wheel.SetPoseInParentFrame(context, pose)

    def set_parameters(self, context: Context, axle: Axle, body: SteeredBody) -> None:
        """Write axle and steered-body parameters into the plant's Context."""
        self.set_body(context, axle, body)
        if self.steering_spring is None:  # built without force elements
            return
        self.steering_spring.SetStiffness(context, axle.yaw_stiffness)
        self.lateral_spring.SetForceStiffnessConstants(context, [0.0, axle.lateral_stiffness, 0.0])
        self.lateral_joint.SetDampingVector(context, [axle.lateral_damping])
        self.steering_joint.SetDampingVector(context, [axle.yaw_damping])


def add_front_axle(builder: DiagramBuilder, axle: Axle, body: SteeredBody,
                   scene_graph=None, wheel_radius: float = 0.3,
                   force_elements: bool = True) -> FrontAxle:
    """Add the finalized front axle plant to ``builder``, with defaults from the parameters.

    With a ``scene_graph``, the plant also registers illustration geometry (wheel, axle,
    steering axis) for a 3D view. With ``force_elements=False`` the plant has its bodies
    and joints only, no springs and no joint damping: whoever feeds its generalized-force
    input applies them (the compiled path, where they cost a third of the plant's time).
    """
    plant = builder.AddSystem(MultibodyPlant(time_step=0.0))
    plant.set_name("front_axle")
    if scene_graph is not None:
        plant.RegisterAsSourceForSceneGraph(scene_graph)
    plant.mutable_gravity_field().set_gravity_vector([0.0, 0.0, 0.0])
    axle_inertia = SpatialInertia(
        axle.mass, np.zeros(3),
        UnitInertia.TriaxiallySymmetric(_AXLE_ROTATIONAL_INERTIA / axle.mass),
    )
    axle_body = plant.AddRigidBody("axle", axle_inertia)
    wheel = plant.AddRigidBody("wheel", steered_spatial_inertia(body))
    lateral = plant.AddJoint(PrismaticJoint(
        "y_a", plant.world_frame(), axle_body.body_frame(), [0.0, 1.0, 0.0],
        damping=axle.lateral_damping if force_elements else 0.0,
    ))
    pose = steering_axis_pose(axle)
    on_axle = plant.AddFrame(
        FixedOffsetFrame("steering_axis_on_axle", axle_body.body_frame(), pose))
    on_wheel = plant.AddFrame(
        FixedOffsetFrame("steering_axis_on_wheel", wheel.body_frame(), pose))
    steering = plant.AddJoint(RevoluteJoint(
        "psi_a", on_axle, on_wheel, [0.0, 0.0, 1.0],
        damping=axle.yaw_damping if force_elements else 0.0,
    ))
    spring = bushing = None
    if force_elements:
        spring = plant.AddForceElement(RevoluteSpring(steering, 0.0, axle.yaw_stiffness))
        bushing = plant.AddForceElement(LinearBushingRollPitchYaw(
            plant.world_frame(), axle_body.body_frame(),
            torque_stiffness_constants=[0.0, 0.0, 0.0],
            torque_damping_constants=[0.0, 0.0, 0.0],
            force_stiffness_constants=[0.0, axle.lateral_stiffness, 0.0],
            force_damping_constants=[0.0, 0.0, 0.0],
        ))
    if scene_graph is not None:
        register_illustration(plant, wheel, wheel_radius, axle_body, pose)
    plant.Finalize()
    if scene_graph is not None:
        connect_scene_graph(builder, plant, scene_graph)
    return FrontAxle(plant, axle_body, wheel, lateral, steering, spring, bushing, on_axle, on_wheel)
