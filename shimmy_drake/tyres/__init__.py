"""Tyre models as Drake ``LeafSystem``s with the shared ports of :mod:`.interface`."""

from shimmy_drake.errors import ShimmyError
from shimmy_drake.tyres.interface import RIM_FORCE, RIM_MOTION, TyreSystem
from shimmy_drake.tyres.rigid_ring import RigidRingTyre, RigidRingTyre_
from shimmy_drake.tyres.straight_tangent import StraightTangentTyre, StraightTangentTyre_
from shimmy_drake.tyres.von_schlippe import VonSchlippeTyre, VonSchlippeTyre_

# Tyre models by their command-line name.
TYRE_MODELS: dict[str, type] = {
    "straight_tangent": StraightTangentTyre,
    "von_schlippe": VonSchlippeTyre,
    "rigid_ring": RigidRingTyre,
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
    "RIM_FORCE", "RIM_MOTION", "TYRE_MODELS", "RigidRingTyre", "RigidRingTyre_",
    "StraightTangentTyre", "StraightTangentTyre_", "TyreSystem", "VonSchlippeTyre",
    "VonSchlippeTyre_", "tyre_class", "tyre_label", "tyre_names",
]
