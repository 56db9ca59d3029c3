"""The three inputs of the tyre rig (thesis eq. 2.50-2.52): their names and units.

Shared vocabulary of the measurement files (``# input:``) and of the rig diagram
(:mod:`shimmy_drake.rig`), which defines what each input does to the rim.
"""

from shimmy_drake.errors import ShimmyError

INPUTS = ("side_slip", "yaw", "turn_slip")
# Units of one unit of each input, for labels and JSON.
INPUT_UNITS = {"side_slip": "rad", "yaw": "rad", "turn_slip": "1/m"}


def check_input(name: str) -> str:
    """The rig input name, or an error that lists them."""
    if name not in INPUTS:
        raise ShimmyError(f"unknown rig input '{name}'; choose one of {', '.join(INPUTS)}")
    return name
