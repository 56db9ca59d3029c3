"""``map --stable-only``: the batched characteristic polynomial equals the thesis's quintic
(eq. 4.42-4.43), the flags equal numpy's eigenvalues on the whole grid, the bisected
boundary lies on the Hurwitz boundaries (eq. 4.44-4.46); threads change no result."""

import csv
import json
import math
from pathlib import Path

import jsonschema
import numpy as np
import pytest
from closed_form import caster_where_moment_vanishes, characteristic_coefficients, r2, r3
from conftest import symbols

from shimmy_drake.analysis.maps import map_axes, stability_map
from shimmy_drake.analysis.parallel import Workers
from shimmy_drake.analysis.routh_hurwitz import characteristic_polynomial, hurwitz_stable
from shimmy_drake.analysis.stable_region import (
    _affine_axis,
    _ends,
    _flags,
    _interpolated,
    stable_region,
)
from shimmy_drake.analysis.state_space import StateMatrixGrid
from shimmy_drake.analysis.sweep import parameter_sweep
from shimmy_drake.cli import main
from shimmy_drake.diagrams import build_front_axle
from shimmy_drake.parameters import load_system, with_values

NO_OFFSETS = {"axle.steering_axis_offset": 0.0, "rim.cg_offset": 0.0,
              "axle.lateral_damping": 0.0, "axle.yaw_damping": 0.0}
CASTER = ("axle.caster_deg", np.linspace(-20.0, 20.0, 41))
CONTRACT = Path(__file__).parent / "contract"


@pytest.mark.parametrize("system_name", ["passenger_car", "truck"])
def test_characteristic_polynomial_is_the_thesis_quintic(system_name):
    system = with_values(load_system(system_name), NO_OFFSETS)
    model = build_front_axle(system)
    yaw = ("axle.yaw_stiffness", np.linspace(0.0, 2.0 * r2(symbols(system)), 7))
    A = StateMatrixGrid(model).matrices([yaw, CASTER]).reshape(-1, 5, 5)
    c, _, scale = characteristic_polynomial(A)
    points = [(j, i) for j in range(7) for i in range(41)]
    for k, (j, i) in enumerate(points):
        s = symbols(with_values(system, {CASTER[0]: CASTER[1][i], yaw[0]: yaw[1][j]}))
        expected = characteristic_coefficients(s)
        got = c[k] * scale[k] ** np.arange(6)
        # each a_k to 1e-9 of the largest term of its size, a_k^(1/k) ~ the roots' scale
        size = max(abs(a) ** (1.0 / max(n, 1)) for n, a in enumerate(expected))
        assert np.allclose(got, expected, rtol=1e-9,
                           atol=1e-9 * size ** np.arange(6)), (j, i)


@pytest.mark.parametrize("system_name", ["passenger_car", "truck"])
def test_polynomials_interpolated_along_the_yaw_stiffness_are_the_thesis_quintic(system_name):
    """The yaw stiffness multiplies one column of A, so the quintic is affine in it: the
    polynomials combined from the two ends of the axis (no matrix of the points between)
    are eq. 4.42-4.43 at every point."""
    system = with_values(load_system(system_name), NO_OFFSETS)
    model = build_front_axle(system)
    yaw = ("axle.yaw_stiffness", np.linspace(0.0, 2.0 * r2(symbols(system)), 7))
    axes = [("speed", np.array([system.speed])), yaw, CASTER]
    pieces = StateMatrixGrid(model).pieces(axes)
    shape = (1, 7, 41)
    axis, entry = _affine_axis(pieces, shape)
    assert axis == 1 and np.allclose(entry, yaw[1])  # C_s = diag(c_ay, c_apsi): c_apsi
    ends = _ends(pieces, shape, 0, axis, entry)
    c, bound = _interpolated(ends, np.arange(7))
    # the ends' common scale: the larger of the two matrices' scales at each caster
    _, _, scale = characteristic_polynomial(StateMatrixGrid(model).matrices(axes[1:]))
    common = np.max(scale[[0, -1]], axis=0)
    for j in range(7):
        for i in range(41):
            s = symbols(with_values(system, {CASTER[0]: CASTER[1][i], yaw[0]: yaw[1][j]}))
            expected = characteristic_coefficients(s)
            got = c[j, i] * common[i] ** np.arange(6)
            size = max(abs(a) ** (1.0 / max(n, 1)) for n, a in enumerate(expected))
            assert np.allclose(got, expected, rtol=1e-9,
                               atol=1e-9 * size ** np.arange(6)), (j, i)
            assert np.all(bound[j, i] >= 0.999 * np.abs(c[j, i]))  # a magnitude of terms


