"""The ``shimmy-drake`` command (design: command-line contract).

Every error in the user's input ends the command with exit code 2 and one line on stderr
naming the file or option, the key, the value and the rule; never a traceback.
"""

import argparse
import json
import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from shimmy_drake.castered_parameters import CasteredWheelSystem
from shimmy_drake.errors import ShimmyError
from shimmy_drake.parameters import System, builtin_systems, load_system, with_values
from shimmy_drake.tyres import all_tyre_names, tyre_names


def _system_options(parser: argparse.ArgumentParser, *, speed: bool = True,
                    default: str = "passenger_car") -> None:
    parser.add_argument(
        "--system", default=default,
        help=f"built-in system ({', '.join(builtin_systems())}) or path to a YAML file "
             f"(default: {default})",
    )
    parser.add_argument(
        "--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
        help="override a parameter, e.g. --set axle.caster_deg=3.5 (may repeat)",
    )
    if speed:
        parser.add_argument("--speed", help="forward speed V [m/s] (default: the system's)")


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="shimmy-drake",
        description="Shimmy stability of steered wheels with dynamic tyre models, on Drake.",
    )
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    modes = commands.add_parser("modes", help="eigenvalues and modes at one speed")
    _system_options(modes)
    modes.add_argument("--tyre", required=True, choices=all_tyre_names(), help="tyre model")
    modes.add_argument("--json", action="store_true", help="print one JSON document")
    modes.add_argument("--delay", choices=("pade", "smiley"), default="pade",
                       help="castered stretched string: the delay 2h/V by the Pade model "
                            "(default) or by Smiley's truncated series (Collins eq. 25)")

    analyze = commands.add_parser(
        "analyze", help="the main job: modes and speed sweeps of every tyre model, as a report"
    )
    _system_options(analyze, speed=False)
    analyze.add_argument("--tyre", action="append", choices=all_tyre_names(),
                         help="tyre model (may repeat; default: all)")
    analyze.add_argument("--speeds", default="1:40:79", metavar="START:STOP:N",
                         help="speed range of the sweep [m/s] (default: 1:40:79)")
    analyze.add_argument("--out", default="shimmy-out", type=Path,
                         help="output folder (default: ./shimmy-out)")
    _rig_parsers(commands)
    _sweep_parsers(commands)
    _measurement_parsers(commands)
    simulate = commands.add_parser("simulate", help="transient response with Drake's Simulator")
    _system_options(simulate)
    simulate.add_argument("--tyre", required=True, choices=all_tyre_names(), help="tyre model")
    simulate.add_argument("--duration", type=float, default=2.0, help="[s] (default: 2)")
    simulate.add_argument("--initial", action="append", default=[], metavar="STATE=VALUE",
                          help="initial state, e.g. psi_a=0.01 (may repeat; SI units)")
    simulate.add_argument("--pulse", metavar="MOMENT:START:STOP",
                          help="steering moment pulse [N m] from START to STOP [s]")
    simulate.add_argument("--integrator", default="runge_kutta3",
                          help="Drake integration scheme (default: runge_kutta3)")
    simulate.add_argument("--accuracy", type=float, default=1e-6,
                          help="integrator target accuracy (default: 1e-6)")
    simulate.add_argument("--samples", type=int, default=1001, help="output points")
    simulate.add_argument("--html", type=Path, metavar="FILE",
                          help="also write an animated 3D view (self-contained HTML, Meshcat)")
    simulate.add_argument("--magnify", type=float, default=20.0,
                          help="magnification of the motion in the 3D view (default: 20)")
    simulate.add_argument("--json", action="store_true", help="print one JSON document")
    simulate.add_argument("--out", default="shimmy-out", type=Path,
                          help="output folder (default: ./shimmy-out)")
    curves = commands.add_parser("curves", help="steady-state tyre curves on a flat-bed rig")
    _system_options(curves, speed=False, default="passenger_car_tyre")
    curves.add_argument("--law", default="fiala",
                        help="slip law: fiala, magic_formula or table (default: fiala)")
    curves.add_argument("--loads", default="200,400,600,800", metavar="KG[,KG...]",
                        help="vertical loads [kg] (default: Blundell's 200,400,600,800)")
    curves.add_argument("--slip", default="-10:10:81", metavar="START:STOP:N",
                        help="slip angles [deg], e.g. --slip=-10:10:81 (the default)")
    curves.add_argument("--json", action="store_true", help="print one JSON document")
    curves.add_argument("--out", default="shimmy-out", type=Path,
                        help="output folder (default: ./shimmy-out)")
    _ring_parser(commands)
    return parser


