"""Tyre models on their own, rim motion prescribed: steady states, Pade delay, gyroscopic
splitting of the rigid ring's belt modes, scalar conversion."""

import numpy as np
import pytest
import scipy.linalg
from pydrake.autodiffutils import AutoDiffXd
from pydrake.symbolic import Expression
from pydrake.systems.primitives import Linearize

from shimmy_drake.diagrams import build_front_axle
from shimmy_drake.parameters import load_system, with_values
from shimmy_drake.tyres import TYRE_MODELS, RigidRingTyre, VonSchlippeTyre
from shimmy_drake.tyres.pade import pade_coefficients, pade_delay
from shimmy_drake.tyres.von_schlippe import string_transfer

ALPHA = np.radians(1.0)  # side slip by a rim yaw of 1 deg, no lateral velocity


def linearized(tyre, speed: float):
    context = tyre.CreateDefaultContext()
    tyre.set_speed(context, speed)
    tyre.get_input_port(0).FixValue(context, np.zeros(6))
    return Linearize(tyre, context)


def steady_rim_force(tyre, speed: float, rim_motion) -> np.ndarray:
    """[F_y, M_x, M_z] once the tyre has settled under a constant rim motion."""
    lin = linearized(tyre, speed)
    x = np.linalg.solve(lin.A(), -lin.B() @ rim_motion)
    return lin.C() @ x + lin.D() @ rim_motion


@pytest.mark.parametrize("system_name", ["passenger_car", "truck"])
@pytest.mark.parametrize("tyre_name", list(TYRE_MODELS))
def test_steady_state_is_cornering_and_aligning_stiffness(system_name, tyre_name):
    """F_y = C_Falpha alpha and M_z = -t_p C_Falpha alpha (eq. 2.11, 2.15); for the rigid
    ring with C_cFalpha from eq. 2.42. Belt dampers off so that the spinning dampers'
    yaw-camber coupling (proportional to Omega) does not enter."""
    system = with_values(load_system(system_name), {
        "tyre.belt.yaw_damping": 0.0, "tyre.belt.camber_damping": 0.0})
    tyre = TYRE_MODELS[tyre_name].from_system(system)
    F_y, M_x, M_z = steady_rim_force(tyre, 20.0, np.array([0.0, ALPHA, 0, 0, 0, 0]))
    C, t_p, R = (system.tyre.cornering_stiffness, system.tyre.pneumatic_trail,
                 system.tyre.loaded_radius)
    assert F_y == pytest.approx(C * ALPHA, rel=1e-9)
    assert M_z == pytest.approx(-t_p * C * ALPHA, rel=1e-9)
    assert M_x == pytest.approx(R * C * ALPHA, rel=1e-9)  # force R below the wheel centre


def test_rigid_ring_steady_state_at_rig_speed_with_belt_damping():
    """At the thesis's step-response speed (5 cm/s) the spinning dampers barely matter."""
    system = load_system("passenger_car")
    F_y, _, M_z = steady_rim_force(RigidRingTyre.from_system(system), 0.05,
                                   np.array([0.0, ALPHA, 0, 0, 0, 0]))
    assert F_y == pytest.approx(6.7e4 * ALPHA, rel=1e-4)
    assert M_z == pytest.approx(-0.03 * 6.7e4 * ALPHA, rel=1e-4)


def test_pade_order_two_is_kluiters_filter():
    """Eq. 2.16: (1 - a s/V + a^2 s^2/(3V^2)) / (1 + a s/V + a^2 s^2/(3V^2)), tau = 2a/V."""
    a, V = 0.0488, 25.0
    s = 1j * 2 * np.pi * np.logspace(-1, 2, 50)
    quadratic = a**2 * s**2 / (3 * V**2)
    kluiters = (1 - a * s / V + quadratic) / (1 + a * s / V + quadratic)
    np.testing.assert_allclose(pade_delay(s, 2 * a / V, 2), kluiters, rtol=1e-13)
    np.testing.assert_allclose(pade_coefficients(2), [1.0, 0.5, 1.0 / 12.0])


def test_pade_error_falls_with_order():
    """Appendix A: the approximant converges to exp(-s tau) as the order grows, over the
    shimmy band: 0.1-20 Hz for the truck tyre at 5 m/s (omega tau up to 5.8 rad)."""
    tau = 2 * 0.116 / 5.0
    s = 1j * 2 * np.pi * np.linspace(0.1, 20.0, 400)
    errors = [np.max(np.abs(pade_delay(s, tau, n) - np.exp(-s * tau))) for n in range(1, 7)]
    assert all(b < a for a, b in zip(errors, errors[1:], strict=False)), errors
    assert errors[-1] < 1e-3 < 1.0 < errors[0]


