"""Tyre models as Drake ``LeafSystem``s with the shared ports of :mod:`.interface`."""

from shimmy_drake.errors import ShimmyError
from shimmy_drake.tyres.interface import RIM_FORCE, RIM_MOTION, TyreSystem
from shimmy_drake.tyres.point_contact import PointContactTyre, PointContactTyre_
from shimmy_drake.tyres.rigid_ring import RigidRingTyre, RigidRingTyre_
from shimmy_drake.tyres.straight_tangent import StraightTangentTyre, StraightTangentTyre_
from shimmy_drake.tyres.von_schlippe import VonSchlippeTyre, VonSchlippeTyre_

# Tyre models of a front axle (Maas 2009) by their command-line name.
TYRE_MODELS: dict[str, type] = {
    "straight_tangent": StraightTangentTyre,
    "von_schlippe": VonSchlippeTyre,
    "rigid_ring": RigidRingTyre,
}
# Tyre models of a castered wheel on a test machine (Collins 1971). The stretched string is
# the Von Schlippe model with the string constants of Collins eq. 21-24 and the lateral
# damping c_L.
CASTERED_TYRE_MODELS: dict[str, type] = {
    "point_contact": PointContactTyre,
    "stretched_string": VonSchlippeTyre,
}


def _models_for(system) -> dict[str, type]:
    from shimmy_drake.parameters.castered import CasteredWheelSystem

    return CASTERED_TYRE_MODELS if isinstance(system, CasteredWheelSystem) else TYRE_MODELS


def tyre_names(system=None) -> list[str]:
    """Names accepted by ``--tyre`` for ``system`` (default: a front axle)."""
    return list(_models_for(system))


def all_tyre_names() -> list[str]:
    """Every tyre model name, for the command line's choices."""
    return list(TYRE_MODELS) + list(CASTERED_TYRE_MODELS)


def tyre_label(name: str) -> str:
    """Name for legends and titles: ``straight_tangent`` -> ``straight tangent``."""
    return name.replace("_", " ")


def tyre_class(name: str, system=None) -> type:
    """The tyre system class of a ``--tyre`` name, for ``system`` (default: a front axle)."""
    models = _models_for(system)
    if name not in models:
        kind = "front axle" if models is TYRE_MODELS else "castered wheel"
        raise ShimmyError(f"tyre model '{name}' is not one of a {kind} system: choose one of "
                          f"{', '.join(models)}")
    return models[name]


__all__ = [
    "CASTERED_TYRE_MODELS", "PointContactTyre", "PointContactTyre_", "all_tyre_names",
    "RIM_FORCE", "RIM_MOTION", "TYRE_MODELS", "RigidRingTyre", "RigidRingTyre_",
    "StraightTangentTyre", "StraightTangentTyre_", "TyreSystem", "VonSchlippeTyre",
    "VonSchlippeTyre_", "tyre_class", "tyre_label", "tyre_names",
]
