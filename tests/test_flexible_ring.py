"""The in-plane flexible ring tyre (La Paglia et al.): rest frequencies against the closed
form of a ring on an elastic foundation, the split of forward and backward waves with speed,
convergence in the number of harmonics, the inertance from linearization against a simulated
impulse, bad input, and the ``ring`` command."""

import json
import math
from pathlib import Path

import jsonschema
import numpy as np
import pytest
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import LogVectorOutput, TrajectorySource
from pydrake.trajectories import PiecewisePolynomial

from shimmy_drake.analysis.ring_modes import campbell, linearize_ring
from shimmy_drake.analysis.ring_response import free_response, inertance
from shimmy_drake.cli import main
from shimmy_drake.errors import ShimmyError
from shimmy_drake.parameters import load_system, with_values
from shimmy_drake.tyres.flexible_ring import FlexibleRingTyre, field_matrices

SYSTEM = "flexible_ring_pirelli"
SCHEMA = json.loads((Path(__file__).parent / "contract" / "ring_campbell.schema.json")
                    .read_text())


@pytest.fixture(scope="module")
def pirelli():
    return load_system(SYSTEM)


def test_file_holds_table_1_and_the_fitted_pressure(pirelli):
    ring, foundation = pirelli.ring, pirelli.foundation
    assert (ring.mass_per_area, ring.axial_stiffness, ring.bending_stiffness) == \
        (19.69, 2.52e7, 7.45)
    assert (foundation.radial_stiffness, foundation.circumferential_stiffness) == \
        (8.27e6, 6.56e5)
    assert ring.loss_factor == 0.025 and pirelli.wheel.support == "clamped"
    assert closed_form_hz(pirelli, 3)[0] == pytest.approx(125.0, abs=0.01)  # p0 fitted


def closed_form_hz(system, n: int) -> np.ndarray:
    """Rest frequencies [Hz] of harmonic n of a ring (radius a, mass m = rho h per area,
    membrane K and bending D per width, pretension N0 = p0 a) on radial and circumferential
    springs k_r, k_theta to a held wheel, written out from the physics.

    With w = W cos(n theta), v = V sin(n theta): membrane strain (v' + w)/a, Love curvature
    change (v' - w'')/a^2, tension N0 acting on the rotation beta = (w' - v)/a, and the
    pressure's work on the enclosed area (p0/a) (w^2 - 2 v w' + v^2)/2 per unit area give
    m omega^2 [W, V] = [[S_w, n X], [n X, S_v]] [W, V] with
    S_w = K/a^2 + D n^4/a^4 + N0 n^2/a^2 - p0/a + k_r, S_v = n^2 (K/a^2 + D/a^4) + k_theta,
    X = K/a^2 + D n^2/a^4. For n = 0, w and v part: breathing and torsion.
    """
    r, f = system.ring, system.foundation
    a, m, K, D, p0 = r.mean_radius, r.mass_per_area, r.axial_stiffness, \
        r.bending_stiffness, r.pressure
    k_r, k_t = f.radial_stiffness, f.circumferential_stiffness
    N0 = p0 * a
    S_w = K / a**2 + D * n**4 / a**4 + N0 * n**2 / a**2 - p0 / a + k_r
    S_v = n**2 * (K / a**2 + D / a**4) + k_t
    X = K / a**2 + D * n**2 / a**4
    mean, gap = (S_w + S_v) / 2.0, math.sqrt(((S_w - S_v) / 2.0) ** 2 + (n * X) ** 2)
    omega2 = np.array([S_w, S_v]) if n == 0 else np.array([mean - gap, mean + gap])
    return np.sqrt(omega2 / m) / (2.0 * np.pi)


def frequencies_hz(system, angular_speed: float = 0.0) -> np.ndarray:
    """Every oscillation frequency of Drake's linearization, ascending [Hz]."""
    ring = FlexibleRingTyre.from_system(system)
    context = ring.CreateDefaultContext()
    ring.set_speed(context, angular_speed)
    values = np.linalg.eigvals(linearize_ring(ring, context)[0])
    return np.sort(values.imag[values.imag > 1e-3] / (2.0 * np.pi))


