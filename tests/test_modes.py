"""Mode conventions (design, thesis ch. 5) on matrices whose modes are known by construction."""

import numpy as np
import pytest
from scipy.linalg import block_diag

from shimmy_drake.analysis.modes import modal_analysis
from shimmy_drake.analysis.tracking import modal_assurance


def oscillator(sigma: float, omega: float, eta: float, lead: bool) -> np.ndarray:
    """2x2 A on [y_a, psi_a] with eigenvalue sigma + i omega and eigenvector [1, +-i eta].

    With v = [1, i eta]: y = cos(wt), psi = -eta sin(wt) = eta cos(wt + 90 deg), so yaw
    leads lateral by 90 deg; with [1, -i eta] it lags by 90 deg.
    """
    sign = 1.0 if lead else -1.0
    base = np.array([[sigma, sign * omega], [-sign * omega, sigma]])
    S = np.diag([1.0, eta])
    return S @ base @ np.linalg.inv(S)


@pytest.mark.parametrize(("lead", "phase"), [(True, 90.0), (False, -90.0)])
def test_frequency_damping_amplitude_ratio_and_phase(lead, phase):
    sigma, omega, eta = -2.0, 2 * np.pi * 15.0, 3.5
    analysis = modal_analysis(oscillator(sigma, omega, eta, lead), ("y_a", "psi_a"))
    (mode,) = analysis.modes
    assert mode.frequency_hz == pytest.approx(15.0, rel=1e-12)
    assert mode.damping_ratio == pytest.approx(-sigma / np.hypot(sigma, omega), rel=1e-12)
    assert mode.amplitude_ratio == pytest.approx(eta, rel=1e-12)
    assert mode.phase_deg == pytest.approx(phase, abs=1e-9)
    assert analysis.stable


def test_uncoupled_block_is_a_tyre_mode_and_eigenvalues_are_sorted():
    suspension = oscillator(0.5, 100.0, 2.0, True)  # unstable suspension mode
    tyre = np.array([[0.0, 1.0], [-400.0**2, -30.0]])  # states z, dz
    A = block_diag(suspension, tyre)
    analysis = modal_analysis(A, ("y_a", "psi_a", "z", "dz"))
    kinds = {round(m.frequency_hz): m.kind for m in analysis.modes}
    assert kinds[round(100.0 / (2 * np.pi))] == "suspension"
    assert kinds[round(np.sqrt(400.0**2 - 15.0**2) / (2 * np.pi))] == "tyre"
    assert list(analysis.eigenvalues.real) == sorted(analysis.eigenvalues.real, reverse=True)
    assert not analysis.stable and analysis.max_real == pytest.approx(0.5)
    assert not analysis.monotonically_unstable


def test_real_positive_root_is_monotonic_instability():
    A = np.diag([0.3, -1.0])
    analysis = modal_analysis(A, ("y_a", "psi_a"))
    assert analysis.modes == [] and analysis.monotonically_unstable


def test_modal_assurance_ignores_scale_and_phase():
    v = np.array([1.0 + 2.0j, -0.5j, 3.0])
    assert modal_assurance(v, (2.0 - 1.0j) * v) == pytest.approx(1.0)
    assert modal_assurance(np.array([1.0, 0.0]), np.array([0.0, 1.0])) == 0.0
