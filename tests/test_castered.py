"""Freely castered wheel on a test machine (Collins 1971): point contact and stretched string
against the paper's closed forms."""

import math

import numpy as np
import pytest
from conftest import assert_same_spectrum

from shimmy_drake.analysis.castered import (
    characteristic,
    characteristic_polynomial,
    pade_polynomials,
    prominent_root,
    smiley_polynomials,
    smiley_roots,
)
from shimmy_drake.analysis.linearize import state_matrix
from shimmy_drake.analysis.modes import modal_analysis
from shimmy_drake.diagrams import build_front_axle
from shimmy_drake.parameters import load_system, with_values
from shimmy_drake.parameters.castered import string_constants

LB, IN = 4.4482216152605, 0.0254  # N per lb, m per in


def eigenvalues(system, tyre: str) -> np.ndarray:
    model = build_front_axle(system, tyre)
    return np.linalg.eigvals(state_matrix(model))


def stable(system, tyre: str) -> bool:
    model = build_front_axle(system, tyre)
    return modal_analysis(state_matrix(model), model.state_names).stable


def test_table_1_converted_to_si():
    system = load_system("collins_18x5.5_775lb")
    assert system.tyre.lateral_stiffness == pytest.approx(1865 * LB / IN, rel=1e-5)
    assert system.tyre.yaw_coefficient == pytest.approx(1.53e-4 / LB, rel=1e-5)
    assert system.tyre.half_contact_length == pytest.approx(1.69 * IN, rel=1e-5)
    # mu_1 of table 1 came from eq. 24; the string constants reproduce it
    assert string_constants(system)["U_2"] == pytest.approx(system.tyre.torsional_stiffness,
                                                            rel=3e-3)


DE_CARBON = {"tyre.time_constant": 0.0, "tyre.time_constant_per_speed": 0.0,
             "tyre.lateral_damping": 0.0, "machine.pivot_damping": 0.0,
             "tyre.torsional_stiffness": 0.0}


@pytest.mark.parametrize("speed", [5.0, 20.0, 50.0])
def test_de_carbon_boundary_is_one_over_c_k1_at_every_speed(speed):
    """Eq. 9: with c_1 = c_L = C_D = mu_1 = 0 the wheel is stable for L > 1/(c k_1)."""
    system = with_values(load_system("collins_18x5.5_775lb"), {**DE_CARBON, "speed": speed})
    boundary = 1.0 / (system.tyre.yaw_coefficient * system.tyre.lateral_stiffness)
    assert boundary == pytest.approx(1.0 / (1.53e-4 * 1865) * IN, rel=1e-5)  # 3.5 in.
    assert pytest.approx(4.0, abs=0.01) == 1.0 / (1.34e-4 * 1865)  # the text's "4 in."
    below = with_values(system, {"machine.trail": boundary * 0.999})
    above = with_values(system, {"machine.trail": boundary * 1.001})
    assert not stable(below, "point_contact") and stable(above, "point_contact")
    assert build_front_axle(below, "point_contact").state_names[2:] == ("Delta",)


def corrected_eq_12(system) -> list[float]:
    """[B0..B4] of eq. 12, with B2's term L c_1/(I k_1 c) corrected to L c_L/(I k_1 c):
    derived from eq. 1-6 (psi, Delta, psi_t; the printed term does not follow from them)."""
    tyre, machine = system.tyre, system.machine
    V, L, I, C_D = system.speed, machine.trail, machine.inertia, machine.pivot_damping
    k1, cL, mu1, c = (tyre.lateral_stiffness, tyre.lateral_damping, tyre.torsional_stiffness,
                      tyre.yaw_coefficient)
    c1 = tyre.time_constant + tyre.time_constant_per_speed * V
    B0 = V * (L / c + mu1) / (I * L)
    B1 = V * (C_D / L + c1 / c + L / (V * c) + cL / (k1 * c) + cL * mu1 / (L * k1)
              + mu1 / V) / I
    B2 = (V / L + L * cL / (I * k1 * c) + mu1 * cL / (I * k1) + C_D / (I * L * k1 * c)
          + C_D * V * cL / (I * L * k1) + L * c1 / (I * c) + V * cL * c1 / (I * k1 * c))
    B3 = (1 + V * cL * c + L**2 * c1 * cL / I + C_D * c1 / I) / (L * k1 * c)
    B4 = c1 / (L * k1 * c)
    return [B0, B1, B2, B3, B4]


@pytest.mark.parametrize("name", ["collins_18x5.5_775lb", "collins_18x5.5_3100lb"])
@pytest.mark.parametrize(("trail", "speed"), [(0.05, 5.0), (0.15, 20.0), (0.4, 45.0)])
def test_point_contact_eigenvalues_are_roots_of_eq_12(name, trail, speed):
    system = with_values(load_system(name), {"machine.trail": trail, "speed": speed})
    B = corrected_eq_12(system)
    assert_same_spectrum(eigenvalues(system, "point_contact"), np.roots(B[::-1]), rtol=1e-9)
    printed = list(B)
    tyre, machine = system.tyre, system.machine
    c1 = tyre.time_constant + tyre.time_constant_per_speed * speed
    printed[2] += machine.trail * (c1 - tyre.lateral_damping) / (
        machine.inertia * tyre.lateral_stiffness * tyre.yaw_coefficient)
    assert not np.allclose(np.sort_complex(np.roots(printed[::-1])),
                           np.sort_complex(np.roots(B[::-1])), rtol=1e-3)  # the misprint


