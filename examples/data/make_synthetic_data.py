"""Regenerate the synthetic measurements of examples/data/ and the shipped characteristic
table, deterministically (seeded noise):

    python examples/data/make_synthetic_data.py

None of these is a measurement: the thesis's rig data (Higuchi 1997, Maurice 2000) and
Blundell's tables are not public. They stand in for measurements so that `compare` and `fit`
can be run and checked: made by the rigid ring with the table 3.1 parameters (after the
optimization of appendix C), with 2 % relative Gaussian noise on each real and imaginary
part, so that fitting from the
table C.1 starting values (passenger_car_tyre_maurice) should recover table 3.1.

- yaw_frequency_response.csv: pure yaw, F_y and M_z at the mounting point per rad, at 25, 59
  and 92 km/h (figs 3.7-3.9), 60 log-spaced frequencies from 1 to 80 Hz per speed;
- side_slip_step.csv: a 1 deg side slip step at 5 cm/s (sec. 3.2), F_y and M_z over 2 m;
- shimmy_drake/io/data/passenger_car_table.csv: F_y and M_z of the shipped Magic Formula
  file (passenger_car_mf52.tir, its own load-dependent K_y and trail) at Blundell's loads,
  200 to 800 kg, slip angles -10 to +10 deg, no noise.
"""

from pathlib import Path

import numpy as np

from shimmy_drake import load_system
from shimmy_drake.analysis.curves import BLUNDELL_LOADS_KG, steady_curves
from shimmy_drake.analysis.rig_response import OUTPUTS, RigLinearization, step_response
from shimmy_drake.io.measurements import (
    MeasuredResponse,
    StepMeasurement,
    write_frequency_measurement,
    write_step_measurement,
)
from shimmy_drake.io.output import write_text
from shimmy_drake.io.tir import DATA_DIR

HERE = Path(__file__).parent
NOISE = 0.02  # relative standard deviation of the noise, real and imaginary parts [-]
SPEEDS = (25 / 3.6, 59 / 3.6, 92 / 3.6)  # [m/s], figs 3.7-3.9
TABLE_SLIP_DEG = (-10, -8, -6, -4, -3, -2, -1, -0.5, 0, 0.5, 1, 2, 3, 4, 6, 8, 10)


def noisy(values: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Values with NOISE relative Gaussian noise on each real and imaginary part."""
    real = values.real * (1.0 + NOISE * rng.standard_normal(np.shape(values)))
    if not np.iscomplexobj(values):
        return real
    return real + 1j * values.imag * (1.0 + NOISE * rng.standard_normal(np.shape(values)))


def main() -> None:
    rng = np.random.default_rng(2009)
    system = load_system("passenger_car_tyre")
    truth = "rigid ring, passenger_car_tyre (table 3.1)"
    rig = RigLinearization(system, "rigid_ring")
    frequency = np.geomspace(1.0, 80.0, 60)
    responses = []
    for speed in SPEEDS:
        model = rig.response(system, "yaw", speed=speed, frequency_hz=frequency)
        responses.append(MeasuredResponse(speed, frequency, {
            key: noisy(model.response[OUTPUTS.index(key)], rng) for key in ("Fy", "Mz")}))
    print(write_frequency_measurement(
        HERE / "yaw_frequency_response.csv", "yaw", responses,
        f"SYNTHETIC frequency response (examples/data/make_synthetic_data.py): {truth},\n"
        f"mounting load per rad of pure yaw, {100 * NOISE:g} % noise on each real and "
        "imaginary part"))
    step = step_response(system, "rigid_ring", "side_slip", amplitude=np.radians(1.0),
                         speed=0.05, distance=2.0, samples=201)
    measured = StepMeasurement(Path("side_slip_step.csv"), "side_slip", 0.05, step.amplitude,
                               step.distance, {key: noisy(step.loads[OUTPUTS.index(key)], rng)
                                               for key in ("Fy", "Mz")})
    print(write_step_measurement(
        HERE / "side_slip_step.csv", measured,
        f"SYNTHETIC step response (examples/data/make_synthetic_data.py): {truth},\n"
        f"load on the rim after a 1 deg side slip step, {100 * NOISE:g} % noise"))
    curves = steady_curves(system, "magic_formula", BLUNDELL_LOADS_KG, TABLE_SLIP_DEG)
    lines = ["# SYNTHETIC characteristic table (examples/data/make_synthetic_data.py): the",
             "# Magic Formula of passenger_car_mf52.tir (own K_y and trail) at Blundell's loads",
             "slip_angle [deg],vertical_load [kg],Fy [N],Mz [N m]"]
    lines += [f"{slip:g},{load:g},{curves.lateral_force[i, k]:.6g},"
              f"{curves.aligning_moment[i, k]:.6g}"
              for i, load in enumerate(curves.loads_kg) for k, slip in enumerate(curves.slip_deg)]
    print(write_text(DATA_DIR / "passenger_car_table.csv", "\n".join(lines) + "\n"))


if __name__ == "__main__":
    main()
