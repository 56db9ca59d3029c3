"""``shimmy-drake fit``: the options that define a fit, and its files (the fitted system file,
the table C.1 of the result, before/after plots over the measurement)."""

import dataclasses
from pathlib import Path

import matplotlib.pyplot as plt
from pydrake.common.yaml import yaml_dump_typed

from shimmy_drake.analysis.identification import (
    DEFAULT_BOUNDS,
    Fit,
    FreeParameter,
    SumConstraint,
)
from shimmy_drake.comparison import PLOT_POINTS, model_responses
from shimmy_drake.errors import ShimmyError
from shimmy_drake.measurements import FrequencyMeasurement
from shimmy_drake.output import save_figure, write_csv, write_text
from shimmy_drake.plotting import plot_bode

# Table C.1: the rigid ring parameters that appendix C optimizes (tied ones share a factor),
# with their ranges [fraction of start]; the contact patch, C_Falpha, t_p, the turn slip
# stiffnesses and the radii stay fixed.
_DAMPER = (0.01, 1.0)  # the rim-belt dampers, 1-100 %
TABLE_C1 = (
    FreeParameter(("tyre.half_contact_length",)),
    FreeParameter(("tyre.belt.lateral_stiffness",)),
    FreeParameter(("tyre.belt.yaw_stiffness", "tyre.belt.camber_stiffness")),
    FreeParameter(("tyre.belt.yaw_inertia", "tyre.belt.camber_inertia")),
    FreeParameter(("tyre.belt.spin_inertia",)),
    FreeParameter(("rim.yaw_inertia", "rim.camber_inertia")),
    FreeParameter(("rim.spin_inertia",)),
    FreeParameter(("tyre.belt.lateral_damping",), *_DAMPER),
    FreeParameter(("tyre.belt.yaw_damping", "tyre.belt.camber_damping"), *_DAMPER),
    FreeParameter(("tyre.belt.mass",)),
    FreeParameter(("rim.mass",)),
)
# Eq. C.2: the wheel's measured totals, kept at the starting values' sums.
EQUATION_C2 = (
    SumConstraint(("rim.mass", "tyre.belt.mass")),
    SumConstraint(("rim.yaw_inertia", "tyre.belt.yaw_inertia")),
    SumConstraint(("rim.camber_inertia", "tyre.belt.camber_inertia")),
    SumConstraint(("rim.spin_inertia", "tyre.belt.spin_inertia")),
)
PRESETS = {"table_c1": (TABLE_C1, EQUATION_C2)}


def _fractions(text: str, option: str) -> tuple[float, float]:
    try:
        lower, upper = (float(v) for v in text.split(":"))
    except ValueError as error:
        raise ShimmyError(f"{option}: bounds '{text}': expected LOWER:UPPER as fractions of "
                          "the start, e.g. 0.75:1.25") from error
    return lower, upper


def parse_free(text: str) -> FreeParameter:
    """``KEY[,KEY...][=LOWER:UPPER]``: tied keys and their bounds (default 0.75:1.25)."""
    keys, sep, bounds = text.partition("=")
    lower, upper = _fractions(bounds, f"--free {text}") if sep else DEFAULT_BOUNDS
    return FreeParameter(tuple(k.strip() for k in keys.split(",") if k.strip()), lower, upper)


def parse_sum(text: str) -> SumConstraint:
    """``KEY+KEY[=TOTAL]``: keep the sum at TOTAL (default: the starting sum)."""
    keys, sep, total = text.partition("=")
    try:
        value = float(total) if sep else None
    except ValueError as error:
        raise ShimmyError(f"--keep-sum {text}: TOTAL '{total}' is not a number") from error
    return SumConstraint(tuple(k.strip() for k in keys.split("+")), value)


def fit_options(preset: str | None, free: list[str], sums: list[str]) -> tuple[list, list]:
    """The free parameters and constraints of the options: a preset, then additions."""
    parameters, constraints = [], []
    if preset is not None:
        parameters, constraints = (list(part) for part in PRESETS[preset])
    parameters += [parse_free(text) for text in free]
    constraints += [parse_sum(text) for text in sums]
    return parameters, constraints


def fit_document(fit: Fit) -> dict:
    return {"tyre": fit.tyre, "objective": fit.objective,
            "objective_start": fit.objective_start,
            "objective_fitted": fit.objective_fitted, "evaluations": fit.evaluations,
            "parameters": [{"keys": list(p.keys), "start": p.start, "fitted": p.fitted,
                            "ratio": p.ratio, "range": [p.lower, p.upper], "bound": p.bound,
                            "constrained": p.constrained} for p in fit.parameters]}


def fitted_yaml(fit: Fit, measured: list[FrequencyMeasurement]) -> str:
    """The fitted system file, headed by what was fitted to what."""
    system = dataclasses.replace(fit.fitted, name=f"{fit.start.name}, fitted")
    sources = ", ".join(str(m.path) for m in measured)
    objective = "eq. C.1" if fit.objective == "c1" else f"objective {fit.objective}"
    lines = [f"Fitted by shimmy-drake fit ({fit.tyre}, {objective}) to {sources}",
             f"objective {fit.objective_start:.6g} -> {fit.objective_fitted:.6g} in "
             f"{fit.evaluations} evaluations; free parameters [% of start]:"]
    lines += [f"  {', '.join(p.keys)}: {100 * p.ratio:.1f} % "
              f"(range {100 * p.lower:g}-{100 * p.upper:g} %)"
              + (f", on its {p.bound} bound" if p.bound else "") for p in fit.parameters]
    return "".join(f"# {line}\n" for line in lines) + yaml_dump_typed(system)


def write_fit(fit: Fit, measured: list[FrequencyMeasurement], out: Path) -> list[Path]:
    """fitted_<tyre>.yaml, fit_<tyre>.md and .csv, and fit_<tyre>_<km/h>kmh.png per speed."""
    stem = f"fit_{fit.tyre}"
    paths = [write_text(out / f"fitted_{fit.tyre}.yaml", fitted_yaml(fit, measured)),
             write_text(out / f"{stem}.md", fit.table() + "\n"),
             write_csv(out / f"{stem}.csv",
                       ["keys", "start", "fitted", "ratio", "lower", "upper", "bound"],
                       [[" ".join(p.keys), p.start, p.fitted, p.ratio, p.lower, p.upper,
                         p.bound] for p in fit.parameters])]
    for measurement in measured:
        before = model_responses(fit.start, fit.tyre, measurement, PLOT_POINTS)
        after = model_responses(fit.fitted, fit.tyre, measurement, PLOT_POINTS)
        for data, start, end in zip(measurement.responses, before, after, strict=True):
            figure = plot_bode([dataclasses.replace(start, tyre=f"{fit.tyre}, start"),
                                dataclasses.replace(end, tyre=f"{fit.tyre}, fitted")],
                               f"{fit.start.name}: fit to {measurement.path.name}",
                               measured=data)
            name = f"{stem}_{measurement.input}_{data.speed * 3.6:.0f}kmh.png"
            paths.append(save_figure(figure, out / name))
            plt.close(figure)
    return paths