def _ring_parser(commands) -> None:
    ring = commands.add_parser("ring", help="in-plane flexible ring tyre: Campbell diagram, "
                                            "free and forced response (La Paglia et al.)")
    _system_options(ring, speed=False, default="flexible_ring_pirelli")
    ring.add_argument("--campbell", action="store_true",
                      help="the Campbell diagram only (fig. 5); default: figs 5, 6 and 7")
    ring.add_argument("--speeds", default="0:100:51", metavar="START:STOP:N",
                      help="angular speeds of the Campbell diagram [rad/s] (default: 0:100:51)")
    ring.add_argument("--harmonics", type=int, metavar="N",
                      help="highest circumferential harmonic, n = 0..N (default: the system's)")
    ring.add_argument("--json", action="store_true",
                      help="with --campbell: print one JSON document")
    ring.add_argument("--out", default="shimmy-out", type=Path,
                      help="output folder (default: ./shimmy-out)")


def _sweep_parsers(commands) -> None:
    mapping = commands.add_parser("map", help="stability map over two parameters")
    _system_options(mapping, speed=False)
    mapping.add_argument("--tyre", required=True, choices=all_tyre_names(), help="tyre model")
    mapping.add_argument("--x", required=True, metavar="KEY=START:STOP:N",
                         help="horizontal axis: a parameter key or speed")
    mapping.add_argument("--y", required=True, metavar="KEY=START:STOP:N",
                         help="vertical axis: a parameter key or speed")
    mapping.add_argument("--speed", metavar="V[,V...]",
                         help="forward speed(s) [m/s] (default: the system's)")
    mapping.add_argument("--json", action="store_true", help="print one JSON document")
    mapping.add_argument("--out", default="shimmy-out", type=Path,
                         help="output folder (default: ./shimmy-out)")
    mapping.add_argument("--delay", choices=("pade", "smiley"), default="pade",
                         help="castered stretched string: Pade model (default) or Smiley")
    mapping.add_argument("--resume", action="store_true",
                         help="continue an interrupted map from its partial file in --out")
    sweep = commands.add_parser("sweep", help="suspension modes tracked along one parameter")
    _system_options(sweep, speed=False)
    sweep.add_argument("--tyre", action="append", choices=all_tyre_names(),
                       help="tyre model (may repeat; default: all; one with --json)")
    sweep.add_argument("--param", required=True, metavar="KEY=START:STOP:N",
                       help="the swept parameter key, or speed")
    sweep.add_argument("--speed", type=float, help="forward speed V [m/s] (default: system's)")
    sweep.add_argument("--json", action="store_true", help="print one JSON document")
    sweep.add_argument("--out", default="shimmy-out", type=Path,
                       help="output folder (default: ./shimmy-out)")


def _measurement_parsers(commands) -> None:
    from shimmy_drake.fit_job import PRESETS

    compare = commands.add_parser("compare", help="tyre models against a measured rig "
                                                  "response: thesis tables 3.2 and 3.4")
    fit = commands.add_parser("fit", help="fit tyre parameters to measured frequency "
                                          "responses (thesis appendix C)")
    for parser in (compare, fit):
        _system_options(parser, speed=False, default="passenger_car_tyre")
        parser.add_argument("--measured", required=True, action="append", type=Path,
                            metavar="FILE", help="measurement CSV (see "
                            "shimmy_drake.measurements; may repeat for fit)")
        parser.add_argument("--json", action="store_true", help="print one JSON document")
        parser.add_argument("--out", default="shimmy-out", type=Path,
                            help="output folder (default: ./shimmy-out)")
    compare.add_argument("--tyre", action="append", choices=all_tyre_names(),
                         help="tyre model (may repeat; default: all three)")
    fit.add_argument("--tyre", required=True, choices=all_tyre_names(), help="tyre model")
    fit.add_argument("--preset", choices=sorted(PRESETS),
                     help="table_c1: the free parameters, ranges and eq. C.2 constraints of "
                          "thesis appendix C")
    fit.add_argument("--free", action="append", default=[], metavar="KEY[,KEY][=LO:HI]",
                     help="a fitted parameter (tied keys share a factor), bounds as fractions "
                          "of the start (default 0.75:1.25); may repeat")
    fit.add_argument("--keep-sum", action="append", default=[], metavar="KEY+KEY[=TOTAL]",
                     help="equality constraint, e.g. rim.mass+tyre.belt.mass (eq. C.2); "
                          "TOTAL defaults to the starting sum; may repeat")
    fit.add_argument("--floor", type=float, default=10.0,
                     help="absolute term of the objective eq. C.1 (default: 10, the thesis's)")
    fit.add_argument("--objective", choices=("c1", "relative"), default="c1",
                     help="c1: eq. C.1, each part relative to itself (default); relative: "
                          "relative to |H|, robust to noise proportional to |H|")


