"""A tyre model written outside the package (examples/custom_tyre.py): passed as a class, and
registered by a tiny installed package under the ``shimmy_drake.tyres`` entry point group."""

import importlib.util
import json
import os
import subprocess
import sys
from pathlib import Path

import jsonschema
import numpy as np
import pytest
from conftest import assert_same_spectrum
from test_cli import schema

from shimmy_drake import ShimmyError, build_front_axle, load_system, modes_at, with_values
from shimmy_drake.analysis.linearize import state_matrix

EXAMPLES = Path(__file__).parents[1] / "examples"


@pytest.fixture(scope="module")
def example():
    spec = importlib.util.spec_from_file_location("custom_tyre", EXAMPLES / "custom_tyre.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_a_class_is_a_tyre_model_equal_to_the_straight_tangent_without_a(example):
    """sigma(V) dalpha/dt + V alpha = V psi_c - dy_c/dt is the straight tangent model
    (eq. 2.14) with a = 0 (here 1 nm: the rule wants a > 0) and the relaxation length
    sigma_0 (1 + V/V_0)."""
    speed, sigma_0 = 20.0, 0.3  # m/s, m
    system = with_values(load_system("truck"), {"tyre.relaxation_length": sigma_0})
    model = build_front_axle(system, tyre=example.LagTyre_)
    assert model.tyre_name == "lag"
    context = model.create_context()
    model.set_speed(context, speed)
    reference = build_front_axle(with_values(system, {
        "tyre.half_contact_length": 1e-9, "speed": speed,
        "tyre.relaxation_length": sigma_0 * (1.0 + speed / example.V_0)}), "straight_tangent")
    assert_same_spectrum(np.linalg.eigvals(state_matrix(model, context)),
                         np.linalg.eigvals(state_matrix(reference)), rtol=1e-7)


def test_a_class_that_is_not_a_tyre_model_is_refused():
    with pytest.raises(ShimmyError, match="TyreSystem"):
        build_front_axle(load_system("truck"), tyre=dict)


def test_a_registered_third_party_name_works_with_tyre(example, tmp_path):
    """A package installed as a dist-info directory on the path, with an entry point."""
    (tmp_path / "tiny_tyre.py").write_text("from custom_tyre import LagTyre_ as TinyLag\n")
    info = tmp_path / "tiny_tyre-0.1.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: tiny-tyre\nVersion: 0.1\n")
    (info / "entry_points.txt").write_text("[shimmy_drake.tyres]\ntiny_lag = tiny_tyre:TinyLag\n")
    path = os.pathsep.join([str(tmp_path), str(EXAMPLES), str(Path(__file__).parents[1])])
    result = subprocess.run(
        [sys.executable, "-m", "shimmy_drake.cli", "modes", "--system", "truck", "--tyre",
         "tiny_lag", "--json"], capture_output=True, text=True, timeout=300, check=False,
        env={**os.environ, "PYTHONPATH": path})
    assert result.returncode == 0, result.stderr
    document = json.loads(result.stdout)
    jsonschema.validate(document, schema("modes"))
    assert document["tyre"] == "tiny_lag"
    expected = modes_at(build_front_axle(load_system("truck"), tyre=example.LagTyre_))
    assert_same_spectrum(np.array([complex(*v) for v in document["eigenvalues"]]),
                         expected.eigenvalues, rtol=1e-12)


def test_a_registered_name_that_cannot_be_imported_is_named(tmp_path, monkeypatch):
    from shimmy_drake.tyres import tyre_class

    info = tmp_path / "broken_tyre-0.1.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: broken-tyre\nVersion: 0.1\n")
    (info / "entry_points.txt").write_text("[shimmy_drake.tyres]\nbroken = nowhere_pkg:Tyre\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    with pytest.raises(ShimmyError, match="shimmy_drake.tyres:broken = nowhere_pkg:Tyre"):
        tyre_class("broken")
