"""Illustration geometry of the plants for a 3D view (Meshcat): a wheel, the axle and the
steering axis. It has no mass and no contact; the dynamics never see it."""

import numpy as np
from pydrake.geometry import Box, Cylinder
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import RigidBody
from pydrake.systems.framework import DiagramBuilder

_TYRE, _RIM, _AXLE, _AXIS = ([0.1, 0.1, 0.1, 1.0], [0.7, 0.7, 0.75, 1.0],
                             [0.2, 0.4, 0.8, 1.0], [0.9, 0.2, 0.1, 1.0])


def register_illustration(plant: MultibodyPlant, wheel: RigidBody, radius: float,
                          axle: RigidBody | None, axis_pose: RigidTransform) -> None:
    """Wheel (tyre and hub) on ``wheel``; a box for ``axle`` when there is one; a rod along
    the steering axis at ``axis_pose`` (z along the axis) in the wheel-side body frame."""
    spin_axis = RigidTransform(RotationMatrix.MakeXRotation(np.pi / 2))  # cylinder z -> y
    plant.RegisterVisualGeometry(wheel, spin_axis, Cylinder(radius, 0.4 * radius), "tyre",
                                 np.array(_TYRE))
    plant.RegisterVisualGeometry(wheel, RigidTransform(spin_axis.rotation(), [0, 0.05, 0]),
                                 Cylinder(0.55 * radius, 0.35 * radius), "hub", np.array(_RIM))
    carrier = axle if axle is not None else wheel
    plant.RegisterVisualGeometry(carrier, axis_pose, Cylinder(0.015, 2.5 * radius),
                                 "steering_axis", np.array(_AXIS))
    if axle is not None:
        plant.RegisterVisualGeometry(axle, RigidTransform([0.0, 0.5, 0.0]),
                                     Box(0.12, 0.8, 0.12), "axle", np.array(_AXLE))


def connect_scene_graph(builder: DiagramBuilder, plant: MultibodyPlant, scene_graph) -> None:
    """Wire a finalized plant's geometry ports to its scene graph."""
    builder.Connect(plant.get_geometry_pose_output_port(),
                    scene_graph.get_source_pose_port(plant.get_source_id()))
    builder.Connect(scene_graph.get_query_output_port(), plant.get_geometry_query_input_port())
