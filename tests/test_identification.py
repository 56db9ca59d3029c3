"""Parameter identification (thesis appendix C): synthetic measurements made from a system with
changed parameters, plus 2 % noise, are fitted back from the original system."""

import math
from pathlib import Path

import numpy as np
import pytest

from shimmy_drake import load_system
from shimmy_drake.analysis.comparison import model_responses
from shimmy_drake.analysis.identification import FreeParameter, SumConstraint, fit_parameters
from shimmy_drake.errors import ShimmyError
from shimmy_drake.io.measurements import FrequencyMeasurement, MeasuredResponse
from shimmy_drake.parameters import value_of, with_values

SYSTEM = load_system("passenger_car_tyre")
THESIS_SPEEDS = (25 / 3.6, 59 / 3.6, 92 / 3.6)  # [m/s], figs 3.7-3.9


def synthetic(truth, tyre: str, input_name: str, noise: float, seed: int = 1):
    """The responses of ``truth`` at the thesis speeds, with relative Gaussian noise on each
    real and imaginary part."""
    rng = np.random.default_rng(seed)
    grid = FrequencyMeasurement(Path("synthetic.csv"), input_name, tuple(
        MeasuredResponse(v, np.geomspace(1.0, 80.0, 40), {}) for v in THESIS_SPEEDS))
    responses = []
    for model in model_responses(truth, tyre, grid):
        loads = {}
        for key, row in (("Fy", 0), ("Mz", 2)):
            h = model.response[row]
            loads[key] = (h.real * (1 + noise * rng.standard_normal(h.size))
                          + 1j * h.imag * (1 + noise * rng.standard_normal(h.size)))
        responses.append(MeasuredResponse(model.speed, model.frequency_hz, loads))
    return FrequencyMeasurement(grid.path, input_name, tuple(responses))


def test_rigid_ring_parameters_are_recovered_within_5_percent():
    changes = {"tyre.belt.lateral_stiffness": 1.15, "tyre.belt.yaw_stiffness": 0.88,
               "tyre.belt.camber_stiffness": 0.88, "tyre.belt.yaw_inertia": 1.1,
               "tyre.belt.camber_inertia": 1.1, "tyre.belt.mass": 1.07}
    true_values = {key: factor * value_of(SYSTEM, key) for key, factor in changes.items()}
    total_mass = SYSTEM.rim.mass + SYSTEM.tyre.belt.mass  # eq. C.2: 9.3 kg
    true_values["rim.mass"] = total_mass - true_values["tyre.belt.mass"]
    truth = with_values(SYSTEM, true_values)
    free = [FreeParameter(("tyre.belt.lateral_stiffness",)),
            FreeParameter(("tyre.belt.yaw_stiffness", "tyre.belt.camber_stiffness")),
            FreeParameter(("tyre.belt.yaw_inertia", "tyre.belt.camber_inertia")),
            FreeParameter(("tyre.belt.mass",)), FreeParameter(("rim.mass",), 0.5, 1.5)]
    fit = fit_parameters(SYSTEM, "rigid_ring", [synthetic(truth, "rigid_ring", "yaw", 0.02)],
                         free, [SumConstraint(("rim.mass", "tyre.belt.mass"))])
    for key, value in true_values.items():
        assert value_of(fit.fitted, key) == pytest.approx(value, rel=0.05), key
        assert value_of(SYSTEM, key) != pytest.approx(value, rel=0.05), key  # it had to move
    # The constraint holds exactly, and the objective fell to the noise level.
    assert math.isclose(fit.fitted.rim.mass + fit.fitted.tyre.belt.mass, total_mass)
    assert fit.objective_fitted < 0.01 * fit.objective_start
    assert not any(p.bound for p in fit.parameters)


