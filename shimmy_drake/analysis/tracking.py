"""Mode tracking along a sweep by eigenvector continuity, not by sort order.

Consecutive points of a sweep are matched by the modal assurance criterion
MAC(u, v) = |u^H v|^2 / (|u|^2 |v|^2) between eigenvectors, with the assignment that
maximizes the total MAC, so that a mode keeps its identity where frequencies cross.
"""

import dataclasses
from collections.abc import Sequence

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
    values: Sequence[float], analyses: Sequence[ModalAnalysis]
) -> ModeTracks:
    """Follow the suspension modes of the first point through every later point."""
    tracked: list[Mode] = analyses[0].suspension_modes()
    rows = [tracked]
    for analysis in analyses[1:]:
        tracked = _match(tracked, analysis.modes)
        rows.append(tracked)
    return _tabulate(np.asarray(values, dtype=float), rows, len(rows[0]))


# Below this modal assurance no candidate continues a mode: it has left the oscillatory
# modes (e.g. become overdamped), and is marked absent until it returns.
_MIN_ASSURANCE = 0.5


def _match(previous: list[Mode], candidates: list[Mode]) -> list[Mode]:
    """The candidate that continues each previous mode; an absent one (NaN eigenvalue) keeps
    the previous eigenvector so that the mode can be found again later."""
    def absent(mode: Mode) -> Mode:
        return dataclasses.replace(mode, eigenvalue=complex(np.nan, np.nan))

    from scipy.optimize import linear_sum_assignment  # here: ``modes`` starts without scipy

    if not candidates:
        return [absent(m) for m in previous]
    mac = np.array([[modal_assurance(p.vector, c.vector) for c in candidates] for p in previous])
    rows, cols = linear_sum_assignment(-mac)
    matched = {r: candidates[c] for r, c in zip(rows, cols, strict=True)
               if mac[r, c] >= _MIN_ASSURANCE}
    return [matched.get(i, absent(p)) for i, p in enumerate(previous)]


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