@pytest.mark.parametrize("order", [1, 2, 4])
def test_stretched_string_eigenvalues_are_roots_of_eq_19_with_pade(order):
    """Drake's diagram (Von Schlippe with eq. 21-24 constants and c_L) against the
    characteristic equation 19 with the delay replaced by the same Pade approximant."""
    system = with_values(load_system("collins_18x5.5_3100lb"),
                         {"tyre.pade_order": order, "machine.trail": 0.1, "speed": 12.0})
    tau = 2 * system.tyre.half_contact_length / system.speed
    polynomial = characteristic_polynomial(system, *pade_polynomials(order, tau))
    assert_same_spectrum(eigenvalues(system, "stretched_string"), polynomial.roots(),
                         rtol=1e-9)


def test_smiley_quartic_equals_eq_25_and_drops_its_false_root():
    system = with_values(load_system("collins_18x5.5_3100lb"),
                         {"machine.trail": 0.05, "speed": 10.0})
    tyre, machine, k = system.tyre, system.machine, string_constants(system)
    V, h, L, I, C_D, c_L = (system.speed, tyre.half_contact_length, machine.trail,
                            machine.inertia, machine.pivot_damping, tyre.lateral_damping)
    c_v, U1, U2 = k["c_v"], k["U_1"], k["U_2"]
    c_bar, h_bar = 1 + c_v * (h - L), 2 * h / V
    a, b = L * c_bar * V * c_L / 2, V * c_bar * (U2 / h + L * U1) / 2
    eq_25 = [c_v * V * U2 + c_v * V * L**2 * U1 - U2 * c_bar / h_bar + U1 * V * L * c_bar / 2 + b,
             U2 + L**2 * U1 + V * C_D * c_v + L**2 * V * c_v * c_L + L * V * c_bar * c_L / 2 + a
             - b * h_bar,
             C_D + L**2 * c_L + I * V * c_v - (a - b * h_bar / 2) * h_bar,
             I + (a - b * h_bar / 3) * h_bar**2 / 2,
             -a * h_bar**3 / 6]
    ours = characteristic_polynomial(system, *smiley_polynomials(h_bar)).coef
    np.testing.assert_allclose(ours / ours[-1], np.array(eq_25) / eq_25[-1], rtol=1e-9)
    result = smiley_roots(system)
    assert c_bar > 0 and result.leading_coefficient < 0  # B4 < 0: a false positive root
    assert result.false_root is not None and result.false_root.real > 10 * max(
        abs(r) for r in result.roots)
    assert len(result.roots) == 3
    exact_like = prominent_root(characteristic_polynomial(
        system, *pade_polynomials(8, h_bar)).roots())
    assert prominent_root(result.roots) == pytest.approx(exact_like, rel=0.03)


def test_stretched_string_tends_to_point_contact_as_h_vanishes():
    """Sec. IV: with c_1 = 0 and h -> 0 (mu_1 = U_2 from eq. 24) the theories coincide.
    The lateral damping must vanish too: the point contact tyre's yaw follows the whole
    force k_1 Delta + c_L dDelta/dt (eq. 5), the string's leading point the deflection only
    (assumption 2), so with c_L > 0 the two differ even at h = 0."""
    base = with_values(load_system("collins_18x5.5_775lb"),
                       {"tyre.time_constant": 0.0, "tyre.time_constant_per_speed": 0.0,
                        "tyre.lateral_damping": 0.0, "machine.trail": 0.12, "speed": 15.0})
    gaps = []
    for h in (4e-2, 1e-2, 2.5e-3, 6e-4):
        system = with_values(base, {"tyre.half_contact_length": h})
        point = with_values(system, {"tyre.torsional_stiffness": string_constants(system)["U_2"]})
        string_root = prominent_root(eigenvalues(system, "stretched_string"))
        point_root = prominent_root(eigenvalues(point, "point_contact"))
        gaps.append(abs(string_root - point_root) / abs(point_root))
    assert all(b < a for a, b in zip(gaps, gaps[1:], strict=False)), gaps
    assert gaps[-1] < 0.01


def test_exact_characteristic_vanishes_at_a_pade_boundary_limit():
    """chi(i omega) (eq. 19) is what eq. 20's real and imaginary parts set to zero; a
    high-order Pade model's critical root makes it small."""
    system = with_values(load_system("collins_18x5.5_3100lb"), {"machine.trail": 0.1})
    tau = 2 * system.tyre.half_contact_length / system.speed
    root = prominent_root(characteristic_polynomial(system, *pade_polynomials(10, tau)).roots())
    scale = abs(root) ** 2
    assert abs(characteristic(system, np.array([root]))[0]) < 1e-6 * scale
    assert math.isfinite(root.real)
