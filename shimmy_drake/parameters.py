"""System parameter files: typed dataclasses, loading, validation and ``--set`` overrides.

A system file is YAML with the keys of the design's parameter table (``axle.caster_deg``,
``tyre.belt.mass``, ...). It is loaded with Drake's ``yaml_load_typed`` into :class:`System`;
command-line overrides are layered on top with a second ``yaml_load_typed`` call. Every field
names its thesis symbol (J.W.L.H. Maas, 2009), unit and rule in its metadata, so the error for a
bad value names the file, the key, the value and the rule. SI units throughout; degrees only in
keys ending ``_deg``. Derived quantities (eq. 2.41-2.44, wheel totals) are in
:mod:`shimmy_drake.derived`.
"""

import dataclasses
import math
import typing
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any

from pydrake.common.yaml import yaml_dump, yaml_load_typed

from shimmy_drake.errors import ShimmyError
from shimmy_drake.validation import Rule, check_tree, check_value

SYSTEMS_DIR = Path(__file__).parent / "systems"


def param(symbol: str, unit: str, rule: Rule, default: Any = None) -> Any:
    """A dataclass field with its thesis symbol, unit and rule; required when no default."""
    metadata = {"symbol": symbol, "unit": unit, "rule": rule, "required": default is None}
    return dataclasses.field(default=math.nan if default is None else default, metadata=metadata)


def optional(symbol: str, unit: str, rule: Rule) -> Any:
    """A field that may be absent (``None``): a derived value is used instead."""
    metadata = {"symbol": symbol, "unit": unit, "rule": rule, "required": False}
    return dataclasses.field(default=None, metadata=metadata)


def section(cls: type) -> Any:
    """A nested dataclass field, e.g. ``tyre.belt``."""
    return dataclasses.field(default_factory=cls, metadata={"required": True})


@dataclasses.dataclass
class Axle:
    """Front axle suspension (thesis sec. 4.2, fig. 4.1, tables 4.1 and 5.2)."""

    # Half of the axle mass m_a [kg].
    mass: float = param("m_a", "kg", Rule.POSITIVE)
    # Lateral stiffness of the axle c_ay [N/m].
    lateral_stiffness: float = param("c_ay", "N/m", Rule.NON_NEGATIVE)
    # Lateral damping of the axle k_ay [N s/m].
    lateral_damping: float = param("k_ay", "N s/m", Rule.NON_NEGATIVE, 0.0)
    # Rotational stiffness about the steering axis c_apsi [N m/rad].
    yaw_stiffness: float = param("c_apsi", "N m/rad", Rule.NON_NEGATIVE)
    # Rotational damping about the steering axis k_apsi [N m s/rad].
    yaw_damping: float = param("k_apsi", "N m s/rad", Rule.NON_NEGATIVE, 0.0)
    # Caster angle epsilon [deg]; positive: top of the steering axis tilted backwards.
    caster_deg: float = param("epsilon", "deg", Rule.CASTER)
    # Steering axis offset n [m]; positive: axis ahead of the wheel centre, measured
    # horizontally at wheel-centre height.
    steering_axis_offset: float = param("n", "m", Rule.ANY, 0.0)
    # Coulomb friction moment about the steering axis M_f [N m], smoothed as
    # -M_f tanh(dpsi_a / w) with the width w [rad/s].
    kingpin_friction: float = param("M_f", "N m", Rule.NON_NEGATIVE, 0.0)
    kingpin_friction_width: float = param("w", "rad/s", Rule.NON_NEGATIVE, 0.01)
    # Rotational free play delta [rad] of the steering: the yaw spring acts only beyond
    # +-delta/2.
    free_play: float = param("delta", "rad", Rule.NON_NEGATIVE, 0.0)

    @property
    def caster(self) -> float:
        """Caster angle epsilon [rad]."""
        return math.radians(self.caster_deg)