@pytest.mark.parametrize("tyre", ["straight_tangent", "von_schlippe"])
@pytest.mark.parametrize("swap", [False, True], ids=["yaw_stiffness_y", "yaw_stiffness_x"])
def test_first_pass_flags_equal_the_eigenvalues_without_the_boundary_check(tyre, swap):
    """The flags of the first pass (interpolated polynomials where the yaw stiffness is an
    axis, the eigenvalues where uncertain) before any boundary point is checked again."""
    model = build_front_axle(load_system("truck"), tyre)
    yaw = ("axle.yaw_stiffness", np.linspace(0.0, 3.0 * model.system.axle.yaw_stiffness, 37))
    x, y = (yaw, CASTER) if swap else (CASTER, yaw)
    axes = map_axes(model, x, y, np.array([5.0, 25.0]))
    grid = StateMatrixGrid(model)
    pieces = grid.pieces(axes)
    shape = tuple(len(values) for _, values in axes)
    assert _affine_axis(pieces, shape)[0] == (2 if swap else 1)
    expected = np.max(np.linalg.eigvals(grid.matrices(axes)).real, axis=-1) < 0.0
    with Workers(1) as workers:
        stable, decided = _flags(pieces, shape, True, workers)
    assert 0 < expected.sum() < expected.size
    assert np.array_equal(stable, expected)
    assert decided.mean() < 0.25  # most flags by Routh-Hurwitz


def _with_roots(rng, companion: bool) -> tuple[np.ndarray, bool]:
    """A 9 x 9 matrix with chosen roots (1-3 complex pairs, as many real roots, stable
    padding), either the companion matrix of their polynomial (the worst conditioned) or a
    random orthogonal similarity of its real block-diagonal form; and whether it is stable."""
    n_pairs = rng.integers(1, 4)
    real = -rng.uniform(0.1, 100.0, 2 * n_pairs)  # damping ratios down to 3e-4
    unstable = rng.random() < 0.5
    if unstable:
        real[rng.integers(0, n_pairs)] *= -1.0
    imag = rng.uniform(1.0, 300.0, n_pairs)
    A = -np.eye(9)
    if companion:
        roots = np.concatenate([real[:n_pairs] + 1j * imag, real[:n_pairs] - 1j * imag,
                                real[n_pairs:]])
        n = len(roots)
        A[:n, :n] = np.diag(np.ones(n - 1), 1)
        A[n - 1, :n] = -np.poly(roots).real[:0:-1]
        return A, not unstable
    for k in range(n_pairs):
        A[2 * k:2 * k + 2, 2 * k:2 * k + 2] = [[real[k], imag[k]], [-imag[k], real[k]]]
        A[2 * n_pairs + k, 2 * n_pairs + k] = real[n_pairs + k]
    Q, _ = np.linalg.qr(rng.normal(size=(9, 9)))
    return Q @ A @ Q.T, not unstable


@pytest.mark.parametrize("companion", [False, True], ids=["similar", "companion"])
def test_routh_hurwitz_on_known_roots(companion):
    """Stable exactly when every chosen root has Re < 0 (damping ratios down to 3e-4),
    wherever the flag is certain; certain for most matrices, fewer when the polynomial
    comes from its companion matrix (the worst case of the recursion)."""
    rng = np.random.default_rng(3)
    matrices, expected = zip(*(_with_roots(rng, companion) for _ in range(400)), strict=True)
    stable, certain = hurwitz_stable(np.array(matrices))
    assert certain.mean() > (0.1 if companion else 0.5)  # the bound is pessimistic
    assert np.array_equal(stable[certain], np.array(expected)[certain])


