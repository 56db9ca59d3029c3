"""Stability maps: the fast grid equals per-point Drake Linearize, the straight tangent
boundary lies on the Hurwitz curves and does not move with speed, resume is exact."""

import math

import numpy as np
import pytest
from closed_form import caster_where_moment_vanishes, r2, r3
from conftest import symbols

from shimmy_drake.analysis.linearize import state_matrix
from shimmy_drake.analysis.maps import stability_map
from shimmy_drake.analysis.state_space import StateMatrixGrid
from shimmy_drake.diagrams import build_front_axle
from shimmy_drake.parameters import load_system, with_values
from shimmy_drake.tyres import TYRE_MODELS

CASTER = ("axle.caster_deg", np.linspace(-20.0, 20.0, 41))
YAW = ("axle.yaw_stiffness", np.linspace(0.0, 5.0e4, 41))
SPEED = ("speed", np.linspace(1.0, 40.0, 41))
NO_OFFSETS = {"axle.steering_axis_offset": 0.0, "rim.cg_offset": 0.0,
              "axle.lateral_damping": 0.0, "axle.yaw_damping": 0.0}


@pytest.mark.parametrize("system_name", ["passenger_car", "truck"])
@pytest.mark.parametrize("tyre", list(TYRE_MODELS))
@pytest.mark.parametrize("second", [YAW, SPEED], ids=["yaw_stiffness", "speed"])
def test_fast_grid_equals_per_point_linearize(system_name, tyre, second):
    model = build_front_axle(load_system(system_name), tyre)
    A = StateMatrixGrid(model).matrices([second, CASTER])
    rng = np.random.default_rng(7)
    for j, i in rng.integers(0, 41, size=(6, 2)):
        system = with_values(model.system, {CASTER[0]: CASTER[1][i], second[0]: second[1][j]})
        expected = state_matrix(model, model.create_context(system))
        fast, slow = np.linalg.eigvals(A[j, i]), np.linalg.eigvals(expected)
        assert np.max(fast.real) == pytest.approx(np.max(slow.real), rel=1e-9, abs=1e-9)
        scale = np.max(np.abs(expected))
        assert np.max(np.abs(A[j, i] - expected)) <= 1e-12 * scale


def boundary_cells(stable: np.ndarray) -> list[tuple[int, int]]:
    """Grid cells (j, i) whose four corners are not all of one stability."""
    corners = stable[:-1, :-1].astype(int) + stable[1:, :-1] + stable[:-1, 1:] + stable[1:, 1:]
    return [tuple(c) for c in np.argwhere((corners > 0) & (corners < 4))]


@pytest.mark.parametrize("system_name", ["passenger_car", "truck"])
def test_straight_tangent_boundary_lies_on_hurwitz_curves(system_name):
    """Every boundary cell of the map touches r2, r3 (eq. 4.45), tan eps = -t_p/R (4.46)
    or the a_5 > 0 boundary c_apsi = -C (R tan eps + t_p) cos^2 eps (eq. 4.44)."""
    system = with_values(load_system(system_name), NO_OFFSETS)
    x = ("axle.caster_deg", np.linspace(-20.0, 20.0, 81))
    y = ("axle.yaw_stiffness", np.linspace(0.0, 1.97 * r2(symbols(system)), 81))  # r2 off-grid
    m = stability_map(build_front_axle(system), x, y, [25.0])
    s = symbols(system)
    eps_one = math.degrees(caster_where_moment_vanishes(s))
    cells = boundary_cells(m.stable[0])
    assert len(cells) > 50
    for j, i in cells:
        low, high = y[1][j], y[1][j + 1]
        left, right = x[1][i], x[1][i + 1]
        curves = []
        for caster in (left, right):
            sc = symbols(with_values(system, {"axle.caster_deg": caster}))
            e = math.radians(caster)
            a5 = -sc.C * (sc.R * math.tan(e) + sc.t_p) * math.cos(e) ** 2
            curves.append((r2(sc), r3(sc), a5))
        crosses = any(min(c[k] for c in curves) <= high and max(c[k] for c in curves) >= low
                      for k in range(3))
        assert crosses or left <= eps_one <= right, (left, low)


def test_straight_tangent_boundary_does_not_move_with_speed_but_von_schlippe_does():
    system = load_system("passenger_car")
    x, y = ("axle.caster_deg", np.linspace(-20.0, 20.0, 61)), ("axle.yaw_stiffness",
                                                               np.linspace(0.0, 5e4, 61))
    speeds = [5.0, 15.0, 40.0]
    straight = stability_map(build_front_axle(system), x, y, speeds)
    assert all(np.array_equal(straight.stable[0], straight.stable[k]) for k in (1, 2))
    schlippe = stability_map(build_front_axle(system, "von_schlippe"), x, y, speeds)
    assert not np.array_equal(schlippe.stable[0], schlippe.stable[1])


def test_interrupted_map_resumes_to_the_same_result(tmp_path):
    model = build_front_axle(load_system("truck"), "von_schlippe")
    x, y = ("axle.caster_deg", np.linspace(-10, 10, 31)), ("axle.lateral_stiffness",
                                                           np.linspace(1e6, 6e6, 20))
    whole = stability_map(model, x, y, [5.0, 25.0])
    partial = tmp_path / "map.partial.npz"
    rows = iter(range(1000))

    def interrupt(_count):
        if next(rows) == 17:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        stability_map(model, x, y, [5.0, 25.0], partial=partial, on_row=interrupt)
    assert partial.exists()
    with np.load(partial) as saved:
        assert saved["done"].sum() == 18
    resumed = stability_map(model, x, y, [5.0, 25.0], partial=partial, resume=True)
    assert np.array_equal(resumed.max_real, whole.max_real)
    assert np.array_equal(resumed.monotonic, whole.monotonic)
    assert not partial.exists()


def test_resume_refuses_a_partial_file_of_another_grid(tmp_path):
    from shimmy_drake.errors import ShimmyError

    model = build_front_axle(load_system("truck"))
    partial = tmp_path / "map.partial.npz"
    x, y = ("axle.caster_deg", np.linspace(-10, 10, 5)), ("axle.yaw_stiffness",
                                                          np.linspace(1e4, 1e5, 5))
    with pytest.raises(KeyboardInterrupt):
        stability_map(model, x, y, partial=partial,
                      on_row=lambda _: (_ for _ in ()).throw(KeyboardInterrupt))
    with pytest.raises(ShimmyError, match="another system, tyre or grid"):
        stability_map(model, x, ("axle.yaw_stiffness", np.linspace(1e4, 2e5, 5)),
                      partial=partial, resume=True)
