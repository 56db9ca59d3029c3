"""Steady-state tyre curves on a flat-bed rig (Blundell and Harty, sec. 5.7-5.8): lateral
force and aligning moment against slip angle at several vertical loads, for a slip law.

At a steady slip angle the straight tangent tyre's deformation angle equals the slip angle
(eq. 2.14 with all rates zero), so the curves are the slip law itself. As in Blundell's
Fiala model, one cornering stiffness serves every load; the Magic Formula curves use the
.tir file's own load-dependent K_y and trail (the shipped ``passenger_car_mf52`` unless the
system names another); the table curves interpolate a measured characteristic table
(Blundell's Interpolation method; the shipped ``passenger_car_table`` unless the system
names another).
"""

import dataclasses

import numpy as np

from shimmy_drake.errors import ShimmyError
from shimmy_drake.io.characteristic_table import GRAVITY
from shimmy_drake.parameters import System
from shimmy_drake.tyres.slip_laws import SlipLaw

# Vertical loads of Blundell's rig study [kg] (sec. 5.8) and the slip range [deg].
BLUNDELL_LOADS_KG = (200.0, 400.0, 600.0, 800.0)
BLUNDELL_SLIP_DEG = np.linspace(-10.0, 10.0, 81)


@dataclasses.dataclass(frozen=True)
class TyreCurves:
    """F_y [N] and M_z [N m] over (load, slip angle)."""

    law: str
    loads_kg: np.ndarray
    slip_deg: np.ndarray
    lateral_force: np.ndarray
    aligning_moment: np.ndarray

    def document(self) -> dict:
        return {"law": self.law, "loads_kg": self.loads_kg.tolist(),
                "slip_deg": self.slip_deg.tolist(), "Fy": self.lateral_force.tolist(),
                "Mz": self.aligning_moment.tolist()}


def steady_curves(system: System, law: str, loads_kg=BLUNDELL_LOADS_KG,
                  slip_deg=BLUNDELL_SLIP_DEG) -> TyreCurves:
    """The curves of slip law ``law`` with the tyre's C_Falpha, t_p and mu."""
    if law not in ("fiala", "magic_formula", "table"):
        raise ShimmyError(f"--law {law}: choose fiala, magic_formula or table")
    tyre = system.tyre
    loads, slip = np.asarray(loads_kg, float), np.radians(np.asarray(slip_deg, float))
    force = np.empty((loads.size, slip.size))
    moment = np.empty_like(force)
    if law == "table":
        from shimmy_drake.io.characteristic_table import read_characteristic_table, table_path

        table = read_characteristic_table(table_path(tyre.table_file or "passenger_car_table"))
        for i, load in enumerate(loads):
            lateral, aligning = table.at_load(load * GRAVITY, key="--loads")
            force[i], moment[i] = [lateral(a) for a in slip], [aligning(a) for a in slip]
        return TyreCurves(law, loads, np.degrees(slip), force, moment)
    coefficients = {}
    if law == "magic_formula":
        from shimmy_drake.io.tir import read_tir, tir_path

        coefficients = read_tir(tir_path(tyre.tir_file or "passenger_car_mf52"))
    for i, load in enumerate(loads):
        rule = SlipLaw(law, tyre.friction_coefficient, load * GRAVITY, coefficients)
        stiffness, trail = tyre.cornering_stiffness, tyre.pneumatic_trail
        if law == "magic_formula":  # the file's own, load-dependent K_y and trail
            stiffness, trail = rule.own_stiffness_and_trail()
        force[i] = [rule.force(a, stiffness) for a in slip]
        moment[i] = [rule.moment(a, stiffness, trail) for a in slip]
    return TyreCurves(law, loads, np.degrees(slip), force, moment)
