"""The sweep commands, ``shimmy-drake map`` and ``shimmy-drake sweep``: stability maps and
mode tracking over parameter keys, as JSON, or as NPZ, CSV and PNG files."""

import argparse
import sys
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from shimmy_drake.analysis.maps import StabilityMap, stability_map
from shimmy_drake.commands.common import (
    Command,
    check_smiley,
    emit,
    load,
    one_tyre_for_json,
    output_options,
    speeds,
    system_options,
    tyre_option,
)
from shimmy_drake.diagrams import build_front_axle
from shimmy_drake.errors import ShimmyError
from shimmy_drake.io.output import save_figure, write_csv, write_npz
from shimmy_drake.io.progress import Progress
from shimmy_drake.parameters import CasteredWheelSystem, System, field_of, with_values
from shimmy_drake.plots.maps import design_point, plot_amplitude_ratio, plot_max_real


def parse_axis(text: str, option: str, system: System) -> tuple[str, np.ndarray]:
    """``KEY=START:STOP:N`` as (key, N evenly spaced values), each value checked against
    the key's rule (``speed`` included)."""
    key, sep, grid = text.partition("=")
    parts = grid.split(":")
    try:
        if not sep or len(parts) != 3:
            raise ValueError
        start, stop, count = float(parts[0]), float(parts[1]), int(parts[2])
        if count < 2:
            raise ValueError
    except ValueError as error:
        raise ShimmyError(f"{option} '{text}': expected KEY=START:STOP:N with N >= 2, "
                          "e.g. axle.caster_deg=-20:20:201") from error
    key = key.strip()
    field_of(key, option, type(system))
    for value in (start, stop):  # the rule holds at both ends, so everywhere between
        with_values(system, {key: value}, source=f"{option} {text}")
    return key, np.linspace(start, stop, count)


def run_map(system: System, tyre: str, x, y, speeds, *, out: Path | None,
            resume: bool = False, quiet: bool = False) -> StabilityMap:
    """The map, with a progress line on stderr and, with ``out``, a resumable partial file."""
    model = build_front_axle(system, tyre)
    rows = len(y[1]) * (1 if speeds is None or "speed" in (x[0], y[0]) else len(speeds))
    progress = None if quiet else Progress(f"map {tyre}", rows)
    partial = None if out is None else Path(out) / f"map_{tyre}.partial.npz"
    return stability_map(model, x, y, speeds, partial=partial, resume=resume,
                         on_row=None if progress is None else progress.advance)


def write_map(m: StabilityMap, system: System, out: Path) -> list[Path]:
    """map_<tyre>.npz, map_<tyre>.csv and one PNG per speed."""
    out = Path(out)
    paths = [write_npz(out / f"map_{m.tyre}.npz", x_key=np.array(m.x_key),
                       x_values=m.x_values, y_key=np.array(m.y_key), y_values=m.y_values,
                       speeds=m.speeds, max_real=m.max_real, monotonic=m.monotonic,
                       stable=m.stable, amplitude_ratio=m.amplitude_ratio,
                       frequency_hz=m.frequency_hz)]
    rows = [[m.speeds[s], m.y_values[j], m.x_values[i], m.max_real[s, j, i],
             bool(m.stable[s, j, i]), bool(m.monotonic[s, j, i]), m.amplitude_ratio[s, j, i],
             m.frequency_hz[s, j, i]]
            for s, j, i in np.ndindex(m.max_real.shape)]
    paths.append(write_csv(out / f"map_{m.tyre}.csv",
                           ["speed_m_s", m.y_key, m.x_key, "max_real_1_s", "stable",
                            "monotonic", "amplitude_ratio", "frequency_hz"], rows))
    castered = isinstance(system, CasteredWheelSystem)
    for s, speed in enumerate(m.speeds):
        figure = (plot_amplitude_ratio(m, system.name, s, design=design_point(system, m))
                  if castered
                  else plot_max_real(m, system, s))
        paths.append(save_figure(figure, out / f"map_{m.tyre}_{speed:g}ms.png"))
        plt.close(figure)
    return paths


def run_sweep(system: System, tyres: list[str], axis, speed: float | None) -> dict:
    """(modal analyses, tracked suspension modes) of each tyre model along ``axis`` =
    (key, values)."""
    from shimmy_drake.analysis.sweep import parameter_sweep

    return {tyre: parameter_sweep(build_front_axle(system, tyre), axis[0], axis[1], speed)
            for tyre in tyres}


