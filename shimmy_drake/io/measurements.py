"""Measured tyre rig responses in CSV files: step responses (thesis sec. 3.2, Higuchi 1997)
and frequency responses (sec. 3.3, Maurice 2000), and the CSV-with-units layout they share
with the tyre characteristic tables (:mod:`shimmy_drake.io.characteristic_table`).

The layout: ``# key: value`` lines give the metadata, then one header line names every
column with its unit in brackets, then one row of numbers per line::

    # shimmy-drake step response
    # input: side_slip          (side_slip, yaw or turn_slip)
    # speed: 0.05 m/s           (forward speed V)
    # amplitude: 1 deg          (deg for side_slip and yaw, deg/m for turn_slip)
    distance [m],Fy [N],Mz [N m]
    0.000,0.0,0.0
    ...

Step responses have the column ``distance [m]`` (travelled distance s = V t, increasing)
and at least one of ``Fy [N]``, ``Mx [N m]``, ``Mz [N m]``: the load on the rim.

Frequency responses have ``frequency [Hz]`` (increasing within each speed), the speed as a
``speed [m/s]`` column (several speeds in one file) or a ``# speed:`` line, and for each of
Fy, Mx, Mz measured either ``Fy_re``/``Fy_im`` or ``Fy_mag``/``Fy_phase``: the load per unit
input at the mounting point, in N/rad and N m/rad (side slip, yaw) or N m and N m^2 per
1/m (turn slip); phase in [deg] or [rad]. Every error names the file, the line and the
column.
"""

import dataclasses
import math
import re
from pathlib import Path

import numpy as np

from shimmy_drake.errors import ShimmyError
from shimmy_drake.io.output import write_text
from shimmy_drake.io.rig_inputs import INPUTS

LOADS = ("Fy", "Mx", "Mz")  # lateral force [N], overturning and aligning moment [N m]
_HEADER = re.compile(r"^\s*([^\[\]]+?)\s*\[([^\[\]]*)\]\s*$")


def normalized_unit(unit: str) -> str:
    """A unit with spaces and multiplication dots removed: 'N m/rad' -> 'Nm/rad'."""
    return re.sub(r"[\s\u00b7*]", "", unit)


@dataclasses.dataclass(frozen=True)
class UnitTable:
    """The contents of a CSV-with-units file: metadata, columns and their units, values."""

    path: Path
    metadata: dict[str, str]
    units: dict[str, str]  # column name -> unit as written
    values: np.ndarray  # (rows, columns), finite
    lines: np.ndarray  # line number (1-based) of each row

    def column(self, name: str) -> np.ndarray:
        return self.values[:, list(self.units).index(name)]

    def label(self, name: str) -> str:
        return f"'{name} [{self.units[name]}]'"

    def require(self, name: str, units: tuple[str, ...]) -> np.ndarray:
        """Column ``name``, whose unit must be one of ``units``."""
        if name not in self.units:
            raise ShimmyError(f"{self.path}: no column '{name} [{units[0]}]' in the header "
                              f"(columns: {', '.join(self.units)})")
        if normalized_unit(self.units[name]) not in [normalized_unit(u) for u in units]:
            raise ShimmyError(f"{self.path}: column {self.label(name)}: unit must be "
                              f"{' or '.join(units)}")
        return self.column(name)

    def where(self, name: str, row: int) -> str:
        return f"{self.path} line {self.lines[row]}, column {self.label(name)}"

    def meta_number(self, key: str, units: tuple[str, ...]) -> tuple[float, str]:
        """Metadata ``# key: VALUE UNIT`` as (value, unit); the unit one of ``units``."""
        if key not in self.metadata:
            raise ShimmyError(f"{self.path}: missing the line '# {key}: VALUE {units[0]}'")
        text = self.metadata[key]
        number, _, unit = text.partition(" ")
        try:
            value = float(number)
        except ValueError as error:
            raise ShimmyError(f"{self.path}: '# {key}: {text}': '{number}' is not a "
                              "number") from error
        if normalized_unit(unit) not in [normalized_unit(u) for u in units]:
            raise ShimmyError(f"{self.path}: '# {key}: {text}': unit must be "
                              f"{' or '.join(units)}")
        if not math.isfinite(value):
            raise ShimmyError(f"{self.path}: '# {key}: {text}': must be finite")
        return value, unit.strip()


