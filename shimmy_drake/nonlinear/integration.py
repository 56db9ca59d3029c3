"""One run of Drake's ``Simulator`` over fixed sample times, shared by every simulation path
(the Python reference diagram, the compiled diagram, the linear model).

A path is a :class:`Setup`: the diagram, a function that writes the parameters (and a
steering pulse) into its Context, and one that reads the rim force [F_y, M_x, M_z] there.
A run that leaves the small-angle range stops with an error rather than writing numbers
that mean nothing.
"""

import dataclasses
from collections.abc import Callable, Sequence

import numpy as np
from pydrake.systems.analysis import ResetIntegratorFromFlags, Simulator
from pydrake.systems.framework import Context, Diagram

from shimmy_drake.errors import ShimmyError

# Largest steering angle [rad] of a meaningful run: the tyre models are linear in slip and
# the rim motion is taken in small angles (thesis sec. 4.2).
MAX_STEERING_ANGLE = 0.5


@dataclasses.dataclass(frozen=True)
class SteeringPulse:
    """A steering moment [N m] on the steering joint from ``start`` to ``stop`` [s]."""

    moment: float
    start: float
    stop: float


@dataclasses.dataclass(frozen=True)
class Setup:
    """What a simulation path integrates and how it is prepared and read."""

    diagram: Diagram
    prepare: Callable[[Context], None]  # parameters (and pulse) into the root Context
    rim_force: Callable[[Context], np.ndarray]  # [F_y, M_x, M_z] at the root Context


@dataclasses.dataclass(frozen=True)
class Run:
    """States (rows in the diagram's state order) and rim force at the sample times."""

    time: np.ndarray  # [s]
    states: np.ndarray  # (states, samples)
    rim_force: np.ndarray  # (3, samples): F_y [N], M_x, M_z [N m]
    derivative_evaluations: int


def integrate(setup: Setup, initial_state: Sequence[float], *, duration: float,
              samples: int, steering: int, integrator: str = "runge_kutta3",
              accuracy: float = 1e-6) -> Run:
    """Integrate ``setup`` from ``initial_state`` for ``duration`` [s], sampled at
    ``samples`` equally spaced times; ``steering`` is the index of psi_a in the state."""
    simulator = Simulator(setup.diagram)
    context = simulator.get_mutable_context()
    setup.prepare(context)
    context.SetContinuousState(np.asarray(initial_state, dtype=float))
    ResetIntegratorFromFlags(simulator, integrator, max_step_size=duration / 50)
    simulator.get_mutable_integrator().set_target_accuracy(accuracy)
    simulator.Initialize()
    times = np.linspace(0.0, duration, samples)
    history = np.empty((len(initial_state), samples))
    forces = np.empty((3, samples))
    state = context.get_continuous_state_vector()
    for k, t in enumerate(times):
        _advance(simulator, t, accuracy)
        history[:, k] = state.CopyToVector()
        forces[:, k] = setup.rim_force(context)
        if not np.all(np.isfinite(history[:, k])) or abs(history[steering, k]) > \
                MAX_STEERING_ANGLE:
            raise ShimmyError(
                f"simulation diverged at t = {t:.4g} s: |psi_a| = "
                f"{abs(history[steering, k]):.3g} rad > {MAX_STEERING_ANGLE} rad, beyond the "
                "small-angle models; the axle is unstable here (see `shimmy-drake modes`): "
                "shorten --duration or reduce --initial")
    evaluations = simulator.get_integrator().get_num_derivative_evaluations()
    return Run(times, history, forces, evaluations)


def _advance(simulator: Simulator, time: float, accuracy: float) -> None:
    """``AdvanceTo(time)``; Drake's failure of the integration (a step size below the
    minimum, a NaN force) is one line naming what to change."""
    try:
        simulator.AdvanceTo(time)
    except RuntimeError as error:
        reason = str(error).split(". ")[0].strip().rstrip(".")
        raise ShimmyError(
            f"simulation failed at t = {simulator.get_context().get_time():.4g} s with "
            f"--accuracy {accuracy:g}: Drake: {reason}; change --accuracy (1e-6 works for "
            "the built-in systems) or --integrator, or reduce the --initial and --set "
            "values") from error
