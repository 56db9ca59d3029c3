"""Steady-state tyre curves on the flat-bed rig (Blundell and Harty, sec. 5.7-5.8)."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from shimmy_drake.analysis.curves import TyreCurves  # noqa: E402


def plot_curves(curves: TyreCurves, system_name: str) -> plt.Figure:
    """F_y and M_z against slip angle, one line per vertical load."""
    figure, (top, bottom) = plt.subplots(1, 2, figsize=(13, 5))
    for i, load in enumerate(curves.loads_kg):
        label = f"F_z = {load:g} kg"
        top.plot(curves.slip_deg, curves.lateral_force[i], label=label)
        bottom.plot(curves.slip_deg, curves.aligning_moment[i], label=label)
    top.set_ylabel("lateral force F_y [N]")
    bottom.set_ylabel("aligning moment M_z [N m]")
    for axis in (top, bottom):
        axis.set_xlabel("slip angle [deg]")
        axis.grid(True, alpha=0.3)
        axis.legend(fontsize="small")
    figure.suptitle(f"{system_name}: {curves.law} tyre model, steady state on the rig")
    figure.tight_layout()
    return figure