def read_unit_csv(path: str | Path) -> UnitTable:
    """Read a CSV-with-units file (module docstring); errors name the line and column."""
    path = Path(path)
    try:
        text = path.read_text()
    except (OSError, UnicodeDecodeError) as error:
        raise ShimmyError(f"{path}: cannot be read: {error}") from error
    metadata: dict[str, str] = {}
    units: dict[str, str] | None = None
    rows, lines = [], []
    for number, line in enumerate(text.splitlines(), start=1):
        if not line.strip():
            continue
        if line.lstrip().startswith("#"):
            key, sep, value = line.lstrip()[1:].partition(":")
            if sep and units is None:
                metadata[key.strip().lower()] = value.split("(")[0].strip()
            continue
        fields = [field.strip() for field in line.split(",")]
        if units is None:
            units = _header(path, number, fields)
            continue
        rows.append(_row(path, number, fields, units))
        lines.append(number)
    if units is None:
        raise ShimmyError(f"{path}: no header line 'name [unit],...'")
    if not rows:
        raise ShimmyError(f"{path}: no rows of numbers after the header")
    return UnitTable(path, metadata, units, np.array(rows), np.array(lines))


def _header(path: Path, number: int, fields: list[str]) -> dict[str, str]:
    units: dict[str, str] = {}
    for column, field in enumerate(fields, start=1):
        match = _HEADER.match(field)
        if not match:
            raise ShimmyError(f"{path} line {number}, column {column} '{field}': the header "
                              "names each column with its unit, e.g. 'distance [m]'")
        name, unit = match.group(1), match.group(2).strip()
        if name in units:
            raise ShimmyError(f"{path} line {number}: column '{name}' appears twice")
        units[name] = unit
    return units


def _row(path: Path, number: int, fields: list[str], units: dict[str, str]) -> list[float]:
    if len(fields) != len(units):
        raise ShimmyError(f"{path} line {number}: {len(fields)} values, but the header has "
                          f"{len(units)} columns")
    values = []
    for field, (name, unit) in zip(fields, units.items(), strict=True):
        try:
            value = float(field)
        except ValueError as error:
            raise ShimmyError(f"{path} line {number}, column '{name} [{unit}]': '{field}' "
                              "is not a number") from error
        if not math.isfinite(value):
            raise ShimmyError(f"{path} line {number}, column '{name} [{unit}]': '{field}' "
                              "is not a finite number")
        values.append(value)
    return values


def _increasing(table: UnitTable, name: str, rows: np.ndarray, what: str = "") -> None:
    """The column ``name`` must increase strictly over ``rows``."""
    values = table.column(name)[rows]
    for k in np.flatnonzero(np.diff(values) <= 0.0):
        raise ShimmyError(f"{table.where(name, rows[k + 1])}: {values[k + 1]:g} does not "
                          f"increase from {values[k]:g} on line {table.lines[rows[k]]}{what}")


def _input_of(table: UnitTable) -> str:
    name = table.metadata.get("input")
    if name not in INPUTS:
        raise ShimmyError(f"{table.path}: the line '# input: NAME' must name one of "
                          f"{', '.join(INPUTS)} (found {name!r})")
    return name


@dataclasses.dataclass(frozen=True)
class StepMeasurement:
    """A measured step response: loads on the rim against travelled distance."""

    path: Path
    input: str
    speed: float  # V [m/s]
    amplitude: float  # [rad] (side slip, yaw) or [1/m] (turn slip)
    distance: np.ndarray  # [m]
    loads: dict[str, np.ndarray]  # "Fy" [N], "Mx", "Mz" [N m]: the measured ones


def read_step_measurement(path: str | Path) -> StepMeasurement:
    """A step response file (module docstring)."""
    table = read_unit_csv(path)
    input_name = _input_of(table)
    speed, _ = table.meta_number("speed", ("m/s",))
    amplitude, _ = table.meta_number(
        "amplitude", ("deg/m",) if input_name == "turn_slip" else ("deg",))
    if speed <= 0.0:
        raise ShimmyError(f"{table.path}: '# speed: {speed:g}': must be positive (m/s)")
    distance = table.require("distance", ("m",))
    _increasing(table, "distance", np.arange(distance.size))
    if distance[0] < 0.0:
        raise ShimmyError(f"{table.where('distance', 0)}: must not be negative")
    units = {"Fy": ("N",), "Mx": ("N m",), "Mz": ("N m",)}
    loads = {key: table.require(key, units[key]) for key in LOADS if key in table.units}
    if not loads:
        raise ShimmyError(f"{table.path}: no measured load: add a column 'Fy [N]', "
                          "'Mx [N m]' or 'Mz [N m]'")
    return StepMeasurement(table.path, input_name, speed, math.radians(amplitude), distance,
                           loads)


@dataclasses.dataclass(frozen=True)
class MeasuredResponse:
    """A measured frequency response at one speed: complex load per unit input."""

    speed: float  # V [m/s]
    frequency_hz: np.ndarray
    loads: dict[str, np.ndarray]  # "Fy", "Mx", "Mz": complex, the measured ones


@dataclasses.dataclass(frozen=True)
class FrequencyMeasurement:
    """A measured frequency response file: one input, one or more speeds."""

    path: Path
    input: str
    responses: tuple[MeasuredResponse, ...]

    @property
    def outputs(self) -> tuple[str, ...]:
        return tuple(self.responses[0].loads)


