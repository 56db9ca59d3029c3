"""The ``shimmy-drake ring`` command: the flexible ring tyre's Campbell diagram, free response
and transfer inertance (La Paglia et al. figs 5-7), as JSON or as PNG and CSV files."""

from __future__ import annotations

import argparse
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from shimmy_drake.commands.common import (
    Command,
    check_grid,
    emit,
    grid_limit_option,
    output_options,
    parse_range,
    system_options,
    whole_number,
)
from shimmy_drake.errors import ShimmyError
from shimmy_drake.io.output import save_figure, write_csv
from shimmy_drake.parameters.ring import FlexibleRingSystem

if TYPE_CHECKING:  # imported where used: the parser needs neither Drake nor matplotlib
    from shimmy_drake.analysis.ring_modes import Campbell
    from shimmy_drake.analysis.ring_response import FreeResponse, Inertance

# Speeds of the Campbell diagram by default [rad/s]: rest to 100 rad/s (119 km/h at the
# paper's 0.330 m rolling radius).
DEFAULT_SPEEDS = np.linspace(0.0, 100.0, 51)
# Frequencies of the inertance, the paper's 0-300 Hz (sec. 3, fig. 7) [Hz].
INERTANCE_HZ = np.linspace(1.0, 300.0, 600)
# Free response: harmonic, initial radial amplitude [m] and the plot's magnification.
FREE_ORDER, FREE_AMPLITUDE, FREE_MAGNIFY = 3, 0.005, 6.0


def write_campbell(diagram: Campbell, out: Path) -> list[Path]:
    """ring_campbell.csv (every speed and n, both frames) and ring_campbell.png."""
    from shimmy_drake.plots.ring import plot_campbell

    forward_rotating, backward_rotating = diagram.rotating_frame()
    rows = [[speed, n, diagram.forward_hz[i, k], diagram.backward_hz[i, k],
             forward_rotating[i, k], backward_rotating[i, k]]
            for i, n in enumerate(diagram.orders)
            for k, speed in enumerate(diagram.speeds_rad_s)]
    paths = [write_csv(out / "ring_campbell.csv",
                       ["speed_rad_s", "n", "forward_hz", "backward_hz",
                        "forward_rotating_frame_hz", "backward_rotating_frame_hz"], rows)]
    return paths + [_save(plot_campbell(diagram), out / "ring_campbell.png")]


def write_free_response(responses: Sequence[FreeResponse], out: Path) -> list[Path]:
    """ring_free_response.csv (w at every frame and angle) and ring_free_response.png."""
    from shimmy_drake.plots.ring import plot_free_response

    rows = [[r.angular_speed, t, np.degrees(theta), r.radial[k, j]]
            for r in responses for k, t in enumerate(r.time)
            for j, theta in enumerate(r.angles)]
    paths = [write_csv(out / "ring_free_response.csv",
                       ["speed_rad_s", "time_s", "theta_rotating_deg", "w_m"], rows)]
    figure = plot_free_response(list(responses), FREE_MAGNIFY)
    return paths + [_save(figure, out / "ring_free_response.png")]


def write_inertance(curves: Sequence[Inertance], out: Path) -> list[Path]:
    """ring_inertance.csv (magnitude, phase, real and imaginary parts) and the PNG."""
    from shimmy_drake.plots.ring import plot_inertance

    rows = [[c.angular_speed, f, abs(v), np.degrees(np.angle(v)), v.real, v.imag]
            for c in curves for f, v in zip(c.frequency_hz, c.values, strict=True)]
    paths = [write_csv(out / "ring_inertance.csv",
                       ["speed_rad_s", "frequency_hz", "magnitude_m_s2_per_N", "phase_deg",
                        "real", "imag"], rows)]
    return paths + [_save(plot_inertance(list(curves)), out / "ring_inertance.png")]


def _save(figure, path: Path) -> Path:
    import matplotlib.pyplot as plt

    save_figure(figure, path)
    plt.close(figure)
    return path


def paper_cases(system: FlexibleRingSystem) -> list[float]:
    """The speeds of figs 6 and 7: at rest and the system's Omega [rad/s]."""
    return [0.0, system.angular_speed]


def ring_figures(system: FlexibleRingSystem, speeds: Sequence[float], out: Path,
                 harmonics: int | None = None) -> list[Path]:
    """All three figures with their tables: Campbell over ``speeds`` [rad/s] (truncated at
    ``harmonics``, default the smallest exact one), the free response, and the inertance at
    rest and at the system's Omega with the system's N."""
    from shimmy_drake.analysis.ring_modes import campbell
    from shimmy_drake.analysis.ring_response import free_response, inertance

    out = Path(out)
    paths = write_campbell(campbell(system, speeds, harmonics=harmonics), out)
    responses = [free_response(system, angular_speed=speed, order=FREE_ORDER,
                               amplitude=FREE_AMPLITUDE) for speed in paper_cases(system)]
    paths += write_free_response(responses, out)
    curves = [inertance(system, INERTANCE_HZ, angular_speed=speed)
              for speed in paper_cases(system)]
    return paths + write_inertance(curves, out)


def arguments(parser: argparse.ArgumentParser) -> None:
    system_options(parser, speed=False, default="flexible_ring_pirelli")
    parser.add_argument("--campbell", action="store_true",
                        help="the Campbell diagram only (fig. 5); default: figs 5, 6 and 7")
    parser.add_argument("--speeds", default="0:100:51", metavar="START:STOP:N",
                        help="angular speeds of the Campbell diagram [rad/s] "
                             "(default: 0:100:51)")
    parser.add_argument("--harmonics", type=whole_number(1, 100), metavar="N",
                        help="highest circumferential harmonic, n = 0..N (default: the "
                             "system's)")
    output_options(parser, json_help="with --campbell: print one JSON document")
    grid_limit_option(parser, 100_000)


def run(args: argparse.Namespace) -> int:
    from shimmy_drake.parameters import load_system, with_values

    system = load_system(args.system, args.overrides)
    if not isinstance(system, FlexibleRingSystem):
        raise ShimmyError(f"--system {args.system}: not a flexible ring system (a file with a "
                          "ring section, e.g. flexible_ring_pirelli)")
    if args.harmonics is not None:
        system = with_values(system, {"harmonics": args.harmonics},
                             source=f"--harmonics {args.harmonics}")
    speeds = parse_range(args.speeds, "--speeds")
    if speeds.min() < 0.0:
        raise ShimmyError(f"--speeds '{args.speeds}': angular speeds must be zero or positive "
                          "(rad/s)")
    if args.json and not args.campbell:
        raise ShimmyError("ring --json prints the Campbell diagram: add --campbell")
    # Per speed: the eigenvalues of the ring's harmonics (a few hundred numbers).
    check_grid("--speeds", (len(speeds),), args.max_points, len(speeds) * 4096,
               "Campbell diagram eigenvalue problems")
    if not args.campbell:
        return emit(args, None, lambda: ring_figures(system, speeds, args.out,
                                                     args.harmonics))
    from shimmy_drake.analysis.ring_modes import campbell

    diagram = campbell(system, speeds, harmonics=args.harmonics)
    return emit(args, diagram.document, lambda: write_campbell(diagram, args.out))


COMMANDS = {"ring": Command(arguments, run)}
