"""Reader of the pure-slip lateral and aligning coefficients of a Magic Formula tyre property
file (``.tir``, MF 5.2 / PAC2002 layout: ``[SECTION]`` headers, ``NAME = value $comment``
lines). Only what the pure lateral slip law needs is read (camber, shifts and combined slip
are left out)."""

import re
from pathlib import Path

from shimmy_drake.errors import ShimmyError

# Section and key of every coefficient used, with the default an MF 5.2 file implies.
COEFFICIENTS = {
    "FNOMIN": ("VERTICAL", None), "UNLOADED_RADIUS": ("DIMENSION", None),
    "PCY1": ("LATERAL_COEFFICIENTS", None), "PDY1": ("LATERAL_COEFFICIENTS", None),
    "PDY2": ("LATERAL_COEFFICIENTS", 0.0), "PEY1": ("LATERAL_COEFFICIENTS", 0.0),
    "PEY2": ("LATERAL_COEFFICIENTS", 0.0), "PKY1": ("LATERAL_COEFFICIENTS", None),
    "PKY2": ("LATERAL_COEFFICIENTS", None),
    "QBZ1": ("ALIGNING_COEFFICIENTS", None), "QBZ2": ("ALIGNING_COEFFICIENTS", 0.0),
    "QCZ1": ("ALIGNING_COEFFICIENTS", None), "QDZ1": ("ALIGNING_COEFFICIENTS", None),
    "QDZ2": ("ALIGNING_COEFFICIENTS", 0.0), "QEZ1": ("ALIGNING_COEFFICIENTS", 0.0),
    "QEZ2": ("ALIGNING_COEFFICIENTS", 0.0),
}
_LINE = re.compile(r"^\s*([A-Za-z_0-9]+)\s*=\s*([^$!]+)")


def read_tir(path: str | Path) -> dict[str, float]:
    """The coefficients of :data:`COEFFICIENTS` from a ``.tir`` file; an error names the
    file and the missing or malformed key."""
    path = Path(path)
    try:
        lines = path.read_text().splitlines()
    except OSError as error:
        raise ShimmyError(f"{path}: cannot be read: {error}") from error
    found: dict[tuple[str, str], str] = {}
    section = ""
    for line in lines:
        header = re.match(r"^\s*\[([A-Z_]+)\]", line)
        if header:
            section = header.group(1)
            continue
        match = _LINE.match(line)
        if match:
            found[(section, match.group(1).upper())] = match.group(2).strip().strip("'")
    values = {}
    for key, (where, default) in COEFFICIENTS.items():
        text = found.get((where, key))
        if text is None:
            if default is None:
                raise ShimmyError(f"{path}: missing {key} in [{where}]")
            values[key] = default
            continue
        try:
            values[key] = float(text)
        except ValueError as error:
            raise ShimmyError(f"{path}: [{where}] {key} = '{text}' is not a number") from error
    if values["FNOMIN"] <= 0.0 or values["PCY1"] <= 0.0:
        raise ShimmyError(f"{path}: FNOMIN and PCY1 must be positive")
    return values


DATA_DIR = Path(__file__).parent / "data"


def shipped_file(name: str, suffix: str, key: str) -> Path:
    """A path as given, or the file ``name`` + ``suffix`` shipped in ``shimmy_drake/io/data``
    (``key`` names the system-file key in the error)."""
    path = Path(name)
    if path.is_file():
        return path
    shipped = DATA_DIR / (name if name.endswith(suffix) else f"{name}{suffix}")
    if shipped.is_file():
        return shipped
    raise ShimmyError(f"{key} '{name}': no such file, nor one shipped in {DATA_DIR}")


def tir_path(name: str) -> Path:
    """A ``.tir`` path as given, or a file shipped in ``shimmy_drake/io/data``."""
    return shipped_file(name, ".tir", "tyre.tir_file")
