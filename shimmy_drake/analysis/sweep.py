"""One-parameter sweeps of the front axle's modes, with the suspension modes tracked by
eigenvector continuity (thesis figs 5.1-5.4, 5.11-5.12), and critical speeds."""

import dataclasses
from collections.abc import Sequence

import numpy as np

from shimmy_drake.analysis.linearize import state_matrix
from shimmy_drake.analysis.modes import ModalAnalysis, Mode, modal_analyses, modal_analysis
from shimmy_drake.analysis.state_space import StateMatrixGrid
from shimmy_drake.analysis.tracking import ModeTracks, modal_assurance, track_suspension_modes
from shimmy_drake.diagrams import FrontAxleModel


def modes_at(model: FrontAxleModel, speed: float | None = None,
             system=None) -> ModalAnalysis:
    """Modes of the model (Drake ``Linearize``) with the parameters of ``system`` (default:
    as built), at ``speed`` [m/s] (default: the system's)."""
    context = model.create_context(system)
    if speed is not None:
        model.set_speed(context, speed)
    return modal_analysis(state_matrix(model, context), model.state_names)


def parameter_sweep(model: FrontAxleModel, key: str, values: Sequence[float],
                    speed: float | None = None, *, threads: int | None = None
                    ) -> tuple[list[ModalAnalysis], ModeTracks]:
    """Modes at each value of ``key`` (a parameter key or ``speed``), at ``speed`` (default:
    the system's), and the suspension modes tracked from the first value; the
    eigen-decompositions on ``threads`` threads (default: every available core)."""
    values = np.asarray(values, dtype=float)
    axes = [(key, values)]
    if speed is not None and key != "speed":
        axes.insert(0, ("speed", np.array([speed])))
    n = len(model.state_names)
    A = StateMatrixGrid(model).matrices(axes).reshape(len(values), n, n)
    analyses = modal_analyses(A, model.state_names, threads)
    return analyses, track_suspension_modes(values, analyses)


def speed_sweep(model: FrontAxleModel, speeds: Sequence[float]) -> tuple[list, ModeTracks]:
    """:func:`parameter_sweep` over the forward speed [m/s]."""
    return parameter_sweep(model, "speed", speeds)


@dataclasses.dataclass(frozen=True)
class CriticalSpeed:
    """A speed [m/s] where suspension mode ``mode`` (1 or 2, as tracked) has zero damping."""

    speed: float
    mode: int
    frequency_hz: float
    stable_above: bool  # the mode's damping is positive just above this speed


def critical_speeds(model: FrontAxleModel, speeds: Sequence[float],
                    tracks: ModeTracks | None = None) -> list[CriticalSpeed]:
    """Zero crossings of each tracked suspension mode's damping ratio over ``speeds``,
    refined by Brent's method on the damping of the mode that continues the tracked one
    (largest modal assurance with its eigenvector at the lower grid speed)."""
    import scipy.optimize

    speeds = np.asarray(speeds, dtype=float)
    if tracks is None:
        _, tracks = speed_sweep(model, speeds)
    found = []
    for j in range(tracks.num_modes):
        zeta = tracks.damping_ratio[:, j]
        for i in np.flatnonzero(np.sign(zeta[:-1]) * np.sign(zeta[1:]) < 0):
            reference = tracks.modes[i][j]
            speed = scipy.optimize.brentq(
                lambda v, r=reference: _continued(model, v, r).damping_ratio,
                speeds[i], speeds[i + 1], xtol=1e-10, rtol=1e-14)
            mode = _continued(model, speed, reference)
            found.append(CriticalSpeed(float(speed), j + 1, mode.frequency_hz, zeta[i + 1] > 0))
    return sorted(found, key=lambda c: c.speed)


def _continued(model: FrontAxleModel, speed: float, reference: Mode) -> Mode:
    """The mode at ``speed`` whose eigenvector is closest to ``reference``'s."""
    modes = modes_at(model, speed).modes
    return max(modes, key=lambda m: modal_assurance(m.vector, reference.vector))
