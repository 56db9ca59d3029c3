"""The front axle with the Von Schlippe and rigid ring tyres against the thesis's closed-form
state matrices (eq. 4.24-4.34; eq. 4.35-4.41 with appendix E), and the high-speed limit."""

import numpy as np
import pytest
from closed_form import rigid_ring_state_matrix, state_matrix, von_schlippe_state_matrix
from conftest import assert_same_spectrum, drake_state_matrix, ring_symbols, symbols

from shimmy_drake.analysis.linearize import state_matrix as drake_state_matrix_at
from shimmy_drake.analysis.modes import modal_analysis
from shimmy_drake.diagrams import build_front_axle
from shimmy_drake.parameters import load_system, with_values

CASES = [
    # n [m], q [m], k_ay [N s/m], k_apsi [N m s/rad], caster [deg], speed [m/s]
    (0.0, 0.0, 0.0, 0.0, 6.46, 25.0),
    (0.0311, 0.03, 460.0, 6.8, 6.46, 25.0),  # thesis sec. 4.6 values
    (-0.019, -0.0131, 300.0, 40.0, 3.5, 10.0),  # truck offsets, table 5.2
    (0.05, -0.02, 1000.0, 20.0, -12.0, 3.0),
]


def values(n, q, k_y, k_psi, caster_deg, speed) -> dict:
    return {"axle.steering_axis_offset": n, "rim.cg_offset": q, "axle.lateral_damping": k_y,
            "axle.yaw_damping": k_psi, "axle.caster_deg": caster_deg, "speed": speed}


@pytest.fixture(scope="module", params=["passenger_car", "truck"])
def system(request):
    return load_system(request.param)


@pytest.fixture(scope="module")
def von_schlippe_axle(system):
    return build_front_axle(system, "von_schlippe")


@pytest.fixture(scope="module")
def rigid_ring_axle(system):
    return build_front_axle(system, "rigid_ring")


@pytest.mark.parametrize("case", CASES)
def test_von_schlippe_matches_eq_4_24_to_4_34(von_schlippe_axle, case):
    changed = values(*case)
    A = drake_state_matrix(von_schlippe_axle, changed)
    expected = von_schlippe_state_matrix(symbols(with_values(von_schlippe_axle.system, changed)))
    assert von_schlippe_axle.state_names[4:] == ("z", "dz", "ddz")
    assert_same_spectrum(np.linalg.eigvals(A), np.linalg.eigvals(expected), rtol=1e-9)


@pytest.mark.parametrize("case", CASES)
def test_rigid_ring_matches_eq_4_35_to_4_41(rigid_ring_axle, case):
    changed = values(*case)
    A = drake_state_matrix(rigid_ring_axle, changed)
    system = with_values(rigid_ring_axle.system, changed)
    expected = rigid_ring_state_matrix(symbols(system, rim_only=True), ring_symbols(system))
    assert A.shape == (20, 20)
    assert_same_spectrum(np.linalg.eigvals(A), np.linalg.eigvals(expected), rtol=1e-8)


def test_von_schlippe_approaches_straight_tangent_at_high_speed(system):
    """Thesis sec. 4.5: the two models' stability results coincide at high speed. The gap
    between their suspension eigenvalues shrinks steadily as V grows (the delay 2a/V -> 0)."""
    straight, schlippe = (build_front_axle(system, t) for t in ("straight_tangent",
                                                                  "von_schlippe"))
    gaps = []
    for speed in (5.0, 20.0, 80.0, 320.0, 1280.0):
        pair = []
        for model in (straight, schlippe):
            context = model.create_context()
            model.set_speed(context, speed)
            analysis = modal_analysis(drake_state_matrix_at(model, context), model.state_names)
            pair.append(np.array([m.eigenvalue for m in analysis.suspension_modes()]))
        gaps.append(np.max(np.abs(pair[0] - pair[1]) / np.abs(pair[0])))
    assert all(later < earlier for earlier, later in zip(gaps, gaps[1:], strict=False))
    assert gaps[-1] < 0.02 * gaps[0]


def test_straight_tangent_closed_form_is_not_the_von_schlippe_one(system):
    """Guard against a test that cannot fail: the two closed forms differ at 25 m/s."""
    s = symbols(system)
    straight = np.linalg.eigvals(state_matrix(s))
    schlippe = np.linalg.eigvals(von_schlippe_state_matrix(s))
    assert not np.allclose(np.max(straight.real), np.max(schlippe.real), rtol=1e-3)