def sweep_document(system: System, tyre: str, key: str, tracks, speed: float) -> dict:
    """JSON of ``sweep --json``: the tracked modes' frequency [Hz], damping ratio [-],
    amplitude ratio [rad/m] and phase [deg] (null where a mode is not oscillatory)."""
    def column(values: np.ndarray) -> list:
        return [None if not np.isfinite(v) else float(v) for v in values]

    modes = [{attribute: column(getattr(tracks, attribute)[:, j])
              for attribute in ("frequency_hz", "damping_ratio", "amplitude_ratio",
                                "phase_deg")} for j in range(tracks.num_modes)]
    return {"system": system.name, "tyre": tyre, "speed": speed,
            "param": {"key": key, "values": tracks.values.tolist()}, "modes": modes}


def write_sweep(sweeps: dict, key: str, system: System, speed: float, out: Path) -> list[Path]:
    """sweep_<key>.csv, sweep_<key>.png and root_locus_<key>.png of :func:`run_sweep`'s
    result."""
    from shimmy_drake.plots.linear import plot_root_locus
    from shimmy_drake.plots.maps import plot_mode_tracks

    out = Path(out)
    tracks = {tyre: tracked for tyre, (_, tracked) in sweeps.items()}
    rows = [[tyre, t.values[i], j + 1, t.frequency_hz[i, j], t.damping_ratio[i, j],
             t.amplitude_ratio[i, j], t.phase_deg[i, j]]
            for tyre, t in tracks.items() for i in range(len(t.values))
            for j in range(t.num_modes)]
    stem = f"sweep_{key.replace('.', '_')}"
    paths = [write_csv(out / f"{stem}.csv", ["tyre", key, "mode", "frequency_hz",
                                              "damping_ratio", "amplitude_ratio_rad_m",
                                              "phase_deg"], rows)]
    at = None if key == "speed" else speed
    for name, figure in ((stem, plot_mode_tracks(tracks, key, system.name, at)),
                         (f"root_locus_{key.replace('.', '_')}",
                          plot_root_locus(sweeps, key, system.name, at))):
        paths.append(save_figure(figure, out / f"{name}.png"))
        plt.close(figure)
    return paths


def map_arguments(parser: argparse.ArgumentParser) -> None:
    system_options(parser, speed=False)
    tyre_option(parser, many=False)
    parser.add_argument("--x", required=True, metavar="KEY=START:STOP:N",
                        help="horizontal axis: a parameter key or speed")
    parser.add_argument("--y", required=True, metavar="KEY=START:STOP:N",
                        help="vertical axis: a parameter key or speed")
    parser.add_argument("--speed", metavar="V[,V...]",
                        help="forward speed(s) [m/s] (default: the system's)")
    output_options(parser)
    parser.add_argument("--delay", choices=("pade", "smiley"), default="pade",
                        help="castered stretched string: Pade model (default) or Smiley")
    parser.add_argument("--resume", action="store_true",
                        help="continue an interrupted map from its partial file in --out")


def map_run(args: argparse.Namespace) -> int:
    from shimmy_drake.parameters import load_system

    system = load_system(args.system, args.overrides)
    x, y = parse_axis(args.x, "--x", system), parse_axis(args.y, "--y", system)
    chosen = None if args.speed is None else speeds(args.speed)
    if args.delay == "smiley":
        from shimmy_drake.analysis.castered import smiley_map

        check_smiley(args, system)
        if chosen is not None:
            raise ShimmyError("--delay smiley maps at one speed: make speed an axis, or --set")
        result, discarded = smiley_map(system, x, y)
        print(f"Smiley: discarded the truncated series' false positive root (B4 < 0) at "
              f"{discarded} of {result.max_real.size} grid points", file=sys.stderr)
    else:
        result = run_map(system, args.tyre, x, y, chosen,
                         out=None if args.json else args.out, resume=args.resume)
    return emit(args, result.document, lambda: write_map(result, system, args.out))


def sweep_arguments(parser: argparse.ArgumentParser) -> None:
    system_options(parser, speed=False)
    tyre_option(parser, many=True, what="default: all; one with --json")
    parser.add_argument("--param", required=True, metavar="KEY=START:STOP:N",
                        help="the swept parameter key, or speed")
    parser.add_argument("--speed", type=float, help="forward speed V [m/s] (default: system's)")
    output_options(parser)


def sweep_run(args: argparse.Namespace) -> int:
    system = load(args)
    axis = parse_axis(args.param, "--param", system)
    tyres = one_tyre_for_json(args, system)
    sweeps = run_sweep(system, tyres, axis, system.speed)
    return emit(args, lambda: sweep_document(system, tyres[0], axis[0], sweeps[tyres[0]][1],
                                             system.speed),
                lambda: write_sweep(sweeps, axis[0], system, system.speed, args.out))


COMMANDS = {"map": Command(map_arguments, map_run), "sweep": Command(sweep_arguments, sweep_run)}
