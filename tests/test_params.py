"""``shimmy-drake params``: every parameter with its symbol, unit, value and source, and the
derived quantities, checked against the thesis equations written out here and Drake's mass
matrix."""

import json
import math

import jsonschema
import numpy as np
import pytest
from test_cli import run, schema

from shimmy_drake.diagrams import build_front_axle
from shimmy_drake.parameters import load_system, parameter_keys, value_of


def _params(capsys, *argv) -> dict:
    code, out, _ = run(capsys, "params", "--json", *argv)
    assert code == 0
    document = json.loads(out)
    jsonschema.validate(document, schema("params"))
    return document


@pytest.mark.parametrize("name", ["passenger_car", "truck", "collins_18x5.5_775lb"])
def test_every_parameter_is_listed_with_its_value_and_source(capsys, name):
    system = load_system(name, ["axle.yaw_damping=12.5"] if name == "truck" else [])
    document = _params(capsys, "--system", name,
                       *(["--set", "axle.yaw_damping=12.5"] if name == "truck" else []))
    rows = {p["key"]: p for p in document["parameters"]}
    assert set(rows) == set(parameter_keys(type(system))) - {"name"}
    for key, row in rows.items():
        assert row["value"] == value_of(system, key)
    if name == "truck":
        assert rows["axle.mass"]["symbol"] == "m_a" and rows["axle.mass"]["unit"] == "kg"
        assert rows["axle.mass"]["source"].endswith("table 5.2")  # the file's comment
        assert rows["axle.yaw_damping"]["source"] == "--set axle.yaw_damping=12.5"
        assert rows["axle.free_play"]["source"] == "default"


def test_derived_quantities_follow_the_thesis(capsys):
    """Truck: eq. 2.41-2.44 and m_w written out; I_wpsi against the plant's mass matrix."""
    system = load_system("truck")
    derived = {d["symbol"]: d["value"] for d in _params(capsys, "--system", "truck")["derived"]}
    tyre, belt, patch = system.tyre, system.tyre.belt, system.tyre.contact_patch
    assert derived["m_w"] == pytest.approx(232.0 + 47.0)  # table 5.2 m_r + table 5.1 m_b
    c_psi = 1.0 / (1.0 / belt.yaw_stiffness + 1.0 / patch.yaw_stiffness)  # eq. 2.41
    C_cF = tyre.cornering_stiffness / (1.0 - tyre.cornering_stiffness * tyre.pneumatic_trail
                                       / c_psi)  # eq. 2.42
    assert derived["C_cFalpha"] == pytest.approx(C_cF)
    c_y = 1.0 / (1.0 / belt.lateral_stiffness + 1.0 / patch.lateral_stiffness
                 + tyre.loaded_radius**2 / belt.camber_stiffness)  # eq. 2.44
    # Eq. 2.43 as the thesis used it: sigma = sigma_c C_Falpha / C_cFalpha + C_Falpha / c_y.
    assert derived["sigma"] == pytest.approx(tyre.half_contact_length
                                             * tyre.cornering_stiffness / C_cF
                                             + tyre.cornering_stiffness / c_y)
    assert derived["sigma"] == pytest.approx(0.4053, abs=5e-5)  # issue 14: truck, 0.4053 m
    model = build_front_axle(system, "straight_tangent")  # the steered body: rim + belt
    plant = model.axle.plant
    mass = plant.CalcMassMatrix(model.context_of(plant, model.create_context()))
    assert derived["I_wpsi"] == pytest.approx(mass[1, 1], rel=1e-9)
    assert "r2" not in derived  # n, q != 0: the boundaries of sec. 4.3 do not apply


def test_stability_boundaries_where_they_apply(capsys):
    """Passenger car (n = q = 0, no damping): r2, r3 of eq. 4.45, eps_I of eq. 4.46, and
    eps_II satisfying eq. 4.48, I_wpsi = m_t cos^2 eps (R tan eps + t_p)(sigma + a - R tan eps)."""
    system = load_system("passenger_car")
    derived = {d["symbol"]: d["value"] for d in
               _params(capsys, "--system", "passenger_car")["derived"]}
    tyre = system.tyre
    m_t = system.axle.mass + system.rim.mass + tyre.belt.mass
    inertia = system.rim.yaw_inertia + tyre.belt.yaw_inertia
    C, R, t_p, a, sigma = (tyre.cornering_stiffness, tyre.loaded_radius, tyre.pneumatic_trail,
                           tyre.half_contact_length, tyre.relaxation_length)
    eps = math.radians(system.axle.caster_deg)
    r2 = system.axle.lateral_stiffness * inertia / m_t
    assert derived["r2"] == pytest.approx(r2)
    assert derived["r3"] == pytest.approx(
        r2 - C * (R * math.tan(eps) + t_p) * math.cos(eps) ** 2
        + C * inertia / (m_t * (sigma + a - R * math.tan(eps))))
    assert derived["eps_I"] == pytest.approx(math.degrees(math.atan(-t_p / R)))
    t = math.tan(math.radians(derived["eps_II"]))
    assert m_t * (R * t + t_p) * (sigma + a - R * t) / (1 + t**2) == pytest.approx(inertia)
    assert derived["eps_I"] < derived["eps_II"]
    assert np.isfinite(derived["eps_II"])
