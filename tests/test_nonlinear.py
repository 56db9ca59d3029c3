"""Nonlinear slip law (Fiala) and kingpin nonlinearities (friction, free play)."""

import math

import numpy as np
import pytest

from shimmy_drake.analysis.linearize import state_matrix
from shimmy_drake.analysis.state_space import StateMatrixGrid
from shimmy_drake.diagrams import build_front_axle
from shimmy_drake.errors import ShimmyError
from shimmy_drake.nonlinear.simulation import simulate
from shimmy_drake.parameters import load_system, with_values
from shimmy_drake.tyres.slip_laws import SlipLaw

FIALA = {"tyre.slip_law": "fiala", "tyre.vertical_load": 4000.0,
         "tyre.friction_coefficient": 0.9}
C, T_P, MU, F_Z = 6.7e4, 0.03, 0.9, 4000.0  # passenger car tyre, table 3.1


def test_fiala_slope_is_the_cornering_stiffness_and_it_saturates_at_mu_fz():
    law = SlipLaw("fiala", MU, F_Z)
    h = 1e-7
    assert (law.force(h, C) - law.force(-h, C)) / (2 * h) == pytest.approx(C, rel=1e-6)
    assert (law.moment(h, C, T_P) - law.moment(-h, C, T_P)) / (2 * h) == pytest.approx(
        -T_P * C, rel=1e-5)  # the |t| term's O(h) error is 2e-6 here
    sliding = math.atan(3 * MU * F_Z / C)  # full sliding angle
    assert law.force(1.01 * sliding, C) == pytest.approx(MU * F_Z)
    assert law.force(-0.3, C) == pytest.approx(-MU * F_Z)
    assert law.force(0.99 * sliding, C) == pytest.approx(MU * F_Z, rel=1e-5)
    assert law.moment(1.01 * sliding, C, T_P) == 0.0
    forces = [law.force(a, C) for a in np.linspace(0, sliding, 50)]
    assert all(b >= a for a, b in zip(forces, forces[1:], strict=False))  # monotonic


def test_fiala_needs_a_vertical_load():
    with pytest.raises(ShimmyError, match="vertical_load"):
        build_front_axle(with_values(load_system("truck"), {"tyre.slip_law": "fiala"}))


@pytest.mark.parametrize("tyre", ["straight_tangent", "von_schlippe", "rigid_ring"])
def test_fiala_linearizes_to_the_linear_model(tyre):
    """Small-slip slope = cornering stiffness, so Drake's linearization is unchanged."""
    linear = build_front_axle(load_system("passenger_car"), tyre)
    fiala = build_front_axle(with_values(load_system("passenger_car"), FIALA), tyre)
    np.testing.assert_allclose(state_matrix(fiala), state_matrix(linear), rtol=1e-9,
                               atol=1e-9)


def test_saturating_law_bounds_an_unstable_oscillation():
    """The linear straight tangent passenger axle diverges; with Fiala the tyre force stays
    below mu F_z."""
    system = with_values(load_system("passenger_car"), {**FIALA, "tyre.vertical_load": 800.0})
    transient = simulate(build_front_axle(system), duration=3.0, initial={"psi_a": 0.01})
    assert np.max(np.abs(transient.rim_force[0])) <= MU * 800.0 * (1 + 1e-9)


KINGPIN = {"axle.kingpin_friction": 20.0, "axle.kingpin_friction_width": 0.05,
           "axle.free_play": 0.002, "axle.yaw_damping": 3.0}


@pytest.mark.parametrize("tyre", ["straight_tangent", "rigid_ring"])
def test_fast_grid_linearizes_friction_and_free_play_like_drake(tyre):
    system = with_values(load_system("truck"), KINGPIN)
    model = build_front_axle(system, tyre)
    caster = ("axle.caster_deg", np.array([-5.0, 3.5, 8.0]))
    A = StateMatrixGrid(model).matrices([caster])
    for i, value in enumerate(caster[1]):
        expected = state_matrix(model, model.create_context(
            with_values(system, {"axle.caster_deg": value})))
        np.testing.assert_allclose(A[i], expected, rtol=1e-12, atol=1e-9)


def test_zero_friction_equals_the_frictionless_model():
    base = load_system("truck")
    plain = simulate(build_front_axle(base), duration=0.3, initial={"psi_a": 0.01},
                     samples=31)
    zero = simulate(build_front_axle(with_values(base, {"axle.kingpin_friction": 0.0,
                                                        "axle.kingpin_friction_width": 0.0})),
                    duration=0.3, initial={"psi_a": 0.01}, samples=31)
    np.testing.assert_array_equal(plain.states["psi_a"], zero.states["psi_a"])
    rubbing = simulate(build_front_axle(with_values(base, {"axle.kingpin_friction": 50.0})),
                       duration=0.3, initial={"psi_a": 0.01}, samples=31)
    assert not np.allclose(rubbing.states["psi_a"], plain.states["psi_a"])
    with pytest.raises(ShimmyError, match="kingpin_friction_width > 0"):
        build_front_axle(with_values(base, {"axle.kingpin_friction": 50.0,
                                            "axle.kingpin_friction_width": 0.0}))


