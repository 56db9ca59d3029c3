"""Tyre test rig (thesis ch. 3): step and frequency responses against closed-form values
derived here from the thesis's equations."""

import math

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import Sine

from shimmy_drake.analysis.rig_response import frequency_response, step_response
from shimmy_drake.parameters import load_system
from shimmy_drake.rig import build_rig
from shimmy_drake.tyres import TYRE_MODELS

ALPHA = math.radians(1.0)
SYSTEM = load_system("passenger_car_tyre")  # table 3.1
C, T_P, SIGMA, A = 6.7e4, 0.03, 0.4833, 0.0488  # C_Falpha [N/rad], t_p, sigma, a [m]


def steady(response) -> np.ndarray:
    return response.loads[:, -1]


@pytest.fixture(scope="module")
def settled():
    """Steps simulated out to 12 relaxation lengths, at 0.5 m/s (the rigid ring's spinning
    dampers shift its steady state by O(Omega k_b / c_b), 3e-4 here)."""
    return {(tyre, name): step_response(SYSTEM, tyre, name, amplitude=ALPHA, speed=0.5,
                                        distance=6.0, samples=3)
            for tyre in TYRE_MODELS for name in ("side_slip", "turn_slip")}


@pytest.mark.parametrize("tyre", list(TYRE_MODELS))
def test_side_slip_step_settles_at_cornering_and_aligning_stiffness(settled, tyre):
    F_y, M_x, M_z = steady(settled[tyre, "side_slip"])
    assert F_y == pytest.approx(C * ALPHA, rel=1e-3)
    assert M_z == pytest.approx(-T_P * C * ALPHA, rel=1e-3)


def test_turn_slip_steady_aligning_moment_signs(settled):
    """Table 3.2, fig. 3.5: straight tangent negative, Von Schlippe zero, rigid ring
    positive. Straight tangent: alpha' -> a phi (eq. 2.14 with dy_c = V psi_c)."""
    phi = ALPHA  # 1/m
    M_st = steady(settled["straight_tangent", "turn_slip"])[2]
    assert M_st == pytest.approx(-T_P * C * A * phi, rel=1e-3)
    assert abs(steady(settled["von_schlippe", "turn_slip"])[2]) < 1e-3 * abs(M_st)
    assert steady(settled["rigid_ring", "turn_slip"])[2] > 0.1 * abs(M_st)
    F = {t: steady(settled[t, "turn_slip"])[0] for t in TYRE_MODELS}
    assert F["straight_tangent"] == pytest.approx(C * A * phi, rel=1e-3)
    assert F["straight_tangent"] > F["von_schlippe"] > 0  # fig. 3.5


def initial_slope_ratio(tyre: str, input_name: str, row: int) -> float:
    """Slope of the response over its first millimetre, relative to the mean slope to
    its steady value over one relaxation length: ~1 for a first-order start, ~0 for a
    start with zero slope (thesis fig. 2.7-2.8)."""
    short = step_response(SYSTEM, tyre, input_name, amplitude=ALPHA, speed=0.05,
                          distance=1e-3, samples=2)
    long = step_response(SYSTEM, "straight_tangent", input_name, amplitude=ALPHA,
                         speed=0.05, distance=SIGMA, samples=2)
    return (short.loads[row, -1] / 1e-3) / (long.loads[row, -1] / SIGMA)


def test_aligning_moment_to_side_slip_starts_flat_except_straight_tangent():
    assert initial_slope_ratio("straight_tangent", "side_slip", 2) > 1.0
    assert abs(initial_slope_ratio("von_schlippe", "side_slip", 2)) < 0.02
    assert abs(initial_slope_ratio("rigid_ring", "side_slip", 2)) < 0.05


def test_lateral_force_to_turn_slip_starts_flat_for_string_and_ring():
    assert initial_slope_ratio("straight_tangent", "turn_slip", 0) > 1.0
    assert abs(initial_slope_ratio("von_schlippe", "turn_slip", 0)) < 0.02
    assert abs(initial_slope_ratio("rigid_ring", "turn_slip", 0)) < 0.05


def test_yaw_step_initial_values_have_the_thesis_signs():
    """Sec. 3.2: straight tangent F_y starts negative (alpha'(0+) = -a alpha / sigma from
    the a dpsi/dt term of eq. 2.14) and M_z positive; Von Schlippe's M_z starts at its
    steady value -t_p C alpha."""
    st = step_response(SYSTEM, "straight_tangent", "yaw", amplitude=ALPHA, speed=0.05,
                       distance=1e-6, samples=2)
    assert st.loads[0, -1] == pytest.approx(-C * A * ALPHA / SIGMA, rel=1e-3)
    assert st.loads[2, -1] == pytest.approx(T_P * C * A * ALPHA / SIGMA, rel=1e-3)
    vs = step_response(SYSTEM, "von_schlippe", "yaw", amplitude=ALPHA, speed=0.05,
                       distance=1e-6, samples=2)
    assert vs.loads[2, -1] == pytest.approx(-T_P * C * ALPHA, rel=1e-3)


