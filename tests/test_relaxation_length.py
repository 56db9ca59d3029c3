"""Eq. 2.43 as the thesis used it: the rigid ring's relaxation length seen from the rim."""

import numpy as np
import pytest

from shimmy_drake import load_system, with_values
from shimmy_drake.analysis.rig_response import frequency_response
from shimmy_drake.parameters.derived import relaxation_length

# Belt and patch dampers, turn slip, and the belt's spin inertia (gyroscopic terms) off.
QUASI_STATIC = {
    "tyre.belt.lateral_damping": 0.0, "tyre.belt.yaw_damping": 0.0,
    "tyre.belt.camber_damping": 0.0, "tyre.contact_patch.lateral_damping": 0.0,
    "tyre.contact_patch.yaw_damping": 0.0, "tyre.turn_slip_force_stiffness": 0.0,
    "tyre.turn_slip_moment_stiffness": 0.0, "tyre.belt.spin_inertia": 1e-9,
    "tyre.relaxation_length": None,
}


@pytest.mark.parametrize("name", ["passenger_car_tyre", "truck"])
def test_rigid_ring_on_the_rig_at_low_speed_has_the_relaxation_length_of_eq_2_43(name):
    """At 5 cm/s and a path frequency p = omega/V with p sigma = 1e-3, the side slip response
    F_y = C_Falpha alpha / (1 + p sigma_eff) of the rigid ring gives sigma_eff. The massless
    ring behind c_y,total (eq. 2.44) and c_psi,total (eq. 2.41), with a moment whose lag is
    sigma_M, has sigma_eff = sigma_c + (C_cFalpha / c_y - k sigma_M) / (1 + k),
    k = C_cFalpha t_p / c_psi; eq. 2.43 takes sigma_M = sigma_c, and the rigid ring's
    M_z = -t_p C_cFalpha (2 alpha' - alpha'_t) (eq. 2.27, lags sigma_c and sigma_c / 2) has
    the low-frequency lag sigma_M = 2 sigma_c - sigma_c / 2 = 1.5 sigma_c."""
    system = with_values(load_system(name), QUASI_STATIC)
    tyre, belt, patch = system.tyre, system.tyre.belt, system.tyre.contact_patch
    a, C, t_p, R = (tyre.half_contact_length, tyre.cornering_stiffness, tyre.pneumatic_trail,
                    tyre.loaded_radius)
    c_y = 1 / (1 / belt.lateral_stiffness + 1 / patch.lateral_stiffness
               + R**2 / belt.camber_stiffness)
    c_psi = 1 / (1 / belt.yaw_stiffness + 1 / patch.yaw_stiffness)
    C_c = C / (1 - C * t_p / c_psi)  # eq. 2.42
    k = C_c * t_p / c_psi

    def sigma_eff(sigma_moment: float) -> float:
        return a + (C_c / c_y - k * sigma_moment) / (1 + k)

    assert relaxation_length(system) == pytest.approx(sigma_eff(a), rel=1e-12)  # eq. 2.43
    V = 0.05
    omega = 1e-3 * V / sigma_eff(a)
    response = frequency_response(system, "rigid_ring", "side_slip", speed=V,
                                  frequency_hz=np.array([omega / (2 * np.pi)]), inertia=False)
    inverse = 1 / response.response[0, 0]  # (1 + j omega sigma / V + O(omega^2)) / C_Falpha
    assert 1 / inverse.real == pytest.approx(C, rel=1e-5)
    measured = V * inverse.imag / (omega * inverse.real)
    assert measured == pytest.approx(sigma_eff(1.5 * a), rel=1e-5)
    assert abs(measured - relaxation_length(system)) > 1e-3  # the moment lag matters
