"""Free radial response of the Pirelli flexible ring tyre released from the n = 3 rest mode
shape, at rest and at 67.3 rad/s (80 km/h), frames over one period in the rotating frame
(La Paglia et al. fig. 6): a standing wave at rest, a travelling one when rotating.

    python examples/ring_free_response.py [OUT_DIR]
"""

import sys
from pathlib import Path

from shimmy_drake import load_system
from shimmy_drake.analysis.ring_response import free_response
from shimmy_drake.commands.ring import FREE_AMPLITUDE, paper_cases, write_free_response


def main(out: Path) -> None:
    system = load_system("flexible_ring_pirelli")
    responses = [free_response(system, angular_speed=speed, order=3, amplitude=FREE_AMPLITUDE)
                 for speed in paper_cases(system)]
    print(f"n = 3 rest mode: {responses[0].rest_frequency_hz:.2f} Hz (paper: f_3 = 125 Hz)")
    for path in write_free_response(responses, out):
        print(path)


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path("shimmy-out"))
