"""Transient simulation with Drake's Simulator against the linearization's exp(A t) x0."""

import json

import jsonschema
import numpy as np
import pytest
import scipy.linalg
from test_cli import run, schema

from shimmy_drake.analysis.linearize import state_matrix
from shimmy_drake.diagrams import build_front_axle
from shimmy_drake.errors import ShimmyError
from shimmy_drake.nonlinear.simulation import SteeringPulse, simulate
from shimmy_drake.parameters import load_system


@pytest.mark.parametrize(("system_name", "tyre"), [
    ("truck", "straight_tangent"), ("truck", "rigid_ring"),
    ("collins_18x5.5_3100lb", "point_contact"),
])
def test_small_amplitude_simulation_follows_the_linearization(system_name, tyre):
    model = build_front_axle(load_system(system_name), tyre)
    transient = simulate(model, duration=0.3, initial={"psi_a": 1e-4}, accuracy=1e-10,
                         samples=31)
    A = state_matrix(model)
    x0 = np.zeros(len(model.state_names))
    x0[model.state_names.index("psi_a")] = 1e-4
    for k in (10, 20, 30):
        expected = scipy.linalg.expm(A * transient.time[k]) @ x0
        simulated = np.array([transient.states[n][k] for n in model.state_names])
        scale = np.max(np.abs(expected[: len(model.axle.state_names)]))
        np.testing.assert_allclose(simulated[:2], expected[:2], atol=1e-6 * scale + 1e-12)


def test_fitted_growth_rate_and_frequency_match_the_linear_mode():
    model = build_front_axle(load_system("truck"), "straight_tangent")  # unstable, 17.09 Hz
    transient = simulate(model, duration=1.0, initial={"psi_a": 1e-3})
    assert transient.fitted.frequency_hz == pytest.approx(transient.linear.frequency_hz,
                                                          rel=1e-3)
    assert transient.fitted.growth_rate == pytest.approx(transient.linear.growth_rate, rel=2e-2)
    assert transient.linear.growth_rate > 0


def test_steering_pulse_starts_a_response_from_rest():
    model = build_front_axle(load_system("truck"), "rigid_ring")
    quiet = simulate(model, duration=0.1, initial={}, samples=11)
    assert not np.any(quiet.states["psi_a"])
    kicked = simulate(model, duration=0.1, initial={}, samples=11,
                      pulse=SteeringPulse(500.0, 0.0, 0.005))
    assert np.max(np.abs(kicked.states["psi_a"])) > 1e-5


def test_diverging_simulation_stops_with_a_message():
    model = build_front_axle(load_system("passenger_car"), "straight_tangent")
    with pytest.raises(ShimmyError, match="diverged at t = .* unstable"):
        simulate(model, duration=5.0, initial={"psi_a": 0.01})


def test_unknown_initial_state_is_named():
    model = build_front_axle(load_system("truck"))
    with pytest.raises(ShimmyError, match="psi: not a state"):
        simulate(model, duration=0.1, initial={"psi": 0.01})


def test_simulate_cli(capsys, tmp_path):
    code, out, _ = run(capsys, "simulate", "--system", "truck", "--tyre", "rigid_ring",
                       "--duration", "0.5", "--initial", "psi_a=0.01", "--samples", "101",
                       "--json")
    assert code == 0
    document = json.loads(out)
    jsonschema.validate(document, schema("simulate"))
    assert len(document["time"]) == len(document["states"]["psi_a"]) == 101
    assert document["states"]["psi_a"][0] == pytest.approx(0.01)
    code, out, _ = run(capsys, "simulate", "--system", "truck", "--tyre", "straight_tangent",
                       "--duration", "0.2", "--initial", "y_a=0.001", "--out", str(tmp_path))
    assert code == 0 and (tmp_path / "simulate.csv").exists() and "simulate.png" in out
    code, _, err = run(capsys, "simulate", "--tyre", "straight_tangent", "--pulse", "1:2")
    assert code == 2 and "MOMENT:START:STOP" in err


def test_animation_is_one_self_contained_page(capsys, tmp_path):
    """simulate --html: a Meshcat recording in one HTML file whose scripts are inline (no
    script or stylesheet is fetched); when Chromium is installed, it renders offline."""
    import re
    import shutil
    import subprocess

    page = tmp_path / "shimmy.html"
    code, out, _ = run(capsys, "simulate", "--system", "truck", "--tyre", "rigid_ring",
                       "--duration", "0.2", "--initial", "psi_a=0.01", "--samples", "41",
                       "--out", str(tmp_path), "--html", str(page))
    assert code == 0 and str(page) in out
    html = page.read_text()
    assert "animation" in html.lower() and len(html) > 100_000
    assert not re.findall(r"<script[^>]+src=[\"']https?:", html)
    assert not re.findall(r"<link[^>]+href=[\"']https?:", html)
    browser = shutil.which("chromium") or shutil.which("chromium-browser")
    if browser is None:
        return
    shot = tmp_path / "shot.png"
    subprocess.run([browser, "--headless", "--no-sandbox", "--disable-gpu",
                    "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
                    "--disable-background-networking", "--disable-component-update",
                    "--disable-sync", "--no-first-run", f"--user-data-dir={tmp_path / 'c'}",
                    "--window-size=800,600", "--virtual-time-budget=6000",
                    f"--screenshot={shot}", page.as_uri()], capture_output=True, timeout=120,
                   check=False)
    assert shot.exists() and shot.stat().st_size > 10_000
