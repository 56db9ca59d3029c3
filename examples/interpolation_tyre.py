"""Blundell's Interpolation tyre model (sec. 5.8 (i)): a measured characteristic table drives
the shimmy of the passenger car front axle.

    python examples/interpolation_tyre.py [OUT_DIR]

The shipped table ``passenger_car_table`` (synthetic: sampled from the shipped Magic Formula
file at Blundell's loads, see examples/data/make_synthetic_data.py) is drawn at 200-800 kg
and put inside the straight tangent tyre at 400 kg (``tyre.slip_law: table``), on the axle
with the dampers of figs 4.10-4.11, whose critical speed is then about 44.5 m/s. Beyond it,
at 50 m/s, the linear law with the table's slopes at zero slip (the same eigenvalues) lets
the shimmy grow; the table's saturation holds it back.
"""

import sys
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
from pydrake.autodiffutils import AutoDiffXd

from shimmy_drake import build_front_axle, load_system
from shimmy_drake.analysis.curves import steady_curves
from shimmy_drake.analysis.sweep import modes_at
from shimmy_drake.io.output import save_figure
from shimmy_drake.nonlinear.simulation import simulate
from shimmy_drake.parameters import with_values
from shimmy_drake.plots.curves import plot_curves

AXLE = ["axle.lateral_damping=460", "axle.yaw_damping=6.8"]  # k_ay, k_apsi, figs 4.10-4.11
TABLE = ["tyre.slip_law=table", "tyre.table_file=passenger_car_table",
         "tyre.vertical_load=3922.66"]  # F_z = 400 kg [N], Blundell's second load
SPEED = 50.0  # V [m/s], beyond the critical speed
START = 0.08  # psi_a(0) [rad]


def table_slopes(model) -> tuple[float, float]:
    """C_Falpha [N/rad] and t_p [m] of the table at zero slip (AutoDiff through it)."""
    force, moment = model.tyre.slip_law.table
    zero = AutoDiffXd(0.0, np.ones(1))
    stiffness = force(zero).derivatives()[0]
    return stiffness, -moment(zero).derivatives()[0] / stiffness


def main(out: Path) -> None:
    curves = steady_curves(load_system("passenger_car_tyre"), "table")
    figure = plot_curves(curves, "Passenger car tyre, characteristic table")
    print(save_figure(figure, out / "curves_table.png"))
    plt.close(figure)

    table = load_system("passenger_car", AXLE + TABLE)
    stiffness, trail = table_slopes(build_front_axle(table, "straight_tangent"))
    print(f"table at 400 kg: C_Falpha = {stiffness:.0f} N/rad, t_p = {trail * 1e3:.2f} mm")
    linear = load_system("passenger_car", AXLE + [f"tyre.cornering_stiffness={stiffness}",
                                                  f"tyre.pneumatic_trail={trail}"])
    figure, axis = plt.subplots(figsize=(9, 4.5))
    for label, system in (("table slip law", table), ("linear law, the table's slopes", linear)):
        model = build_front_axle(system, "straight_tangent")
        at_speed = with_values(system, {"speed": SPEED})
        growth = modes_at(model, SPEED, at_speed).eigenvalues.real.max()
        run = simulate(model, duration=2.0, initial={"psi_a": START}, accuracy=1e-5,
                       samples=2001, system=at_speed)
        peak = np.abs(run.states["psi_a"][run.time > 1.5]).max()
        print(f"{label}: largest real part {growth:.3f} 1/s; |psi_a| over the last 0.5 s "
              f"{peak:.4f} rad")
        axis.plot(run.time, np.degrees(run.states["psi_a"]), linewidth=0.8, label=label)
    axis.set_xlabel("time [s]")
    axis.set_ylabel("steering angle psi_a [deg]")
    axis.set_title(f"{table.name}\nstraight tangent tyre, table at 400 kg against its "
                   f"linearization, V = {SPEED:g} m/s")
    axis.grid(True, alpha=0.3)
    axis.legend(fontsize="small")
    print(save_figure(figure, out / "table_tyre_shimmy.png"))
    plt.close(figure)


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path("shimmy-out"))
