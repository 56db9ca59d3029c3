"""The freely castered wheel of Collins (1971): V-L stability maps of the point contact and
stretched string theories for the 18x5.5 tyre at 775 and 3100 lb (figs 3, 5, 6, 7).

    python examples/collins_castered_wheel.py [OUT_DIR] [--quick]

fig. 3: point contact boundaries of a structurally rigid machine (C_D = mu_1 = 0) as c_L and
c_1 are added; fig. 5: stretched string amplitude-ratio contours by Smiley's truncation,
with the exact-delay boundary (eq. 20) dashed; fig. 6: point contact amplitude ratios;
fig. 7: the frequency along the boundaries.
"""

import sys
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from shimmy_drake import build_front_axle, load_system, with_values
from shimmy_drake.analysis.castered import (
    boundary_crossings,
    exact_boundary_points,
    smiley_map,
)
from shimmy_drake.analysis.maps import stability_map
from shimmy_drake.io.output import save_figure
from shimmy_drake.plots.maps import design_point, plot_amplitude_ratio

# --quick (the example test): the same figures on coarser grids.
QUICK = "--quick" in sys.argv[1:]
POINTS = 31 if QUICK else 121
TRAIL = ("machine.trail", np.linspace(0.01, 0.6, POINTS))  # [m], 0.4-24 in.
SPEED = ("speed", np.linspace(1.0, 60.0, POINTS))  # [m/s]
LOADS = ("775lb", "3100lb")


def save(figure, path: Path) -> None:
    print(save_figure(figure, path))
    plt.close(figure)


def figure_3(out: Path) -> None:
    system = load_system("collins_18x5.5_775lb")
    rigid = {"machine.pivot_damping": 0.0, "tyre.torsional_stiffness": 0.0}
    cases = {"a) c, k_1": {"tyre.lateral_damping": 0.0, "tyre.time_constant": 0.0,
                           "tyre.time_constant_per_speed": 0.0},
             "b) + c_L": {"tyre.time_constant": 0.0, "tyre.time_constant_per_speed": 0.0},
             "c) + c_1": {"tyre.lateral_damping": 0.0},
             "d) + c_L and c_1": {}}
    figure, axes = plt.subplots(1, 4, figsize=(18, 4.5), sharey=True)
    for axis, (label, values) in zip(axes, cases.items(), strict=True):
        model = build_front_axle(with_values(system, {**rigid, **values}), "point_contact")
        m = stability_map(model, TRAIL, SPEED)
        axis.contourf(m.x_values, m.y_values, (~m.stable[0]).astype(float), levels=[0.5, 1.5],
                      colors=["0.7"])
        axis.set_title(label)
        axis.set_xlabel("trail L [m]")
    axes[0].set_ylabel("speed V [m/s]")
    figure.suptitle(f"{system.name}: point contact, C_D = mu_1 = 0 (grey: unstable)")
    save(figure, out / "fig_3_point_contact_parameters.png")


def figures_5_to_7(out: Path) -> None:
    frequency_figure, frequency_axes = plt.subplots(1, 2, figsize=(13, 5))
    for load, axis in zip(LOADS, frequency_axes, strict=True):
        system = load_system(f"collins_18x5.5_{load}")
        smiley, discarded = smiley_map(system, TRAIL, SPEED)
        print(f"{load}: Smiley's false positive root discarded at {discarded} grid points")
        approximate = boundary_crossings(smiley.amplitude_ratio[0], smiley.frequency_hz[0],
                                         TRAIL[1], SPEED[1])
        # seeds for the exact boundary from a tenth-order Pade model, refined by eq. 20
        fine = stability_map(build_front_axle(with_values(system, {"tyre.pade_order": 10}),
                                              "stretched_string"), TRAIL, SPEED)
        seeds = boundary_crossings(fine.amplitude_ratio[0], fine.frequency_hz[0], TRAIL[1],
                                   SPEED[1])
        exact = exact_boundary_points(system, seeds)
        print(f"{load}: exact boundary at {len(exact)} of {len(seeds)} points")
        boundary = (np.array([p[0] for p in exact]), np.array([p[1] for p in exact]))
        save(plot_amplitude_ratio(smiley, f"{system.name}, Smiley (fig. 5)", 0, boundary,
                                  "exact delay, eq. 20"),
             out / f"fig_5_stretched_string_{load}.png")
        point = stability_map(build_front_axle(system, "point_contact"), TRAIL, SPEED)
        save(plot_amplitude_ratio(point, f"{system.name} (fig. 6)",
                                  design=design_point(system, point)),
             out / f"fig_6_point_contact_{load}.png")
        point_crossings = boundary_crossings(point.amplitude_ratio[0], point.frequency_hz[0],
                                             TRAIL[1], SPEED[1])
        for points, marker, label in ((approximate, "o", "stretched string, Smiley"),
                                      (exact, "x", "stretched string, exact delay"),
                                      (point_crossings, "s", "point contact")):
            if points:
                axis.plot([p[0] for p in points], [p[2] for p in points], marker,
                          markersize=3, linestyle="none", label=label)
        axis.set_xlabel("trail L [m]")
        axis.set_ylabel("frequency on the stability boundary [Hz]")
        axis.set_title(system.name)
        axis.grid(True, alpha=0.3)
        axis.legend(fontsize="small")
    frequency_figure.suptitle("Frequency along the stability boundary (fig. 7)")
    save(frequency_figure, out / "fig_7_boundary_frequency.png")


def main(out: Path) -> None:
    figure_3(out)
    figures_5_to_7(out)


if __name__ == "__main__":
    arguments = [a for a in sys.argv[1:] if a != "--quick"]
    main(Path(arguments[0]) if arguments else Path("shimmy-out"))
