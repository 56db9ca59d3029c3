"""Figures of the flexible ring tyre: Campbell diagram (La Paglia et al. fig. 5), frames of
the free response (fig. 6) and transfer inertance (fig. 7)."""

import matplotlib.pyplot as plt
import numpy as np

from shimmy_drake.analysis.ring_modes import Campbell
from shimmy_drake.analysis.ring_response import FreeResponse, Inertance
from shimmy_drake.plots.style import colours


def plot_campbell(diagram: Campbell) -> plt.Figure:
    """Radial-branch frequencies against Omega, n = 1, 2 (left) and n = 3, 4 (right) as the
    paper's fig. 5 (a), (b): fixed frame solid, rotating frame dashed."""
    figure, axes = plt.subplots(1, 2, figsize=(13, 5), sharex=True)
    forward_rotating, backward_rotating = diagram.rotating_frame()
    for i, (n, colour) in enumerate(zip(diagram.orders, colours(), strict=False)):
        axis = axes[0 if n <= 2 else 1]
        speeds = diagram.speeds_rad_s
        axis.plot(speeds, diagram.forward_hz[i], "-", color=colour,
                  label=f"n = {n} forward (fixed frame)")
        axis.plot(speeds, diagram.backward_hz[i], "-", color=colour, alpha=0.5,
                  label=f"n = {n} backward (fixed frame)")
        axis.plot(speeds, forward_rotating[i], "--", color=colour, linewidth=0.9,
                  label=f"n = {n} forward (rotating frame)")
        axis.plot(speeds, backward_rotating[i], ":", color=colour, linewidth=1.2,
                  label=f"n = {n} backward (rotating frame)")
    for axis, title in zip(axes, ("(a) n = 1 and n = 2", "(b) n = 3 and n = 4"), strict=True):
        axis.set_xlabel("angular speed Omega [rad/s]")
        axis.set_ylabel("natural frequency f_n [Hz]")
        axis.set_title(title)
        axis.grid(True, alpha=0.3)
        axis.legend(fontsize="x-small")
    figure.suptitle(f"{diagram.system_name}\nCampbell diagram, N = {diagram.harmonics} "
                    "harmonics; forward: travelling with the rotation")
    figure.tight_layout()
    return figure


def plot_free_response(responses: list[FreeResponse], magnify: float) -> plt.Figure:
    """The deformed ring at successive times over one period of the rest mode, one polar
    panel per speed, in the rotating frame (paper fig. 6)."""
    figure, axes = plt.subplots(1, len(responses), figsize=(6 * len(responses), 6.2),
                                subplot_kw={"projection": "polar"}, squeeze=False)
    for axis, response in zip(axes[0], responses, strict=True):
        a = response.mean_radius
        axis.plot(response.angles, np.full(response.angles.shape, a), "k--", linewidth=0.8,
                  label="undeformed")
        colours = plt.get_cmap("viridis")(np.linspace(0.0, 1.0, len(response.time)))
        for k, t in enumerate(response.time):
            axis.plot(response.angles, a + magnify * response.radial[k], color=colours[k],
                      linewidth=1.2, label=f"t = {t * 1e3:.2f} ms")
        axis.set_ylim(0.0, a + 1.6 * magnify * np.max(np.abs(response.radial)))
        axis.set_yticklabels([])
        axis.set_title(f"Omega = {response.angular_speed:g} rad/s\n"
                       f"n = {response.order}, rest mode {response.rest_frequency_hz:.1f} Hz; "
                       "theta in the rotating frame", fontsize="medium")
    axes[0, -1].legend(fontsize="x-small", loc="upper left", bbox_to_anchor=(1.05, 1.0))
    figure.suptitle(f"{responses[0].system_name}\nfree radial response, displacement "
                    f"magnified {magnify:g} x, frames over one period")
    figure.tight_layout()
    return figure


def plot_inertance(curves: list[Inertance]) -> plt.Figure:
    """Magnitude and phase of the transfer inertance, one line per speed (paper fig. 7b)."""
    figure, (top, bottom) = plt.subplots(2, 1, figsize=(9, 7), sharex=True)
    for curve, colour in zip(curves, colours(), strict=False):
        label = f"Omega = {curve.angular_speed:g} rad/s"
        top.semilogy(curve.frequency_hz, curve.magnitude(), color=colour, label=label)
        bottom.plot(curve.frequency_hz, curve.phase_deg(), color=colour, label=label)
    first = curves[0]
    peak = max(np.max(curve.magnitude()) for curve in curves)
    top.set_ylim(1e-3 * peak, 2.0 * peak)  # the rise as omega^2 below the first mode aside
    top.set_ylabel("inertance |a_r / F_r| [m/s^2 / N]")
    bottom.set_ylabel("phase [deg]")
    bottom.set_xlabel("frequency [Hz]")
    for axis in (top, bottom):
        axis.grid(True, which="both", alpha=0.3)
    top.legend(fontsize="small")
    top.set_title(f"{first.system_name}\nradial force at {np.degrees(first.input_angle):g} "
                  f"deg, radial acceleration at {np.degrees(first.output_angle):g} deg (fixed "
                  f"in space); eta = {first.loss_factor:g}, N = {first.harmonics}")
    figure.tight_layout()
    return figure
