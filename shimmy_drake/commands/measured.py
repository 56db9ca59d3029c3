"""The measured-data commands, ``shimmy-drake compare`` (tyre models against a measured rig
response: thesis tables 3.2 and 3.4, with the model responses plotted over the measurement)
and ``shimmy-drake fit`` (the options that define a fit, and its files: the fitted system
file, the table C.1 of the result, before/after plots over the measurement)."""

from __future__ import annotations

import argparse
import dataclasses
from pathlib import Path
from typing import TYPE_CHECKING

from shimmy_drake.analysis.free_parameters import DEFAULT_BOUNDS, FreeParameter, SumConstraint
from shimmy_drake.commands.common import (
    Command,
    emit,
    output_options,
    positive,
    system_options,
    tyre_option,
)
from shimmy_drake.errors import ShimmyError
from shimmy_drake.io.output import save_figure, write_csv, write_text
from shimmy_drake.parameters import System, load_system
from shimmy_drake.tyres import tyre_names

if TYPE_CHECKING:  # the fit, the comparison and the plots load scipy, Drake and matplotlib
    from shimmy_drake.analysis.comparison import Comparison
    from shimmy_drake.analysis.identification import Fit
    from shimmy_drake.io.measurements import FrequencyMeasurement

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
    from pydrake.common.yaml import yaml_dump_typed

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
    import matplotlib.pyplot as plt

    from shimmy_drake.analysis.comparison import PLOT_POINTS, model_responses
    from shimmy_drake.plots.rig import plot_bode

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


def write_comparison(comparison: Comparison, system: System, out: Path) -> list[Path]:
    """compare_<input>.csv (the errors), .md (the table) and the plots over the measurement."""
    import matplotlib.pyplot as plt

    from shimmy_drake.analysis.comparison import PLOT_POINTS, model_responses
    from shimmy_drake.io.measurements import StepMeasurement
    from shimmy_drake.plots.rig import plot_bode, plot_step_responses

    measured = comparison.measurement
    stem = f"compare_{measured.input}"
    paths = [write_csv(out / f"{stem}.csv", ["tyre", "output", "metric", "speed_m_s", "error"],
                       [dataclasses.astuple(e) for e in comparison.errors])]
    paths.append(write_text(out / f"{stem}.md", comparison.table() + "\n"))
    if isinstance(measured, StepMeasurement):
        figures = {f"{stem}_step.png": plot_step_responses(
            list(comparison.responses.values()), system.name, measured=measured)}
    else:
        dense = {tyre: model_responses(system, tyre, measured, PLOT_POINTS)
                 for tyre in comparison.responses}
        figures = {f"{stem}_{m.speed * 3.6:.0f}kmh.png": plot_bode(
            [dense[t][k] for t in dense], system.name, measured=m)
            for k, m in enumerate(measured.responses)}
    for name, figure in figures.items():
        paths.append(save_figure(figure, out / name))
        plt.close(figure)
    return paths


def _measured_arguments(parser: argparse.ArgumentParser) -> None:
    system_options(parser, speed=False, default="passenger_car_tyre")
    parser.add_argument("--measured", required=True, action="append", type=Path,
                        metavar="FILE", help="measurement CSV (see "
                        "shimmy_drake.io.measurements; may repeat for fit)")
    output_options(parser)


def compare_arguments(parser: argparse.ArgumentParser) -> None:
    _measured_arguments(parser)
    tyre_option(parser, many=True, what="default: all three")


def compare_run(args: argparse.Namespace) -> int:
    from shimmy_drake.analysis.comparison import compare
    from shimmy_drake.io.measurements import read_measurement

    system = load_system(args.system, args.overrides)
    if len(args.measured) != 1:
        raise ShimmyError("--measured: compare takes one measurement file")
    tyres = args.tyre or tyre_names(system)
    result = compare(system, tyres, read_measurement(args.measured[0]))
    if not args.json:
        print(result.table())
    return emit(args, result.document, lambda: write_comparison(result, system, args.out))


def fit_arguments(parser: argparse.ArgumentParser) -> None:
    _measured_arguments(parser)
    tyre_option(parser, many=False)
    parser.add_argument("--preset", choices=sorted(PRESETS),
                        help="table_c1: the free parameters, ranges and eq. C.2 constraints "
                             "of thesis appendix C")
    parser.add_argument("--free", action="append", default=[], metavar="KEY[,KEY][=LO:HI]",
                        help="a fitted parameter (tied keys share a factor), bounds as "
                             "fractions of the start (default 0.75:1.25); may repeat")
    parser.add_argument("--keep-sum", action="append", default=[], metavar="KEY+KEY[=TOTAL]",
                        help="equality constraint, e.g. rim.mass+tyre.belt.mass (eq. C.2); "
                             "TOTAL defaults to the starting sum; may repeat")
    parser.add_argument("--floor", type=float, default=10.0,
                        help="absolute term of the objective eq. C.1 (default: 10, the "
                             "thesis's)")
    parser.add_argument("--objective", choices=("c1", "relative"), default="c1",
                        help="c1: eq. C.1, each part relative to itself (default); relative: "
                             "relative to |H|, robust to noise proportional to |H|")


def fit_run(args: argparse.Namespace) -> int:
    from shimmy_drake.analysis.identification import fit_parameters
    from shimmy_drake.io.measurements import read_frequency_measurement

    system = load_system(args.system, args.overrides)
    measured = [read_frequency_measurement(path) for path in args.measured]
    free, constraints = fit_options(args.preset, args.free, args.keep_sum)
    result = fit_parameters(system, args.tyre, measured, free, constraints,
                            floor=positive(args.floor, "--floor", "N/rad or N m/rad"),
                            objective=args.objective)
    if not args.json:
        print(result.table())
        print(f"objective ({args.objective}): {result.objective_start:.6g} -> "
              f"{result.objective_fitted:.6g} ({result.evaluations} evaluations)")
    return emit(args, lambda: fit_document(result), lambda: write_fit(result, measured,
                                                                      args.out))


COMMANDS = {"compare": Command(compare_arguments, compare_run),
            "fit": Command(fit_arguments, fit_run)}
