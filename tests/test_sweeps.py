"""Mode tracking through a frequency crossing, critical speeds, and parameter sweeps."""

import numpy as np
import pytest
from scipy.linalg import block_diag

from shimmy_drake.analysis.modes import modal_analysis
from shimmy_drake.analysis.sweep import critical_speeds, modes_at, parameter_sweep
from shimmy_drake.analysis.tracking import modal_assurance, track_suspension_modes
from shimmy_drake.diagrams import build_front_axle
from shimmy_drake.parameters import load_system, with_values

NAMES = ("y_a", "dy_a", "psi_a", "dpsi_a")


def crossing_family(p: float) -> np.ndarray:
    """Two lightly coupled oscillators on (y_a, dy_a) and (psi_a, dpsi_a) whose frequencies
    cross at p = 5: omega_1 = 2 pi (10 + p), omega_2 = 2 pi (20 - p)."""
    blocks = []
    for omega in (2 * np.pi * (10 + p), 2 * np.pi * (20 - p)):
        blocks.append(np.array([[0.0, 1.0], [-(omega**2), -0.5]]))
    A = block_diag(*blocks)
    A[1, 2] = A[3, 0] = 1.0  # a weak coupling, so that the modes are not exactly degenerate
    return A


def test_tracked_modes_pass_through_a_crossing_smoothly():
    p = np.linspace(0.0, 10.0, 100)  # no grid point on the crossing itself
    analyses = [modal_analysis(crossing_family(v), NAMES) for v in p]
    tracks = track_suspension_modes(p, analyses)
    step = p[1] - p[0]
    jumps = np.abs(np.diff(tracks.frequency_hz, axis=0))
    assert np.max(jumps) < 1.5 * step  # each frequency moves by ~1 Hz per unit of p
    np.testing.assert_allclose(tracks.frequency_hz[:, 0], 10 + p, atol=0.05)  # rising one
    np.testing.assert_allclose(tracks.frequency_hz[:, 1], 20 - p, atol=0.05)  # falling one
    by_order = np.sort(tracks.frequency_hz, axis=1)
    assert np.max(np.abs(np.diff(by_order, axis=0))) > 0  # sort order would have kinks
    assert not np.allclose(by_order[:, 0], tracks.frequency_hz[:, 0])


@pytest.mark.parametrize("system_name", ["passenger_car", "truck"])
def test_critical_speed_has_zero_damping(system_name):
    model = build_front_axle(load_system(system_name), "von_schlippe")
    found = critical_speeds(model, np.linspace(1.0, 40.0, 40))
    assert found, "the Von Schlippe axle changes stability in 1-40 m/s (thesis fig. 5.4)"
    for critical in found:
        modes = modes_at(model, critical.speed).modes
        closest = min(modes, key=lambda m: abs(m.frequency_hz - critical.frequency_hz))
        assert abs(closest.damping_ratio) < 1e-6
        assert closest.kind == "suspension"


def test_parameter_sweep_matches_modes_at_each_point():
    model = build_front_axle(load_system("truck"), "rigid_ring")
    values = np.linspace(-10.0, 10.0, 5)
    analyses, tracks = parameter_sweep(model, "axle.caster_deg", values, speed=20.0)
    for value, analysis in zip(values, analyses, strict=True):
        point = build_front_axle(with_values(model.system, {"axle.caster_deg": value}),
                                 "rigid_ring")
        expected = modes_at(point, 20.0)
        np.testing.assert_allclose(np.sort_complex(analysis.eigenvalues),
                                   np.sort_complex(expected.eigenvalues), rtol=1e-9)
    assert tracks.frequency_hz.shape == (5, 2)
    for before, after in zip(tracks.modes, tracks.modes[1:], strict=False):
        # continuity: each tracked mode's eigenvector changes little from point to point
        assert all(modal_assurance(a.vector, b.vector) > 0.9
                   for a, b in zip(before, after, strict=True))
