"""Transient responses of a front axle (or castered wheel) with Drake's ``Simulator``.

The diagram of :func:`~shimmy_drake.diagrams.build_front_axle` is simulated from an initial
state given by state name (``psi_a=0.01``), optionally with a steering moment pulse on the
steering joint. The response is sampled at fixed times; the growth rate and frequency of
its dominant oscillation are fitted and set beside the linear eigenvalue of the least
damped mode. A run that leaves the small-angle range stops with an error rather than
writing numbers that mean nothing.
"""

import dataclasses

import numpy as np
from pydrake.systems.analysis import ResetIntegratorFromFlags, Simulator
from scipy.optimize import curve_fit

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
    if abs(initial.get("psi_a", 0.0)) > MAX_STEERING_ANGLE:
        raise ShimmyError(f"--initial psi_a={initial['psi_a']:g}: beyond the "
                          f"{MAX_STEERING_ANGLE} rad limit of the small-angle models "
                          "(thesis sec. 4.2); give a smaller steering angle")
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
        _advance(simulator, t, accuracy)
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
    candidates = [Oscillation(m.eigenvalue.real, m.frequency_hz)
                  for m in modes_at(model, system=system).suspension_modes()]
    fitted = fit_oscillation(times, states["psi_a"], candidates)
    linear = None if fitted is None else min(
        candidates, key=lambda c: abs(c.frequency_hz - fitted.frequency_hz))
    return Transient(times, states, forces, fitted, linear)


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


def fit_oscillation(time: np.ndarray, signal: np.ndarray,
                    guesses: list[Oscillation]) -> Oscillation | None:
    """Fit a sum of damped cosines A_k exp(s_k t) cos(2 pi f_k t + phi_k), one per guess
    (the linear suspension modes), plus an offset, to the last 60 % of ``signal``; the
    oscillation that dominates there (largest amplitude at its end) is returned."""
    if not guesses or not np.any(signal):
        return None
    keep = time >= 0.4 * time[-1]
    t, y = time[keep] - time[keep][0], signal[keep]
    count = len(guesses)
    if t.size <= 2 * (4 * count + 1):  # too few samples for the fit
        return None

    def model(t, *p):
        total = np.full_like(t, p[-1])
        for k in range(count):
            amplitude, rate, frequency, phase = p[4 * k:4 * k + 4]
            with np.errstate(over="ignore", invalid="ignore"):  # wild trial rates
                total += amplitude * np.exp(rate * t) * np.cos(
                    2 * np.pi * frequency * t + phase)
        return total

    fits = []
    for phase in np.linspace(-np.pi, np.pi, 4, endpoint=False):
        start = [v for g in guesses
                 for v in (np.max(np.abs(y)) / count, g.growth_rate, g.frequency_hz, phase)]
        try:
            fits.append(curve_fit(model, t, y, p0=[*start, 0.0], maxfev=40000)[0])
        except RuntimeError:  # no convergence from this start
            continue
    if not fits:
        return None
    best = min(fits, key=lambda p: np.sum((model(t, *p) - y) ** 2))
    components = [best[4 * k:4 * k + 4] for k in range(count)]
    amplitude, rate, frequency, _ = max(
        components, key=lambda c: abs(c[0]) * np.exp(c[1] * t[-1]))
    return Oscillation(float(rate), float(abs(frequency)))
