"""The front axle MultibodyPlant: parameters in the Context, the steered body, and the
thesis's wheel inertias that break the triangle inequality."""

import numpy as np
import pytest
from conftest import assert_same_spectrum, drake_state_matrix

from shimmy_drake.analysis.linearize import state_matrix
from shimmy_drake.diagrams import build_front_axle
from shimmy_drake.parameters import load_system, with_values
from shimmy_drake.parameters.derived import steered_body


def test_steered_wheel_is_rim_plus_belt_as_table_3_1_lists():
    """Table 3.1: m_w = 9.30 kg from m_r = 1.66 and m_b = 7.64; I_wpsi = 0.391 from
    0.0698 + 0.321; I_womega = 0.736 from 0.075 + 0.661 [kg m^2]."""
    system = with_values(load_system("passenger_car"), {
        "rim.mass": 1.66, "rim.yaw_inertia": 6.98e-2, "rim.camber_inertia": 6.98e-2,
        "rim.spin_inertia": 7.5e-2,
    })
    wheel = steered_body(system, include_belt=True)
    assert wheel.mass == pytest.approx(9.30, abs=0.005)
    assert wheel.yaw_inertia == pytest.approx(0.391, abs=0.0005)
    assert wheel.camber_inertia == pytest.approx(0.391, abs=0.0005)
    assert wheel.spin_inertia == pytest.approx(0.736, abs=0.0005)
    assert steered_body(system, include_belt=False).mass == 1.66


def test_thesis_inertias_that_break_the_triangle_inequality_are_accepted():
    """Passenger car wheel: I_x + I_z = 0.696 + 0.696 < I_y = 1.411 kg m^2."""
    wheel = steered_body(load_system("passenger_car"), include_belt=True)
    assert wheel.camber_inertia + wheel.yaw_inertia < wheel.spin_inertia
    model = build_front_axle(load_system("passenger_car"))
    assert np.all(np.isfinite(state_matrix(model)))


@pytest.mark.parametrize("system_name", ["passenger_car", "truck"])
def test_spin_inertia_does_not_enter(system_name):
    """A wheel that only steers turns about an axis in its x-z plane: valid spin inertias
    across the whole triangle-inequality range give the same eigenvalues."""
    model = build_front_axle(load_system(system_name))
    body = steered_body(model.system, include_belt=True)
    span = body.camber_inertia + body.yaw_inertia
    checked = 0
    for fraction in (0.05, 0.5, 0.99):
        spin = fraction * span - model.system.tyre.belt.spin_inertia
        if spin <= 0.0:
            continue
        A = drake_state_matrix(model, {"rim.spin_inertia": spin, "axle.caster_deg": 8.0})
        B = drake_state_matrix(model, {"axle.caster_deg": 8.0})
        assert_same_spectrum(np.linalg.eigvals(A), np.linalg.eigvals(B), rtol=1e-12)
        checked += 1
    assert checked >= 2


def test_context_parameters_match_a_rebuild():
    """Every parameter set in the Context gives the A of a model built with it."""
    base = load_system("truck")
    changed = with_values(base, {
        "axle.caster_deg": -7.0, "axle.steering_axis_offset": 0.04, "rim.cg_offset": 0.02,
        "axle.lateral_stiffness": 2.0e6, "axle.yaw_stiffness": 9.0e4, "axle.mass": 120.0,
        "rim.mass": 200.0, "rim.yaw_inertia": 7.0, "axle.lateral_damping": 800.0,
        "axle.yaw_damping": 50.0, "speed": 12.0, "tyre.cornering_stiffness": 1.5e5,
    })
    rebuilt = state_matrix(build_front_axle(changed))
    model = build_front_axle(base)
    in_context = state_matrix(model, model.create_context(changed))
    np.testing.assert_allclose(in_context, rebuilt, rtol=1e-13, atol=1e-9)
    assert not np.allclose(in_context, state_matrix(model))


def test_diagram_converts_to_autodiff():
    model = build_front_axle(load_system("passenger_car"))
    converted = model.diagram.ToAutoDiffXd()
    assert converted.num_continuous_states() == len(model.state_names) == 5
    assert converted.CreateDefaultContext().get_continuous_state_vector().size() == 5
