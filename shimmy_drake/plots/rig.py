"""Figures of the tyre rig: step responses (thesis figs 3.1-3.4) and frequency responses
(figs 3.6-3.11), with measurements drawn over the models."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from shimmy_drake.io.rig_inputs import INPUT_UNITS  # noqa: E402
from shimmy_drake.plots.style import colours, label_bode_column  # noqa: E402
from shimmy_drake.tyres import tyre_label  # noqa: E402

_RIG_INPUT_TEXT = {"side_slip": "side slip", "yaw": "yaw", "turn_slip": "turn slip"}
_LOAD_LABELS = {"Fy": "lateral force F_y [N]", "Mx": "overturning moment M_x [N m]",
                "Mz": "self aligning moment M_z [N m]"}


def plot_step_responses(responses: list, system_name: str, measured=None) -> plt.Figure:
    """F_y and M_z against travelled distance after a step (thesis figs 3.1, 3.3, 3.4),
    with a :class:`~shimmy_drake.io.measurements.StepMeasurement` as dots when given."""
    from shimmy_drake.analysis.rig_response import OUTPUTS

    first = responses[0]
    amount = (f"{np.degrees(first.amplitude):g} deg" if first.input != "turn_slip"
              else f"{first.amplitude:.4g} 1/m")
    figure, axes = plt.subplots(2, 1, sharex=True, figsize=(8, 7))
    for colour, response in zip(colours(), responses, strict=False):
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
    :class:`~shimmy_drake.io.measurements.MeasuredResponse`, when given, as dots (its phase
    unwrapped from within 180 deg of the first model's)."""
    from shimmy_drake.analysis.rig_response import OUTPUTS

    first = responses[0]
    unit = INPUT_UNITS[first.input]
    figure, axes = plt.subplots(2, 3, sharex=True, figsize=(14, 7))
    curves = [(r, tyre_label(r.tyre), "-") for r in responses]
    if exact is not None:
        curves.append((exact, "von schlippe, exact delay", "--"))
    colour_of = dict(zip([r.tyre for r in responses], colours(), strict=False))
    for response, label, style in curves:
        magnitude, phase = response.magnitude(), response.phase_deg()
        for column, key in enumerate(("Fy", "Mz", "Mx")):
            row = OUTPUTS.index(key)
            style_kw = dict(color=colour_of.get(response.tyre, "black"), linestyle=style,
                            label=label)
            axes[0, column].loglog(response.frequency_hz, magnitude[row], **style_kw)
            axes[1, column].semilogx(response.frequency_hz, phase[row], **style_kw)
    if measured is not None:
        _plot_measured_bode(axes, measured, first)
    for column, key in enumerate(("Fy", "Mz", "Mx")):
        force_unit = "N" if key == "Fy" else "N m"
        label_bode_column(axes, column, _LOAD_LABELS[key].split(" [")[0],
                          f"|{key[0]}_{key[1]}| [{force_unit}/{unit}]")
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
        for colour, response in zip(colours(), by_speed[speed], strict=False):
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
