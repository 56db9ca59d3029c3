"""Matplotlib figures, readable without the code: units on axes, tyre models in legends."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from shimmy_drake.analysis.modes import ModalAnalysis  # noqa: E402
from shimmy_drake.analysis.tracking import ModeTracks  # noqa: E402
from shimmy_drake.tyres import tyre_label  # noqa: E402

_MODE_STYLES = ("-", "--")


def plot_speed_sweep(tracks: dict[str, ModeTracks], system_name: str) -> plt.Figure:
    """Frequency and damping ratio of both suspension modes against forward speed (fig. 5.4)."""
    figure, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(8, 7))
    for colour, (tyre, track) in zip(_colours(), tracks.items(), strict=False):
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
    for colour, (tyre, analysis) in zip(_colours(), analyses.items(), strict=False):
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


def _colours() -> list[str]:
    return plt.rcParams["axes.prop_cycle"].by_key()["color"]
