"""Figures of the modes: suspension modes against speed (figs 5.1-5.4), eigenvalues in the
complex plane, and a simulated transient."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from shimmy_drake.analysis.modes import ModalAnalysis  # noqa: E402
from shimmy_drake.analysis.tracking import ModeTracks  # noqa: E402
from shimmy_drake.plots.style import colours  # noqa: E402
from shimmy_drake.tyres import tyre_label  # noqa: E402

_MODE_STYLES = ("-", "--")


def plot_speed_sweep(tracks: dict[str, ModeTracks], system_name: str) -> plt.Figure:
    """Frequency and damping ratio of both suspension modes against forward speed (fig. 5.4)."""
    figure, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(8, 7))
    for colour, (tyre, track) in zip(colours(), tracks.items(), strict=False):
        for j in range(track.num_modes):
            label = f"{tyre_label(tyre)}, suspension mode {j + 1}"
            style = dict(color=colour, linestyle=_MODE_STYLES[j % 2], label=label)
            top.plot(track.values, track.frequency_hz[:, j], **style)
            bottom.plot(track.values, track.damping_ratio[:, j], **style)
    bottom.axhline(0.0, color="black", linewidth=0.8)
    top.set_ylabel("frequency [Hz]")
    bottom.set_ylabel("damping ratio [-]  (< 0: unstable)")
    bottom.set_xlabel("forward speed V [m/s]")
    top.set_title(f"{system_name}\nsuspension modes against forward speed")
    top.legend(fontsize="small")
    for axis in (top, bottom):
        axis.grid(True, alpha=0.3)
    return figure


def plot_eigenvalues(
    analyses: dict[str, ModalAnalysis], system_name: str, speed: float
) -> plt.Figure:
    """Eigenvalues in the complex plane: real part [1/s] against frequency [Hz]."""
    figure, axis = plt.subplots(figsize=(8, 5))
    for colour, (tyre, analysis) in zip(colours(), analyses.items(), strict=False):
        values = analysis.eigenvalues
        axis.plot(values.real, values.imag / (2 * np.pi), "o", color=colour,
                  label=f"{tyre_label(tyre)} ({'stable' if analysis.stable else 'unstable'})",
                  markerfacecolor="none")
    axis.axvline(0.0, color="black", linewidth=0.8)
    axis.set_xlabel("real part [1/s]  (> 0: unstable)")
    axis.set_ylabel("imaginary part / 2 pi [Hz]")
    axis.set_title(f"{system_name}\neigenvalues at V = {speed:g} m/s")
    axis.legend(fontsize="small")
    axis.grid(True, alpha=0.3)
    return figure


def plot_transient(transient, system_name: str, tyre: str, speed: float) -> plt.Figure:
    """Time histories of the plant's coordinates and the tyre force, and the y_a-psi_a
    phase portrait (when the plant has a lateral coordinate)."""
    lateral = "y_a" in transient.states
    figure, axes = plt.subplots(1, 2 if lateral else 1, figsize=(14 if lateral else 8, 5),
                                squeeze=False)
    history = axes[0, 0]
    history.plot(transient.time, transient.states["psi_a"], label="psi_a [rad]")
    if lateral:
        history.plot(transient.time, transient.states["y_a"] * 10.0, label="y_a x 10 [m]")
        portrait = axes[0, 1]
        portrait.plot(transient.states["y_a"], transient.states["psi_a"], linewidth=0.8)
        portrait.set_xlabel("lateral displacement y_a [m]")
        portrait.set_ylabel("steering angle psi_a [rad]")
        portrait.set_title("phase portrait")
        portrait.grid(True, alpha=0.3)
    force = history.twinx()
    force.plot(transient.time, transient.rim_force[0] / 1000.0, color="tab:red",
               linewidth=0.7, alpha=0.6, label="tyre F_y [kN]")
    force.set_ylabel("tyre lateral force on the rim F_y [kN]", color="tab:red")
    history.set_xlabel("time [s]")
    history.set_ylabel("axle coordinates")
    history.grid(True, alpha=0.3)
    lines = history.get_legend_handles_labels()[0] + force.get_legend_handles_labels()[0]
    history.legend(lines, [line.get_label() for line in lines], fontsize="small")
    fitted, linear = transient.fitted, transient.linear
    note = "" if fitted is None else (
        f"\nfitted {fitted.growth_rate:+.3f} 1/s at {fitted.frequency_hz:.2f} Hz; linear "
        f"{linear.growth_rate:+.3f} 1/s at {linear.frequency_hz:.2f} Hz")
    history.set_title(f"{system_name}\n{tyre_label(tyre)} tyre, V = {speed:g} m/s{note}")
    figure.tight_layout()
    return figure