@pytest.mark.parametrize("order", range(1, 7))
def test_von_schlippe_state_space_equals_pade_transfer_function(order):
    """The LeafSystem's linearization reproduces the string with the Pade delay of its order,
    and the state dimension follows the order; the exact delay differs, less with order."""
    system = with_values(load_system("passenger_car"), {"tyre.pade_order": order})
    tyre = VonSchlippeTyre.from_system(system)
    assert tyre.num_continuous_states() == order + 1
    lin = linearized(tyre, system.speed)
    A, B, C, D = lin.A(), lin.B(), lin.C(), lin.D()
    frequencies = np.logspace(-1, 2, 30)
    for f in frequencies:
        s = 2j * np.pi * f
        H = C @ np.linalg.solve(s * np.eye(A.shape[0]) - A, B) + D
        expected = string_transfer(np.array([s]), system, delay_order=order)
        # input 0 is y_r (y_c = y_r), input 1 psi_r; outputs 0 and 2 are F_y and M_z
        assert H[0, 0] == pytest.approx(expected["Fy_y"][0], rel=1e-9)
        assert H[0, 1] == pytest.approx(expected["Fy_psi"][0], rel=1e-9)
        assert H[2, 0] == pytest.approx(expected["Mz_y"][0], rel=1e-9, abs=1e-9)
        assert H[2, 1] == pytest.approx(expected["Mz_psi"][0], rel=1e-9)


def test_exact_delay_is_approached_by_the_pade_models():
    system = load_system("truck")
    s = 2j * np.pi * np.logspace(-1, 2, 200)
    exact = string_transfer(s, system)["Fy_psi"]
    errors = [np.max(np.abs(string_transfer(s, system, delay_order=n)["Fy_psi"] - exact))
              for n in (1, 2, 4, 6)]
    assert all(b < a for a, b in zip(errors, errors[1:], strict=False)), errors


def test_every_pade_order_runs_on_the_front_axle():
    for order in range(1, 7):
        system = with_values(load_system("truck"), {"tyre.pade_order": order})
        model = build_front_axle(system, "von_schlippe")
        assert len(model.state_names) == 4 + order + 1


def belt_rotation_frequencies(speed: float) -> list[float]:
    """Frequencies [Hz] of the rigid ring's two lowest modes dominated by belt yaw and
    camber (participation factors of psi_b, gamma_b and their rates >= 40 %), rim held."""
    tyre = RigidRingTyre.from_system(load_system("passenger_car"))
    A = linearized(tyre, speed).A()
    values, left, right = scipy.linalg.eig(A, left=True, right=True)
    index = [tyre.state_names.index(n) for n in ("psi_b", "gamma_b", "dpsi_b", "dgamma_b")]
    found = []
    for i, value in enumerate(values):
        weight = np.abs(left[:, i].conj() * right[:, i])
        if value.imag > 0 and weight[index].sum() / weight.sum() >= 0.4:
            found.append(value.imag / (2 * np.pi))
    return sorted(found)[:2]


def test_belt_yaw_and_camber_modes_split_with_speed():
    """Thesis sec. 3.3: gyroscopic coupling through I_bomega Omega, Omega = V / R_e, drives
    the belt's yaw and camber resonances apart as the speed grows."""
    gaps = [np.diff(belt_rotation_frequencies(v))[0] for v in (1.0, 10.0, 25.0, 40.0)]
    assert all(b > a for a, b in zip(gaps, gaps[1:], strict=False)), gaps
    assert gaps[-1] > 10 * gaps[0]


@pytest.mark.parametrize("tyre_name", list(TYRE_MODELS))
def test_tyre_models_convert_to_autodiff_and_symbolic(tyre_name):
    tyre = TYRE_MODELS[tyre_name].from_system(load_system("truck"))
    ad, symbolic = tyre.ToAutoDiffXd(), tyre.ToSymbolic()
    assert ad.num_continuous_states() == symbolic.num_continuous_states() \
        == tyre.num_continuous_states()
    context = symbolic.CreateDefaultContext()
    symbolic.get_input_port(0).FixValue(context, [Expression(0.0)] * 6)
    derivatives = symbolic.EvalTimeDerivatives(context).CopyToVector()
    assert all(d.Evaluate() == 0.0 for d in derivatives)  # zero state, zero input: at rest
    ad_context = ad.CreateDefaultContext()
    assert ad_context.get_numeric_parameter(0).size() == len(tyre.PARAMETERS)
    assert isinstance(ad_context.get_numeric_parameter(0)[0], AutoDiffXd)
