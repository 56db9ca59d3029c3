"""Transient responses of a front axle (or castered wheel) with Drake's ``Simulator``.

The diagram of :func:`~shimmy_drake.diagrams.build_front_axle` is simulated from an initial
state given by state name (``psi_a=0.01``), optionally with a steering moment pulse on the
steering joint. The response is sampled at fixed times; the growth rate and frequency of
its dominant oscillation are estimated from all logged states by the matrix pencil method
(no starting guess; :mod:`~shimmy_drake.analysis.pencil`) and set beside the linear
eigenvalue nearest to them. A run that leaves the small-angle range stops with an error rather than
writing numbers that mean nothing.
"""

import dataclasses

import numpy as np
from pydrake.systems.analysis import ResetIntegratorFromFlags, Simulator

from shimmy_drake.analysis.pencil import matrix_pencil
from shimmy_drake.analysis.sweep import modes_at
from shimmy_drake.diagrams import FrontAxleModel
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
class Oscillation:
    """Growth rate [1/s] (negative: decaying) and frequency [Hz] of an oscillation."""

    growth_rate: float
    frequency_hz: float


@dataclasses.dataclass(frozen=True)
class Transient:
    """A simulated response: states and the tyre's rim force at sample times."""

    time: np.ndarray  # [s]
    states: dict[str, np.ndarray]
    rim_force: np.ndarray  # (3, samples): F_y [N], M_x, M_z [N m]
    fitted: Oscillation | None
    linear: Oscillation | None


def simulate(model: FrontAxleModel, *, duration: float, initial: dict[str, float],
             pulse: SteeringPulse | None = None, integrator: str = "runge_kutta3",
             accuracy: float = 1e-6, samples: int = 1001, system=None) -> Transient:
    """Simulate ``model`` for ``duration`` [s] from ``initial`` (state name -> value), with
    the parameters of ``system`` (default: the model's) set in the Context."""
    unknown = sorted(set(initial) - set(model.state_names))
    if unknown:
        raise ShimmyError(f"--initial {', '.join(unknown)}: not a state; the states are "
                          f"{', '.join(model.state_names)}")
    diagram = model.diagram
    simulator = Simulator(diagram)
    context = simulator.get_mutable_context()
    diagram_context = context
    model.set_parameters(context, model.system if system is None else system)
    if pulse is not None:
        model.moments.set_values(model.moments.GetMyMutableContextFromRoot(context),
                                 moment=pulse.moment, start=pulse.start, stop=pulse.stop)
    state = np.zeros(len(model.state_names))
    for name, value in initial.items():
        state[model.state_names.index(name)] = value
    diagram_context.SetContinuousState(state)
    ResetIntegratorFromFlags(simulator, integrator, max_step_size=duration / 50)
    simulator.get_mutable_integrator().set_target_accuracy(accuracy)
    simulator.Initialize()
    times = np.linspace(0.0, duration, samples)
    history = np.empty((len(state), samples))
    forces = np.empty((3, samples))
    tyre_context = model.tyre.GetMyContextFromRoot(context)
    rim_force = model.tyre.GetOutputPort("rim_force")
    steering = model.state_names.index("psi_a")
    for k, t in enumerate(times):
        simulator.AdvanceTo(t)
        history[:, k] = diagram_context.get_continuous_state_vector().CopyToVector()
        forces[:, k] = rim_force.Eval(tyre_context)
        if not np.all(np.isfinite(history[:, k])) or abs(history[steering, k]) > \
                MAX_STEERING_ANGLE:
            raise ShimmyError(
                f"simulation diverged at t = {t:.4g} s: |psi_a| = "
                f"{abs(history[steering, k]):.3g} rad > {MAX_STEERING_ANGLE} rad, beyond the "
                "small-angle models; the axle is unstable here (see `shimmy-drake modes`): "
                "shorten --duration or reduce --initial")
    states = dict(zip(model.state_names, history, strict=True))
    fitted = fit_oscillation(times, history, steering)
    linear = None
    if fitted is not None:
        fitted_value = complex(fitted.growth_rate, 2 * np.pi * fitted.frequency_hz)
        nearest = min(modes_at(model, system=system).modes,
                      key=lambda m: abs(m.eigenvalue - fitted_value))
        linear = Oscillation(nearest.eigenvalue.real, nearest.frequency_hz)
    return Transient(times, states, forces, fitted, linear)


def fit_oscillation(time: np.ndarray, history: np.ndarray, steering: int) -> Oscillation | None:
    """The oscillation that dominates the steering angle (row ``steering`` of ``history``,
    states x samples) at the end of the run: the pole with Im > 0 of the largest final
    amplitude in psi_a, from the matrix pencil of every state over the whole run (the
    early samples are the largest, and the most accurate ones relative to the integrator's
    error control)."""
    if time.size < 4 or not np.any(history[steering]):
        return None
    poles = matrix_pencil(time, history, order=len(history))
    oscillatory = np.flatnonzero(poles.values.imag > 0.0)
    if not oscillatory.size:
        return None
    best = oscillatory[np.argmax(poles.final_amplitude[oscillatory, steering])]
    value = poles.values[best]
    return Oscillation(float(value.real), float(value.imag / (2 * np.pi)))