@dataclasses.dataclass
class Rim:
    """Rim with the part of the tyre fixed to it, brakes and hub (tables 3.1, 4.1, 5.2)."""

    # Mass m_r [kg].
    mass: float = param("m_r", "kg", Rule.POSITIVE)
    # Centre of gravity offset q of the steered body [m]; positive: behind the wheel centre.
    cg_offset: float = param("q", "m", Rule.ANY, 0.0)
    # Moment of inertia about the vertical (z) axis I_rpsi [kg m^2].
    yaw_inertia: float = param("I_rpsi", "kg m^2", Rule.POSITIVE)
    # Moment of inertia about the longitudinal (x) axis I_rgamma [kg m^2].
    camber_inertia: float = param("I_rgamma", "kg m^2", Rule.POSITIVE)
    # Moment of inertia about the spin (y) axis I_romega [kg m^2].
    spin_inertia: float = param("I_romega", "kg m^2", Rule.POSITIVE)


@dataclasses.dataclass
class Belt:
    """Rigid ring belt, elastically suspended on the rim (thesis sec. 2.5, tables 3.1, 5.1)."""

    # Mass m_b [kg].
    mass: float = param("m_b", "kg", Rule.POSITIVE)
    # Moments of inertia I_bpsi, I_bgamma, I_bomega [kg m^2].
    yaw_inertia: float = param("I_bpsi", "kg m^2", Rule.POSITIVE)
    camber_inertia: float = param("I_bgamma", "kg m^2", Rule.POSITIVE)
    spin_inertia: float = param("I_bomega", "kg m^2", Rule.POSITIVE)
    # Rim-to-belt lateral stiffness c_by [N/m] and damping k_by [N s/m].
    lateral_stiffness: float = param("c_by", "N/m", Rule.POSITIVE)
    lateral_damping: float = param("k_by", "N s/m", Rule.NON_NEGATIVE)
    # Rim-to-belt yaw stiffness c_bpsi [N m/rad] and damping k_bpsi [N m s/rad].
    yaw_stiffness: float = param("c_bpsi", "N m/rad", Rule.POSITIVE)
    yaw_damping: float = param("k_bpsi", "N m s/rad", Rule.NON_NEGATIVE)
    # Rim-to-belt camber stiffness c_bgamma [N m/rad] and damping k_bgamma [N m s/rad].
    camber_stiffness: float = param("c_bgamma", "N m/rad", Rule.POSITIVE)
    camber_damping: float = param("k_bgamma", "N m s/rad", Rule.NON_NEGATIVE)


@dataclasses.dataclass
class ContactPatch:
    """Rigid ring contact patch on the residual springs (thesis eq. 2.23, tables 3.1, 5.1)."""

    # Mass m_c [kg] and yaw inertia I_cpsi [kg m^2].
    mass: float = param("m_c", "kg", Rule.POSITIVE)
    yaw_inertia: float = param("I_cpsi", "kg m^2", Rule.POSITIVE)
    # Belt-to-contact-patch lateral stiffness c_cy [N/m] and damping k_cy [N s/m].
    lateral_stiffness: float = param("c_cy", "N/m", Rule.POSITIVE)
    lateral_damping: float = param("k_cy", "N s/m", Rule.NON_NEGATIVE)
    # Belt-to-contact-patch yaw stiffness c_cpsi [N m/rad] and damping k_cpsi [N m s/rad].
    yaw_stiffness: float = param("c_cpsi", "N m/rad", Rule.POSITIVE)
    yaw_damping: float = param("k_cpsi", "N m s/rad", Rule.NON_NEGATIVE)


