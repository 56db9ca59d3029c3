"""Frequency responses of the three tyre models on the rig (thesis figs 3.6-3.11): side slip
and turn slip at 92 km/h, pure yaw at 25, 59 and 92 km/h, the overturning moment to yaw.

    python examples/tyre_rig_bode.py [OUT_DIR]
"""

import sys
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from shimmy_drake import load_system
from shimmy_drake.commands.rig import THESIS_BODE_SPEEDS, bode_responses, write_bode
from shimmy_drake.io.output import save_figure
from shimmy_drake.plots.rig import plot_output_over_speeds
from shimmy_drake.tyres import tyre_names


def main(out: Path) -> None:
    system = load_system("passenger_car_tyre")  # table 3.1
    frequency_hz = np.geomspace(0.1, 100.0, 400)
    fast = THESIS_BODE_SPEEDS[-1]
    cases = {"side_slip": [fast], "yaw": list(THESIS_BODE_SPEEDS), "turn_slip": [fast]}
    for name, speeds in cases.items():
        by_speed = {v: bode_responses(system, tyre_names(), name, v, frequency_hz)
                    for v in speeds}
        for path in write_bode(by_speed, system, out):
            print(path)
        if name == "yaw":  # fig. 3.11
            figure = plot_output_over_speeds({v: r for v, (r, _) in by_speed.items()}, "Mx",
                                             system.name)
            print(save_figure(figure, out / "bode_yaw_Mx_speeds.png"))
            plt.close(figure)


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path("shimmy-out"))
