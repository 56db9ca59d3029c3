"""Step responses of the three tyre models on the rig at 5 cm/s (thesis figs 3.1, 3.3, 3.4).

    python examples/tyre_rig_steps.py [OUT_DIR] [--quick]
"""

import sys
from pathlib import Path

import numpy as np

from shimmy_drake import load_system
from shimmy_drake.commands.rig import THESIS_STEP_SPEED, step_responses, write_steps
from shimmy_drake.io.rig_inputs import INPUTS
from shimmy_drake.tyres import tyre_names

FIGURES = {"side_slip": "3.1", "yaw": "3.3", "turn_slip": "3.4"}
# --quick (the example test): the first 0.5 m of rolling instead of 2 m.
QUICK = "--quick" in sys.argv[1:]
DISTANCE = 0.5 if QUICK else 2.0  # [m]


def main(out: Path) -> None:
    system = load_system("passenger_car_tyre")  # table 3.1
    for name in INPUTS:
        responses = step_responses(system, tyre_names(), name, amplitude=np.radians(1.0),
                                   speed=THESIS_STEP_SPEED, distance=DISTANCE,
                                   samples=int(1000 * DISTANCE) + 1)
        print(f"fig. {FIGURES[name]}: step in {name}")
        for response in responses:
            F_y, _, M_z = response.loads[:, -1]
            print(f"  {response.tyre:17s} F_y({DISTANCE:g} m) = {F_y:9.2f} N   "
                  f"M_z({DISTANCE:g} m) = {M_z:8.3f} N m")
        for path in write_steps(responses, system, out):
            print(" ", path)


if __name__ == "__main__":
    arguments = [a for a in sys.argv[1:] if a != "--quick"]
    main(Path(arguments[0]) if arguments else Path("shimmy-out"))
