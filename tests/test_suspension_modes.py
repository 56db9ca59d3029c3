"""Which modes are the suspension modes: continuity with the rigid-wheel axle (issue 14)."""

import numpy as np
import pytest

from shimmy_drake import build_front_axle, load_system, with_values
from shimmy_drake.analysis.linearize import state_matrix
from shimmy_drake.analysis.modes import modal_analysis
from shimmy_drake.analysis.state_space import StateMatrixGrid, assemble
from shimmy_drake.analysis.sweep import modes_at
from shimmy_drake.cli import main
from shimmy_drake.parameters import value_of

SYSTEMS = ("passenger_car", "truck")
RING_STIFFNESSES = ("tyre.belt.lateral_stiffness", "tyre.belt.yaw_stiffness",
                    "tyre.belt.camber_stiffness", "tyre.contact_patch.lateral_stiffness",
                    "tyre.contact_patch.yaw_stiffness")


def continued(model, scaled_keys, start_values, factors) -> list[complex]:
    """Follow eigenvalues from ``start_values`` (at factors[0]) by the nearest eigenvalue on a
    fine fixed grid of factors multiplying ``scaled_keys``: a brute-force homotopy."""
    grid = StateMatrixGrid(model)
    values = list(start_values)
    for factor in factors:
        s = with_values(model.system, {k: value_of(model.system, k) * factor
                                       for k in scaled_keys})
        A = assemble({"body": list(grid.body(s)), "springs": list(grid.springs(s)),
                      "tyre": list(grid.tyre(s))})
        eigenvalues = np.linalg.eigvals(A)
        values = [eigenvalues[np.argmin(np.abs(eigenvalues - v))] for v in values]
    return values


@pytest.mark.parametrize(("name", "speed"), [("passenger_car", 25.0), ("truck", 5.0)])
def test_rigid_ring_suspension_modes_continue_the_rigid_wheel_axle(name, speed):
    """With belt and patch 1e4 times stiffer their modes sit 100 times higher (above
    1e4 rad/s), so the oscillatory eigenvalues below 1e3 rad/s with the largest suspension
    participation are the rigid-wheel axle's two modes; followed on 150 steps down to the
    file's stiffnesses they are the suspension modes that ``modes`` reports."""
    model = build_front_axle(with_values(load_system(name), {"speed": speed}), "rigid_ring")
    factors = np.geomspace(1e4, 1.0, 150)
    stiff_system = _scaled(model.system, 1e4)
    stiff = [m for m in modal_analysis(state_matrix(model, model.create_context(stiff_system)),
                                       model.state_names).modes if abs(m.eigenvalue) < 1e3]
    start = [m.eigenvalue for m in sorted(stiff, key=lambda m: -m.participation)[:2]]
    expected = continued(model, RING_STIFFNESSES, start, factors)
    reported = [m.eigenvalue for m in modes_at(model).suspension_modes()]
    assert sorted(reported, key=abs) == pytest.approx(sorted(expected, key=abs), rel=1e-9)


def _scaled(system, factor):
    return with_values(system, {k: value_of(system, k) * factor for k in RING_STIFFNESSES})


def test_passenger_car_rim_yaw_mode_at_62_hz_is_not_a_suspension_mode():
    analysis = modes_at(build_front_axle(load_system("passenger_car"), "rigid_ring"), 25.0)
    suspension = analysis.suspension_modes()
    assert [round(m.frequency_hz, 1) for m in suspension] == [23.0, 31.6]
    rim_yaw = min(analysis.modes, key=lambda m: abs(m.frequency_hz - 62.2))
    assert rim_yaw.kind == "tyre" and rim_yaw.amplitude_ratio > 50.0


@pytest.mark.parametrize("name", SYSTEMS)
@pytest.mark.parametrize("tyre", ["straight_tangent", "von_schlippe"])
def test_rigid_wheel_suspension_modes_continue_the_bare_axle(name, tyre):
    """Without tyre forces (C_Falpha -> 0) the axle's two modes are the undamped modes of
    M and C_s; followed as C_Falpha rises to the file's value they are the suspension
    modes."""
    model = build_front_axle(load_system(name), tyre)
    M, _ = StateMatrixGrid(model).body(model.system)
    C_s, _ = model.axle.springs(model.system)
    omega = np.sqrt(np.linalg.eigvals(np.linalg.solve(M, C_s)).real)
    expected = continued(model, ["tyre.cornering_stiffness"], 1j * omega,
                         np.geomspace(1e-6, 1.0, 100))
    reported = [m.eigenvalue for m in modes_at(model).suspension_modes()]
    assert sorted(reported, key=abs) == pytest.approx(sorted(expected, key=abs), rel=1e-9)


def test_mode_table_lists_every_oscillatory_eigenvalue_beside_a_huge_lag(capsys):
    """sigma = 1e-12 m puts the lag at -V/sigma = -2.5e13 1/s; the +4.9 +- 169j pair stays
    an oscillatory mode (it was dropped when 'real' was measured against the largest
    eigenvalue)."""
    system = load_system("passenger_car", ["tyre.relaxation_length=1e-12"])
    model = build_front_axle(system, "straight_tangent")
    eigenvalues = np.linalg.eigvals(state_matrix(model))
    oscillatory = eigenvalues[eigenvalues.imag > 1e-6 * np.abs(eigenvalues)]
    assert oscillatory.size == 2 and np.max(oscillatory.real) > 4.0
    modes = modes_at(model).modes
    assert sorted((m.eigenvalue for m in modes), key=abs) == pytest.approx(
        sorted(oscillatory, key=abs), rel=1e-9)
    assert main(["modes", "--tyre", "straight_tangent",
                 "--set", "tyre.relaxation_length=1e-12"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert "UNSTABLE" in lines[0] and sum(line.startswith("suspension") for line in lines) == 2
