"""Branches started from a simulated cycle (nonlinear/cycle_start.py) on the Hopf normal
form (tests/normal_form.py), simulated by Drake's own Simulator: the converged cycle and the
branches from it against the closed forms r^2 = mu / -a (supercritical), the outer root of
mu + a r^2 + b r^4 = 0 (subcritical with a quintic term), T = 2 pi / omega and the fold at
mu = a^2 / (4 b)."""

import math

import numpy as np
import pytest
from normal_form import HopfNormalForm_, normal_form_field
from pydrake.systems.analysis import Simulator

from shimmy_drake.errors import ShimmyError
from shimmy_drake.nonlinear.continuation import continue_branch
from shimmy_drake.nonlinear.cycle_start import branches_from_cycle, cycle_from_simulation


def drake_run(omega, a, b, mu, x0, duration, samples=2001):
    """(time, states (2, samples)) of the normal form from (x0, 0) in Drake's Simulator
    (its default RK3 integrator at accuracy 1e-6: a coarse record, as a user's run)."""
    system = HopfNormalForm_[None](omega, a, b, 0.0)
    simulator = Simulator(system)
    context = simulator.get_mutable_context()
    context.get_mutable_numeric_parameter(0).SetFromVector([mu, a])
    context.SetContinuousState([x0, 0.0])
    simulator.get_mutable_integrator().set_target_accuracy(1e-6)
    time = np.linspace(0.0, duration, samples)
    states = []
    for t in time:
        simulator.AdvanceTo(t)
        states.append(context.get_continuous_state_vector().CopyToVector())
    return time, np.array(states).T


def test_a_simulated_stable_cycle_converges_to_the_closed_form_and_continues():
    omega, a, mu = 2.0, -1.5, 0.3
    r = math.sqrt(mu / -a)
    # 20 s from r = 0.05: the record's last radius is still 1e-4 away from the cycle
    time, states = drake_run(omega, a, 0.0, mu, 0.05, 20.0)
    assert abs(np.hypot(*states[:, -1]) - r) > 1e-5
    field = normal_form_field(omega, a)
    cycle = cycle_from_simulation(field, mu, time, states, section="x")
    assert cycle.amplitudes["x"] == pytest.approx(r, rel=1e-7)
    assert np.hypot(*cycle.state) == pytest.approx(r, rel=1e-7)
    assert cycle.period == pytest.approx(2 * math.pi / omega, rel=1e-9)
    assert cycle.stable
    up, down = branches_from_cycle(field, cycle, (0.0, 1.0), 0.3, 0.2)
    for branch in (up, down):
        continue_branch(field, branch, steps=3, ds_max=0.5)
        for c in branch.cycles:
            assert c.amplitudes["x"] == pytest.approx(math.sqrt(c.value / -a), rel=1e-6)
            assert c.period == pytest.approx(2 * math.pi / omega, rel=1e-9)
    assert up.cycles[-1].value > mu + 0.05 and down.cycles[-1].value < mu - 0.05


def test_the_large_cycle_of_the_bistable_range_leads_down_to_the_fold():
    """mu = -0.05: the equilibrium is stable, and a large kick settles on the outer cycle
    r^2 = (a + sqrt(a^2 - 4 b mu)) / (2 |b|); its branch down in mu folds at a^2 / (4 b)."""
    omega, a, b, mu = 3.0, 0.8, -1.3, -0.05
    time, states = drake_run(omega, a, b, mu, 1.0, 16.0)
    field = normal_form_field(omega, a, b)
    cycle = cycle_from_simulation(field, mu, time, states)
    r2 = (a + math.sqrt(a * a - 4 * b * mu)) / (2 * -b)
    assert cycle.amplitudes["x"] ** 2 == pytest.approx(r2, rel=1e-7)
    assert cycle.period == pytest.approx(2 * math.pi / omega, rel=1e-9)
    _, down = branches_from_cycle(field, cycle, (-0.5, 0.5), 0.3, 0.1)
    continue_branch(field, down, steps=12, ds_max=0.3, until_fold=True)
    (fold,) = down.folds
    assert fold.value == pytest.approx(a * a / (4 * b), abs=1e-5)


def test_a_simulation_that_decays_is_refused():
    time, states = drake_run(2.0, -1.5, 0.0, -1.0, 0.2, 20.0)
    with pytest.raises(ShimmyError, match="decayed to the equilibrium"):
        cycle_from_simulation(normal_form_field(2.0, -1.5), -1.0, time, states)


def test_a_record_too_short_for_two_periods_is_refused():
    time, states = drake_run(2.0, -1.5, 0.0, 0.3, 0.4, 5.0)  # 0.8 periods in its last half
    with pytest.raises(ShimmyError, match="simulate more periods"):
        cycle_from_simulation(normal_form_field(2.0, -1.5), 0.3, time, states)


def test_a_branch_from_a_simulation_resumes_from_json_and_is_documented():
    import json

    from shimmy_drake.commands.bifurcation import document
    from shimmy_drake.nonlinear.branch_state import branch_data, branch_from

    omega, a, mu = 2.0, -1.5, 0.3
    time, states = drake_run(omega, a, 0.0, mu, 0.05, 20.0)
    field = normal_form_field(omega, a)
    up, _ = branches_from_cycle(field, cycle_from_simulation(field, mu, time, states),
                                (0.0, 1.0), 0.3, 0.2)
    continue_branch(field, up, steps=1, ds_max=0.5)
    resumed = branch_from(json.loads(json.dumps(branch_data(up))))
    assert resumed.hopf is None and np.allclose(resumed.centre, 0.0)
    continue_branch(field, resumed, steps=2, ds_max=0.5)
    values = [c.value for c in resumed.cycles]
    assert len(values) == 4 and values == sorted(values)
    for c in resumed.cycles:
        assert c.amplitudes["x"] == pytest.approx(math.sqrt(c.value / -a), rel=1e-6)
    item = document({"key": "mu", "grid": np.array([0.0, 1.0]), "stable": [False, False],
                     "hopf": [], "branches": [resumed]})["branches"][0]
    assert (item["start"], item["hopf"]) == ("simulation", None)
