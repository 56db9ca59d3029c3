"""``shimmy-drake modes``: the eigenvalues and modes of a system at one speed, as a table or
as the contract JSON; for the castered stretched string also by Smiley's truncated series."""

import argparse
import json

from shimmy_drake.commands.common import Command, check_smiley, load, system_options, tyre_option


def arguments(parser: argparse.ArgumentParser) -> None:
    system_options(parser)
    tyre_option(parser, many=False)
    parser.add_argument("--json", action="store_true", help="print one JSON document")
    parser.add_argument("--delay", choices=("pade", "smiley"), default="pade",
                        help="castered stretched string: the delay 2h/V by the Pade model "
                             "(default) or by Smiley's truncated series (Collins eq. 25)")


def run(args: argparse.Namespace) -> int:
    from shimmy_drake.analysis.sweep import modes_at
    from shimmy_drake.diagrams import build_front_axle

    system = load(args)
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


def _smiley_modes(args: argparse.Namespace, system) -> int:
    """Roots of Smiley's quartic (Collins eq. 25), its false root discarded and reported."""
    import numpy as np

    from shimmy_drake.analysis.castered import amplitude_ratio, smiley_roots

    check_smiley(args, system)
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


COMMANDS = {"modes": Command(arguments, run)}
