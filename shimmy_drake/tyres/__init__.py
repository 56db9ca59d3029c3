"""Tyre models as Drake ``LeafSystem``s with the shared ports of :mod:`.interface`.

Besides the built-in models, a tyre model is any :class:`TyreSystem` class: passed to
:func:`~shimmy_drake.diagrams.build_front_axle` directly (``tyre=MyTyre``), or registered by
another package under the entry point group ``shimmy_drake.tyres`` (its name is then a
``--tyre`` choice)::

    [project.entry-points."shimmy_drake.tyres"]
    my_lag = "my_package.tyres:MyTyre"
"""

import re
from importlib.metadata import entry_points

from pydrake.systems.scalar_conversion import TemplateSystem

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


# Entry point group of tyre models registered by other packages.
ENTRY_POINT_GROUP = "shimmy_drake.tyres"


def registered_tyre_names() -> list[str]:
    """Names of the tyre models other packages register (entry points, not yet imported)."""
    return sorted(entry_points(group=ENTRY_POINT_GROUP).names)


def all_tyre_names() -> list[str]:
    """Every tyre model name, for the command line's choices (registered ones included)."""
    return list(TYRE_MODELS) + list(CASTERED_TYRE_MODELS) + registered_tyre_names()


def tyre_label(name: str) -> str:
    """Name for legends and titles: ``straight_tangent`` -> ``straight tangent``."""
    return name.replace("_", " ")


def tyre_class(tyre, system=None) -> type:
    """The tyre system class of a ``--tyre`` name (built-in, or registered under
    :data:`ENTRY_POINT_GROUP`) for ``system`` (default: a front axle), or ``tyre`` itself when
    it is a :class:`TyreSystem` class or ``TemplateSystem``."""
    if not isinstance(tyre, str):
        return _checked(tyre, repr(tyre))
    models = _models_for(system)
    if tyre in models:
        return models[tyre]
    registered = entry_points(group=ENTRY_POINT_GROUP, name=tyre)
    if registered:
        entry = next(iter(registered))
        source = f"entry point {ENTRY_POINT_GROUP}:{tyre} = {entry.value}"
        try:
            loaded = entry.load()
        except (ImportError, AttributeError) as error:
            raise ShimmyError(f"{source}: cannot be imported: {error}") from error
        return _checked(loaded, source)
    kind = "front axle" if models is TYRE_MODELS else "castered wheel"
    raise ShimmyError(f"tyre model '{tyre}' is not one of a {kind} system: choose one of "
                      f"{', '.join(list(models) + registered_tyre_names())}")


def tyre_name_of(tyre) -> str:
    """The name of a tyre model given by name or class: ``MyLagTyre`` -> ``my_lag``
    (or the class's ``tyre_name`` attribute)."""
    if isinstance(tyre, str):
        return tyre
    cls = tyre[None] if isinstance(tyre, TemplateSystem) else tyre
    own = getattr(cls, "tyre_name", None)
    if own:
        return own
    stem = cls.__name__.split("_\U0001d4e3")[0].rstrip("_")  # TemplateSystem: Name_[float]
    return re.sub(r"(?<!^)(?=[A-Z])", "_", stem).lower().removesuffix("_tyre")


def _checked(tyre, source: str) -> type:
    cls = tyre[None] if isinstance(tyre, TemplateSystem) else tyre
    if not (isinstance(cls, type) and issubclass(cls, TyreSystem)):
        raise ShimmyError(f"{source}: a tyre model must be a subclass of "
                          "shimmy_drake.tyres.TyreSystem (see its docstring)")
    return cls


__all__ = [
    "CASTERED_TYRE_MODELS", "PointContactTyre", "PointContactTyre_", "all_tyre_names",
    "RIM_FORCE", "RIM_MOTION", "TYRE_MODELS", "RigidRingTyre", "RigidRingTyre_",
    "ENTRY_POINT_GROUP", "StraightTangentTyre", "StraightTangentTyre_", "TyreSystem",
    "VonSchlippeTyre", "VonSchlippeTyre_", "registered_tyre_names", "tyre_class",
    "tyre_label", "tyre_name_of", "tyre_names",
]
