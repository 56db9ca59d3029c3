"""Sweeps of the front axle's modes over forward speed (thesis fig. 5.4)."""

from collections.abc import Sequence

import scipy.optimize

from shimmy_drake.analysis.linearize import state_matrix
from shimmy_drake.analysis.modes import ModalAnalysis, modal_analysis
from shimmy_drake.analysis.tracking import ModeTracks, track_suspension_modes
from shimmy_drake.diagrams import FrontAxleModel


def modes_at(model: FrontAxleModel, speed: float | None = None) -> ModalAnalysis:
    """Modes of the model as built, at ``speed`` [m/s] (default: the system's speed)."""
    context = model.create_context()
    if speed is not None:
        model.set_speed(context, speed)
    return modal_analysis(state_matrix(model, context), model.state_names)


def speed_sweep(model: FrontAxleModel, speeds: Sequence[float]) -> tuple[list, ModeTracks]:
    """Modes at each speed [m/s] (one Context, speed changed in place) and the tracked
    suspension modes, followed from the first speed by eigenvector continuity."""
    context = model.create_context()
    analyses = []
    for speed in speeds:
        model.set_speed(context, speed)
        analyses.append(modal_analysis(state_matrix(model, context), model.state_names))
    return analyses, track_suspension_modes(speeds, analyses)


def critical_speeds(model: FrontAxleModel, speeds: Sequence[float],
                    analyses: Sequence[ModalAnalysis]) -> list[tuple[float, bool]]:
    """Speeds [m/s] where the largest real part crosses zero, refined by Brent's method
    between the grid points that bracket a crossing; each with whether the axle is stable
    just above it."""
    context = model.create_context()

    def max_real(speed: float) -> float:
        model.set_speed(context, speed)
        return modal_analysis(state_matrix(model, context), model.state_names).max_real

    crossings = []
    for i in range(len(speeds) - 1):
        if analyses[i].stable != analyses[i + 1].stable:
            speed = scipy.optimize.brentq(max_real, speeds[i], speeds[i + 1], xtol=1e-9,
                                          rtol=1e-12)
            crossings.append((float(speed), analyses[i + 1].stable))
    return crossings
