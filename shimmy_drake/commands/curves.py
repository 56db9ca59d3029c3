"""``shimmy-drake curves``: steady-state tyre curves on a flat-bed rig (Blundell and Harty,
sec. 5.7-5.8), as JSON, or as CSV and PNG files."""

import argparse
from pathlib import Path

from shimmy_drake.commands.common import (
    Command,
    check_grid,
    emit,
    grid_limit_option,
    output_options,
    parse_range,
    positive,
    system_options,
)
from shimmy_drake.errors import ShimmyError


def arguments(parser: argparse.ArgumentParser) -> None:
    system_options(parser, speed=False, default="passenger_car_tyre")
    parser.add_argument("--law", default="fiala",
                        help="slip law: fiala, magic_formula or table (default: fiala)")
    parser.add_argument("--loads", default="200,400,600,800", metavar="KG[,KG...]",
                        help="vertical loads [kg] (default: Blundell's 200,400,600,800)")
    parser.add_argument("--slip", default="-10:10:81", metavar="START:STOP:N",
                        help="slip angles [deg], e.g. --slip=-10:10:81 (the default)")
    output_options(parser)
    grid_limit_option(parser, 1_000_000)


def run(args: argparse.Namespace) -> int:
    import matplotlib.pyplot as plt

    from shimmy_drake.analysis.curves import steady_curves
    from shimmy_drake.io.output import save_figure, write_csv
    from shimmy_drake.parameters import load_system
    from shimmy_drake.plots.curves import plot_curves

    system = load_system(args.system, args.overrides)
    try:
        loads = [float(v) for v in args.loads.split(",")]
    except ValueError as error:
        raise ShimmyError(f"--loads '{args.loads}': expected KG[,KG...]") from error
    loads = [positive(v, "--loads", "kg") for v in loads]
    slip = parse_range(args.slip, "--slip")
    # Per point: F_y and M_z, in the arrays, the table and the JSON document.
    check_grid("--loads/--slip", (len(loads), len(slip)), args.max_points,
               len(loads) * len(slip) * 300, "slip law evaluations")
    curves = steady_curves(system, args.law, loads, slip)

    def write() -> list[Path]:
        rows = [[load, slip, curves.lateral_force[i, k], curves.aligning_moment[i, k]]
                for i, load in enumerate(curves.loads_kg)
                for k, slip in enumerate(curves.slip_deg)]
        paths = [write_csv(args.out / f"curves_{args.law}.csv",
                           ["load_kg", "slip_deg", "Fy_N", "Mz_Nm"], rows)]
        figure = plot_curves(curves, system.name)
        paths.append(save_figure(figure, args.out / f"curves_{args.law}.png"))
        plt.close(figure)
        return paths

    return emit(args, curves.document, write)


COMMANDS = {"curves": Command(arguments, run)}
