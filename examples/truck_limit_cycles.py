"""Limit cycles of the truck front axle beyond its critical speed (thesis sec. 4.1): the
straight tangent tyre with Fiala's saturating law (mu = 0.9, F_z = 3550 kg, sec. 5.1) and
light axle damping, so that the linear axle turns unstable at a critical speed in range.

    python examples/truck_limit_cycles.py [OUT_DIR] [--quick]

For each speed the axle runs from a small and from a large steering angle; the peaks of the
last half second bracket the steady oscillation (a bifurcation diagram from simulation).
``--quick`` (the test's) brackets two speeds, one below and one above the critical speed,
over 6 s instead of four speeds over 12 s.
"""

import sys
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from shimmy_drake import build_front_axle, load_system
from shimmy_drake.analysis.sweep import critical_speeds
from shimmy_drake.io.output import save_figure
from shimmy_drake.nonlinear.limit_cycles import bifurcation

SETTINGS = ["tyre.slip_law=fiala", "tyre.vertical_load=34814", "tyre.friction_coefficient=0.9",
            "axle.lateral_damping=500", "axle.yaw_damping=10"]


def main(out: Path, quick: bool = False) -> None:
    system = load_system("truck", SETTINGS)
    model = build_front_axle(system)
    critical = critical_speeds(model, np.linspace(1.0, 40.0, 40))
    print("critical speeds [m/s]:", [round(c.speed, 2) for c in critical])
    speeds = [10.0, 30.0] if quick else [10.0, 16.0, 22.0, 30.0]  # [m/s]
    cycles = bifurcation(model, speeds, small=0.02, large=0.3, duration=6.0 if quick else 12.0)
    figure, axis = plt.subplots(figsize=(8, 5))
    axis.fill_between(speeds, [c.psi_from_below for c in cycles],
                      [c.psi_from_above for c in cycles], color="tab:blue", alpha=0.25,
                      label="bracket: peaks from 0.02 and 0.3 rad starts")
    axis.plot(speeds, [c.amplitude for c in cycles], "o-", label="limit cycle amplitude")
    for c in critical:
        axis.axvline(c.speed, color="black", linestyle="--",
                     label=f"linear critical speed {c.speed:.2f} m/s")
    axis.set_xlabel("forward speed V [m/s]")
    axis.set_ylabel("steady steering amplitude |psi_a| [rad]")
    axis.set_title(f"{system.name}\nstraight tangent tyre, Fiala law: limit cycles")
    axis.grid(True, alpha=0.3)
    axis.legend(fontsize="small")
    for c in cycles:
        print(f"V = {c.speed:5.1f} m/s: |psi_a| {c.psi_from_below:.4f}-{c.psi_from_above:.4f} "
              f"rad, |y_a| {c.y_from_below * 1e3:.2f}-{c.y_from_above * 1e3:.2f} mm")
    print(save_figure(figure, out / "limit_cycles_truck.png"))
    plt.close(figure)


if __name__ == "__main__":
    arguments = [a for a in sys.argv[1:] if a != "--quick"]
    main(Path(arguments[0]) if arguments else Path("shimmy-out"), "--quick" in sys.argv[1:])
