"""Tyre models as Drake ``LeafSystem``s with the shared ports of :mod:`.interface`."""

from shimmy_drake.errors import ShimmyError
from shimmy_drake.tyres.interface import RIM_FORCE, RIM_MOTION, TyreSystem
from shimmy_drake.tyres.straight_tangent import StraightTangentTyre, StraightTangentTyre_

# Tyre models by their command-line name.
TYRE_MODELS: dict[str, type] = {
    "straight_tangent": StraightTangentTyre,
}


def tyre_names() -> list[str]:
    """Names accepted by ``--tyre``."""
    return list(TYRE_MODELS)


def tyre_label(name: str) -> str:
    """Name for legends and titles: ``straight_tangent`` -> ``straight tangent``."""
    return name.replace("_", " ")


def tyre_class(name: str) -> type:
    """The tyre system class of a ``--tyre`` name."""
    if name not in TYRE_MODELS:
        raise ShimmyError(f"unknown tyre model '{name}'; choose one of {', '.join(TYRE_MODELS)}")
    return TYRE_MODELS[name]


__all__ = [
    "RIM_FORCE", "RIM_MOTION", "TYRE_MODELS", "StraightTangentTyre", "StraightTangentTyre_",
    "TyreSystem", "tyre_class", "tyre_label", "tyre_names",
]
