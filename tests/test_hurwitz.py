"""The stable flag flips across the analytic stability boundaries of the straight tangent
front axle (thesis eq. 4.44-4.46): r2, r3 and tan(eps) = -t_p / R.

At each boundary point the closed-form boundary value is computed from the thesis's
equations; Drake's linearized system, a small step to either side, must be stable on one
side and unstable on the other, and agree with the Hurwitz determinants of the closed-form
characteristic polynomial."""

import dataclasses
import math

import pytest
from closed_form import (
    caster_where_moment_vanishes,
    caster_where_r2_meets_r3,
    hurwitz_stable,
    r2,
    r3,
)
from conftest import symbols

from shimmy_drake.analysis.linearize import state_matrix
from shimmy_drake.analysis.modes import modal_analysis
from shimmy_drake.parameters import with_values

NO_OFFSETS_OR_DAMPING = {
    "axle.steering_axis_offset": 0.0, "rim.cg_offset": 0.0,
    "axle.lateral_damping": 0.0, "axle.yaw_damping": 0.0,
}
STEP = 1e-3  # relative step across a boundary


def stable_flag(model, caster_deg: float, yaw_stiffness: float) -> bool:
    values = {**NO_OFFSETS_OR_DAMPING, "axle.caster_deg": caster_deg,
              "axle.yaw_stiffness": yaw_stiffness}
    context = model.create_context(with_values(model.system, values))
    return modal_analysis(state_matrix(model, context), model.state_names).stable


def base_symbols(model, caster_deg: float):
    system = with_values(model.system, {**NO_OFFSETS_OR_DAMPING, "axle.caster_deg": caster_deg})
    return symbols(system)


def assert_flips(model, below: tuple[float, float], above: tuple[float, float]) -> None:
    """Stable flag differs between the two (caster_deg, yaw stiffness) points, and each
    equals the Hurwitz prediction."""
    flags = []
    for caster_deg, yaw_stiffness in (below, above):
        s = dataclasses.replace(base_symbols(model, caster_deg), c_psi=yaw_stiffness)
        flag = stable_flag(model, caster_deg, yaw_stiffness)
        assert flag == hurwitz_stable(s), (caster_deg, yaw_stiffness)
        flags.append(flag)
    assert flags[0] != flags[1], (below, above, flags)


@pytest.mark.parametrize("caster_deg", [-3.0, 0.0, -10.0])
def test_flag_flips_across_r2(straight_tangent_axle, caster_deg):
    boundary = r2(base_symbols(straight_tangent_axle, caster_deg))
    assert_flips(straight_tangent_axle, (caster_deg, boundary * (1 - STEP)),
                 (caster_deg, boundary * (1 + STEP)))


@pytest.mark.parametrize("caster_deg", [-3.0, 0.0, -10.0])
def test_flag_flips_across_r3(straight_tangent_axle, caster_deg):
    boundary = r3(base_symbols(straight_tangent_axle, caster_deg))
    assert_flips(straight_tangent_axle, (caster_deg, boundary * (1 - STEP)),
                 (caster_deg, boundary * (1 + STEP)))


def test_flag_flips_where_the_lateral_force_meets_the_steering_axis(straight_tangent_axle):
    """tan(eps) = -t_p / R (eq. 4.46): on one side the force's moment about the steering
    axis is restoring, on the other destabilizing. Crossed in caster at a yaw stiffness
    outside the r2-r3 window (half of r2)."""
    s = base_symbols(straight_tangent_axle, 0.0)
    caster_deg = math.degrees(caster_where_moment_vanishes(s))
    yaw_stiffness = 0.5 * r2(s)
    delta = 0.05  # deg
    assert_flips(straight_tangent_axle, (caster_deg - delta, yaw_stiffness),
                 (caster_deg + delta, yaw_stiffness))


def test_stable_window_between_r2_and_r3_closes_at_point_two(straight_tangent_axle):
    """Thesis sec. 4.3-4.4: right of eq. 4.46 the system is stable only between r2 and r3,
    and that window closes where r2 = r3, at the caster of eq. 4.48 (point II)."""
    s = base_symbols(straight_tangent_axle, 0.0)
    eps_two = math.degrees(caster_where_r2_meets_r3(s))
    eps_one = math.degrees(caster_where_moment_vanishes(s))
    for caster_deg in (0.5 * (eps_one + eps_two), eps_two - 0.05):
        low, high = sorted((r2(base_symbols(straight_tangent_axle, caster_deg)),
                            r3(base_symbols(straight_tangent_axle, caster_deg))))
        assert stable_flag(straight_tangent_axle, caster_deg, 0.5 * (low + high))
        assert not stable_flag(straight_tangent_axle, caster_deg, low * (1 - STEP))
        assert not stable_flag(straight_tangent_axle, caster_deg, high * (1 + STEP))
    beyond = eps_two + 0.05
    middle = 0.5 * (r2(base_symbols(straight_tangent_axle, beyond))
                    + r3(base_symbols(straight_tangent_axle, beyond)))
    assert not stable_flag(straight_tangent_axle, beyond, middle)