def response_units(input_name: str) -> dict[str, str]:
    """The unit of each load per unit of ``input_name``."""
    if input_name == "turn_slip":  # per 1/m
        return {"Fy": "N m", "Mx": "N m^2", "Mz": "N m^2"}
    return {"Fy": "N/rad", "Mx": "N m/rad", "Mz": "N m/rad"}


def read_frequency_measurement(path: str | Path) -> FrequencyMeasurement:
    """A frequency response file (module docstring)."""
    table = read_unit_csv(path)
    input_name = _input_of(table)
    frequency = table.require("frequency", ("Hz",))
    if "speed" in table.units:
        speeds = table.require("speed", ("m/s",))
    else:
        speeds = np.full(frequency.size, table.meta_number("speed", ("m/s",))[0])
    for row in np.flatnonzero(speeds <= 0.0):
        raise ShimmyError(f"{table.where('speed', row)}: must be positive (m/s)")
    for row in np.flatnonzero(frequency <= 0.0):
        raise ShimmyError(f"{table.where('frequency', row)}: must be positive (Hz)")
    loads = _complex_loads(table, response_units(input_name))
    responses = []
    for speed in dict.fromkeys(speeds):
        rows = np.flatnonzero(speeds == speed)
        _increasing(table, "frequency", rows, f" (speed {speed:g} m/s)")
        responses.append(MeasuredResponse(float(speed), frequency[rows],
                                          {key: value[rows] for key, value in loads.items()}))
    return FrequencyMeasurement(table.path, input_name, tuple(responses))


def _complex_loads(table: UnitTable, units: dict[str, str]) -> dict[str, np.ndarray]:
    loads = {}
    for key in LOADS:
        if f"{key}_re" in table.units or f"{key}_im" in table.units:
            loads[key] = (table.require(f"{key}_re", (units[key],))
                          + 1j * table.require(f"{key}_im", (units[key],)))
        elif f"{key}_mag" in table.units or f"{key}_phase" in table.units:
            magnitude = table.require(f"{key}_mag", (units[key],))
            phase = table.require(f"{key}_phase", ("deg", "rad"))
            if normalized_unit(table.units[f"{key}_phase"]) == "deg":
                phase = np.radians(phase)
            loads[key] = magnitude * np.exp(1j * phase)
    if not loads:
        raise ShimmyError(f"{table.path}: no measured load: add columns 'Fy_re [...]' and "
                          "'Fy_im [...]' or 'Fy_mag [...]' and 'Fy_phase [deg]' (or Mx, Mz)")
    return loads


def write_frequency_measurement(path: Path, input_name: str,
                                responses: list[MeasuredResponse], comment: str) -> Path:
    """A frequency response file (real and imaginary parts) that
    :func:`read_frequency_measurement` reads back; ``comment`` goes into its head."""
    units = response_units(input_name)
    outputs = list(responses[0].loads)
    header = ["speed [m/s]", "frequency [Hz]"] + [
        f"{key}_{part} [{units[key]}]" for key in outputs for part in ("re", "im")]
    lines = [f"# {line}" for line in comment.splitlines()] + [f"# input: {input_name}",
                                                                ",".join(header)]
    for response in responses:
        for k, frequency in enumerate(response.frequency_hz):
            values = [response.speed, frequency] + [
                part for key in outputs
                for part in (response.loads[key][k].real, response.loads[key][k].imag)]
            lines.append(",".join(f"{v:.9g}" for v in values))
    return write_text(path, "\n".join(lines) + "\n")


def write_step_measurement(path: Path, measurement: StepMeasurement, comment: str) -> Path:
    """A step response file that :func:`read_step_measurement` reads back."""
    unit = "deg/m" if measurement.input == "turn_slip" else "deg"
    load_units = {"Fy": "N", "Mx": "N m", "Mz": "N m"}
    outputs = list(measurement.loads)
    lines = [f"# {line}" for line in comment.splitlines()] + [
        f"# input: {measurement.input}", f"# speed: {measurement.speed:.9g} m/s",
        f"# amplitude: {math.degrees(measurement.amplitude):.9g} {unit}",
        ",".join(["distance [m]"] + [f"{key} [{load_units[key]}]" for key in outputs])]
    for k, s in enumerate(measurement.distance):
        values = [s] + [measurement.loads[key][k] for key in outputs]
        lines.append(",".join(f"{v:.9g}" for v in values))
    return write_text(path, "\n".join(lines) + "\n")


def read_measurement(path: str | Path) -> StepMeasurement | FrequencyMeasurement:
    """A step or a frequency response file, told apart by its columns."""
    table = read_unit_csv(path)
    if "distance" in table.units:
        return read_step_measurement(path)
    if "frequency" in table.units:
        return read_frequency_measurement(path)
    raise ShimmyError(f"{table.path}: a measurement has a column 'distance [m]' (step "
                      "response) or 'frequency [Hz]' (frequency response)")
