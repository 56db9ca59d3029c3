"""The thesis's error functions (eq. 3.1, 3.2) and objective (eq. C.1), written out by hand,
and ``compare`` against measurements made from a model."""

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest

from shimmy_drake import load_system
from shimmy_drake.analysis.comparison import compare, model_responses
from shimmy_drake.analysis.model_error import (
    magnitude_error,
    objective,
    phase_error,
    phase_error_deg,
    step_error,
)
from shimmy_drake.analysis.rig_response import OUTPUTS, step_response
from shimmy_drake.io.measurements import (
    FrequencyMeasurement,
    MeasuredResponse,
    StepMeasurement,
)

SYSTEM = load_system("passenger_car_tyre")


def test_step_error_is_equation_3_1():
    measured, model = np.array([0.0, 5.0, 10.0]), np.array([1.0, 5.0, 12.0])
    floor = 0.05 * 10.0  # 5 % of the largest measured value
    expected = (1.0 / (0.0 + floor) + 0.0 + 2.0 / (10.0 + floor)) / 3
    assert math.isclose(step_error(model, measured), expected, rel_tol=1e-14)


def test_magnitude_error_of_a_response_scaled_by_1_1_is_0_1():
    measured = np.array([3 + 4j, -1 + 0.1j, 2e4 - 3e4j])
    assert math.isclose(magnitude_error(1.1 * measured, measured), 0.1, rel_tol=1e-12)
    assert phase_error(1.1 * measured, measured) < 1e-12


def test_phase_error_wraps_across_180_degrees():
    # 179 and -179 deg are 2 deg apart, not 358.
    assert math.isclose(phase_error_deg([-179.0, 10.0], [179.0, 10.0]), 1.0)
    assert math.isclose(phase_error_deg([270.0], [-90.0]), 0.0, abs_tol=1e-12)
    measured = np.exp(1j * np.radians([179.0, -170.0]))
    model = np.exp(1j * np.radians([-179.0, 175.0]))
    assert math.isclose(phase_error(model, measured), (2.0 + 15.0) / 2, rel_tol=1e-10)


def test_objective_is_equation_c_1():
    measured, model = np.array([20 - 5j, -40 + 0j]), np.array([10 - 5j, -40 + 2j])
    # Real parts: (20 - 10) / (20 + 10), (-40 + 40) / (40 + 10); imaginary: 0, -2 / (0 + 10).
    expected = (10 / 30) ** 2 + 0.0 + 0.0 + (2 / 10) ** 2
    assert math.isclose(objective(model, measured), expected, rel_tol=1e-14)


def frequency_measurement(system, tyre: str, scale: float) -> FrequencyMeasurement:
    """Responses of ``tyre`` at two speeds, divided by ``scale``, as a measurement."""
    grid = FrequencyMeasurement(Path("made.csv"), "yaw", tuple(
        MeasuredResponse(v, np.geomspace(1.0, 60.0, 25), {}) for v in (7.0, 25.0)))
    models = model_responses(system, tyre, grid)
    return dataclasses.replace(grid, responses=tuple(
        MeasuredResponse(m.speed, m.frequency_hz, {"Fy": m.response[0] / scale,
                                                   "Mz": m.response[2] / scale})
        for m in models))


@pytest.mark.parametrize("scale, magnitude", [(1.0, 0.0), (1.1, 0.1)])
def test_compare_a_model_with_its_own_response(scale, magnitude):
    measured = frequency_measurement(SYSTEM, "rigid_ring", scale)
    result = compare(SYSTEM, ["rigid_ring", "straight_tangent"], measured)
    own = [e for e in result.errors if e.tyre == "rigid_ring"]
    assert len(own) == 2 * 2 * 2  # Fy, Mz x magnitude, phase x two speeds
    for error in own:
        expected = magnitude if error.metric == "magnitude" else 0.0
        assert abs(error.error - expected) < 1e-9
    other = [e.error for e in result.errors if e.tyre == "straight_tangent"]
    assert min(other) > 1e-3  # another model does differ
    assert "| Fy | magnitude | rigid ring | 0." in result.table()


def test_compare_a_step_with_its_own_response():
    model = step_response(SYSTEM, "von_schlippe", "side_slip", amplitude=math.radians(1.0),
                          speed=0.05, distance=1.0, samples=50)
    measured = StepMeasurement(Path("made.csv"), "side_slip", 0.05, model.amplitude, model.distance,
                               {key: model.loads[OUTPUTS.index(key)] for key in ("Fy", "Mz")})
    result = compare(SYSTEM, ["von_schlippe", "straight_tangent"], measured)
    errors = {(e.tyre, e.output): e.error for e in result.errors}
    assert errors[("von_schlippe", "Fy")] < 1e-6 and errors[("von_schlippe", "Mz")] < 1e-6
    # Straight tangent M_z starts with a slope, Von Schlippe's flat (table 3.2's remark).
    assert errors[("straight_tangent", "Mz")] > 10 * errors[("straight_tangent", "Fy")]