def _rig_parsers(commands) -> None:
    from shimmy_drake.rig import INPUTS

    step = commands.add_parser("step", help="tyre rig: step responses (thesis figs 3.1-3.4)")
    bode = commands.add_parser("bode", help="tyre rig: frequency responses (figs 3.6-3.11)")
    for parser in (step, bode):
        _system_options(parser, speed=False, default="passenger_car_tyre")
        parser.add_argument("--tyre", action="append", choices=all_tyre_names(),
                            help="tyre model (may repeat; default: all; one with --json)")
        parser.add_argument("--input", required=True, choices=INPUTS, help="rig input")
        parser.add_argument("--json", action="store_true", help="print one JSON document")
        parser.add_argument("--out", default="shimmy-out", type=Path,
                            help="output folder (default: ./shimmy-out)")
    step.add_argument("--speed", type=float, default=0.05,
                      help="forward speed V [m/s] (default: 0.05, as the thesis)")
    step.add_argument("--amplitude", type=float, default=1.0,
                      help="step size: deg for side_slip and yaw, deg/m for turn_slip "
                           "(default: 1)")
    step.add_argument("--distance", type=float, default=2.0,
                      help="travelled distance to simulate [m] (default: 2)")
    step.add_argument("--samples", type=int, default=2001, help="output points (default 2001)")
    bode.add_argument("--speed", default="6.944,16.389,25.556", metavar="V[,V...]",
                      help="forward speed(s) [m/s] (default: 25, 59 and 92 km/h)")
    bode.add_argument("--frequency", default="0.1:100:300", metavar="START:STOP:N",
                      help="frequency grid [Hz], log spaced (default: 0.1:100:300)")


def _load(args: argparse.Namespace) -> System:
    system = load_system(args.system, args.overrides)
    if getattr(args, "speed", None) is not None:
        system = with_values(system, {"speed": args.speed}, source=f"--speed {args.speed}")
    return system


def parse_range(text: str, option: str) -> np.ndarray:
    """``START:STOP:N`` as N evenly spaced values."""
    parts = text.split(":")
    try:
        start, stop, count = float(parts[0]), float(parts[1]), int(parts[2])
        if len(parts) != 3 or count < 2:
            raise ValueError
    except (ValueError, IndexError) as error:
        raise ShimmyError(
            f"{option} '{text}': expected START:STOP:N with N >= 2, e.g. 1:40:79"
        ) from error
    return np.linspace(start, stop, count)


def _modes(args: argparse.Namespace) -> int:
    from shimmy_drake.analysis.sweep import modes_at
    from shimmy_drake.diagrams import build_front_axle

    system = _load(args)
    if args.delay == "smiley":
        return _smiley_modes(args, system)
    analysis = modes_at(build_front_axle(system, args.tyre))
    document = {
        "system": system.name,
        "tyre": args.tyre,
        "speed": system.speed,
        "states": list(analysis.state_names),
        "eigenvalues": [[float(v.real), float(v.imag)] for v in analysis.eigenvalues],
        "modes": [mode.as_dict() for mode in analysis.modes],
        "stable": analysis.stable,
    }
    if args.json:
        print(json.dumps(document, indent=2))
        return 0
    print(f"{system.name}, {args.tyre} tyre, V = {system.speed:g} m/s: "
          f"{'stable' if analysis.stable else 'UNSTABLE'}")
    print(f"{'kind':<11}{'eigenvalue [1/s]':>26}{'f [Hz]':>9}{'zeta [-]':>10}"
          f"{'eta [rad/m]':>12}{'xi [deg]':>9}")
    for mode in analysis.modes:
        value = mode.eigenvalue
        print(f"{mode.kind:<11}{value.real:>12.4f} {value.imag:+12.4f}j{mode.frequency_hz:>9.3f}"
              f"{mode.damping_ratio:>10.4f}{mode.amplitude_ratio:>12.3f}{mode.phase_deg:>9.1f}")
    real = [v for v in analysis.eigenvalues if abs(v.imag) == 0.0]
    if real:
        print("real eigenvalues [1/s]: " + ", ".join(f"{v.real:.4f}" for v in real))
    return 0


