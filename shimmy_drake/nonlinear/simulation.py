"""Transient responses of a front axle (or castered wheel) with Drake's ``Simulator``.

The diagram of :func:`~shimmy_drake.diagrams.build_front_axle` is simulated from an initial
state given by state name (``psi_a=0.01``), optionally with a steering moment pulse on the
steering joint. The response is sampled at fixed times; the growth rate and frequency of
its dominant oscillation are fitted and set beside the linear eigenvalue of the least
damped mode. A run that leaves the small-angle range stops with an error rather than
writing numbers that mean nothing.

By default the compiled diagram (:mod:`~shimmy_drake.nonlinear.compiled`, Drake's C++
systems only) is integrated; ``path="python"`` integrates the Python reference diagram and
``path="linear"`` the linear model.
"""

import dataclasses

import numpy as np
from scipy.optimize import curve_fit

from shimmy_drake.analysis.sweep import modes_at
from shimmy_drake.diagrams import FrontAxleModel
from shimmy_drake.errors import ShimmyError
from shimmy_drake.nonlinear.compiled import compiled_model
from shimmy_drake.nonlinear.integration import (
    MAX_STEERING_ANGLE,
    Setup,
    SteeringPulse,
    integrate,
)
from shimmy_drake.nonlinear.linear_model import linear_setup

# Simulation paths: the compiled diagram (C++ systems only, the default), the Python
# reference diagram, the LinearSystem of the linearization (a linear model only).
PATHS = ("compiled", "python", "linear")

__all__ = ["MAX_STEERING_ANGLE", "PATHS", "Oscillation", "SteeringPulse", "Transient",
           "fit_oscillation", "reference_setup", "simulate"]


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


def reference_setup(model: FrontAxleModel, system, pulse: SteeringPulse | None = None) -> Setup:
    """The Python diagram of ``model`` (the reference path) with the parameters of
    ``system`` and a steering ``pulse``."""
    def prepare(context) -> None:
        model.set_parameters(context, system)
        if pulse is not None:
            model.moments.set_values(model.moments.GetMyMutableContextFromRoot(context),
                                     moment=pulse.moment, start=pulse.start, stop=pulse.stop)

    port = model.tyre.GetOutputPort("rim_force")
    return Setup(model.diagram, prepare,
                 lambda context: port.Eval(model.tyre.GetMyContextFromRoot(context)))


def simulate(model: FrontAxleModel, *, duration: float, initial: dict[str, float],
             pulse: SteeringPulse | None = None, integrator: str = "runge_kutta3",
             accuracy: float = 1e-6, samples: int = 1001, system=None,
             path: str = "compiled") -> Transient:
    """Simulate ``model`` for ``duration`` [s] from ``initial`` (state name -> value), with
    the parameters of ``system`` (default: the model's), on the simulation ``path``: the
    compiled diagram (:mod:`.compiled`), the Python reference diagram, or the linear model
    (:mod:`.linear_model`)."""
    unknown = sorted(set(initial) - set(model.state_names))
    if unknown:
        raise ShimmyError(f"--initial {', '.join(unknown)}: not a state; the states are "
                          f"{', '.join(model.state_names)}")
    system = model.system if system is None else system
    if path == "compiled":
        setup = compiled_model(model, system, pulse is not None).setup(system, pulse)
    elif path == "python":
        setup = reference_setup(model, system, pulse)
    elif path == "linear":
        setup = linear_setup(model, system, pulse)
    else:
        raise ValueError(f"path {path!r}: not one of {', '.join(PATHS)}")
    state = np.zeros(len(model.state_names))
    for name, value in initial.items():
        state[model.state_names.index(name)] = value
    run = integrate(setup, state, duration=duration, samples=samples,
                    steering=model.state_names.index("psi_a"), integrator=integrator,
                    accuracy=accuracy)
    states = dict(zip(model.state_names, run.states, strict=True))
    candidates = [Oscillation(m.eigenvalue.real, m.frequency_hz)
                  for m in modes_at(model, system=system).suspension_modes()]
    fitted = fit_oscillation(run.time, states["psi_a"], candidates)
    linear = None if fitted is None else min(
        candidates, key=lambda c: abs(c.frequency_hz - fitted.frequency_hz))
    return Transient(run.time, states, run.rim_force, fitted, linear)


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
