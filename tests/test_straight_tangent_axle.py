"""Drake's linearized front axle with the straight tangent tyre against the thesis's closed
forms: the characteristic polynomial (eq. 4.42-4.43) and the state matrix (eq. 4.16-4.23)."""

import itertools

import numpy as np
import pytest
from closed_form import characteristic_coefficients, state_matrix
from conftest import assert_same_spectrum, drake_state_matrix, symbols

from shimmy_drake.parameters import with_values

# Caster [deg] x yaw stiffness [N m/rad] x speed [m/s]: 12 points per system.
POINTS = list(itertools.product((-15.0, 0.0, 6.46, 15.0), (5e3, 5e4), (5.0, 25.0)))[::2] + [
    (-8.0, 2.2e4, 25.0), (3.5, 1.2e4, 5.0), (10.0, 3.0e4, 25.0), (-3.0, 4.0e4, 5.0),
]
NO_OFFSETS_OR_DAMPING = {
    "axle.steering_axis_offset": 0.0, "rim.cg_offset": 0.0,
    "axle.lateral_damping": 0.0, "axle.yaw_damping": 0.0,
}


@pytest.mark.parametrize(("caster_deg", "yaw_stiffness", "speed"), POINTS)
def test_eigenvalues_are_roots_of_characteristic_polynomial(
    straight_tangent_axle, caster_deg, yaw_stiffness, speed
):
    values = {**NO_OFFSETS_OR_DAMPING, "axle.caster_deg": caster_deg,
              "axle.yaw_stiffness": yaw_stiffness, "speed": speed}
    A = drake_state_matrix(straight_tangent_axle, values)
    s = symbols(with_values(straight_tangent_axle.system, values))
    roots = np.roots(characteristic_coefficients(s))
    assert_same_spectrum(np.linalg.eigvals(A), roots, rtol=1e-9)


OFFSET_CASES = [
    # n [m], q [m], k_ay [N s/m], k_apsi [N m s/rad], caster [deg], speed [m/s]
    (0.0311, 0.03, 460.0, 6.8, 6.46, 25.0),  # thesis sec. 4.6 values
    (-0.019, -0.0131, 300.0, 40.0, 3.5, 25.0),  # truck offsets, table 5.2
    (0.05, -0.02, 1000.0, 20.0, -10.0, 8.0),
]


@pytest.mark.parametrize(("n", "q", "k_y", "k_psi", "caster_deg", "speed"), OFFSET_CASES)
def test_state_matrix_with_offsets_and_damping(
    straight_tangent_axle, n, q, k_y, k_psi, caster_deg, speed
):
    values = {"axle.steering_axis_offset": n, "rim.cg_offset": q, "axle.lateral_damping": k_y,
              "axle.yaw_damping": k_psi, "axle.caster_deg": caster_deg, "speed": speed}
    A = drake_state_matrix(straight_tangent_axle, values)
    expected = state_matrix(symbols(with_values(straight_tangent_axle.system, values)))
    scale = np.max(np.abs(expected), axis=1, keepdims=True)
    np.testing.assert_allclose(A / scale, expected / scale, rtol=0, atol=1e-12)
    assert_same_spectrum(np.linalg.eigvals(A), np.linalg.eigvals(expected), rtol=1e-9)

