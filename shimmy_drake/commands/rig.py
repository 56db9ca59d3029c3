"""The rig commands, ``shimmy-drake step`` and ``shimmy-drake bode``: responses of one or
more tyre models, as JSON, or as PNG and CSV files."""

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
    number,
    one_tyre_for_json,
    output_options,
    parse_range,
    require_kind,
    speeds,
    system_options,
    tyre_option,
    whole_number,
)
from shimmy_drake.errors import ShimmyError
from shimmy_drake.io.output import save_figure, write_csv

if TYPE_CHECKING:  # imported where used: the parser needs neither Drake nor matplotlib
    from shimmy_drake.analysis.rig_response import FrequencyResponse, StepResponse
    from shimmy_drake.parameters import System

# Thesis speeds of the frequency responses: 25, 59 and 92 km/h (figs 3.7-3.9) [m/s].
THESIS_BODE_SPEEDS = (25 / 3.6, 59 / 3.6, 92 / 3.6)
# Speed of the step responses, 5 cm/s as in the measurements (sec. 3.2) [m/s].
THESIS_STEP_SPEED = 0.05
# Most output points of a step response (its table stays below a few hundred MB).
MAX_SAMPLES = 1_000_000


def step_document(response: StepResponse) -> dict:
    """The contract JSON of ``step --json``."""
    from shimmy_drake.analysis.rig_response import OUTPUTS

    loads = {key: response.loads[i].tolist() for i, key in enumerate(OUTPUTS)}
    return {"tyre": response.tyre, "input": response.input, "speed": response.speed,
            "amplitude": response.amplitude,
            "amplitude_unit": "1/m" if response.input == "turn_slip" else "rad",
            "distance": response.distance.tolist(), **loads}


def bode_document(response: FrequencyResponse) -> dict:
    """The contract JSON of ``bode --json``."""
    from shimmy_drake.analysis.rig_response import OUTPUTS

    magnitude, phase = response.magnitude(), response.phase_deg()
    loads = {key: {"magnitude": magnitude[i].tolist(), "phase_deg": phase[i].tolist()}
             for i, key in enumerate(OUTPUTS)}
    return {"tyre": response.tyre, "input": response.input, "speed": response.speed,
            "frequency_hz": response.frequency_hz.tolist(), **loads}


def step_responses(system: System, tyres: Sequence[str], input_name: str, *,
                   amplitude: float, speed: float, distance: float,
                   samples: int) -> list[StepResponse]:
    from shimmy_drake.analysis.rig_response import step_response

    return [step_response(system, tyre, input_name, amplitude=amplitude, speed=speed,
                          distance=distance, samples=samples) for tyre in tyres]


def write_steps(responses: list[StepResponse], system: System, out: Path) -> list[Path]:
    """step_<input>.png (all tyre models on one figure) and step_<input>.csv."""
    import matplotlib.pyplot as plt

    from shimmy_drake.plots.rig import plot_step_responses

    name = responses[0].input
    rows = [[r.tyre, s, *r.loads[:, i]] for r in responses for i, s in enumerate(r.distance)]
    paths = [write_csv(out / f"step_{name}.csv",
                       ["tyre", "distance_m", "Fy_N", "Mx_Nm", "Mz_Nm"], rows)]
    figure = plot_step_responses(responses, system.name)
    paths.append(save_figure(figure, out / f"step_{name}.png"))
    plt.close(figure)
    return paths


def bode_responses(system: System, tyres: Sequence[str], input_name: str, speed: float,
                   frequency_hz: np.ndarray) -> tuple[list[FrequencyResponse], object]:
    """Responses of each tyre model at one speed, and the exact-delay Von Schlippe one
    (None when Von Schlippe is not among ``tyres``)."""
    from shimmy_drake.analysis.rig_response import frequency_response

    responses = [frequency_response(system, tyre, input_name, speed=speed,
                                    frequency_hz=frequency_hz) for tyre in tyres]
    exact = None
    if "von_schlippe" in tyres:
        exact = frequency_response(system, "von_schlippe", input_name, speed=speed,
                                   frequency_hz=frequency_hz, exact_delay=True)
    return responses, exact


