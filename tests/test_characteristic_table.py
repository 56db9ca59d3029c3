"""Blundell's Interpolation tyre model: a measured table reproduced at its nodes, monotone
between monotone nodes, the table's slope at zero slip inside the straight tangent axle."""

import math

import numpy as np
import pytest
from conftest import assert_file_refused
from pydrake.autodiffutils import AutoDiffXd
from pydrake.symbolic import Variable
from scipy.interpolate import CubicSpline

from shimmy_drake import build_front_axle, load_system
from shimmy_drake.analysis.curves import steady_curves
from shimmy_drake.analysis.sweep import modes_at
from shimmy_drake.errors import ShimmyError
from shimmy_drake.io.characteristic_table import (
    GRAVITY,
    read_characteristic_table,
    table_path,
)
from shimmy_drake.parameters import with_values

# A saturating force with a sharp knee at 2 deg: a natural cubic spline overshoots it.
SLIP_DEG = np.array([-8.0, -4.0, -2.0, -1.0, 0.0, 1.0, 2.0, 4.0, 8.0])
FORCE_300 = np.array([-3000.0, -2990.0, -2900.0, -1600.0, 0.0, 1600.0, 2900.0, 2990.0, 3000.0])
MOMENT_300 = np.array([0.0, -5.0, 20.0, 40.0, 0.0, -40.0, -20.0, 5.0, 0.0])


def write_table(path, loads=(300.0, 500.0)):
    lines = ["# test table", "slip_angle [deg],vertical_load [kg],Fy [N],Mz [N m]"]
    for load in loads:
        scale = load / 300.0
        lines += [f"{a:g},{load:g},{scale * f:g},{scale * m:g}"
                  for a, f, m in zip(SLIP_DEG, FORCE_300, MOMENT_300, strict=True)]
    path.write_text("\n".join(lines) + "\n")
    return path


def test_nodes_are_reproduced_exactly(tmp_path):
    table = read_characteristic_table(write_table(tmp_path / "t.csv"))
    force, moment = table.at_load(300.0 * GRAVITY)
    for a, f, m in zip(np.radians(SLIP_DEG), FORCE_300, MOMENT_300, strict=True):
        assert force(a) == pytest.approx(f, abs=1e-9) and moment(a) == pytest.approx(m, abs=1e-9)
    shipped = read_characteristic_table(table_path("passenger_car_table"))
    for load, (slip, fy, mz) in zip(shipped.loads, shipped.nodes, strict=True):
        force, moment = shipped.at_load(load)
        np.testing.assert_allclose([force(a) for a in slip], fy, atol=1e-9)
        np.testing.assert_allclose([moment(a) for a in slip], mz, atol=1e-9)


def test_monotone_between_monotone_nodes(tmp_path):
    force, _ = read_characteristic_table(write_table(tmp_path / "t.csv")).at_load(300 * GRAVITY)
    fine = np.radians(np.linspace(-8.0, 8.0, 1601))
    values = np.array([force(a) for a in fine])
    assert np.all(np.diff(values) >= -1e-9)  # the nodes increase throughout
    assert values.max() <= 3000.0 + 1e-9  # no overshoot beyond the largest node
    spline = CubicSpline(np.radians(SLIP_DEG), FORCE_300, bc_type="natural")(fine)
    assert np.any(np.diff(spline) < 0.0)  # which a plain cubic spline would not give


def test_linear_in_load_and_flat_beyond_the_slip_range(tmp_path):
    table = read_characteristic_table(write_table(tmp_path / "t.csv"))
    force, _ = table.at_load(400.0 * GRAVITY)  # halfway between 300 and 500 kg
    assert force(math.radians(1.0)) == pytest.approx(0.5 * (1600.0 + 1600.0 * 5 / 3))
    assert force(math.radians(12.0)) == pytest.approx(0.5 * (3000.0 + 5000.0))
    with pytest.raises(ShimmyError, match="outside the loads"):
        table.at_load(600.0 * GRAVITY)


def test_slope_at_zero_slip_equals_the_table_s(tmp_path):
    force, moment = read_characteristic_table(write_table(tmp_path / "t.csv")).at_load(
        300.0 * GRAVITY)
    step = math.radians(1.0)  # the nodes at +-1 deg, odd data: the table's central slope
    zero = AutoDiffXd(0.0, np.array([1.0]))
    assert force(zero).derivatives()[0] == pytest.approx((1600.0 + 1600.0) / (2 * step))
    assert moment(zero).derivatives()[0] == pytest.approx((-40.0 - 40.0) / (2 * step))
    slip = Variable("alpha")
    expression = force(slip)
    for a in np.radians([-9.0, -3.0, 0.3, 1.5, 7.0]):
        assert expression.Evaluate({slip: a}) == pytest.approx(force(a), rel=1e-12)


def test_straight_tangent_axle_with_the_table_has_the_table_s_stiffnesses(tmp_path):
    path = write_table(tmp_path / "t.csv")
    base = load_system("passenger_car")
    table = with_values(base, {"tyre.slip_law": "table", "tyre.table_file": str(path),
                               "tyre.vertical_load": 300.0 * GRAVITY})
    step = math.radians(1.0)
    stiffness = 1600.0 / step  # C_Falpha of the table
    trail = (40.0 / step) / stiffness  # M_z slope -t_p C_Falpha
    linear = with_values(base, {"tyre.cornering_stiffness": stiffness,
                                "tyre.pneumatic_trail": trail})
    for system_a, system_b in ((table, linear),):
        a = modes_at(build_front_axle(system_a, "straight_tangent"), 25.0, system_a)
        b = modes_at(build_front_axle(system_b, "straight_tangent"), 25.0, system_b)
        np.testing.assert_allclose(np.sort_complex(a.eigenvalues),
                                   np.sort_complex(b.eigenvalues), rtol=1e-9)
    with pytest.raises(ShimmyError, match="use straight_tangent or von_schlippe"):
        build_front_axle(table, "rigid_ring")


def test_curves_of_the_shipped_table_at_blundell_s_loads():
    curves = steady_curves(load_system("passenger_car_tyre"), "table")
    peak = np.abs(curves.lateral_force).max(axis=1)
    assert np.all(np.diff(peak) > 0.0)  # more load, more force
    np.testing.assert_allclose(curves.lateral_force[:, curves.slip_deg == 0.0], 0.0, atol=1e-9)


@pytest.mark.parametrize("text, message", [
    ("slip_angle [deg],vertical_load [kg],Fy [N],Mz [N m]\n1,300,1,1\n1,300,2,2\n",
     "line 3, column 'slip_angle [deg]': slip angle 1 deg appears twice"),
    ("slip_angle [deg],vertical_load [kg],Fy [N]\n1,300,1\n", "no column 'Mz [N m]'"),
    ("slip_angle [deg],vertical_load [lb],Fy [N],Mz [N m]\n1,300,1,1\n", "unit must be kg or N"),
    ("slip_angle [deg],vertical_load [kg],Fy [N],Mz [N m]\n1,300,1,1\n",
     "each load needs at least two"),
])
def test_malformed_table_is_refused(tmp_path, text, message):
    assert_file_refused(tmp_path, read_characteristic_table, text, message)