def test_straight_tangent_from_side_slip_responses():
    truth = with_values(SYSTEM, {"tyre.cornering_stiffness": 6.0e4,
                                 "tyre.relaxation_length": 0.55, "tyre.pneumatic_trail": 0.035})
    fit = fit_parameters(SYSTEM, "straight_tangent",
                         [synthetic(truth, "straight_tangent", "side_slip", 0.02, seed=7)],
                         [FreeParameter((key,)) for key in (
                             "tyre.cornering_stiffness", "tyre.relaxation_length",
                             "tyre.pneumatic_trail")])
    for key in ("tyre.cornering_stiffness", "tyre.relaxation_length", "tyre.pneumatic_trail"):
        assert value_of(fit.fitted, key) == pytest.approx(value_of(truth, key), rel=0.05)


def test_a_parameter_beyond_its_range_ends_on_the_bound():
    truth = with_values(SYSTEM, {"tyre.belt.lateral_stiffness": 1.5 * 6.39e5})
    fit = fit_parameters(SYSTEM, "rigid_ring", [synthetic(truth, "rigid_ring", "yaw", 0.0)],
                         [FreeParameter(("tyre.belt.lateral_stiffness",), 0.75, 1.25)])
    (row,) = fit.parameters
    assert row.bound == "upper" and math.isclose(row.ratio, 1.25, rel_tol=1e-6)
    assert "(upper bound)" in fit.table()


@pytest.mark.parametrize("free, constraints, message", [
    ([FreeParameter(("axle.mass",))], [], "does not enter the rigid_ring tyre on the rig"),
    ([FreeParameter(("tyre.slip_law",))], [], "must be a number"),
    ([FreeParameter(("tyre.belt.mass",))], [SumConstraint(("rim.mass", "tyre.belt.mass"))],
     "key 'rim.mass' is not free"),
    ([FreeParameter(("tyre.belt.mass",), 1.2, 0.8)], [], "need 0 <= LOWER < UPPER"),
    ([FreeParameter(("tyre.belt.mass",)), FreeParameter(("rim.mass",), 0.99, 1.01)],
     [SumConstraint(("rim.mass", "tyre.belt.mass"), 20.0)], "leaves no values"),
    ([FreeParameter(("tyre.belt.mass", "tyre.belt.mass"))], [], "is free twice"),
])
def test_an_ill_posed_fit_is_refused(free, constraints, message):
    measured = synthetic(SYSTEM, "rigid_ring", "yaw", 0.0)
    with pytest.raises(ShimmyError, match=message):
        fit_parameters(SYSTEM, "rigid_ring", [measured], free, constraints)


def test_relative_objective_with_noise_proportional_to_the_magnitude():
    """Noise proportional to |H| (complex Gaussian): the relative objective recovers the
    parameters; eq. C.1's per-part weighting is dominated by the zero crossings of the parts."""
    truth = with_values(SYSTEM, {"tyre.belt.lateral_stiffness": 1.15 * 6.39e5,
                                 "tyre.belt.yaw_stiffness": 0.88 * 2.02e4,
                                 "tyre.belt.camber_stiffness": 0.88 * 2.02e4})
    rng = np.random.default_rng(3)
    clean = synthetic(truth, "rigid_ring", "yaw", 0.0)
    noisy = FrequencyMeasurement(clean.path, "yaw", tuple(
        MeasuredResponse(m.speed, m.frequency_hz, {
            key: h * (1 + 0.02 * (rng.standard_normal(h.size) + 1j * rng.standard_normal(h.size)))
            for key, h in m.loads.items()}) for m in clean.responses))
    free = [FreeParameter(("tyre.belt.lateral_stiffness",)),
            FreeParameter(("tyre.belt.yaw_stiffness", "tyre.belt.camber_stiffness"))]
    fit = fit_parameters(SYSTEM, "rigid_ring", [noisy], free, objective="relative")
    for key in ("tyre.belt.lateral_stiffness", "tyre.belt.yaw_stiffness"):
        assert value_of(fit.fitted, key) == pytest.approx(value_of(truth, key), rel=0.02), key
    with pytest.raises(ShimmyError, match="choose c1 or relative"):
        fit_parameters(SYSTEM, "rigid_ring", [noisy], free, objective="l1")
