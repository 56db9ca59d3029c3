"""Eigenvalues and eigenvectors of the truck front axle (thesis ch. 5, figs 5.1-5.12).

    python examples/truck_modes.py [OUT_DIR] [--quick]

figs 5.1-5.4: frequency, damping, amplitude ratio and phase of both suspension modes
against caster, yaw stiffness, lateral stiffness and speed; figs 5.5-5.7: unstable areas
over pairs of them at 5 and 25 m/s; figs 5.8-5.10: frequency of the least damped mode with
its switches; figs 5.11-5.12: the rigid ring's modes against caster at two yaw stiffnesses.
"""

import sys
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from shimmy_drake import build_front_axle, load_system, with_values
from shimmy_drake.analysis.maps import least_damped_map, stability_map
from shimmy_drake.analysis.sweep import parameter_sweep
from shimmy_drake.io.output import save_figure
from shimmy_drake.plots.maps import (
    design_point,
    plot_least_damped,
    plot_mode_tracks,
    plot_unstable_areas,
)
from shimmy_drake.tyres import tyre_names

# --quick (the example test): the same figures on coarser grids.
QUICK = "--quick" in sys.argv[1:]
POINTS, MAP_POINTS = (31, 21) if QUICK else (121, 81)
CASTER = ("axle.caster_deg", np.linspace(-20.0, 20.0, POINTS))
YAW = ("axle.yaw_stiffness", np.linspace(2.0e4, 2.5e5, POINTS))
LATERAL = ("axle.lateral_stiffness", np.linspace(1.0e6, 7.0e6, POINTS))
SPEED = ("speed", np.linspace(1.0, 40.0, POINTS))


def save(figure, path: Path) -> None:
    print(save_figure(figure, path))
    plt.close(figure)


def main(out: Path) -> None:
    system = load_system("truck")  # tables 5.1 + 5.2, V = 25 m/s
    for figure, axis in (("5_1", CASTER), ("5_2", YAW), ("5_3", LATERAL), ("5_4", SPEED)):
        tracks = {t: parameter_sweep(build_front_axle(system, t), *axis)[1]
                  for t in tyre_names()}
        save(plot_mode_tracks(tracks, axis[0], system.name,
                              None if axis is SPEED else system.speed),
             out / f"fig_{figure}_{axis[0].split('.')[-1]}.png")
    for figure, (x, y) in (("5_5", (CASTER, YAW)), ("5_6", (CASTER, LATERAL)),
                           ("5_7", (LATERAL, YAW))):
        maps = {t: stability_map(build_front_axle(system, t), x, y, [5.0, 25.0])
                for t in tyre_names()}
        save(plot_unstable_areas(maps, system), out / f"fig_{figure}_unstable_areas.png")
    grid = (("axle.caster_deg", np.linspace(-20, 20, MAP_POINTS)),
            ("axle.yaw_stiffness", np.linspace(2.0e4, 2.5e5, MAP_POINTS)))
    for figure, tyre in zip(("5_8", "5_9", "5_10"), tyre_names(), strict=True):
        m = least_damped_map(build_front_axle(system, tyre), *grid)
        save(plot_least_damped(m, system.name, tyre, design_point(system, m)),
             out / f"fig_{figure}_{tyre}.png")
    for figure, yaw in (("5_11", 1.30e5), ("5_12", 1.35e5)):  # fig. 5.12's caption: 1.35e4
        model = build_front_axle(with_values(system, {"axle.yaw_stiffness": yaw}), "rigid_ring")
        tracks = {"rigid_ring": parameter_sweep(model, *CASTER)[1]}
        save(plot_mode_tracks(tracks, CASTER[0], f"{system.name}, c_apsi = {yaw:.3g} N m/rad",
                              system.speed), out / f"fig_{figure}_rigid_ring_caster.png")


if __name__ == "__main__":
    arguments = [a for a in sys.argv[1:] if a != "--quick"]
    main(Path(arguments[0]) if arguments else Path("shimmy-out"))
