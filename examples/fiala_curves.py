"""Steady-state Fiala curves on the flat-bed rig at Blundell's loads (Blundell and Harty,
sec. 5.8: 200-800 kg, slip -10..+10 deg), for the passenger car tyre of thesis table 3.1.

    python examples/fiala_curves.py [OUT_DIR]
"""

import sys
from pathlib import Path

import matplotlib.pyplot as plt

from shimmy_drake import load_system
from shimmy_drake.analysis.curves import steady_curves
from shimmy_drake.io.output import save_figure
from shimmy_drake.plots.curves import plot_curves


def main(out: Path) -> None:
    system = load_system("passenger_car_tyre", ["tyre.friction_coefficient=0.9"])
    curves = steady_curves(system, "fiala")
    for load, force in zip(curves.loads_kg, curves.lateral_force, strict=True):
        print(f"{load:5.0f} kg: F_y(10 deg) = {force[-1]:8.1f} N")
    figure = plot_curves(curves, system.name)
    print(save_figure(figure, out / "curves_fiala.png"))
    plt.close(figure)


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path("shimmy-out"))
