"""Mode tracking along a sweep by eigenvector continuity, not by sort order.

Consecutive points of a sweep are matched by the modal assurance criterion
MAC(u, v) = |u^H v|^2 / (|u|^2 |v|^2) between eigenvectors, with the assignment that
maximizes the total MAC, so that a mode keeps its identity where frequencies cross. Where
a step between two requested points is ambiguous (a continued mode's MAC below 0.9), the
step is split at its midpoint, whose modes the caller computes, until every step is clear;
only the requested points are reported.
"""

import dataclasses
from collections.abc import Callable, Sequence

import numpy as np

from shimmy_drake.analysis.modes import ModalAnalysis, Mode


@dataclasses.dataclass(frozen=True)
class ModeTracks:
    """Tracked modes along a sweep: arrays of shape (points, modes); NaN where absent."""

    values: np.ndarray  # the swept parameter
    eigenvalue: np.ndarray  # complex [1/s]
    frequency_hz: np.ndarray
    damping_ratio: np.ndarray
    amplitude_ratio: np.ndarray
    phase_deg: np.ndarray
    # The tracked Mode objects, rows by point (eigenvectors for continuing a mode).
    modes: list = dataclasses.field(default_factory=list, repr=False, compare=False)

    @property
    def num_modes(self) -> int:
        return self.eigenvalue.shape[1]


def modal_assurance(u: np.ndarray, v: np.ndarray) -> float:
    """MAC between two complex vectors, in [0, 1]; invariant to their scale and phase."""
    return float(abs(np.vdot(u, v)) ** 2 / (np.vdot(u, u).real * np.vdot(v, v).real))


def track_suspension_modes(
    values: Sequence[float], analyses: Sequence[ModalAnalysis],
    refine: Callable[[float], ModalAnalysis] | None = None,
) -> ModeTracks:
    """Follow the suspension modes of the first point through every later point; with
    ``refine`` (the modal analysis at any value between two points) ambiguous steps are
    split until tracking is unambiguous."""
    values = np.asarray(values, dtype=float)
    tracked: list[Mode] = analyses[0].suspension_modes()
    rows = [tracked]
    for i in range(1, len(analyses)):
        budget = [_MAX_REFINEMENTS]
        tracked = _step(tracked, values[i - 1], values[i], analyses[i], refine, budget)
        rows.append(tracked)
    return _tabulate(values, rows, len(rows[0]))


# Below this modal assurance no candidate continues a mode: it has left the oscillatory
# modes (e.g. become overdamped), and is marked absent until it returns.
_MIN_ASSURANCE = 0.5
# A step is clear when every present mode is continued with at least this assurance.
_CLEAR_ASSURANCE = 0.9
# At most this many intermediate points per requested step (a mode that becomes overdamped
# stays ambiguous down to the last split: about two points per halving).
_MAX_REFINEMENTS = 64


def _step(previous: list[Mode], start: float, stop: float, analysis: ModalAnalysis,
          refine: Callable[[float], ModalAnalysis] | None, budget: list[int]) -> list[Mode]:
    """The modes at ``stop`` that continue ``previous`` (at ``start``), splitting the step
    while it is ambiguous and ``budget[0]`` intermediate points remain."""
    matched, clear = _match(previous, analysis.modes)
    if clear or refine is None or budget[0] <= 0:
        return matched
    budget[0] -= 1
    middle = 0.5 * (start + stop)
    halfway = _step(previous, start, middle, refine(middle), refine, budget)
    return _step(halfway, middle, stop, analysis, refine, budget)


def _match(previous: list[Mode], candidates: list[Mode]) -> tuple[list[Mode], bool]:
    """The candidate that continues each previous mode, and whether the match is clear; an
    absent one (NaN eigenvalue) keeps the previous eigenvector so that the mode can be found
    again later."""
    def absent(mode: Mode) -> Mode:
        return dataclasses.replace(mode, eigenvalue=complex(np.nan, np.nan))

    from scipy.optimize import linear_sum_assignment  # here: ``modes`` starts without scipy

    present = [not np.isnan(p.eigenvalue.real) for p in previous]
    if not candidates:
        return [absent(m) for m in previous], not any(present)
    mac = np.array([[modal_assurance(p.vector, c.vector) for c in candidates] for p in previous])
    rows, cols = linear_sum_assignment(-mac)
    best = dict(zip(rows, cols, strict=True))
    clear = all(i in best and mac[i, best[i]] >= _CLEAR_ASSURANCE
                for i, here in enumerate(present) if here)
    matched = {r: candidates[c] for r, c in best.items() if mac[r, c] >= _MIN_ASSURANCE}
    return [matched.get(i, absent(p)) for i, p in enumerate(previous)], clear


def _tabulate(values: np.ndarray, rows: list[list[Mode]], width: int) -> ModeTracks:
    def column(attribute: str, dtype: type) -> np.ndarray:
        table = np.full((len(rows), width), np.nan, dtype=dtype)
        for i, row in enumerate(rows):
            for j, mode in enumerate(row):
                absent = np.isnan(mode.eigenvalue.real)
                table[i, j] = np.nan if absent else getattr(mode, attribute)
        return table

    return ModeTracks(
        values=values,
        eigenvalue=column("eigenvalue", complex),
        frequency_hz=column("frequency_hz", float),
        damping_ratio=column("damping_ratio", float),
        amplitude_ratio=column("amplitude_ratio", float),
        phase_deg=column("phase_deg", float),
        modes=rows,
    )
