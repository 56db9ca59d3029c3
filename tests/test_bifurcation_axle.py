"""Continuation on the front axle diagram, against independent sources: the linear
critical-speed machinery (analysis/sweep.py), the normal form's leading-order amplitude,
Drake's Simulator started on the cycle, and the grid stability map."""

import json
import math
from pathlib import Path

import jsonschema
import numpy as np
import pytest

from shimmy_drake.analysis.maps import stability_map
from shimmy_drake.analysis.sweep import critical_speeds
from shimmy_drake.commands.bifurcation import document
from shimmy_drake.diagrams import build_front_axle
from shimmy_drake.nonlinear.continuation import continue_branch, start_branch
from shimmy_drake.nonlinear.hopf import hopf_points
from shimmy_drake.nonlinear.simulation import simulate
from shimmy_drake.nonlinear.two_parameter import hopf_curve
from shimmy_drake.nonlinear.vector_field import axle_vector_field
from shimmy_drake.parameters import load_system, with_values

# examples/truck_limit_cycles.py: Fiala law (mu = 0.9, F_z = 3550 kg) and light damping.
TRUCK = ["tyre.slip_law=fiala", "tyre.vertical_load=34814", "tyre.friction_coefficient=0.9",
         "axle.lateral_damping=500", "axle.yaw_damping=10"]
CAR = ["tyre.slip_law=magic_formula", "tyre.tir_file=passenger_car_mf52",
       "tyre.vertical_load=4000", "axle.lateral_damping=460", "axle.yaw_damping=6.8"]


@pytest.fixture(scope="module")
def truck():
    return build_front_axle(load_system("truck", TRUCK))


@pytest.fixture(scope="module")
def truck_branch(truck):
    field = axle_vector_field(truck, "speed")
    (hopf,) = hopf_points(field, np.linspace(5.0, 40.0, 8))
    branch = start_branch(field, hopf, (5.0, 40.0), 0.1 / (2 * abs(hopf.eigenvector[1])),
                          0.02)
    return continue_branch(field, branch, steps=4, ds_max=0.3)


@pytest.mark.parametrize(("name", "settings"), [("truck", TRUCK), ("passenger_car", CAR)])
def test_hopf_points_are_the_linear_critical_speeds(name, settings):
    model = build_front_axle(load_system(name, settings))
    expected = critical_speeds(model, np.linspace(1.0, 60.0, 60))
    found = hopf_points(axle_vector_field(model, "speed"), np.linspace(1.0, 60.0, 12))
    assert [h.value for h in found] == pytest.approx([c.speed for c in expected], abs=1e-8)
    for h, c in zip(found, expected, strict=True):
        assert h.frequency_hz == pytest.approx(c.frequency_hz, rel=1e-8)
        assert (h.crossing > 0) == (not c.stable_above)


def test_cycles_leave_the_hopf_point_at_its_period_and_normal_form_amplitude(truck_branch):
    hopf, first = truck_branch.hopf, truck_branch.cycles[0]
    assert hopf.period == pytest.approx(2 * math.pi / hopf.omega)
    assert first.period == pytest.approx(hopf.period, rel=1e-4)
    # Fiala's |alpha| alpha term: rho = Re(lambda) / (-a_2), psi_a = 2 rho |q_psi|.
    rho = hopf.crossing * (first.value - hopf.value) / (-hopf.quadratic * hopf.omega)
    assert first.amplitudes["psi_a"] == pytest.approx(2 * rho * abs(hopf.eigenvector[1]),
                                                      rel=0.05)
    amplitudes = [c.amplitudes["psi_a"] for c in truck_branch.cycles]
    assert all(b > a for a, b in zip(amplitudes, amplitudes[1:], strict=False))


def test_trivial_floquet_multiplier_is_one_and_the_cycles_are_stable(truck_branch):
    for cycle in truck_branch.cycles:
        assert abs(cycle.trivial_multiplier - 1.0) < 1e-6
        assert cycle.stable  # supercritical: a_2 < 0
    assert truck_branch.hopf.criticality == "supercritical"