@pytest.mark.parametrize(("tyre", "speed"), [
    ("straight_tangent", 25.56), ("von_schlippe", 25.56),
    # the rigid ring's spinning belt dampers lower its steady C_Falpha with Omega = V / R_e
    # (-1.5 % at 92 km/h with table 3.1's k_b); at 1 m/s the shift is below 1e-3
    ("rigid_ring", 1.0),
])
def test_bode_low_frequency_is_the_steady_state(tyre, speed):
    low = np.array([4e-4 * speed])  # Hz: omega sigma / V = 1.2e-3 rad
    response = frequency_response(SYSTEM, tyre, "side_slip", speed=speed, frequency_hz=low)
    magnitude, phase = response.magnitude()[:, 0], response.phase_deg()[:, 0]
    assert magnitude[0] == pytest.approx(C, rel=2e-3) and abs(phase[0]) < 1.0
    assert magnitude[2] == pytest.approx(T_P * C, rel=2e-3)
    assert abs(phase[2] % 360.0 - 180.0) < 1.0


def dip_frequency(speed: float, exact: bool, predicted: float) -> float:
    """Frequency [Hz] of the smallest |F_y| to pure yaw within 20 % of ``predicted``."""
    grid = np.linspace(0.8 * predicted, 1.2 * predicted, 4001)
    response = frequency_response(SYSTEM, "von_schlippe", "yaw", speed=speed,
                                  frequency_hz=grid, exact_delay=exact)
    return float(grid[np.argmin(response.magnitude()[0])])


def test_von_schlippe_pure_yaw_force_dips_where_contact_points_oppose():
    """Pure yaw (y_c = 0): F_y ~ (y_1 + y_2)/2 = y_1 (1 + D(s))/2 (eq. 2.12), zero when
    D = -1. Exact delay: exp(-j omega 2a/V) = -1 at omega = pi V/(2a), f = V/(4a).
    Kluiters' filter: 1 + P(-x)/P(x) = 0 <=> P(x) + P(-x) = 2 (1 + x^2/12) = 0,
    x = j omega tau, so omega tau = sqrt(12) and f = sqrt(3) V/(2 pi a)."""
    V = 25 / 3.6
    for exact, predicted in ((True, V / (4 * A)), (False, math.sqrt(3) * V / (2 * math.pi * A))):
        assert dip_frequency(V, exact, predicted) == pytest.approx(predicted, rel=2e-4)


def test_rigid_ring_resonances_lie_between_30_and_60_hz():
    grid = np.linspace(10.0, 100.0, 1801)
    response = frequency_response(SYSTEM, "rigid_ring", "yaw", speed=25.56, frequency_hz=grid)
    magnitude = response.magnitude()[0]
    peaks = grid[1:-1][(magnitude[1:-1] > magnitude[:-2]) & (magnitude[1:-1] > magnitude[2:])]
    assert len(peaks) >= 2 and all(30.0 <= f <= 60.0 for f in peaks[:2]), peaks


def test_straight_tangent_relaxation_corner():
    """F_y / alpha = C / (1 + s sigma / V) (eq. 2.14): |H| = C / sqrt(2) and phase -45 deg
    at f = V / (2 pi sigma) (tyre force, without the wheel's inertia)."""
    V = 25.56
    corner = np.array([V / (2 * math.pi * SIGMA)])
    response = frequency_response(SYSTEM, "straight_tangent", "side_slip", speed=V,
                                  frequency_hz=corner, inertia=False)
    assert response.magnitude()[0, 0] == pytest.approx(C / math.sqrt(2), rel=1e-9)
    assert response.phase_deg()[0, 0] == pytest.approx(-45.0, abs=1e-6)


@pytest.mark.parametrize("frequency", [2.0, 11.0])
def test_linearized_response_equals_simulated_sinusoidal_steady_state(frequency):
    """Drive the rig's rim acceleration with a sinusoid in yaw, simulate past the transient,
    fit amplitude and phase of F_y and M_z, compare with the linearization."""
    V, tyre, amplitude = 25.56, "von_schlippe", 1e-3
    omega = 2 * math.pi * frequency
    rig = build_rig(SYSTEM, tyre)
    builder = DiagramBuilder()
    diagram_rig = builder.AddSystem(rig.diagram)
    # psi_r = amplitude sin(wt) from psidd = -amplitude w^2 sin(wt), psid(0) = amplitude w
    source = builder.AddSystem(Sine(np.array([0.0, -amplitude * omega**2, 0.0]),
                                    omega * np.ones(3), np.zeros(3), 3))
    builder.Connect(source.get_output_port(0), diagram_rig.get_input_port(0))
    simulator = Simulator(builder.Build())
    context = simulator.get_mutable_context()
    rig_context = diagram_rig.GetMyMutableContextFromRoot(context)
    rig.set_speed(context, V)
    kinematics = rig.diagram.GetSubsystemByName("rim_kinematics")
    kinematics.GetMyMutableContextFromRoot(context).SetContinuousState(
        [0, 0, 0, 0, amplitude * omega, 0])
    simulator.get_mutable_integrator().set_target_accuracy(1e-9)
    settle, periods = 1.0, 3
    times = settle + np.linspace(0.0, periods / frequency, 240)
    samples = []
    for t in times:
        simulator.AdvanceTo(t)
        samples.append(diagram_rig.GetOutputPort("mounting_load").Eval(rig_context).copy())
    samples = np.array(samples)
    basis = np.column_stack([np.sin(omega * times), np.cos(omega * times), np.ones_like(times)])
    expected = frequency_response(SYSTEM, tyre, "yaw", speed=V, frequency_hz=np.array([frequency]))
    for row in (0, 2):
        (s_coeff, c_coeff, _), *_ = np.linalg.lstsq(basis, samples[:, row], rcond=None)
        measured = (s_coeff + 1j * c_coeff) / amplitude  # response to sin: Im-part convention
        assert measured == pytest.approx(expected.response[row, 0], rel=1e-4)