@dataclasses.dataclass
class Tyre:
    """Tyre parameters shared by the tyre models (thesis ch. 2, tables 3.1 and 5.1)."""

    # Loaded radius R [m]: the contact centre lies R below the wheel centre.
    loaded_radius: float = param("R", "m", Rule.POSITIVE)
    # Effective rolling radius R_e [m]: belt spin speed Omega = V / R_e.
    effective_radius: float = param("R_e", "m", Rule.POSITIVE)
    # Half contact length a [m]; also the contact patch relaxation length sigma_c.
    half_contact_length: float = param("a", "m", Rule.POSITIVE)
    # Relaxation length sigma [m] of the straight tangent and Von Schlippe models;
    # derived by eq. 2.43 when absent.
    relaxation_length: float | None = optional("sigma", "m", Rule.POSITIVE)
    # Cornering stiffness of the whole tyre C_Falpha [N/rad] (eq. 2.11).
    cornering_stiffness: float = param("C_Falpha", "N/rad", Rule.POSITIVE)
    # Pneumatic trail t_p [m] (eq. 2.15): C_Malpha = -t_p C_Falpha.
    pneumatic_trail: float = param("t_p", "m", Rule.NON_NEGATIVE)
    # Turn slip stiffnesses of the rigid ring, C_cFphi [N s/rad] and C_cMphi [N m s/rad].
    turn_slip_force_stiffness: float = param("C_cFphi", "N s/rad", Rule.NON_NEGATIVE)
    turn_slip_moment_stiffness: float = param("C_cMphi", "N m s/rad", Rule.NON_NEGATIVE)
    # Order of the Pade approximant of the Von Schlippe delay (Kluiters: 2, eq. 2.16).
    pade_order: int = param("", "", Rule.ORDER, 2)
    # Slip law replacing the linear C_Falpha alpha' and -t_p C_Falpha alpha':
    # "linear" (the thesis), "fiala" (saturating at mu F_z, Blundell sec. 5.5),
    # "magic_formula" (a .tir file) or "table" (a measured table, Blundell sec. 5.8).
    slip_law: str = param("", "", Rule.SLIP_LAW, "linear")
    # Friction coefficient mu [-] and vertical load F_z [N] of the Fiala law.
    friction_coefficient: float = param("mu", "-", Rule.POSITIVE, 1.0)
    vertical_load: float | None = optional("F_z", "N", Rule.POSITIVE)
    # Magic Formula property file (.tir path, or the name of one shipped with the package,
    # e.g. passenger_car_mf52) for slip_law = magic_formula.
    tir_file: str | None = optional("", "", Rule.TEXT)
    # Characteristic table (CSV path, or the name of one shipped with the package, e.g.
    # passenger_car_table) for slip_law = table: F_y, M_z over slip angle and load.
    table_file: str | None = optional("", "", Rule.TEXT)
    belt: Belt = section(Belt)
    contact_patch: ContactPatch = section(ContactPatch)


@dataclasses.dataclass
class System:
    """One physical system: a steered wheel on its suspension, rolling at speed V."""

    # Human-readable name of the system.
    name: str = param("", "", Rule.TEXT)
    # Nominal forward speed V [m/s].
    speed: float = param("V", "m/s", Rule.POSITIVE)
    axle: Axle = section(Axle)
    rim: Rim = section(Rim)
    tyre: Tyre = section(Tyre)


def builtin_systems() -> list[str]:
    """Names accepted by ``--system`` besides a path: the files in ``systems/``."""
    return sorted(p.stem for p in SYSTEMS_DIR.glob("*.yaml"))


def system_path(system: str | Path) -> Path:
    """The YAML file of a built-in system name, or the given path."""
    if str(system) in builtin_systems():
        return SYSTEMS_DIR / f"{system}.yaml"
    path = Path(system)
    if not path.is_file():
        raise ShimmyError(
            f"system '{system}': no such file, and not a built-in system "
            f"({', '.join(builtin_systems())})"
        )
    return path


def load_system(system: str | Path = "passenger_car", overrides: Sequence[str] = ()) -> Any:
    """Load a system file (built-in name or path), apply ``KEY=VALUE`` overrides, validate.

    A file with a top-level ``machine`` section is a freely castered wheel on a test machine
    (:class:`~shimmy_drake.castered_parameters.CasteredWheelSystem`, Collins 1971), one with
    a top-level ``ring`` section an in-plane flexible ring tyre
    (:class:`~shimmy_drake.ring_parameters.FlexibleRingSystem`, La Paglia et al.); any other
    is a front axle (:class:`System`, Maas 2009).
    """
    path = system_path(system)
    source = str(path)
    try:
        text = path.read_text()
    except OSError as error:
        raise ShimmyError(f"{source}: cannot be read: {error}") from error
    schema = schema_of_text(text)
    check_tree(text, schema, source)
    result = yaml_load_typed(schema=schema, data=text)
    result = apply_overrides(result, overrides)
    validate(result, source)
    return result


def schema_of_text(text: str) -> type:
    """The dataclass a system file's text is loaded into, by its top-level sections."""
    from shimmy_drake.castered_parameters import CasteredWheelSystem
    from shimmy_drake.ring_parameters import FlexibleRingSystem

    top = {line.split(":", 1)[0].strip() for line in text.splitlines()
           if line and not line[0].isspace() and not line.startswith("#") and ":" in line}
    if "ring" in top:
        return FlexibleRingSystem
    return CasteredWheelSystem if "machine" in top else System


