"""Figures of studies: Monte Carlo probability of instability and least damping, Sobol
indices, grids beyond two axes, nonlinear maps with the linear boundary."""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402

from shimmy_drake.io.output import save_figure  # noqa: E402
from shimmy_drake.parameters import axis_label  # noqa: E402
from shimmy_drake.tyres import tyre_label  # noqa: E402

# Colours of the nonlinear outcomes, in the order of studies.nonlinear_map.OUTCOMES.
_OUTCOME_COLOURS = ("#a6d96a", "#fdae61", "#abd9e9", "#d7191c", "#d9d9d9")
_OUTCOME_LABELS = ("decays", "limit cycle", "bistable", "diverges", "unsettled")


def _save(figure, path: Path) -> Path:
    saved = save_figure(figure, path)
    plt.close(figure)
    return saved


def plot_monte_carlo(result, path: Path) -> Path:
    """Probability of instability against speed with its 95 % interval, and the
    distribution of the least damping ratio at each speed."""
    figure, (left, right) = plt.subplots(1, 2, figsize=(12, 4.8))
    p = result.probability_unstable
    low, high = np.array(result.ci95).T
    below, above = np.maximum(p - low, 0.0), np.maximum(high - p, 0.0)  # rounding at 0, 1
    left.errorbar(result.speeds, p, yerr=[below, above], fmt="o-", capsize=4,
                  label=f"{tyre_label(result.tyre)} tyre, 95 % interval (Wilson)")
    left.set_xlabel("forward speed V [m/s]")
    left.set_ylabel("probability of instability [-]")
    left.set_ylim(-0.02, 1.02)
    left.grid(True, alpha=0.3)
    left.legend(fontsize="small")
    zeta = result.least_damping
    finite = zeta[np.isfinite(zeta)]
    bins = np.linspace(finite.min(), finite.max(), 41) if finite.size else 10
    for s, speed in enumerate(result.speeds):
        right.hist(zeta[:, s], bins=bins, histtype="step", linewidth=1.5,
                   label=f"V = {speed:g} m/s")
    right.axvline(0.0, color="black", linestyle="--", label="stability limit")
    right.set_xlabel("least damping ratio min(-Re/|lambda|) [-]")
    right.set_ylabel("samples [-]")
    right.grid(True, alpha=0.3)
    right.legend(fontsize="small", title=f"{tyre_label(result.tyre)} tyre")
    keys = ", ".join(result.values)
    figure.suptitle(f"{result.system_name}, V = "
                    + ", ".join(f"{v:g}" for v in result.speeds) + " m/s\n"
                    f"Monte Carlo of {zeta.shape[0]} samples: {keys}", fontsize="medium")
    figure.tight_layout()
    return _save(figure, path)


def plot_sensitivity(result, path: Path) -> Path:
    """Sobol indices of the least damping ratio: first and total order per key, one panel
    per speed, with 95 % intervals."""
    count = len(result.speeds)
    figure, axes = plt.subplots(1, count, figsize=(max(6, 4.5 * count), 4.8), squeeze=False,
                                sharey=True)
    x = np.arange(len(result.keys))
    for s, axis in enumerate(axes[0]):
        axis.bar(x - 0.2, result.first_order[s], 0.4, yerr=result.first_order_ci95[s],
                 capsize=3, label="first order S1")
        axis.bar(x + 0.2, result.total_order[s], 0.4, yerr=result.total_order_ci95[s],
                 capsize=3, label="total order ST")
        axis.set_xticks(x, result.keys, rotation=30, ha="right", fontsize="small")
        axis.set_title(f"V = {result.speeds[s]:g} m/s")
        axis.grid(True, axis="y", alpha=0.3)
    axes[0][0].set_ylabel("Sobol index of the least damping ratio [-]")
    axes[0][0].legend(fontsize="small", title=f"{tyre_label(result.tyre)} tyre")
    figure.suptitle(f"{result.system_name}\nSobol sensitivity ({result.evaluations} "
                    "evaluations, SALib)")
    figure.tight_layout()
    return _save(figure, path)