def test_free_play_removes_the_spring_inside_the_band():
    """Inside +-delta/2 the steering spring does not act: the free wheel's yaw at rest,
    without tyre force (V tiny), stays where it is put."""
    system = with_values(load_system("truck"), {"axle.free_play": 0.02, "speed": 1e-3})
    transient = simulate(build_front_axle(system), duration=0.05, initial={"psi_a": 0.005},
                         samples=11)
    assert transient.states["psi_a"][-1] == pytest.approx(0.005, rel=1e-3)
    stiff = simulate(build_front_axle(with_values(system, {"axle.free_play": 0.0})),
                     duration=0.05, initial={"psi_a": 0.005}, samples=11)
    assert abs(stiff.states["psi_a"][-1] - 0.005) > 1e-3


MF = {"tyre.slip_law": "magic_formula", "tyre.tir_file": "passenger_car_mf52",
      "tyre.vertical_load": 4000.0}


def shipped_law(load: float) -> SlipLaw:
    from shimmy_drake.io.tir import read_tir, tir_path

    return SlipLaw("magic_formula", 1.0, load, read_tir(tir_path("passenger_car_mf52")))


def test_magic_formula_peak_is_D_and_slope_is_BCD():
    """With the shipped file at F_z0 = 4000 N: D = mu_y F_z = 1.0 * 4000 N is the peak,
    reached where C atan(...) = pi/2; the slope at zero is B C D = the stiffness given."""
    law = shipped_law(4000.0)
    K, trail = law.own_stiffness_and_trail()
    assert pytest.approx(67000.0, rel=1e-6) == K and trail == pytest.approx(0.03, rel=1e-9)
    h = 1e-8
    assert (law.force(h, K) - law.force(-h, K)) / (2 * h) == pytest.approx(K, rel=1e-6)
    assert (law.moment(h, K, trail) - law.moment(-h, K, trail)) / (2 * h) == pytest.approx(
        -trail * K, rel=1e-6)
    slips = np.linspace(0.0, 0.6, 6001)
    forces = np.array([law.force(a, K) for a in slips])
    assert np.max(forces) == pytest.approx(4000.0, rel=1e-6)
    heavier = shipped_law(8000.0)  # PDY2 = -0.1: mu_y = 0.9 at twice the load
    peak = max(heavier.force(a, heavier.own_stiffness_and_trail()[0]) for a in slips)
    assert peak == pytest.approx(0.9 * 8000.0, rel=1e-5)


@pytest.mark.parametrize("tyre", ["straight_tangent", "von_schlippe", "rigid_ring"])
def test_magic_formula_linearizes_to_the_linear_model(tyre):
    linear = build_front_axle(load_system("passenger_car"), tyre)
    mf = build_front_axle(with_values(load_system("passenger_car"), MF), tyre)
    np.testing.assert_allclose(state_matrix(mf), state_matrix(linear), rtol=1e-9, atol=1e-9)


def test_tir_reader_names_the_file_and_the_missing_key(tmp_path):
    from shimmy_drake.io.tir import DATA_DIR, read_tir

    text = (DATA_DIR / "passenger_car_mf52.tir").read_text()
    broken = tmp_path / "broken.tir"
    broken.write_text(text.replace("PKY1", "PKYX"))
    with pytest.raises(ShimmyError, match=r"broken.tir: missing PKY1 in \[LATERAL_COEFFICIENTS\]"):
        read_tir(broken)
    broken.write_text(text.replace("= 1.3 ", "= one "))
    with pytest.raises(ShimmyError, match="PCY1 = 'one' is not a number"):
        read_tir(broken)
    with pytest.raises(ShimmyError, match="needs tyre.tir_file"):
        build_front_axle(with_values(load_system("passenger_car"),
                                     {"tyre.slip_law": "magic_formula",
                                      "tyre.vertical_load": 4000.0}))


# Passenger car, straight tangent, Fiala, light axle damping: linear critical speed 15.3 m/s.
SUPERCRITICAL = {**FIALA, "axle.lateral_damping": 460.0, "axle.yaw_damping": 3.0}


def test_limit_cycle_is_independent_of_the_start_and_vanishes_towards_the_critical_speed():
    from shimmy_drake.analysis.sweep import critical_speeds
    from shimmy_drake.nonlinear.limit_cycles import limit_cycle

    model = build_front_axle(with_values(load_system("passenger_car"), SUPERCRITICAL))
    (critical,) = critical_speeds(model, np.linspace(5.0, 40.0, 36))
    assert critical.speed == pytest.approx(15.29, abs=0.05) and not critical.stable_above
    # Integrator accuracy 1e-4 (limit_cycle's default 1e-5): half the steps of RK3, and the
    # peaks move by far less than the margins checked (spread 0.014, 0.21 < 0.26 rad).
    fast = limit_cycle(model, 30.0, small=0.05, large=0.3, duration=4.0, accuracy=1e-4)
    assert fast.spread < 0.05  # from 0.05 and from 0.3 rad: the same oscillation
    slower = limit_cycle(model, 22.0, small=0.05, large=0.3, duration=4.0, accuracy=1e-4)
    assert slower.psi_from_above < fast.psi_from_below  # smaller nearer the critical speed
    below = limit_cycle(model, 12.0, small=0.05, large=0.3, duration=3.0, accuracy=1e-4)
    assert below.psi_from_below < 0.05 and below.psi_from_above < 0.3 / 2  # both decay
