"""Transfer inertance of the Pirelli flexible ring tyre between a radial force at 0 deg and
the radial acceleration at 100 deg, at rest and at 67.3 rad/s, with the loss factor
eta = 0.025 (La Paglia et al. fig. 7b).

    python examples/ring_inertance.py [OUT_DIR]
"""

import sys
from pathlib import Path

import numpy as np

from shimmy_drake import load_system
from shimmy_drake.analysis.ring_response import inertance
from shimmy_drake.commands.ring import INERTANCE_HZ, paper_cases, write_inertance


def main(out: Path) -> None:
    system = load_system("flexible_ring_pirelli")
    curves = [inertance(system, INERTANCE_HZ, angular_speed=speed)
              for speed in paper_cases(system)]
    for curve in curves:
        peak = int(np.argmax(curve.magnitude()))
        print(f"Omega = {curve.angular_speed:5.1f} rad/s: largest |I| = "
              f"{curve.magnitude()[peak]:.2f} m/s^2/N at {curve.frequency_hz[peak]:.1f} Hz")
    for path in write_inertance(curves, out):
        print(path)


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path("shimmy-out"))