@pytest.mark.parametrize("system_name, tyre, size, method", [
    ("passenger_car", "straight_tangent", 61, "routh_hurwitz"),
    ("truck", "straight_tangent", 61, "routh_hurwitz"),
    ("passenger_car", "von_schlippe", 41, "routh_hurwitz"),
    ("truck", "rigid_ring", 15, "eigenvalues"),
])
def test_flags_equal_the_eigenvalues_on_the_whole_grid(system_name, tyre, size, method):
    model = build_front_axle(load_system(system_name), tyre)
    x = ("axle.caster_deg", np.linspace(-20.0, 20.0, size))
    stiffness = model.system.axle.yaw_stiffness
    y = ("axle.yaw_stiffness", np.linspace(0.0, 3.0 * stiffness, size))
    A = StateMatrixGrid(model).matrices([("speed", np.array([5.0, 25.0])), y, x])
    expected = np.max(np.linalg.eigvals(A).real, axis=-1) < 0.0
    region = stable_region(model, x, y, [5.0, 25.0], threads=1)
    assert region.method == method
    assert 0 < expected.sum() < expected.size  # a boundary to find
    assert np.array_equal(region.stable, expected)
    if method == "routh_hurwitz":  # the eigenvalues only next to the boundary
        assert region.eigenvalue_points < 0.25 * expected.size
    else:
        assert region.eigenvalue_points == expected.size


@pytest.mark.parametrize("system_name", ["passenger_car", "truck"])
def test_bisected_boundary_lies_on_the_hurwitz_curves(system_name):
    """Each boundary point, bisected to 1e-3 of a grid step, lies within that of r2, r3
    (eq. 4.45), the a_5 = 0 curve c_apsi = -C (R tan eps + t_p) cos^2 eps (eq. 4.44) or
    tan eps = -t_p/R (eq. 4.46)."""
    system = with_values(load_system(system_name), NO_OFFSETS)
    s0 = symbols(system)
    x = ("axle.caster_deg", np.linspace(-20.0, 20.0, 41))
    y = ("axle.yaw_stiffness", np.linspace(0.0, 1.97 * r2(s0), 41))
    refine = 1e-3
    region = stable_region(build_front_axle(system), x, y, [25.0], refine=refine)
    step_x, step_y = x[1][1] - x[1][0], y[1][1] - y[1][0]

    def curves(caster_deg: float) -> list[float]:
        s = symbols(with_values(system, {"axle.caster_deg": caster_deg}))
        e = math.radians(caster_deg)
        return [r2(s), r3(s), -s.C * (s.R * math.tan(e) + s.t_p) * math.cos(e) ** 2]

    eps_one = math.degrees(caster_where_moment_vanishes(s0))
    assert len(region.boundary) > 40 and set(region.along) == {"x", "y"}
    for (_, yaw, caster), along in zip(region.boundary, region.along, strict=True):
        if along == "y":
            assert min(abs(c - yaw) for c in curves(caster)) <= refine * step_y, caster
        else:
            left, right = curves(caster - refine * step_x), curves(caster + refine * step_x)
            crossing = any(min(a, b) <= yaw <= max(a, b) for a, b in zip(left, right, strict=True))
            assert crossing or abs(caster - eps_one) <= refine * step_x, (caster, yaw)