def apply_overrides(system: Any, overrides: Sequence[str]) -> Any:
    """Layer ``KEY=VALUE`` strings (``axle.caster_deg=3.5``) on top of a system with a second
    ``yaml_load_typed`` (Drake's pattern for command-line overrides)."""
    for item in overrides:
        key, sep, value = item.partition("=")
        if not sep:
            raise ShimmyError(f"--set '{item}': expected KEY=VALUE, e.g. axle.caster_deg=3.5")
        key, source = key.strip(), f"--set {item}"
        checked = check_value(key, value.strip(), field_of(key, source, type(system)), source)
        system = yaml_load_typed(schema=type(system), data=yaml_dump(_nested(key, checked)),
                                 defaults=system)
    return system


def _nested(key: str, value: Any) -> dict[str, Any]:
    """``{"axle": {"caster_deg": value}}`` from ``"axle.caster_deg"``."""
    *parents, leaf = key.split(".")
    node: dict[str, Any] = {leaf: value}
    for part in reversed(parents):
        node = {part: node}
    return node


def with_values(system: Any, values: dict[str, Any], source: str = "<python>") -> Any:
    """A copy of ``system`` with dotted keys set, each value checked against its rule.

    Fast enough for sweeps (a ``dataclasses.replace`` per level); string values are read
    as numbers, as from the command line.
    """
    for key, value in values.items():
        checked = check_value(key, value, field_of(key, source, type(system)), source)
        system = _replace(system, key.split("."), checked)
    return system


def _replace(node: Any, path: list[str], value: Any) -> Any:
    head, *rest = path
    new = value if not rest else _replace(getattr(node, head), rest, value)
    return dataclasses.replace(node, **{head: new})


def value_of(system: Any, key: str) -> Any:
    """The value of a dotted key, e.g. ``value_of(system, "tyre.belt.mass")``."""
    field_of(key, "<python>", type(system))
    node: Any = system
    for part in key.split("."):
        node = getattr(node, part)
    return node


def field_of(key: str, source: str, schema: type = System) -> dataclasses.Field:
    """The dataclass field of a dotted key; an error lists the keys when it is unknown."""
    cls: Any = schema
    parameter = None
    for part in key.split("."):
        fields = {f.name: f for f in dataclasses.fields(cls)} if cls else {}
        if part not in fields:
            raise ShimmyError(
                f"{source}: unknown key '{key}'; known keys: "
                f"{', '.join(parameter_keys(schema))}"
            )
        parameter = fields[part]
        cls = _section_type(cls, part)
    if cls is not None:
        raise ShimmyError(f"{source}: key '{key}' is a section; name one of its keys")
    return parameter


def _section_type(cls: type, name: str) -> type | None:
    hint = _hints(cls)[name]
    return hint if dataclasses.is_dataclass(hint) else None


def _hints(cls: type) -> dict[str, Any]:
    return typing.get_type_hints(cls)


def parameter_keys(cls: type = System, prefix: str = "") -> list[str]:
    """Every dotted key of the schema, in file order."""
    return list(_walk_keys(cls, prefix))


def _walk_keys(cls: type, prefix: str) -> Iterator[str]:
    for f in dataclasses.fields(cls):
        nested = _section_type(cls, f.name)
        if nested is None:
            yield prefix + f.name
        else:
            yield from _walk_keys(nested, f"{prefix}{f.name}.")


def validate(system: Any, source: str = "<python>") -> None:
    """Check every value against its rule; the error names source, key, value and rule."""
    for key in parameter_keys(type(system)):
        check_value(key, value_of(system, key), field_of(key, source, type(system)), source)


def axis_label(key: str) -> str:
    """``"epsilon: axle.caster_deg [deg]"``: symbol, key and unit of a parameter of either
    kind of system file, for plots."""
    from shimmy_drake.castered_parameters import CasteredWheelSystem

    for schema in (System, CasteredWheelSystem):
        try:
            metadata = field_of(key, "<plot>", schema).metadata
        except ShimmyError:
            continue
        symbol, unit = metadata.get("symbol", ""), metadata.get("unit", "")
        return f"{symbol}: {key} [{unit}]" if symbol else key
    return key
