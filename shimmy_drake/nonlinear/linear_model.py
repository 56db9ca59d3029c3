"""The linear model as a simulation path (``simulate --linear``): Drake's ``LinearSystem`` of
the compiled diagram's linearization about the zero state (thesis eq. 4.22, dx/dt = A x),
with the rim force as its output (F = C x) and a steering moment pulse as its input.

Only a model that is linear already has a meaningful linear run: linear slip law, no
kingpin friction, no free play; otherwise the run would silently be a different model.
"""

import functools

import numpy as np
from pydrake.systems.framework import DiagramBuilder, InputPortSelection
from pydrake.systems.primitives import (
    ConstantVectorSource,
    Linearize,
    LinearSystem,
    TrajectorySource,
)
from pydrake.trajectories import PiecewisePolynomial

from shimmy_drake.diagrams import FrontAxleModel
from shimmy_drake.errors import ShimmyError
from shimmy_drake.nonlinear.compiled import compiled_model
from shimmy_drake.nonlinear.integration import Recorded, Setup, SteeringPulse, recorded
from shimmy_drake.tyres.interface import slip_law_of


def check_linear(system) -> None:
    """A ``ShimmyError`` naming the first setting that makes ``system`` nonlinear."""
    law = slip_law_of(system).kind
    if law != "linear":
        raise ShimmyError(f"--linear: tyre.slip_law = {law} is not linear; the linear model "
                          "needs tyre.slip_law = linear (drop --linear to simulate it)")
    axle = getattr(system, "axle", None)
    for key in ("kingpin_friction", "free_play"):
        value = 0.0 if axle is None else getattr(axle, key)
        if value != 0.0:
            raise ShimmyError(f"--linear: axle.{key} = {value:g} is not linear; the linear "
                              f"model needs axle.{key} = 0 (drop --linear to simulate it)")


def linear_setup(model: FrontAxleModel, system, pulse=None) -> Setup:
    """The ``LinearSystem`` of ``model`` with the parameters of ``system`` (a pulse, if any,
    as a piecewise-constant input) as a simulation path."""
    check_linear(system)
    compiled = compiled_model(model, system)
    context = compiled.create_context()
    rim_force = compiled.diagram.GetOutputPort("rim_force")
    linear = Linearize(compiled.diagram, context,
                       input_port_index=InputPortSelection.kNoInput,
                       output_port_index=rim_force.get_index())
    A, C = np.array(linear.A()), np.array(linear.C())
    # The moment enters the generalized force additively: B is the derivative at the zero
    # state (an equilibrium) under a unit moment.
    B = compiled_model(model, system, SteeringPulse(1.0, 0.0, 1.0)).derivatives(
        np.zeros(len(A))).reshape(-1, 1)
    diagram = _linear_diagram(A, B, C, pulse)
    diagram.set_name(f"linear model of {model.diagram.get_name()}")
    full = np.vstack([np.eye(len(A)), C])  # output [x; F] for the recorded run

    @functools.lru_cache(maxsize=4)
    def record(period: float) -> Recorded:
        return recorded(_linear_diagram(A, B, full, pulse),
                        lambda d: d.GetOutputPort("rim_force"), period)

    return Setup(diagram, lambda context: None, diagram.GetOutputPort("rim_force").Eval,
                 record)


def _linear_diagram(A: np.ndarray, B: np.ndarray, C: np.ndarray, pulse):
    """dx/dt = A x + B M(t), output C x as ``rim_force``, M the pulse's moment."""
    builder = DiagramBuilder()
    plant = builder.AddNamedSystem("linear_model",
                                   LinearSystem(A, B, C, np.zeros((len(C), 1))))
    builder.Connect(builder.AddSystem(_moment_source(pulse)).get_output_port(0),
                    plant.get_input_port(0))
    builder.ExportOutput(plant.get_output_port(0), "rim_force")
    return builder.Build()


def _moment_source(pulse):
    """The steering moment [N m] against time: zero, or the pulse (piecewise constant)."""
    if pulse is None or pulse.moment == 0.0 or pulse.stop <= pulse.start:
        return ConstantVectorSource([0.0])
    breaks, values = [pulse.start, pulse.stop, pulse.stop + 1.0], [pulse.moment, 0.0, 0.0]
    if pulse.start > 0.0:
        breaks, values = [0.0, *breaks], [0.0, *values]
    return TrajectorySource(PiecewisePolynomial.ZeroOrderHold(breaks, [values]))
