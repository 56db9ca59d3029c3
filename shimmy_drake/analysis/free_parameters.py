"""What a fit of tyre parameters frees and keeps (thesis appendix C, table C.1 and eq. C.2),
apart from the fit itself (:mod:`.identification`), so that the ``fit`` command's options and
presets are defined without the optimizer or Drake."""

import dataclasses

# Table C.1: most parameters vary between 75 % and 125 % of their starting value.
DEFAULT_BOUNDS = (0.75, 1.25)


@dataclasses.dataclass(frozen=True)
class FreeParameter:
    """One fitted factor on the starting values of ``keys`` (tied keys share it), within
    [lower, upper] times the start."""

    keys: tuple[str, ...]
    lower: float = DEFAULT_BOUNDS[0]
    upper: float = DEFAULT_BOUNDS[1]


@dataclasses.dataclass(frozen=True)
class SumConstraint:
    """Eq. C.2: the values of ``keys`` sum to ``total`` (the starting sum when None)."""

    keys: tuple[str, ...]
    total: float | None = None