def plot_grid(result, path: Path) -> Path:
    """Fraction of stable points over the last two axes (the share of the leading axes'
    combinations that are stable; 0 or 1 for a two-axis grid)."""
    figure, axis = plt.subplots(figsize=(8.5, 6))
    (y_key, y), (x_key, x) = result.axes[-2:] if len(result.axes) > 1 else (
        ("", np.zeros(1)), result.axes[-1])
    fraction = np.atleast_2d(result.stable_fraction)
    if len(y) > 1 and len(x) > 1:
        filled = axis.contourf(x, y, fraction, levels=np.linspace(0, 1, 11), cmap="RdBu")
        figure.colorbar(filled, ax=axis, label="fraction of stable points [-]")
        if fraction.min() < 0.5 < fraction.max():
            axis.contour(x, y, fraction, levels=[0.5], colors="black", linewidths=1.5)
            axis.plot([], [], color="black", label="half of the points stable")
        axis.set_ylabel(axis_label(y_key))
    else:
        axis.plot(x, fraction.ravel(), "o-", label="fraction of stable points")
        axis.set_ylabel("fraction of stable points [-]")
    axis.set_xlabel(axis_label(x_key))
    axis.legend(fontsize="small", title=f"{tyre_label(result.tyre)} tyre")
    over = [f"{k} ({len(v)})" for k, v in result.axes[:-2]]
    speeds = dict(result.axes).get("speed")
    title = f"{result.system_name}\ngrid of {result.points} points"
    if over:
        title += ", share over " + ", ".join(over)
    if speeds is not None:
        title += f", V = {speeds[0]:g}-{speeds[-1]:g} m/s"
    axis.set_title(title)
    return _save(figure, path)


def plot_nonlinear_map(result, plane: int, path: Path) -> Path:
    """Outcome of the two runs over (x, y) with the limit cycle amplitude as contours and
    the linear stability boundary (largest real part = 0) on top."""
    (y_key, y), (x_key, x) = result.axes[-2:]
    figure, axis = plt.subplots(figsize=(9, 6.5))
    outcome = result.outcome[plane]
    count = len(_OUTCOME_LABELS)
    mesh = axis.pcolormesh(x, y, outcome, cmap=ListedColormap(_OUTCOME_COLOURS), vmin=-0.5,
                           vmax=count - 0.5, shading="nearest")
    bar = figure.colorbar(mesh, ax=axis, ticks=range(count))
    bar.ax.set_yticklabels(_OUTCOME_LABELS)
    amplitude = result.amplitude[plane]
    if len(x) > 1 and len(y) > 1 and np.nanmax(np.nan_to_num(amplitude)) > 0.0:
        lines = axis.contour(x, y, np.nan_to_num(amplitude), colors="0.3", linewidths=0.8)
        axis.clabel(lines, fmt="%.3g rad", fontsize="x-small")
        axis.plot([], [], color="0.3", linewidth=0.8, label="limit cycle amplitude |psi_a|")
    max_real = result.max_real[plane]
    if len(x) > 1 and len(y) > 1 and max_real.min() < 0.0 < max_real.max():
        axis.contour(x, y, max_real, levels=[0.0], colors="black", linewidths=2)
        axis.plot([], [], color="black", linewidth=2, label="linear stability boundary")
    axis.legend(loc="upper left", fontsize="small", title=f"{tyre_label(result.tyre)} tyre")
    axis.set_xlabel(axis_label(x_key))
    axis.set_ylabel(axis_label(y_key))
    speed = f", V = {result.speeds[plane]:g} m/s" if result.speeds else ""
    axis.set_title(f"{result.system_name}\nsteady response after a small and a large "
                   f"steering disturbance{speed}")
    return _save(figure, path)
