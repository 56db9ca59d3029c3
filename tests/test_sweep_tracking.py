"""Sweeps that always track: coarse grids, structural keys, the order of the grid, and the
report's wording over the whole range (issue 14)."""

import numpy as np
import pytest

from shimmy_drake import build_front_axle, load_system
from shimmy_drake.analysis.sweep import critical_speeds, modes_at, parameter_sweep
from shimmy_drake.cli import main
from shimmy_drake.commands import analyze as analyze_command


@pytest.mark.parametrize("name", ["passenger_car", "truck"])
def test_coarse_speed_grid_tracks_like_a_fine_one(name):
    """speed = 1:40:5 equals the 1:40:157 sweep (a step of 0.25 m/s) at its five points."""
    model = build_front_axle(load_system(name), "von_schlippe")
    coarse = parameter_sweep(model, "speed", np.linspace(1.0, 40.0, 5))[1]
    fine = parameter_sweep(model, "speed", np.linspace(1.0, 40.0, 157))[1]
    assert np.all(np.isfinite(coarse.eigenvalue))
    np.testing.assert_allclose(coarse.eigenvalue, fine.eigenvalue[::39], rtol=1e-9)


@pytest.mark.parametrize("command", ["sweep --param", "map --y axle.caster_deg=0:5:2 --x"])
def test_structural_keys_are_refused(capsys, command):
    argv = [*command.split(), "tyre.pade_order=1:5:5", "--tyre", "von_schlippe"]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert "tyre.pade_order" in err and "structure" in err and "--set" in err


def test_critical_speeds_do_not_depend_on_the_order_of_the_grid():
    """The truck's Von Schlippe axle changes stability twice below 15 m/s (fig. 5.4); just
    above each critical speed the crossing mode's damping has the sign ``stable_above``
    says, whichever way the grid runs."""
    model = build_front_axle(load_system("truck"), "von_schlippe")
    ascending = critical_speeds(model, np.linspace(1.0, 15.0, 29))
    descending = critical_speeds(model, np.linspace(15.0, 1.0, 29))
    assert len(ascending) == 2
    assert [c.stable_above for c in descending] == [c.stable_above for c in ascending]
    assert [c.speed for c in descending] == pytest.approx([c.speed for c in ascending],
                                                          rel=1e-9)
    for c in ascending:
        above = modes_at(model, c.speed + 1e-3).modes
        crossing = min(above, key=lambda m: abs(m.frequency_hz - c.frequency_hz))
        assert (crossing.damping_ratio > 0) == c.stable_above


def test_report_says_unstable_over_the_whole_range_with_the_end_damping(tmp_path,
                                                                       monkeypatch):
    """The truck with the straight tangent tyre is unstable at every speed of 1-40 m/s
    (fig. 5.4): no critical speed, and the report says so, with the least damped mode's
    damping ratio at both ends, whichever order the speeds are given in."""
    system = load_system("truck")
    model = build_front_axle(system, "straight_tangent")
    speeds = np.linspace(40.0, 1.0, 40)
    assert not any(modes_at(model, v).stable for v in speeds)
    monkeypatch.setattr(analyze_command, "MAP_POINTS", 11)  # the map is not under test
    analyze_command.analyze(system, tmp_path, ["straight_tangent"], speeds)
    report = (tmp_path / "report.md").read_text()
    line = next(x for x in report.splitlines() if x.startswith("- straight tangent"))
    assert "none; unstable over the whole range" in line
    low = min(m.damping_ratio for m in modes_at(model, 1.0).modes)
    high = min(m.damping_ratio for m in modes_at(model, 40.0).modes)
    assert f"{low:.4f} at 1 m/s" in line and f"{high:.4f} at 40 m/s" in line
