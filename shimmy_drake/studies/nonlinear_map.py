"""Nonlinear maps: at each point of two axes (and each speed), the steady response after a
small and after a large steering disturbance, classified as

- ``decays``: both runs die out (the straight running is stable for both disturbances);
- ``limit_cycle``: both runs end on the same sustained oscillation, their peaks within
  ``agree`` (relative) of each other (its amplitude: the mean of the two peaks, as in
  :mod:`~shimmy_drake.nonlinear.limit_cycles`);
- ``bistable``: the small disturbance dies out, the large one does not (a stable
  equilibrium beside a limit cycle: a subcritical Hopf bifurcation, thesis sec. 4.1);
- ``diverges``: a run leaves the small-angle range without settling;
- ``unsettled``: neither run has died out, and their peaks still differ by more than
  ``agree`` (relative): simulate longer.

The linear boundary (largest real part = 0 of the linearized diagram) is computed on the
same grid for the plot.
"""

import dataclasses
from pathlib import Path

import numpy as np

from shimmy_drake.studies.execution import Plan
from shimmy_drake.studies.schema import NonlinearMap
from shimmy_drake.studies.store import ChunkStore

OUTCOMES = ("decays", "limit_cycle", "bistable", "diverges", "unsettled")


def points(axes: list) -> dict[str, np.ndarray]:
    """Every point of the product of ``axes`` ([speed,] y, x), flattened in C order."""
    grids = np.meshgrid(*(values for _, values in axes), indexing="ij")
    return {key: grid.ravel() for (key, _), grid in zip(axes, grids, strict=True)}


def plan(axes: list, settings: NonlinearMap, spec) -> Plan:
    """Chunks of ``settings.chunk`` points."""
    every = points(axes)
    total = len(next(iter(every.values())))
    starts = range(0, total, settings.chunk)

    def block(index: int) -> tuple:
        part = slice(index * settings.chunk, (index + 1) * settings.chunk)
        return "responses", {key: values[part] for key, values in every.items()}

    return Plan(spec, block, tuple(min(settings.chunk, total - s) for s in starts),
                "study nonlinear_map")


def classify(peak_small: np.ndarray, peak_large: np.ndarray, settings: NonlinearMap
             ) -> tuple[np.ndarray, np.ndarray]:
    """Index into :data:`OUTCOMES` and the steady amplitude [rad] (0 where it decays, NaN
    where a run diverges or the runs have not settled)."""
    threshold = settings.decayed * settings.small
    small_dies, large_dies = peak_small < threshold, peak_large < threshold
    with np.errstate(invalid="ignore"):
        agree = np.abs(peak_large - peak_small) <= settings.agree * np.maximum(peak_small,
                                                                               peak_large)
    diverged = ~np.isfinite(peak_small) | (~np.isfinite(peak_large) & ~small_dies)
    outcome = np.select([diverged, small_dies & large_dies, small_dies, agree], [3, 0, 2, 1],
                        4)
    amplitude = np.select([outcome == 0, outcome == 1, outcome == 2],
                          [0.0, 0.5 * (peak_small + peak_large), peak_large], np.nan)
    return outcome, amplitude


@dataclasses.dataclass(frozen=True)
class NonlinearMapResult:
    """Over (plane, y, x), a plane per speed (one plane when speed is x or y): peaks of the
    two runs [rad], outcome, amplitude [rad], largest real part [1/s] of the linearization."""

    system_name: str
    tyre: str
    axes: list
    peak_small: np.ndarray
    peak_large: np.ndarray
    outcome: np.ndarray
    amplitude: np.ndarray
    max_real: np.ndarray

    @property
    def speeds(self) -> list[float]:
        """The speed of each plane [m/s]; empty when speed is x or y."""
        return self.axes[0][1].tolist() if len(self.axes) == 3 else []

    def document(self) -> dict:
        def listed(array):
            return np.where(np.isfinite(array), array, None).tolist()

        (y_key, y), (x_key, x) = self.axes[-2:]
        return {"kind": "nonlinear_map", "system": self.system_name, "tyre": self.tyre,
                "speeds": self.speeds, "x": {"key": x_key, "values": x.tolist()},
                "y": {"key": y_key, "values": y.tolist()}, "outcomes": list(OUTCOMES),
                "outcome": [[[OUTCOMES[k] for k in row] for row in plane]
                            for plane in self.outcome],
                "amplitude": listed(self.amplitude), "peak_small": listed(self.peak_small),
                "peak_large": listed(self.peak_large), "linear_max_real": self.max_real.tolist()}

    def write(self, out: Path, stem: str) -> list[Path]:
        from shimmy_drake.io.output import write_csv
        from shimmy_drake.plots.studies import plot_nonlinear_map

        every = points(self.axes)
        rows = zip(*every.values(), self.peak_small.ravel(), self.peak_large.ravel(),
                   (OUTCOMES[k] for k in self.outcome.ravel()), self.amplitude.ravel(),
                   self.max_real.ravel(), strict=True)
        table = write_csv(out / f"{stem}.csv", [*every, "peak_small_rad", "peak_large_rad",
                                                "outcome", "amplitude_rad",
                                                "linear_max_real_1_s"], rows)
        if not self.speeds:
            return [table, plot_nonlinear_map(self, 0, out / f"{stem}.png")]
        return [table] + [plot_nonlinear_map(self, s, out / f"{stem}_{v:g}_m_s.png")
                          for s, v in enumerate(self.speeds)]


def summarize(store: ChunkStore, axes: list, settings: NonlinearMap, linear,
              system_name: str, tyre: str) -> NonlinearMapResult:
    """The classified map; ``linear``: a :class:`~.engines.LinearEngine` of the system."""
    shape = (-1, *(len(values) for _, values in axes[-2:]))
    small = store.column("peak_small").reshape(shape)
    large = store.column("peak_large").reshape(shape)
    outcome, amplitude = classify(small, large, settings)
    max_real = linear.grid(axes)["max_real"].reshape(shape)
    return NonlinearMapResult(system_name, tyre, axes, small, large, outcome, amplitude,
                              max_real)
