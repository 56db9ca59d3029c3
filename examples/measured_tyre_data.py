"""Measured tyre data (thesis sec. 3.4 and appendix C): the three tyre models against a
frequency and a step response measurement, tables 3.2 and 3.4; then the rigid ring fitted
to the frequency responses from the table C.1 starting values, as appendix C does.

    python examples/measured_tyre_data.py [OUT_DIR]

The measurements in examples/data/ are synthetic (examples/data/make_synthetic_data.py): the
rigid ring with the table 3.1 values, 2 % noise. So the fit should land on table 3.1, which
is table C.1's "adjusted value" column, with the same parameters on their bounds. The same
from the command line:

    shimmy-drake compare --measured examples/data/yaw_frequency_response.csv
    shimmy-drake fit --system passenger_car_tyre_maurice --tyre rigid_ring \\
        --measured examples/data/yaw_frequency_response.csv --preset table_c1
"""

import sys
from pathlib import Path

from shimmy_drake import load_system
from shimmy_drake.analysis.comparison import compare
from shimmy_drake.analysis.identification import fit_parameters
from shimmy_drake.commands.measured import EQUATION_C2, TABLE_C1, write_comparison, write_fit
from shimmy_drake.io.measurements import read_measurement
from shimmy_drake.parameters import value_of

DATA = Path(__file__).parent / "data"


def main(out: Path) -> None:
    system = load_system("passenger_car_tyre")
    for name in ("side_slip_step.csv", "yaw_frequency_response.csv"):
        comparison = compare(system, ["straight_tangent", "von_schlippe", "rigid_ring"],
                             read_measurement(DATA / name))
        print(comparison.table(), "\n")
        for path in write_comparison(comparison, system, out):
            print(path)

    measured = [read_measurement(DATA / "yaw_frequency_response.csv")]
    fit = fit_parameters(load_system("passenger_car_tyre_maurice"), "rigid_ring", measured,
                         TABLE_C1, EQUATION_C2)
    print(fit.table())
    print(f"objective (eq. C.1) {fit.objective_start:.4g} -> {fit.objective_fitted:.4g}")
    print("\nfitted against table 3.1 (the values the data were made from):")
    for parameter in fit.parameters:
        truth = value_of(system, parameter.keys[0])
        print(f"  {parameter.keys[0]:28s} {parameter.fitted:10.4g} {truth:10.4g} "
              f"({100 * (parameter.fitted / truth - 1):+.1f} %)")
    for path in write_fit(fit, measured, out):
        print(path)


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path("shimmy-out"))