def _check_smiley(args: argparse.Namespace, system) -> None:
    if not (isinstance(system, CasteredWheelSystem) and args.tyre == "stretched_string"):
        raise ShimmyError("--delay smiley is for --tyre stretched_string on a castered wheel "
                          "system (e.g. collins_18x5.5_775lb)")


def _smiley_modes(args: argparse.Namespace, system) -> int:
    """Roots of Smiley's quartic (Collins eq. 25), its false root discarded and reported."""
    from shimmy_drake.analysis.castered import amplitude_ratio, smiley_roots

    _check_smiley(args, system)
    result = smiley_roots(system)
    roots = sorted(result.roots, key=lambda r: -r.real)
    oscillatory = [r for r in roots if r.imag > 0]
    note = ("no false root: B4 >= 0" if result.false_root is None else
            f"discarded the false root {result.false_root.real:.4g} 1/s of the truncated "
            f"series (B4 = {result.leading_coefficient:.3g} < 0, Collins sec. V)")
    document = {
        "system": system.name, "tyre": args.tyre, "delay": "smiley", "speed": system.speed,
        "states": [], "eigenvalues": [[float(r.real), float(r.imag)] for r in roots],
        "modes": [{"kind": "suspension", "eigenvalue": [r.real, r.imag],
                   "frequency_hz": r.imag / (2 * np.pi), "damping_ratio": -r.real / abs(r),
                   "amplitude_ratio": None, "phase_deg": None,
                   "peak_ratio": amplitude_ratio(r)} for r in oscillatory],
        "stable": bool(max(r.real for r in roots) < 0),
        "discarded_false_root": (None if result.false_root is None
                                 else [result.false_root.real, result.false_root.imag]),
        "note": note,
    }
    if args.json:
        print(json.dumps(document, indent=2))
        return 0
    print(f"{system.name}, stretched string by Smiley's truncation, V = {system.speed:g} m/s: "
          f"{'stable' if document['stable'] else 'UNSTABLE'}")
    for r in roots:
        print(f"  root {r.real:12.4f} {r.imag:+12.4f}j")
    print(f"  {note}")
    return 0


def _analyze(args: argparse.Namespace) -> int:
    from shimmy_drake.report import analyze

    system = _load(args)
    speeds = parse_range(args.speeds, "--speeds")
    if speeds.min() <= 0.0:
        raise ShimmyError(f"--speeds '{args.speeds}': speeds must be positive (m/s)")
    if isinstance(system, CasteredWheelSystem):
        raise ShimmyError(f"{args.system}: analyze is the front axle's job; for a castered "
                          "wheel use modes, map or sweep")
    for path in analyze(system, args.out, args.tyre or tyre_names(system), speeds):
        print(path)
    return 0


def _one_tyre_for_json(args: argparse.Namespace, system=None) -> list[str]:
    tyres = args.tyre or tyre_names(system)
    if args.json and len(tyres) != 1:
        raise ShimmyError("--json prints one tyre model's response: give exactly one --tyre")
    return tyres


def _positive(value: float, option: str, unit: str) -> float:
    if not value > 0.0:
        raise ShimmyError(f"{option} {value:g}: must be positive ({unit})")
    return value


def _step(args: argparse.Namespace) -> int:
    from shimmy_drake.rig_jobs import step_document, step_responses, write_steps

    system = load_system(args.system, args.overrides)
    tyres = _one_tyre_for_json(args)
    speed = _positive(args.speed, "--speed", "m/s")
    distance = _positive(args.distance, "--distance", "m")
    if args.samples < 2:
        raise ShimmyError(f"--samples {args.samples}: must be at least 2")
    amplitude = np.radians(args.amplitude)  # rad, or 1/m from deg/m for turn slip
    responses = step_responses(system, tyres, args.input, amplitude=amplitude, speed=speed,
                               distance=distance, samples=args.samples)
    return _emit(args, lambda: step_document(responses[0]),
                 lambda: write_steps(responses, system, args.out))


def _emit(args: argparse.Namespace, document, write) -> int:
    """Print the JSON ``document()`` with --json, else write the files and print their paths."""
    if args.json:
        print(json.dumps(document()))
    else:
        for path in write():
            print(path)
    return 0


