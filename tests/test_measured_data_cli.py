"""``compare`` and ``fit`` on the synthetic measurements shipped in examples/data/: the error
tables print, the fit from table C.1's starting values recovers the table 3.1 values the
data were made from, and the fitted system file loads."""

import json
from pathlib import Path

import pytest

from shimmy_drake.cli import main
from shimmy_drake.parameters import load_system, value_of

DATA = Path(__file__).parents[1] / "examples" / "data"
YAW = str(DATA / "yaw_frequency_response.csv")


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def test_compare_prints_the_error_tables_and_writes_plots(capsys, tmp_path):
    code, out, _ = run(capsys, "compare", "--measured", YAW, "--out", str(tmp_path))
    assert code == 0
    assert "| Fy | magnitude | rigid ring |" in out and "V = 92 km/h" in out
    assert (tmp_path / "compare_yaw_92kmh.png").is_file()
    code, out, _ = run(capsys, "compare", "--measured", str(DATA / "side_slip_step.csv"),
                       "--tyre", "straight_tangent", "--json")
    document = json.loads(out)
    assert code == 0 and document["kind"] == "step"
    assert {e["output"] for e in document["errors"]} == {"Fy", "Mz"}


def test_fit_recovers_table_3_1_from_table_c1(capsys, tmp_path):
    code, out, _ = run(capsys, "fit", "--system", "passenger_car_tyre_maurice",
                       "--tyre", "rigid_ring", "--measured", YAW, "--preset", "table_c1",
                       "--out", str(tmp_path))
    assert code == 0 and "(upper bound)" in out
    fitted = load_system(tmp_path / "fitted_rigid_ring.yaml")
    truth = load_system("passenger_car_tyre")  # table 3.1: what the data were made from
    for key in ("tyre.half_contact_length", "tyre.belt.lateral_stiffness",
                "tyre.belt.yaw_stiffness", "tyre.belt.yaw_inertia", "tyre.belt.spin_inertia",
                "rim.yaw_inertia", "rim.spin_inertia", "tyre.belt.mass", "rim.mass"):
        assert value_of(fitted, key) == pytest.approx(value_of(truth, key), rel=0.05), key
    assert (tmp_path / "fit_rigid_ring_yaw_59kmh.png").is_file()


def test_fit_json_and_errors(capsys):
    code, out, _ = run(capsys, "fit", "--tyre", "straight_tangent", "--measured", YAW,
                       "--free", "tyre.relaxation_length=0.5:1.5", "--json")
    document = json.loads(out)
    assert code == 0 and document["parameters"][0]["keys"] == ["tyre.relaxation_length"]
    code, _, err = run(capsys, "fit", "--tyre", "rigid_ring", "--measured", YAW,
                       "--free", "tyre.belt.mass=x")
    assert code == 2 and "expected LOWER:UPPER" in err
    code, _, err = run(capsys, "fit", "--tyre", "rigid_ring", "--measured", YAW)
    assert code == 2 and "no free parameter" in err
    code, _, err = run(capsys, "compare", "--measured", "no_such.csv")
    assert code == 2 and "no_such.csv: cannot be read" in err
