"""Campbell diagram of the Pirelli flexible ring tyre (La Paglia et al. fig. 5): the radial
natural frequencies of n = 1..4 against the angular speed, forward and backward waves.

    python examples/ring_campbell.py [OUT_DIR]
"""

import sys
from pathlib import Path

import numpy as np

from shimmy_drake import load_system
from shimmy_drake.analysis.ring_modes import campbell
from shimmy_drake.commands.ring import write_campbell


def main(out: Path) -> None:
    system = load_system("flexible_ring_pirelli")
    speeds = np.union1d(np.linspace(0.0, 100.0, 51), [system.angular_speed])
    diagram = campbell(system, speeds)
    at = int(np.flatnonzero(speeds == system.angular_speed)[0])
    print(f"n   rest [Hz]   at {diagram.speeds_rad_s[at]:g} rad/s: forward / backward [Hz]")
    for i, n in enumerate(diagram.orders):
        print(f"{n}   {diagram.forward_hz[i, 0]:8.2f}   "
              f"{diagram.forward_hz[i, at]:8.2f} / {diagram.backward_hz[i, at]:8.2f}")
    for path in write_campbell(diagram, out):
        print(path)


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path("shimmy-out"))