def write_bode(by_speed: dict, system: System, out: Path) -> list[Path]:
    """bode_<input>_<km/h>kmh.png per speed and bode_<input>.csv for all."""
    import matplotlib.pyplot as plt

    from shimmy_drake.analysis.rig_response import OUTPUTS
    from shimmy_drake.plots.rig import plot_bode

    paths, rows = [], []
    for speed, (responses, exact) in by_speed.items():
        name = responses[0].input
        figure = plot_bode(responses, system.name, exact)
        paths.append(save_figure(figure, out / f"bode_{name}_{speed * 3.6:.0f}kmh.png"))
        plt.close(figure)
        for response in responses + ([exact] if exact is not None else []):
            label = response.tyre + ("_exact_delay" if response is exact else "")
            magnitude, phase = response.magnitude(), response.phase_deg()
            for k, f in enumerate(response.frequency_hz):
                rows.append([label, speed, f, *[v for i in range(3)
                                                for v in (magnitude[i, k], phase[i, k])]])
    header = ["tyre", "speed_m_s", "frequency_hz"] + [
        f"{key}_{part}" for key in OUTPUTS for part in ("magnitude", "phase_deg")]
    paths.append(write_csv(out / f"bode_{name}.csv", header, rows))
    return paths


def _rig_arguments(parser: argparse.ArgumentParser) -> None:
    from shimmy_drake.io.rig_inputs import INPUTS

    system_options(parser, speed=False, default="passenger_car_tyre")
    tyre_option(parser, many=True, what="default: all; one with --json")
    parser.add_argument("--input", required=True, choices=INPUTS, help="rig input")
    output_options(parser)


def step_arguments(parser: argparse.ArgumentParser) -> None:
    _rig_arguments(parser)
    parser.add_argument("--speed", type=number("positive", "m/s"), default=0.05,
                        help="forward speed V [m/s] (default: 0.05, as the thesis)")
    parser.add_argument("--amplitude", type=number(), default=1.0,
                        help="step size: deg for side_slip and yaw, deg/m for turn_slip "
                             "(default: 1)")
    parser.add_argument("--distance", type=number("positive", "m"), default=2.0,
                        help="travelled distance to simulate [m] (default: 2)")
    parser.add_argument("--samples", type=whole_number(2, MAX_SAMPLES), default=2001,
                        help=f"output points, 2 to {MAX_SAMPLES} (default 2001)")


def step_run(args: argparse.Namespace) -> int:
    from shimmy_drake.parameters import System, load_system

    system = require_kind(args, load_system(args.system, args.overrides), System,
                          "a tyre on the rig (e.g. passenger_car_tyre)")
    tyres = one_tyre_for_json(args)
    amplitude = np.radians(args.amplitude)  # rad, or 1/m from deg/m for turn slip
    responses = step_responses(system, tyres, args.input, amplitude=amplitude,
                               speed=args.speed, distance=args.distance, samples=args.samples)
    return emit(args, lambda: step_document(responses[0]),
                lambda: write_steps(responses, system, args.out))


def bode_arguments(parser: argparse.ArgumentParser) -> None:
    _rig_arguments(parser)
    parser.add_argument("--speed", default="6.944,16.389,25.556", metavar="V[,V...]",
                        help="forward speed(s) [m/s] (default: 25, 59 and 92 km/h)")
    parser.add_argument("--frequency", default="0.1:100:300", metavar="START:STOP:N",
                        help="frequency grid [Hz], log spaced (default: 0.1:100:300)")
    grid_limit_option(parser, 1_000_000)


def bode_run(args: argparse.Namespace) -> int:
    from shimmy_drake.parameters import System, load_system

    system = require_kind(args, load_system(args.system, args.overrides), System,
                          "a tyre on the rig (e.g. passenger_car_tyre)")
    tyres = one_tyre_for_json(args)
    chosen = speeds(args.speed)
    grid = parse_range(args.frequency, "--frequency")
    if grid[0] <= 0.0 or grid[-1] <= grid[0]:
        raise ShimmyError(f"--frequency '{args.frequency}': need 0 < START < STOP (Hz)")
    frequency_hz = np.geomspace(grid[0], grid[-1], len(grid))
    if args.json and len(chosen) != 1:
        raise ShimmyError("--json prints the response at one speed: give one --speed")
    # Per point: the 3 complex loads, in the arrays, the table and the JSON document.
    shape = (len(tyres), len(chosen), len(frequency_hz))
    check_grid("--tyre/--speed/--frequency", shape, args.max_points,
               np.prod(shape) * 600, "frequency responses")
    by_speed = {v: bode_responses(system, tyres, args.input, v, frequency_hz) for v in chosen}
    return emit(args, lambda: bode_document(by_speed[chosen[0]][0][0]),
                lambda: write_bode(by_speed, system, args.out))


COMMANDS = {"step": Command(step_arguments, step_run), "bode": Command(bode_arguments, bode_run)}
