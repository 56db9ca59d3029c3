"""Modes of the passenger car and truck front axles with the straight tangent tyre, and their
suspension modes against forward speed (thesis sec. 4.3 and fig. 5.4).

    python examples/front_axle_modes.py [OUT_DIR]
"""

import sys
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from shimmy_drake import build_front_axle, critical_speeds, load_system, modes_at, speed_sweep
from shimmy_drake.io.output import save_figure
from shimmy_drake.plots.modes import plot_speed_sweep


def main(out: Path) -> None:
    speeds = np.linspace(1.0, 40.0, 79)
    for name in ("passenger_car", "truck"):
        model = build_front_axle(load_system(name), "straight_tangent")
        analysis = modes_at(model)
        print(f"{model.system.name} at V = {model.system.speed:g} m/s: "
              f"{'stable' if analysis.stable else 'unstable'}")
        for mode in analysis.modes:
            print(f"  {mode.kind}: {mode.frequency_hz:.3f} Hz, damping {mode.damping_ratio:.4f},"
                  f" eta {mode.amplitude_ratio:.3f} rad/m, xi {mode.phase_deg:.1f} deg")
        _, tracks = speed_sweep(model, speeds)
        crossings = critical_speeds(model, speeds, tracks)
        print("  suspension mode damping crosses zero at:",
              [f"{c.speed:.2f} m/s (mode {c.mode})" for c in crossings] or "none")
        figure = plot_speed_sweep({"straight_tangent": tracks}, model.system.name)
        print(save_figure(figure, out / f"{name}_speed_sweep.png"))
        plt.close(figure)


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path("shimmy-out"))
