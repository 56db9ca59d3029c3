"""Tyre models against a measured step or frequency response, as the
thesis's tables 3.2 (step error, eq. 3.1) and 3.4 (magnitude and phase errors, eq. 3.2),
with the model responses plotted over the measurement.

The model is run as the measurement was made: the step at the measured speed and amplitude,
evaluated at the measured distances (``rim_force``, as the thesis's step responses); the
frequency response at each measured speed and frequency, at the mounting point
(``mounting_load``, as the ``bode`` command and figs 3.6-3.11).
"""

import dataclasses
from collections.abc import Sequence

import numpy as np

from shimmy_drake.analysis.model_error import magnitude_error, phase_error, step_error
from shimmy_drake.analysis.rig_response import (
    OUTPUTS,
    FrequencyResponse,
    RigLinearization,
    step_response,
)
from shimmy_drake.io.measurements import FrequencyMeasurement, StepMeasurement
from shimmy_drake.parameters import System
from shimmy_drake.tyres import tyre_label

PLOT_POINTS = 300  # frequencies of the model curves drawn over a measurement


@dataclasses.dataclass(frozen=True)
class ModelError:
    """One entry of table 3.2 or 3.4."""

    tyre: str
    output: str  # "Fy", "Mx" or "Mz"
    metric: str  # "step" (eq. 3.1), "magnitude" or "phase_deg" (eq. 3.2)
    speed: float  # [m/s]
    error: float  # [-], or [deg] for the phase


@dataclasses.dataclass(frozen=True)
class Comparison:
    """Errors of each tyre model against one measurement, and the model responses."""

    measurement: StepMeasurement | FrequencyMeasurement
    errors: list[ModelError]
    responses: dict  # tyre -> StepResponse, or tyre -> [FrequencyResponse per speed]

    def document(self) -> dict:
        kind = "step" if isinstance(self.measurement, StepMeasurement) else "frequency"
        return {"measured": str(self.measurement.path), "kind": kind,
                "input": self.measurement.input,
                "errors": [dataclasses.asdict(e) for e in self.errors]}

    def table(self) -> str:
        """The errors as a Markdown table: rows output, metric and tyre; a column per speed."""
        speeds = sorted({e.speed for e in self.errors})
        by_key = {(e.output, e.metric, e.tyre, e.speed): e.error for e in self.errors}
        rows = sorted(dict.fromkeys((e.output, e.metric, e.tyre) for e in self.errors),
                      key=lambda row: (row[0], row[1], list(self.responses).index(row[2])))
        head = ["output", "error", "tyre model"] + [f"V = {v * 3.6:.3g} km/h" for v in speeds]
        lines = [f"Errors against {self.measurement.path.name}, "
                 f"{self.measurement.input.replace('_', ' ')} input:", "",
                 "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        for output, metric, tyre in rows:
            text = {"step": "eq. 3.1", "magnitude": "magnitude",
                    "phase_deg": "phase [deg]"}[metric]
            values = [f"{by_key[(output, metric, tyre, v)]:.4f}" for v in speeds]
            lines.append(f"| {output} | {text} | {tyre_label(tyre)} | " + " | ".join(values)
                         + " |")
        return "\n".join(lines)


def compare(system: System, tyres: Sequence[str],
            measurement: StepMeasurement | FrequencyMeasurement) -> Comparison:
    """Run each tyre model as ``measurement`` was made and compute the thesis's errors."""
    if isinstance(measurement, StepMeasurement):
        return _compare_steps(system, tyres, measurement)
    return _compare_frequency(system, tyres, measurement)


def _compare_steps(system: System, tyres: Sequence[str], measured: StepMeasurement):
    errors, responses = [], {}
    for tyre in tyres:
        response = step_response(system, tyre, measured.input, amplitude=measured.amplitude,
                                 speed=measured.speed, distance=0.0,
                                 distances=measured.distance)
        responses[tyre] = response
        errors += [ModelError(tyre, key, "step", measured.speed,
                              step_error(response.loads[OUTPUTS.index(key)], values))
                   for key, values in measured.loads.items()]
    return Comparison(measured, errors, responses)


def model_responses(system: System, tyre: str, measured: FrequencyMeasurement,
                    points: int | None = None) -> list[FrequencyResponse]:
    """The model's frequency response at each measured speed and frequency, or at ``points``
    log-spaced frequencies over the measured range (for plots)."""
    rig = RigLinearization(system, tyre)
    return [rig.response(system, measured.input, speed=m.speed, frequency_hz=(
        m.frequency_hz if points is None
        else np.geomspace(m.frequency_hz[0], m.frequency_hz[-1], points)))
        for m in measured.responses]


def _compare_frequency(system: System, tyres: Sequence[str], measured: FrequencyMeasurement):
    errors, responses = [], {}
    for tyre in tyres:
        responses[tyre] = model_responses(system, tyre, measured)
        for model, data in zip(responses[tyre], measured.responses, strict=True):
            for key, values in data.loads.items():
                row = model.response[OUTPUTS.index(key)]
                errors += [ModelError(tyre, key, "magnitude", data.speed,
                                      magnitude_error(row, values)),
                           ModelError(tyre, key, "phase_deg", data.speed,
                                      phase_error(row, values))]
    return Comparison(measured, errors, responses)
