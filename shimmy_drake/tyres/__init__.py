"""Tyre models as Drake ``LeafSystem``s with the shared ports of :mod:`.interface`."""

import importlib
from typing import Any

from shimmy_drake.errors import ShimmyError

# Each class is imported on first use (its module body defines a TemplateSystem and imports
# Drake), so that the command line's parser, which needs only the names, starts fast.
# name of a class -> its module in this package
_CLASSES: dict[str, str] = {
    "PointContactTyre": "point_contact", "PointContactTyre_": "point_contact",
    "RigidRingTyre": "rigid_ring", "RigidRingTyre_": "rigid_ring",
    "StraightTangentTyre": "straight_tangent", "StraightTangentTyre_": "straight_tangent",
    "VonSchlippeTyre": "von_schlippe", "VonSchlippeTyre_": "von_schlippe",
    "RIM_FORCE": "interface", "RIM_MOTION": "interface", "TyreSystem": "interface",
}
# Tyre models of a front axle (Maas 2009): command-line name -> class name.
_FRONT_AXLE = {"straight_tangent": "StraightTangentTyre", "von_schlippe": "VonSchlippeTyre",
               "rigid_ring": "RigidRingTyre"}
# Tyre models of a castered wheel on a test machine (Collins 1971). The stretched string is
# the Von Schlippe model with the string constants of Collins eq. 21-24 and the lateral
# damping c_L.
_CASTERED = {"point_contact": "PointContactTyre", "stretched_string": "VonSchlippeTyre"}


def __getattr__(name: str) -> Any:
    """The classes, and ``TYRE_MODELS`` / ``CASTERED_TYRE_MODELS`` (name -> class)."""
    if name in _CLASSES:
        return getattr(importlib.import_module(f"{__name__}.{_CLASSES[name]}"), name)
    if name in ("TYRE_MODELS", "CASTERED_TYRE_MODELS"):
        names = _FRONT_AXLE if name == "TYRE_MODELS" else _CASTERED
        return {tyre: __getattr__(cls) for tyre, cls in names.items()}
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def _models_for(system) -> dict[str, str]:
    from shimmy_drake.parameters.castered import CasteredWheelSystem

    return _CASTERED if isinstance(system, CasteredWheelSystem) else _FRONT_AXLE


def tyre_names(system=None) -> list[str]:
    """Names accepted by ``--tyre`` for ``system`` (default: a front axle)."""
    return list(_models_for(system))


def all_tyre_names() -> list[str]:
    """Every tyre model name, for the command line's choices."""
    return list(_FRONT_AXLE) + list(_CASTERED)


def tyre_label(name: str) -> str:
    """Name for legends and titles: ``straight_tangent`` -> ``straight tangent``."""
    return name.replace("_", " ")


def tyre_class(name: str, system=None) -> type:
    """The tyre system class of a ``--tyre`` name, for ``system`` (default: a front axle)."""
    models = _models_for(system)
    if name not in models:
        kind = "front axle" if models is _FRONT_AXLE else "castered wheel"
        raise ShimmyError(f"tyre model '{name}' is not one of a {kind} system: choose one of "
                          f"{', '.join(models)}")
    return __getattr__(models[name])


__all__ = [
    "CASTERED_TYRE_MODELS", "PointContactTyre", "PointContactTyre_", "all_tyre_names",
    "RIM_FORCE", "RIM_MOTION", "TYRE_MODELS", "RigidRingTyre", "RigidRingTyre_",
    "StraightTangentTyre", "StraightTangentTyre_", "TyreSystem", "VonSchlippeTyre",
    "VonSchlippeTyre_", "tyre_class", "tyre_label", "tyre_names",
]