def _bode(args: argparse.Namespace) -> int:
    from shimmy_drake.rig_jobs import bode_document, bode_responses, write_bode

    system = load_system(args.system, args.overrides)
    tyres = _one_tyre_for_json(args)
    speeds = _speeds(args.speed)
    grid = parse_range(args.frequency, "--frequency")
    if grid[0] <= 0.0 or grid[-1] <= grid[0]:
        raise ShimmyError(f"--frequency '{args.frequency}': need 0 < START < STOP (Hz)")
    frequency_hz = np.geomspace(grid[0], grid[-1], len(grid))
    if args.json and len(speeds) != 1:
        raise ShimmyError("--json prints the response at one speed: give one --speed")
    by_speed = {v: bode_responses(system, tyres, args.input, v, frequency_hz) for v in speeds}
    return _emit(args, lambda: bode_document(by_speed[speeds[0]][0][0]),
                 lambda: write_bode(by_speed, system, args.out))


def _map(args: argparse.Namespace) -> int:
    from shimmy_drake.sweep_jobs import parse_axis, run_map, write_map

    system = load_system(args.system, args.overrides)
    x, y = parse_axis(args.x, "--x", system), parse_axis(args.y, "--y", system)
    speeds = None if args.speed is None else _speeds(args.speed)
    if args.delay == "smiley":
        from shimmy_drake.analysis.castered import smiley_map

        _check_smiley(args, system)
        if speeds is not None:
            raise ShimmyError("--delay smiley maps at one speed: make speed an axis, or --set")
        result, discarded = smiley_map(system, x, y)
        print(f"Smiley: discarded the truncated series' false positive root (B4 < 0) at "
              f"{discarded} of {result.max_real.size} grid points", file=sys.stderr)
    else:
        result = run_map(system, args.tyre, x, y, speeds,
                         out=None if args.json else args.out, resume=args.resume)
    return _emit(args, result.document, lambda: write_map(result, system, args.out))


def _sweep(args: argparse.Namespace) -> int:
    from shimmy_drake.sweep_jobs import parse_axis, run_sweep, sweep_document, write_sweep

    system = _load(args)
    axis = parse_axis(args.param, "--param", system)
    tyres = _one_tyre_for_json(args, system)
    tracks = run_sweep(system, tyres, axis, system.speed)
    return _emit(args, lambda: sweep_document(system, tyres[0], axis[0], tracks[tyres[0]],
                                              system.speed),
                 lambda: write_sweep(tracks, axis[0], system, system.speed, args.out))


def _simulate(args: argparse.Namespace) -> int:
    from pydrake.systems.analysis import GetIntegrationSchemes

    from shimmy_drake.diagrams import build_front_axle
    from shimmy_drake.simulate_job import document, write
    from shimmy_drake.simulation import SteeringPulse, simulate

    system = _load(args)
    duration = _positive(args.duration, "--duration", "s")
    if args.integrator not in GetIntegrationSchemes():
        raise ShimmyError(f"--integrator {args.integrator}: choose one of "
                          f"{', '.join(GetIntegrationSchemes())}")
    initial = {}
    for item in args.initial:
        name, sep, value = item.partition("=")
        try:
            initial[name.strip()] = float(value)
        except ValueError as error:
            raise ShimmyError(f"--initial '{item}': expected STATE=NUMBER, e.g. "
                              "psi_a=0.01") from error
        if not sep:
            raise ShimmyError(f"--initial '{item}': expected STATE=NUMBER")
    pulse = None
    if args.pulse:
        try:
            pulse = SteeringPulse(*(float(v) for v in args.pulse.split(":")))
        except (TypeError, ValueError) as error:
            raise ShimmyError(f"--pulse '{args.pulse}': expected MOMENT:START:STOP, "
                              "e.g. 200:0:0.01") from error
    model = build_front_axle(system, args.tyre)
    transient = simulate(model, duration=duration, initial=initial, pulse=pulse,
                         integrator=args.integrator, accuracy=args.accuracy,
                         samples=max(args.samples, 2))

    def files() -> list[Path]:
        paths = write(transient, system, args.tyre, args.out)
        if args.html is not None:
            from shimmy_drake.visualization import write_animation

            paths.append(write_animation(model, transient, args.html,
                                         magnification=_positive(args.magnify, "--magnify",
                                                                 "-")))
        return paths

    return _emit(args, lambda: document(transient), files)