def undamped(system, **values):
    return with_values(system, {"foundation.radial_damping": 0.0,
                                "foundation.circumferential_damping": 0.0, **values})


def test_rest_frequencies_equal_the_closed_form(pirelli):
    N = 6
    system = undamped(pirelli, harmonics=N)
    expected = np.sort(np.concatenate(
        [closed_form_hz(system, 0)] + [np.repeat(closed_form_hz(system, n), 2)
                                       for n in range(1, N + 1)]))
    np.testing.assert_allclose(frequencies_hz(system), expected, rtol=1e-9)
    # A free wheel changes n = 0 and n = 1 only.
    free = frequencies_hz(with_values(system, {"wheel.support": "free"}))
    for n in range(2, N + 1):
        for f in closed_form_hz(system, n):
            assert np.sum(np.isclose(free, f, rtol=1e-9)) == 2
    assert not np.any(np.isclose(free, closed_form_hz(system, 1)[0], rtol=1e-3))


@pytest.mark.parametrize("speed", [0.0, 67.3, 300.0])
def test_a_free_ring_moves_rigidly_at_no_cost(pirelli, speed):
    """Without a foundation the ring's rigid translation (x, z) and rotation are free at any
    speed: Coriolis, centrifugal and pretension terms balance (six zero eigenvalues)."""
    system = undamped(pirelli, harmonics=3, **{"foundation.radial_stiffness": 0.0,
                                               "foundation.circumferential_stiffness": 0.0})
    ring = FlexibleRingTyre.from_system(system)
    context = ring.CreateDefaultContext()
    ring.set_speed(context, speed)
    values = np.abs(np.linalg.eigvals(linearize_ring(ring, context)[0]))
    assert np.sum(values < 1e-3) == 6 and np.sort(values)[6] > 10.0


def test_rotation_splits_each_harmonic_symmetrically(pirelli):
    """To first order in Omega the fixed-frame frequencies are f0 +- Omega (n - 2 r /
    (1 + r^2)) / 2 pi, with r = V/W of the rest mode (Coriolis in the rotating frame,
    Bryan's 2n/(n^2 + 1) for an inextensible ring, plus the n Omega of the frame change);
    the mean moves only to second order; the split grows with Omega."""
    system = undamped(pirelli, harmonics=4)
    r, f = system.ring, system.foundation
    a, m, K, D = r.mean_radius, r.mass_per_area, r.axial_stiffness, r.bending_stiffness
    small = 0.5
    diagram = campbell(system, [0.0, small, 2 * small, 20.0, 40.0, 67.3, 100.0])
    for i, n in enumerate(diagram.orders):
        f0 = closed_form_hz(system, n)[0]
        X = K / a**2 + D * n**2 / a**4
        S_v = n**2 * (K / a**2 + D / a**4) + f.circumferential_stiffness
        ratio = n * X / (S_v - m * (2 * np.pi * f0) ** 2)
        slope = (n - 2 * ratio / (1 + ratio**2)) / np.pi  # split per rad/s [Hz s]
        split = diagram.forward_hz[i] - diagram.backward_hz[i]
        mean = (diagram.forward_hz[i] + diagram.backward_hz[i]) / 2 - f0
        assert diagram.forward_hz[i, 0] == pytest.approx(f0, rel=1e-9)
        assert split[1] == pytest.approx(slope * small, rel=1e-3)
        assert abs(mean[1]) < 2e-3 * split[1]
        assert split[2] == pytest.approx(2 * split[1], rel=1e-3)
        assert np.all(np.diff(split) > 0)
    # In the rotating frame (the paper's fig. 5) the backward wave is the higher one.
    forward, backward = diagram.rotating_frame()
    assert np.all(backward[:, -1] > forward[:, -1])