def test_threads_change_no_result():
    model = build_front_axle(load_system("truck"), "von_schlippe")
    x, y = CASTER, ("axle.yaw_stiffness", np.linspace(0.0, 1e5, 23))
    one, two = (stability_map(model, x, y, [5.0, 25.0], threads=t) for t in (1, 2))
    for name in ("max_real", "monotonic", "amplitude_ratio", "frequency_hz"):
        assert np.array_equal(getattr(one, name), getattr(two, name), equal_nan=True)
    values = np.linspace(1.0, 40.0, 30)
    (_, serial), (_, threaded) = (parameter_sweep(model, "speed", values, threads=t)
                                  for t in (1, 2))
    assert np.array_equal(serial.eigenvalue, threaded.eigenvalue, equal_nan=True)


def test_cli_stable_only_json_and_files(capsys, tmp_path):
    grid = ["--x", "axle.caster_deg=-20:20:21", "--y", "axle.yaw_stiffness=0:5e4:11"]
    assert main(["map", "--tyre", "straight_tangent", *grid, "--stable-only", "--refine",
                 "0.01", "--json", "--threads", "2"]) == 0
    document = json.loads(capsys.readouterr().out)
    schema = json.loads((CONTRACT / "map_stable_only.schema.json").read_text())
    jsonschema.validate(document, schema)
    assert main(["map", "--tyre", "straight_tangent", *grid, "--json"]) == 0
    full = json.loads(capsys.readouterr().out)
    assert document["stable"] == full["stable"]
    assert main(["map", "--tyre", "straight_tangent", *grid, "--stable-only", "--refine",
                 "0.01", "--out", str(tmp_path)]) == 0
    written = {Path(p).name for p in capsys.readouterr().out.split()}
    assert written == {"map_straight_tangent_stable.npz", "map_straight_tangent_stable.csv",
                       "map_straight_tangent_boundary.csv",
                       "map_straight_tangent_stable_25ms.png"}
    with open(tmp_path / "map_straight_tangent_boundary.csv") as handle:
        rows = list(csv.DictReader(handle))
    assert len(rows) == len(document["boundary"]["x"]) > 0
    assert {row["along"] for row in rows} <= {"x", "y"}


@pytest.mark.parametrize("options, message", [
    (["--threads", "0"], "--threads 0: must be a positive integer"),
    (["--refine", "0.01"], "--refine 0.01: needs --stable-only"),
    (["--stable-only", "--refine", "2"], "--refine 2: needs --stable-only and 0 < FRACTION"),
])
def test_cli_option_errors(capsys, options, message):
    code = main(["map", "--tyre", "straight_tangent", "--x", "axle.caster_deg=-20:20:5",
                 "--y", "axle.yaw_stiffness=0:5e4:5", *options])
    err = capsys.readouterr().err
    assert code == 2 and err.startswith(f"shimmy-drake: error: {message}")
    assert err.count("\n") == 1


def test_map_csv_holds_the_map(tmp_path):
    """The vectorised CSV writer: every row's numbers equal the map's to its 12 digits."""
    from shimmy_drake.commands.maps import write_map

    system = load_system("collins_18x5.5_775lb")
    model = build_front_axle(system, "stretched_string")
    m = stability_map(model, ("speed", np.linspace(1.0, 30.0, 9)),
                      ("machine.trail", np.linspace(0.05, 0.3, 7)))
    write_map(m, system, tmp_path)
    with open(tmp_path / "map_stretched_string.csv") as handle:
        rows = list(csv.DictReader(handle))
    assert len(rows) == m.max_real.size
    for k, (s, j, i) in enumerate(np.ndindex(m.max_real.shape)):
        row = rows[k]
        assert float(row["machine.trail"]) == pytest.approx(m.y_values[j], rel=1e-11)
        assert float(row["speed"]) == pytest.approx(m.x_values[i], rel=1e-11)
        assert float(row["max_real_1_s"]) == pytest.approx(m.max_real[s, j, i], rel=1e-11)
        ratio = m.amplitude_ratio[s, j, i]
        assert (row["amplitude_ratio"] == "nan" if np.isnan(ratio)
                else float(row["amplitude_ratio"]) == pytest.approx(ratio, rel=1e-11))
        assert row["stable"] == str(bool(m.max_real[s, j, i] < 0.0))
