"""An animated 3D view of a transient: the plant, with illustration geometry, replays the
simulated coordinates into a Drake Meshcat recording, saved as one self-contained HTML page
(Meshcat's static HTML carries its JavaScript: it plays with no network)."""

from pathlib import Path

import numpy as np
from pydrake.geometry import Meshcat, MeshcatVisualizer, SceneGraph
from pydrake.math import RigidTransform
from pydrake.systems.framework import DiagramBuilder

from shimmy_drake.diagrams import FrontAxleModel
from shimmy_drake.io.output import write_text
from shimmy_drake.nonlinear.simulation import Transient
from shimmy_drake.parameters.castered import CasteredWheelSystem
from shimmy_drake.parameters.derived import steered_body
from shimmy_drake.plants.castered_wheel import add_castered_wheel
from shimmy_drake.plants.front_axle import add_front_axle

# Shimmy is a motion of milliradians and millimetres: the view magnifies it by default.
DEFAULT_MAGNIFICATION = 20.0


def write_animation(model: FrontAxleModel, transient: Transient, path: Path, *,
                    magnification: float = DEFAULT_MAGNIFICATION,
                    meshcat: Meshcat | None = None) -> Path:
    """Write ``path``: an HTML page in which the wheel shimmies as in ``transient``, its
    coordinates magnified by ``magnification``."""
    system = model.system
    builder = DiagramBuilder()
    scene_graph = builder.AddSystem(SceneGraph())
    if isinstance(system, CasteredWheelSystem):
        plant = add_castered_wheel(builder, system, scene_graph)
    else:
        body = steered_body(system, include_belt=model.tyre.rigid_wheel)
        plant = add_front_axle(builder, system.axle, body, scene_graph,
                               system.tyre.loaded_radius)
    meshcat = meshcat or Meshcat()
    radius = getattr(system.tyre, "loaded_radius", 0.23)
    meshcat.SetTransform("/Grid", RigidTransform([0.0, 0.0, -radius]))  # the road
    meshcat.SetCameraPose([2.2, -1.6, 1.0], [0.0, 0.2, -0.1])  # front right, above
    MeshcatVisualizer.AddToBuilder(builder, scene_graph, meshcat)
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    plant_context = plant.plant.GetMyMutableContextFromRoot(context)
    plant.configure(plant_context, system, model.tyre.rigid_wheel)
    names = plant.state_names[: plant.plant.num_positions()]
    positions = np.array([transient.states[name] for name in names]) * magnification
    meshcat.StartRecording(set_visualizations_while_recording=False)
    for k, time in enumerate(transient.time):
        context.SetTime(time)
        plant.plant.SetPositions(plant_context, positions[:, k])
        diagram.ForcedPublish(context)
    meshcat.StopRecording()
    meshcat.PublishRecording()
    return write_text(Path(path), meshcat.StaticHtml())
