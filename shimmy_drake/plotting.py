"""Matplotlib figures, readable without the code: units on axes, tyre models in legends."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from shimmy_drake.analysis.modes import ModalAnalysis  # noqa: E402
from shimmy_drake.analysis.tracking import ModeTracks  # noqa: E402
from shimmy_drake.rig import INPUT_UNITS  # noqa: E402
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


_RIG_INPUT_TEXT = {"side_slip": "side slip", "yaw": "yaw", "turn_slip": "turn slip"}
_LOAD_LABELS = {"Fy": "lateral force F_y [N]", "Mx": "overturning moment M_x [N m]",
                "Mz": "self aligning moment M_z [N m]"}


def plot_step_responses(responses: list, system_name: str, measured=None) -> plt.Figure:
    """F_y and M_z against travelled distance after a step (thesis figs 3.1, 3.3, 3.4),
    with a :class:`~shimmy_drake.measurements.StepMeasurement` as dots when given."""
    from shimmy_drake.analysis.rig_response import OUTPUTS

    first = responses[0]
    amount = (f"{np.degrees(first.amplitude):g} deg" if first.input != "turn_slip"
              else f"{first.amplitude:.4g} 1/m")
    figure, axes = plt.subplots(2, 1, sharex=True, figsize=(8, 7))
    for colour, response in zip(_colours(), responses, strict=False):
        for axis, key in zip(axes, ("Fy", "Mz"), strict=True):
            axis.plot(response.distance, response.loads[OUTPUTS.index(key)], color=colour,
                      label=tyre_label(response.tyre))
    for axis, key in zip(axes, ("Fy", "Mz"), strict=True):
        if measured is not None and key in measured.loads:
            axis.plot(measured.distance, measured.loads[key], ".", color="black",
                      markersize=3, label="measured")
        axis.set_ylabel(_LOAD_LABELS[key])
        axis.grid(True, alpha=0.3)
        axis.axhline(0.0, color="black", linewidth=0.6)
    axes[-1].set_xlabel("travelled distance s = V t [m]")
    axes[0].set_title(f"{system_name}\nstep of {amount} in {_RIG_INPUT_TEXT[first.input]}, "
                      f"V = {first.speed:g} m/s")
    axes[0].legend(fontsize="small")
    return figure


def plot_bode(responses: list, system_name: str, exact=None, measured=None) -> plt.Figure:
    """Magnitude and phase of F_y, M_z and M_x per unit input (thesis figs 3.6-3.11); the
    exact Von Schlippe delay, when given, dashed; a
    :class:`~shimmy_drake.measurements.MeasuredResponse`, when given, as dots (its phase
    unwrapped from within 180 deg of the first model's)."""
    from shimmy_drake.analysis.rig_response import OUTPUTS

    first = responses[0]
    unit = INPUT_UNITS[first.input]
    figure, axes = plt.subplots(2, 3, sharex=True, figsize=(14, 7))
    curves = [(r, tyre_label(r.tyre), "-") for r in responses]
    if exact is not None:
        curves.append((exact, "von schlippe, exact delay", "--"))
    colours = dict(zip([r.tyre for r in responses], _colours(), strict=False))
    for response, label, style in curves:
        magnitude, phase = response.magnitude(), response.phase_deg()
        for column, key in enumerate(("Fy", "Mz", "Mx")):
            row = OUTPUTS.index(key)
            style_kw = dict(color=colours.get(response.tyre, "black"), linestyle=style,
                            label=label)
            axes[0, column].loglog(response.frequency_hz, magnitude[row], **style_kw)
            axes[1, column].semilogx(response.frequency_hz, phase[row], **style_kw)
    if measured is not None:
        _plot_measured_bode(axes, measured, first)
    for column, key in enumerate(("Fy", "Mz", "Mx")):
        force_unit = "N" if key == "Fy" else "N m"
        axes[0, column].set_title(_LOAD_LABELS[key].split(" [")[0])
        axes[0, column].set_ylabel(f"|{key[0]}_{key[1]}| [{force_unit}/{unit}]")
        axes[1, column].set_ylabel("phase [deg]")
        axes[1, column].set_xlabel("frequency [Hz]")
        for row in range(2):
            axes[row, column].grid(True, which="both", alpha=0.3)
    axes[0, 0].legend(fontsize="small")
    figure.suptitle(f"{system_name}: {_RIG_INPUT_TEXT[first.input]} input, "
                    f"V = {first.speed:.2f} m/s ({first.speed * 3.6:.0f} km/h)")
    figure.tight_layout()
    return figure


def _plot_measured_bode(axes, measured, reference) -> None:
    from shimmy_drake.analysis.model_error import wrap_deg
    from shimmy_drake.analysis.rig_response import OUTPUTS

    for column, key in enumerate(("Fy", "Mz", "Mx")):
        if key not in measured.loads:
            continue
        values = measured.loads[key]
        phase = np.degrees(np.unwrap(np.angle(values)))
        start = np.interp(measured.frequency_hz[0], reference.frequency_hz,
                          reference.phase_deg()[OUTPUTS.index(key)])
        phase += start + wrap_deg(phase[0] - start) - phase[0]
        style = dict(color="black", marker=".", linestyle="none", markersize=3,
                     label="measured")
        axes[0, column].loglog(measured.frequency_hz, np.abs(values), **style)
        axes[1, column].semilogx(measured.frequency_hz, phase, **style)


def plot_output_over_speeds(by_speed: dict, key: str, system_name: str) -> plt.Figure:
    """One output (e.g. M_x, thesis fig. 3.11) of every tyre model, one column per speed."""
    from shimmy_drake.analysis.rig_response import OUTPUTS

    row = OUTPUTS.index(key)
    speeds = list(by_speed)
    figure, axes = plt.subplots(2, len(speeds), sharex=True, figsize=(5 * len(speeds), 7),
                                squeeze=False)
    for column, speed in enumerate(speeds):
        for colour, response in zip(_colours(), by_speed[speed], strict=False):
            style = dict(color=colour, label=tyre_label(response.tyre))
            axes[0, column].loglog(response.frequency_hz, response.magnitude()[row], **style)
            axes[1, column].semilogx(response.frequency_hz, response.phase_deg()[row], **style)
        axes[0, column].set_title(f"V = {speed:.2f} m/s ({speed * 3.6:.0f} km/h)")
        axes[1, column].set_xlabel("frequency [Hz]")
        for r in range(2):
            axes[r, column].grid(True, which="both", alpha=0.3)
    first = by_speed[speeds[0]][0]
    unit = "N" if key == "Fy" else "N m"
    axes[0, 0].set_ylabel(f"|{key[0]}_{key[1]}| [{unit}/{INPUT_UNITS[first.input]}]")
    axes[1, 0].set_ylabel("phase [deg]")
    axes[0, 0].legend(fontsize="small")
    figure.suptitle(f"{system_name}: {_LOAD_LABELS[key].split(' [')[0]}, "
                    f"{_RIG_INPUT_TEXT[first.input]} input")
    figure.tight_layout()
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
