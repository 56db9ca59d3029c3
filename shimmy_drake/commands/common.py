"""What the commands share: the system options, loading, ranges, checks, and the JSON/file
switch. Light to import: the parser of every command uses it."""

import argparse
import dataclasses
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from shimmy_drake.errors import ShimmyError


@dataclasses.dataclass(frozen=True)
class Command:
    """One subcommand: its options (``arguments(parser)``) and its body (``run(args)``)."""

    arguments: Callable[[argparse.ArgumentParser], None]
    run: Callable[[argparse.Namespace], int]


def system_options(parser: argparse.ArgumentParser, *, speed: bool = True,
                   default: str = "passenger_car") -> None:
    """``--system``, ``--set`` and (with ``speed``) ``--speed``."""
    from shimmy_drake.parameters import builtin_systems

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


def output_options(parser: argparse.ArgumentParser, json_help: str = "print one JSON document"
                   ) -> None:
    """``--json`` and ``--out DIR``."""
    parser.add_argument("--json", action="store_true", help=json_help)
    parser.add_argument("--out", default="shimmy-out", type=Path,
                        help="output folder (default: ./shimmy-out)")


def tyre_option(parser: argparse.ArgumentParser, *, many: bool, what: str = "default: all"
                ) -> None:
    """``--tyre``: one required model, or (``many``) a repeatable choice."""
    from shimmy_drake.tyres import all_tyre_names

    if many:
        parser.add_argument("--tyre", action="append", choices=all_tyre_names(),
                            help=f"tyre model (may repeat; {what})")
    else:
        parser.add_argument("--tyre", required=True, choices=all_tyre_names(),
                            help="tyre model")


def load(args: argparse.Namespace) -> Any:
    """The system of ``--system`` with ``--set`` and, where the command has it, ``--speed``."""
    from shimmy_drake.parameters import load_system, with_values

    system = load_system(args.system, args.overrides)
    if getattr(args, "speed", None) is not None:
        system = with_values(system, {"speed": args.speed}, source=f"--speed {args.speed}")
    return system


def parse_range(text: str, option: str):
    """``START:STOP:N`` as N evenly spaced values."""
    import numpy as np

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


def positive(value: float, option: str, unit: str) -> float:
    """``value``, or an error naming the option when it is not positive."""
    if not value > 0.0:
        raise ShimmyError(f"{option} {value:g}: must be positive ({unit})")
    return value


def speeds(text: str) -> list[float]:
    """``V[,V...]`` in m/s, each positive."""
    try:
        values = [float(v) for v in text.split(",")]
    except ValueError as error:
        raise ShimmyError(f"--speed '{text}': expected V[,V...] in m/s") from error
    return [positive(v, "--speed", "m/s") for v in values]


def one_tyre_for_json(args: argparse.Namespace, system=None) -> list[str]:
    """The ``--tyre`` models (default: all the system takes); exactly one with ``--json``."""
    from shimmy_drake.tyres import tyre_names

    tyres = args.tyre or tyre_names(system)
    if args.json and len(tyres) != 1:
        raise ShimmyError("--json prints one tyre model's response: give exactly one --tyre")
    return tyres


def check_smiley(args: argparse.Namespace, system) -> None:
    """``--delay smiley`` needs the stretched string on a castered wheel."""
    from shimmy_drake.parameters import CasteredWheelSystem

    if not (isinstance(system, CasteredWheelSystem) and args.tyre == "stretched_string"):
        raise ShimmyError("--delay smiley is for --tyre stretched_string on a castered wheel "
                          "system (e.g. collins_18x5.5_775lb)")


def emit(args: argparse.Namespace, document: Callable[[], dict] | None,
         write: Callable[[], Sequence[Path]]) -> int:
    """Print the JSON ``document()`` with --json (numpy arrays in it formatted by
    :func:`shimmy_drake.io.number_text.dumps`), else write the files and print their paths."""
    if args.json:
        from shimmy_drake.io.number_text import dumps

        print(dumps(document()))
    else:
        for path in write():
            print(path)
    return 0