def test_frequencies_and_response_converge_in_harmonics(pirelli, capsys):
    """Each harmonic is exact at any N >= n (the ring is axisymmetric); the inertance at a
    point, a sum over all harmonics, converges: the table of the closing note."""
    frequency = np.array([60.0, 110.0, 180.0])
    reference = inertance(pirelli, frequency, angular_speed=67.3, harmonics=48).values
    rows, errors = [], []
    for N in (4, 8, 16, 32):
        diagram = campbell(pirelli, [0.0, 67.3], harmonics=N)
        values = inertance(pirelli, frequency, angular_speed=67.3, harmonics=N).values
        errors.append(np.max(np.abs(values - reference) / np.abs(reference)))
        rows.append((N, diagram.forward_hz[:, 1], diagram.backward_hz[:, 1], np.abs(values)))
    for _, forward, backward, _ in rows[1:]:
        np.testing.assert_allclose(forward, rows[0][1], rtol=1e-9)
        np.testing.assert_allclose(backward, rows[0][2], rtol=1e-9)
    assert errors[1] > errors[2] > errors[3] and errors[3] < 1e-3
    with capsys.disabled():
        print("\nN   f_fwd,bwd at 67.3 rad/s, n = 1..4 [Hz]            |I| at 60/110/180 Hz "
              "[m/s^2/N]   error vs N = 48")
        for (N, forward, backward, magnitude), error in zip(rows, errors, strict=True):
            pairs = " ".join(f"{a:.2f}/{b:.2f}" for a, b in zip(forward, backward, strict=True))
            print(f"{N:<3} {pairs}  {' '.join(f'{v:.4f}' for v in magnitude)}  {error:.2e}")


def test_inertance_equals_a_simulated_impulse(pirelli):
    """A triangular force pulse of unit area (1 ms) on the ring_load port, simulated with
    Drake's Simulator at 67.3 rad/s; the DFT of the radial displacement at 100 deg over the
    pulse's spectrum sinc^2(omega tau/4) exp(-i omega tau/2), times -omega^2, equals the
    inertance of eq. 7 (no loss factor: it has no time-domain form) within 0.5 %."""
    system = with_values(pirelli, {"harmonics": 4})
    speed, tau, duration, step = 67.3, 1e-3, 0.25, 5e-5
    builder = DiagramBuilder()
    ring = builder.AddSystem(FlexibleRingTyre.from_system(system))
    pulse = PiecewisePolynomial.FirstOrderHold(
        [0.0, tau / 2, tau, 2 * duration], np.array([[0.0, 2 / tau, 0.0, 0.0], [0.0] * 4]))
    source = builder.AddSystem(TrajectorySource(pulse))
    builder.Connect(source.get_output_port(), ring.GetInputPort("ring_load"))
    logger = LogVectorOutput(ring.GetOutputPort("state"), builder, publish_period=step)
    simulator = Simulator(builder.Build())
    context = simulator.get_mutable_context()
    ring.set_speed(ring.GetMyMutableContextFromRoot(context), speed)
    simulator.get_mutable_integrator().set_target_accuracy(1e-5)
    simulator.AdvanceTo(duration)
    log = logger.FindLog(context)
    W, _ = field_matrices(4, False, math.radians(100.0))
    radial = W[0] @ log.data()[:W.shape[1]]
    time = log.sample_times()
    frequency = np.array([60.0, 110.0, 180.0])
    omega = 2 * np.pi * frequency
    spectrum = np.array([np.trapezoid(radial * np.exp(-1j * w * time), time) for w in omega])
    force = np.sinc(omega * tau / (4 * np.pi)) ** 2 * np.exp(-1j * omega * tau / 2)
    simulated = -omega**2 * spectrum / force
    linear = inertance(system, frequency, angular_speed=speed, loss_factor=0.0).values
    np.testing.assert_allclose(simulated, linear, rtol=5e-3)
    assert np.all(np.abs(linear) > 0.05)  # a response, not noise