def _curves(args: argparse.Namespace) -> int:
    from shimmy_drake.curves import plot_curves, steady_curves
    from shimmy_drake.output import save_figure, write_csv

    system = load_system(args.system, args.overrides)
    try:
        loads = [float(v) for v in args.loads.split(",")]
    except ValueError as error:
        raise ShimmyError(f"--loads '{args.loads}': expected KG[,KG...]") from error
    loads = [_positive(v, "--loads", "kg") for v in loads]
    curves = steady_curves(system, args.law, loads, parse_range(args.slip, "--slip"))

    def write() -> list[Path]:
        rows = [[load, slip, curves.lateral_force[i, k], curves.aligning_moment[i, k]]
                for i, load in enumerate(curves.loads_kg)
                for k, slip in enumerate(curves.slip_deg)]
        paths = [write_csv(args.out / f"curves_{args.law}.csv",
                           ["load_kg", "slip_deg", "Fy_N", "Mz_Nm"], rows)]
        figure = plot_curves(curves, system.name)
        paths.append(save_figure(figure, args.out / f"curves_{args.law}.png"))
        return paths

    return _emit(args, curves.document, write)


def _compare(args: argparse.Namespace) -> int:
    from shimmy_drake.comparison import compare, write_comparison
    from shimmy_drake.measurements import read_measurement

    system = load_system(args.system, args.overrides)
    if len(args.measured) != 1:
        raise ShimmyError("--measured: compare takes one measurement file")
    tyres = args.tyre or tyre_names(system)
    result = compare(system, tyres, read_measurement(args.measured[0]))
    if not args.json:
        print(result.table())
    return _emit(args, result.document, lambda: write_comparison(result, system, args.out))


def _fit(args: argparse.Namespace) -> int:
    from shimmy_drake.analysis.identification import fit_parameters
    from shimmy_drake.fit_job import fit_document, fit_options, write_fit
    from shimmy_drake.measurements import read_frequency_measurement

    system = load_system(args.system, args.overrides)
    measured = [read_frequency_measurement(path) for path in args.measured]
    free, constraints = fit_options(args.preset, args.free, args.keep_sum)
    result = fit_parameters(system, args.tyre, measured, free, constraints,
                            floor=_positive(args.floor, "--floor", "N/rad or N m/rad"),
                            objective=args.objective)
    if not args.json:
        print(result.table())
        print(f"objective ({args.objective}): {result.objective_start:.6g} -> "
              f"{result.objective_fitted:.6g} ({result.evaluations} evaluations)")
    return _emit(args, lambda: fit_document(result), lambda: write_fit(result, measured,
                                                                       args.out))


def _ring(args: argparse.Namespace) -> int:
    from shimmy_drake.analysis.ring_modes import campbell
    from shimmy_drake.ring_jobs import ring_figures, write_campbell
    from shimmy_drake.ring_parameters import FlexibleRingSystem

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
    if not args.campbell:
        return _emit(args, None, lambda: ring_figures(system, speeds, args.out,
                                                      args.harmonics))
    diagram = campbell(system, speeds, harmonics=args.harmonics)
    return _emit(args, diagram.document, lambda: write_campbell(diagram, args.out))


def _check_ring_only_in_ring(args: argparse.Namespace) -> None:
    """A flexible ring file is for ``ring`` alone; the other commands need a wheel on a
    suspension or a test machine."""
    from shimmy_drake.parameters import schema_of_text, system_path
    from shimmy_drake.ring_parameters import FlexibleRingSystem

    if args.command == "ring" or getattr(args, "system", None) is None:
        return
    path = system_path(args.system)
    if path.is_file() and schema_of_text(path.read_text()) is FlexibleRingSystem:
        raise ShimmyError(f"--system {args.system}: a flexible ring tyre; use shimmy-drake ring")


def _speeds(text: str) -> list[float]:
    try:
        speeds = [float(v) for v in text.split(",")]
    except ValueError as error:
        raise ShimmyError(f"--speed '{text}': expected V[,V...] in m/s") from error
    return [_positive(v, "--speed", "m/s") for v in speeds]


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``shimmy-drake`` console script."""
    args = _parser().parse_args(argv)
    try:
        _check_ring_only_in_ring(args)
        commands = {"modes": _modes, "analyze": _analyze, "step": _step, "bode": _bode,
                    "map": _map, "sweep": _sweep, "simulate": _simulate,
                    "curves": _curves, "compare": _compare, "fit": _fit,
                    "ring": _ring}
        return commands[args.command](args)
    except ShimmyError as error:
        print(f"shimmy-drake: error: {error}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # the reader of stdout went away (e.g. | head)
        sys.stderr.close()
        return 0


if __name__ == "__main__":
    sys.exit(main())
