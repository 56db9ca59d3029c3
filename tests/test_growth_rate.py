"""The growth rate and frequency of a simulation by the matrix pencil (issue 14)."""

import numpy as np
import pytest

from shimmy_drake import build_front_axle, load_system, with_values
from shimmy_drake.analysis.linearize import state_matrix
from shimmy_drake.analysis.pencil import matrix_pencil
from shimmy_drake.nonlinear.simulation import simulate
from shimmy_drake.tyres import tyre_names


def test_pencil_finds_every_pole_of_a_sum_of_modes_and_survives_a_dead_one():
    """Three channels of two damped oscillations, one real decay and a mode of amplitude
    1e-13 (died out): the three live poles to 1e-9 and no spurious dominant pole."""
    t = np.linspace(0.0, 2.0, 401)
    poles = np.array([-1.5 + 104.6j, -12.5 + 63.9j, -35.0, -200.0 + 300.0j])
    amplitudes = np.array([[1.0, 0.5, 0.2, 1e-13], [0.3, -2.0, 1.0, 1e-13],
                           [2.0, 0.1, -0.5, 1e-13]])
    signals = np.real(amplitudes.astype(complex) @ np.exp(np.outer(poles, t)))
    found = matrix_pencil(t, signals, order=7)
    for pole in poles[:3]:
        assert np.min(np.abs(found.values - pole)) < 1e-9 * abs(pole)
    dominant = found.values[np.argmax(found.final_amplitude[:, 0])]
    assert dominant == pytest.approx(poles[0], rel=1e-9) or dominant.imag < 0


def random_points(count: int) -> list[tuple[str, str, dict]]:
    """Random (system, tyre, overrides) covering stable and unstable, with and without
    damping, every tyre model."""
    rng = np.random.default_rng(14)
    tyres = tyre_names()
    points = []
    for k in range(count):
        undamped = k % 2 == 1  # mostly unstable near the files' casters
        overrides = {"axle.caster_deg": float(rng.uniform(2.0, 8.0) if undamped
                                              else rng.uniform(-10.0, 10.0)),
                     "speed": float(rng.uniform(5.0, 35.0)),
                     "axle.yaw_damping": 0.0 if undamped else float(rng.uniform(5.0, 200.0)),
                     "axle.lateral_damping": 0.0 if undamped else float(rng.uniform(0.0, 500.0))}
        points.append(("truck" if k % 4 else "passenger_car", tyres[k % len(tyres)],
                       overrides))
    return points


def test_fitted_rate_and_frequency_equal_the_linear_eigenvalue_at_random_points():
    """Small-amplitude runs from psi_a = 1e-4 rad: the fitted lambda = rate + 2 pi f j is an
    eigenvalue of Drake's A to 1e-3 of its modulus, and it is the one reported as linear.
    The integration is accurate (the fit is only as good as the run: with runge_kutta3 at
    the default 1e-6 the decaying runs carry errors of a few 1e-3 |lambda|)."""
    unstable = stable = 0
    for name, tyre, overrides in random_points(10):
        model = build_front_axle(with_values(load_system(name), overrides), tyre)
        eigenvalues = np.linalg.eigvals(state_matrix(model))
        transient = simulate(model, duration=0.25, initial={"psi_a": 1e-4}, samples=51,
                             integrator="runge_kutta5", accuracy=1e-8)
        fitted = complex(transient.fitted.growth_rate, 2 * np.pi * transient.fitted.frequency_hz)
        nearest = eigenvalues[np.argmin(np.abs(eigenvalues - fitted))]
        assert abs(fitted - nearest) < 1e-3 * abs(nearest), (name, tyre, overrides)
        assert transient.linear.growth_rate == pytest.approx(nearest.real, rel=1e-9)
        assert transient.linear.frequency_hz == pytest.approx(nearest.imag / (2 * np.pi))
        worst = eigenvalues.real.max()
        unstable, stable = unstable + (worst > 0), stable + (worst < 0)
    assert unstable >= 2 and stable >= 2


def test_issue_case_truck_straight_tangent_at_20_m_s():
    """The run of issue 14 (-1.766 fitted against -1.521 1/s linear before): with an
    accurate integration the fitted rate is the linear -1.5212 1/s to 1e-3 relative."""
    system = with_values(load_system("truck"), {"axle.caster_deg": -8.0, "speed": 20.0,
                                                "axle.yaw_stiffness": 6e4,
                                                "axle.yaw_damping": 200.0})
    model = build_front_axle(system, "straight_tangent")
    transient = simulate(model, duration=0.6, initial={"psi_a": 0.001}, samples=121,
                         integrator="runge_kutta5", accuracy=1e-9)
    eigenvalues = np.linalg.eigvals(state_matrix(model))
    least_damped = eigenvalues[np.argmax(eigenvalues.real)]
    assert transient.fitted.growth_rate == pytest.approx(least_damped.real, rel=1e-3)
    assert 2 * np.pi * transient.fitted.frequency_hz == pytest.approx(abs(least_damped.imag),
                                                                      rel=1e-4)