def test_loss_factor_damps_the_resonance(pirelli):
    system = undamped(pirelli, harmonics=8)
    peak = [abs(inertance(system, [125.0], angular_speed=0.0, output_angle=0.0,
                          loss_factor=eta).values[0]) for eta in (0.025, 0.05)]
    assert peak[0] == pytest.approx(2 * peak[1], rel=0.05)  # |I| ~ 1/eta at resonance


def test_free_response_stands_at_rest_and_travels_when_rotating(pirelli):
    system = undamped(pirelli)
    rest = free_response(system, angular_speed=0.0, frames=5)
    rolling = free_response(system, angular_speed=67.3, frames=5)
    assert rest.rest_frequency_hz == pytest.approx(125.0, abs=0.01)
    # One period later the standing wave is back; the travelling one is not.
    np.testing.assert_allclose(rest.radial[-1], rest.radial[0], atol=1e-6 * 0.01)
    assert np.max(np.abs(rolling.radial[-1] - rolling.radial[0])) > 0.1 * 0.01
    nodes = np.isclose(np.cos(3 * rest.angles), 0.0, atol=1e-9)
    assert np.allclose(rest.radial[:, nodes], 0.0, atol=1e-9)


@pytest.mark.parametrize(("override", "words"), [
    ("foundation.radial_stiffness=-1", "'foundation.radial_stiffness' = -1.0 (k_r, N/m^3)"),
    ("harmonics=0", "'harmonics' = 0 (N, -): must be a whole number from 1 to 100"),
    ("ring.bending_stiffness=0", "'ring.bending_stiffness' = 0.0 (D, N m): must be a positive"),
    ("wheel.support=welded", "must be one of: clamped, free"),
])
def test_bad_parameters_name_key_value_and_rule(override, words):
    with pytest.raises(ShimmyError) as error:
        load_system(SYSTEM, [override])
    assert words in str(error.value)


def test_ring_campbell_json_follows_contract(capsys):
    code = main(["ring", "--campbell", "--json", "--speeds", "0:100:3", "--harmonics", "4"])
    captured = capsys.readouterr()
    assert code == 0 and captured.err == ""
    document = json.loads(captured.out)
    jsonschema.validate(document, SCHEMA)
    assert document["speeds_rad_s"] == [0.0, 50.0, 100.0]
    assert [mode["n"] for mode in document["modes"]] == [1, 2, 3, 4]
    n3 = document["modes"][2]
    assert n3["forward_hz"][0] == pytest.approx(125.0, abs=0.5)
    assert n3["forward_hz"][2] > n3["forward_hz"][0] > n3["backward_hz"][2]


def test_ring_writes_three_figures_and_tables(capsys, tmp_path):
    code = main(["ring", "--harmonics", "8", "--speeds", "0:80:5", "--out", str(tmp_path)])
    written = {Path(line).name for line in capsys.readouterr().out.split()}
    assert code == 0
    assert written == {"ring_campbell.png", "ring_campbell.csv", "ring_free_response.png",
                       "ring_free_response.csv", "ring_inertance.png", "ring_inertance.csv"}
    assert (tmp_path / "ring_inertance.png").read_bytes()[:4] == b"\x89PNG"


@pytest.mark.parametrize(("argv", "words"), [
    (["ring", "--campbell", "--harmonics", "3"], "needs N >= 4"),
    (["ring", "--harmonics", "0"], "--harmonics 0"),
    (["ring", "--json"], "--campbell"),
    (["ring", "--campbell", "--speeds=-5:10:3"], "--speeds"),
    (["ring", "--set", "ring.width=-0.2"], "'ring.width' = -0.2 (b, m)"),
])
def test_ring_errors(capsys, argv, words):
    code = main(argv)
    captured = capsys.readouterr()
    assert code == 2 and captured.out == "" and words in captured.err
