"""Stability maps of the passenger car front axle (thesis sec. 4.3-4.6, figs 4.4-4.16).

    python examples/passenger_car_maps.py [OUT_DIR] [--quick]

fig. 4.7 (with figs 4.4-4.5's Hurwitz boundaries): largest real part, straight tangent,
V = 25 m/s; figs 4.8-4.9: unstable areas of the Von Schlippe and rigid ring models at
several speeds; figs 4.10-4.16: unstable areas before (grey) and after (hatched) one change.
"""

import sys
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from shimmy_drake import build_front_axle, load_system, with_values
from shimmy_drake.analysis.maps import stability_map
from shimmy_drake.io.output import save_figure
from shimmy_drake.plots.maps import plot_max_real, plot_unstable_areas
from shimmy_drake.tyres import tyre_names

# --quick (the example test): the same figures on coarser grids.
QUICK = "--quick" in sys.argv[1:]
POINTS = 41 if QUICK else 161
CASTER = ("axle.caster_deg", np.linspace(-20.0, 20.0, POINTS))
YAW = ("axle.yaw_stiffness", np.linspace(0.0, 5.0e4, POINTS))
# figs 4.10-4.16: (figure, key, changed value, tyre models)
CHANGES = [
    ("4.10", "axle.lateral_damping", 460.0, None),
    ("4.11", "axle.yaw_damping", 6.8, None),
    ("4.12", "axle.steering_axis_offset", 0.0311, None),
    ("4.13", "rim.cg_offset", 0.03, None),
    ("4.14", "tyre.cornering_stiffness", 134000.0, None),
    ("4.15", "tyre.pneumatic_trail", 0.06, None),
    ("4.16", "tyre.turn_slip_moment_stiffness", 354.0, ["rigid_ring"]),
]


def save(figure, path: Path) -> None:
    print(save_figure(figure, path))
    plt.close(figure)


def maps(system, tyres, speeds=(25.0,)):
    return {t: stability_map(build_front_axle(system, t), CASTER, YAW, list(speeds))
            for t in tyres}


def main(out: Path) -> None:
    system = load_system("passenger_car")  # tables 3.1 + 4.1, k = n = q = 0
    save(plot_max_real(maps(system, ["straight_tangent"])["straight_tangent"], system),
         out / "fig_4_7_straight_tangent_max_real.png")
    for figure, tyre in (("4_8", "von_schlippe"), ("4_9", "rigid_ring")):
        save(plot_unstable_areas(maps(system, [tyre], (5.0, 15.0, 25.0, 40.0)), system),
             out / f"fig_{figure}_{tyre}_speeds.png")
    base = maps(system, tyre_names())
    for figure, key, value, tyres in CHANGES:
        chosen = tyres or tyre_names()
        changed = maps(with_values(system, {key: value}), chosen)
        save(plot_unstable_areas({t: base[t] for t in chosen}, system, changed,
                                 f"{key} = {value:g}"),
             out / f"fig_{figure.replace('.', '_')}_{key.split('.')[-1]}.png")


if __name__ == "__main__":
    arguments = [a for a in sys.argv[1:] if a != "--quick"]
    main(Path(arguments[0]) if arguments else Path("shimmy-out"))
