"""The Von Schlippe front axle with the exact delay exp(-s 2a/V): ``modes --delay exact``."""

import json
from pathlib import Path

import jsonschema
import numpy as np
import pytest

from shimmy_drake import build_front_axle, load_system, with_values
from shimmy_drake.analysis.exact_delay import CharacteristicMatrix, exact_delay_roots
from shimmy_drake.analysis.linearize import state_matrix
from shimmy_drake.analysis.sweep import modes_at
from shimmy_drake.cli import main

CONTRACT = Path(__file__).parent / "contract"
CASES = [(name, speed) for name in ("passenger_car", "truck") for speed in (5.0, 25.0)]


def axle(name: str, speed: float, order: int = 2):
    system = with_values(load_system(name), {"speed": speed, "tyre.pade_order": order})
    return build_front_axle(system, "von_schlippe")


@pytest.mark.parametrize(("name", "speed"), CASES)
def test_characteristic_function_with_the_pade_delay_vanishes_at_drakes_eigenvalues(name,
                                                                                    speed):
    """det D(s) with the Pade delay of the diagram is zero at every eigenvalue of Drake's A
    but the Pade filter's own poles: D is assembled independently of the state matrix."""
    model = axle(name, speed)
    D = CharacteristicMatrix(model, model.system)
    eigenvalues = np.linalg.eigvals(state_matrix(model))
    for mode in modes_at(model).suspension_modes():
        assert np.min(np.abs(eigenvalues - mode.eigenvalue)) < 1e-9 * abs(mode.eigenvalue)
        assert D.residual(mode.eigenvalue, delay_order=2) < 1e-10


def exact_suspension_roots(model):
    return [r for r in exact_delay_roots(model, modes_at(model)) if r.kind == "suspension"]


@pytest.mark.parametrize(("name", "speed"), CASES)
def test_exact_roots_solve_the_characteristic_equation(name, speed):
    model = axle(name, speed)
    roots = exact_suspension_roots(model)
    assert len(roots) == 2
    D = CharacteristicMatrix(model, model.system)
    for root in roots:
        assert root.residual < 1e-10
        assert D.residual(root.exact) < 1e-10
        assert D.residual(root.exact, delay_order=2) > 1e3 * D.residual(root.exact)
        assert root.shift == root.exact - root.pade


@pytest.mark.parametrize(("name", "speed"), [("passenger_car", 5.0), ("truck", 25.0)])
def test_pade_roots_converge_to_the_exact_roots_as_the_order_rises(name, speed):
    roots = exact_suspension_roots(axle(name, speed))
    errors = []
    for order in range(1, 7):
        higher = axle(name, speed, order)
        eigenvalues = np.linalg.eigvals(state_matrix(higher))
        errors.append([np.min(np.abs(eigenvalues - r.exact)) / abs(r.exact) for r in roots])
    errors = np.array(errors)  # (orders, modes)
    assert np.all(np.diff(errors[1:], axis=0) < 0.0)  # from order 2 on, every order is closer
    assert np.all(errors[-1] < 2e-7)  # order 6
    assert np.all(errors[1] == pytest.approx([abs(r.shift) / abs(r.exact) for r in roots],
                                             rel=1e-6))  # order 2 is the file's


def test_modes_delay_exact_json_follows_the_contract(capsys):
    code = main(["modes", "--system", "truck", "--tyre", "von_schlippe", "--delay", "exact",
                 "--speed", "5", "--json"])
    document = json.loads(capsys.readouterr().out)
    assert code == 0
    jsonschema.validate(document, json.loads((CONTRACT / "modes.schema.json").read_text()))
    assert document["delay"] == "exact"
    suspension = [m for m in document["modes"] if m["kind"] == "suspension"]
    assert len(suspension) == 2
    for mode in suspension:
        exact, pade = complex(*mode["eigenvalue"]), complex(*mode["pade_eigenvalue"])
        assert complex(*mode["shift"]) == pytest.approx(exact - pade, abs=1e-12)
        assert mode["residual"] < 1e-10
    assert document["stable"] == (max(v[0] for v in document["eigenvalues"]) < 0)


def test_modes_delay_exact_refuses_other_tyres(capsys):
    code = main(["modes", "--tyre", "rigid_ring", "--delay", "exact"])
    err = capsys.readouterr().err
    assert code == 2 and "--delay exact" in err and "von_schlippe" in err