def test_cycle_is_a_periodic_solution_of_drakes_simulator(truck, truck_branch):
    """Drake's Simulator (its own integrator) from the cycle's start state returns there
    after each period, with the cycle's amplitude."""
    cycle = truck_branch.cycles[-1]
    periods = 2
    system = with_values(truck.system, {"speed": cycle.value})
    transient = simulate(truck, duration=periods * cycle.period, system=system,
                         initial=dict(zip(truck.state_names, cycle.state, strict=True)),
                         integrator="runge_kutta5", accuracy=1e-10,
                         samples=periods * 400 + 1)
    psi = transient.states["psi_a"]
    last = transient.time >= (periods - 1) * cycle.period - 1e-12
    assert 0.5 * (psi[last].max() - psi[last].min()) == pytest.approx(
        cycle.amplitudes["psi_a"], rel=1e-4)
    end = np.array([transient.states[n][-1] for n in truck.state_names])
    scale = np.array([cycle.amplitudes[n] for n in truck.state_names])
    np.testing.assert_allclose(end / scale, cycle.state / scale, atol=1e-4)


def test_two_parameter_hopf_curve_lies_on_the_grid_maps_boundary(truck):
    keys, bounds = ("speed", "axle.caster_deg"), [(5.0, 40.0), (1.0, 6.0)]
    field = axle_vector_field(truck, keys)
    (hopf,) = hopf_points(axle_vector_field(truck, "speed"), np.linspace(5.0, 40.0, 8))
    curve = hopf_curve(field, keys, (hopf.value, 3.5), bounds, steps=12, ds=0.1)
    speeds, casters = np.linspace(*bounds[0], 12), np.linspace(*bounds[1], 10)
    grid = stability_map(truck, ("speed", speeds), ("axle.caster_deg", casters))
    stable = grid.stable[0]  # (caster, speed)
    dense = np.concatenate([np.linspace(a, b, 50) for a, b in
                            zip(curve.points[:-1], curve.points[1:], strict=True)])
    boundary = 0
    for j in range(len(casters) - 1):
        for i in range(len(speeds) - 1):
            corners = stable[j:j + 2, i:i + 2]
            if corners.all() or not corners.any():
                continue
            boundary += 1
            inside = ((dense[:, 0] >= speeds[i]) & (dense[:, 0] <= speeds[i + 1])
                      & (dense[:, 1] >= casters[j]) & (dense[:, 1] <= casters[j + 1]))
            assert inside.any(), f"boundary cell at V {speeds[i]:.3g}, eps {casters[j]:.3g}"
    assert boundary >= len(casters) - 1


def test_json_document_follows_the_contract(truck_branch):
    grid = np.linspace(5.0, 40.0, 8)
    result = {"key": "speed", "grid": grid, "stable": [v < truck_branch.hopf.value for v in grid],
              "hopf": [truck_branch.hopf], "branches": [truck_branch]}
    doc = json.loads(json.dumps(document(result)))
    schema = json.loads((Path(__file__).parent / "contract" /
                         "bifurcation.schema.json").read_text())
    jsonschema.validate(doc, schema)
    assert doc["hopf"][0]["criticality"] == "supercritical"
    assert doc["branches"][0]["amplitude"]["psi_a"] == [
        c.amplitudes["psi_a"] for c in truck_branch.cycles]
    assert doc["folds"] == []


def test_grid_map_follows_kingpin_friction_like_the_vector_field():
    """The map's state matrices along axle.kingpin_friction (linear damping M_f / w) give
    the same largest real part as the diagram's own Jacobian."""
    model = build_front_axle(load_system("passenger_car", CAR + [
        "axle.kingpin_friction=2", "axle.kingpin_friction_width=0.5"]))
    speeds, frictions = np.array([20.0, 40.0]), np.array([0.5, 2.0])
    grid = stability_map(model, ("speed", speeds), ("axle.kingpin_friction", frictions))
    field = axle_vector_field(model, ("speed", "axle.kingpin_friction"))
    for j, friction in enumerate(frictions):
        for i, speed in enumerate(speeds):
            A = field.jacobian(np.zeros(field.size), (speed, friction))[1]
            assert grid.max_real[0, j, i] == pytest.approx(
                np.max(np.linalg.eigvals(A).real), rel=1e-9, abs=1e-9)
