"""Slip laws: the steady lateral force and aligning moment as functions of a slip angle,
replacing the linear F = C alpha and M = -t_p C alpha inside the tyre models.

Fiala (Blundell and Harty, sec. 5.5; the MSC.ADAMS Fiala model) with H = 1 - C|tan a| /
(3 mu F_z), below the full-sliding angle a_s = atan(3 mu F_z / C)::

    F_y = mu F_z (1 - H^3) sign(a)      = C t - C^2 |t| t / (3 mu F_z) + C^3 t^3 / (27 mu^2 F_z^2)
    M_z = -3 t_p mu F_z (1 - H) H^3 sign(a) = -t_p C t (1 - C |t| / (3 mu F_z))^3,   t = tan a

and F_y = mu F_z sign(a), M_z = 0 beyond. Written in t and |t| t, the laws differentiate
correctly at zero slip for AutoDiff (slope C and -t_p C: the small-slip slope is the
cornering stiffness); the moment's lever is scaled so that its slope is the thesis's t_p.
"""

import dataclasses
from typing import Any

import numpy as np
from pydrake.symbolic import Expression, if_then_else


def _sliding(slip: Any, stiffness: Any, limit: float, sliding: Any, adhesion: Any) -> Any:
    """``sliding`` where C |tan a| >= 3 mu F_z, else ``adhesion`` (symbolic-safe)."""
    measure = abs(np.tan(slip)) * stiffness
    if isinstance(measure, Expression):
        return if_then_else(measure >= 3.0 * limit, Expression(sliding), Expression(adhesion))
    return sliding if measure >= 3.0 * limit else adhesion


@dataclasses.dataclass(frozen=True)
class SlipLaw:
    """A slip law: ``linear``, or ``fiala`` with friction coefficient and vertical load."""

    kind: str = "linear"
    friction_coefficient: float = 1.0  # mu [-]
    vertical_load: float = 0.0  # F_z [N]

    @classmethod
    def from_tyre(cls, tyre) -> "SlipLaw":
        """The slip law of a system file's tyre section."""
        kind = getattr(tyre, "slip_law", "linear")
        if kind == "fiala" and tyre.vertical_load is None:
            from shimmy_drake.errors import ShimmyError

            raise ShimmyError("tyre.slip_law = fiala needs tyre.vertical_load (F_z, N)")
        return cls(kind, getattr(tyre, "friction_coefficient", 1.0),
                   getattr(tyre, "vertical_load", None) or 0.0)

    def force(self, slip: Any, stiffness: Any) -> Any:
        """Lateral force [N] at slip angle ``slip`` [rad] for cornering stiffness [N/rad]."""
        if self.kind == "linear":
            return stiffness * slip
        t, limit = np.tan(slip), self.friction_coefficient * self.vertical_load
        adhesion = (stiffness * t - stiffness**2 * abs(t) * t / (3.0 * limit)
                    + stiffness**3 * t**3 / (27.0 * limit**2))
        if isinstance(t, Expression):
            sliding = if_then_else(t >= 0.0, Expression(limit), Expression(-limit))
        else:
            sliding = limit if t > 0 else -limit
        return _sliding(slip, stiffness, limit, sliding, adhesion)

    def moment(self, slip: Any, stiffness: Any, trail: Any) -> Any:
        """Aligning moment [N m] at slip angle ``slip`` [rad]; slope -trail * stiffness."""
        if self.kind == "linear":
            return -trail * stiffness * slip
        t, limit = np.tan(slip), self.friction_coefficient * self.vertical_load
        adhesion = -trail * stiffness * t * (1.0 - stiffness * abs(t) / (3.0 * limit)) ** 3
        return _sliding(slip, stiffness, limit, 0.0 * t, adhesion)
