"""The main job, ``shimmy-drake analyze``: modes and speed sweeps of every tyre model,
written as a Markdown report with PNG figures and CSV tables."""

import dataclasses
from collections.abc import Sequence
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from shimmy_drake.analysis.modes import ModalAnalysis
from shimmy_drake.analysis.sweep import critical_speeds, modes_at, speed_sweep
from shimmy_drake.analysis.tracking import ModeTracks
from shimmy_drake.diagrams import build_front_axle
from shimmy_drake.output import save_figure, write_csv, write_text
from shimmy_drake.parameters import System
from shimmy_drake.plotting import plot_eigenvalues, plot_speed_sweep
from shimmy_drake.tyres import tyre_label

# Default speed range of the sweep [m/s] (issue 2: 1-40 m/s).
DEFAULT_SPEEDS = np.linspace(1.0, 40.0, 79)


@dataclasses.dataclass
class TyreResult:
    """Everything ``analyze`` computes for one tyre model."""

    nominal: ModalAnalysis
    tracks: ModeTracks
    critical: list[tuple[float, bool]]
    # Stability at the lowest speed of the sweep.
    stable_at_start: bool


def analyze(system: System, out: Path, tyres: Sequence[str],
            speeds: Sequence[float] = DEFAULT_SPEEDS) -> list[Path]:
    """Run the analysis for each tyre model; returns the paths written under ``out``."""
    results = {}
    for tyre in tyres:
        model = build_front_axle(system, tyre)
        analyses, tracks = speed_sweep(model, speeds)
        results[tyre] = TyreResult(modes_at(model), tracks,
                                   critical_speeds(model, speeds, analyses), analyses[0].stable)
    out = Path(out)
    paths = [
        _write_modes_csv(out / "modes.csv", results),
        _write_sweep_csv(out / "speed_sweep.csv", results),
        _save(plot_speed_sweep({t: r.tracks for t, r in results.items()}, system.name),
              out / "speed_sweep.png"),
        _save(plot_eigenvalues({t: r.nominal for t, r in results.items()}, system.name,
                               system.speed), out / "eigenvalues.png"),
    ]
    paths.append(write_text(out / "report.md", _report(system, results, speeds)))
    return paths


def _save(figure, path: Path) -> Path:
    try:
        return save_figure(figure, path)
    finally:
        plt.close(figure)


def _write_modes_csv(path: Path, results: dict[str, TyreResult]) -> Path:
    header = ["tyre", "kind", "real_1_s", "imag_1_s", "frequency_hz", "damping_ratio",
              "amplitude_ratio_rad_m", "phase_deg"]
    rows = [[tyre, m.kind, m.eigenvalue.real, m.eigenvalue.imag, m.frequency_hz,
             m.damping_ratio, m.amplitude_ratio, m.phase_deg]
            for tyre, result in results.items() for m in result.nominal.modes]
    return write_csv(path, header, rows)


def _write_sweep_csv(path: Path, results: dict[str, TyreResult]) -> Path:
    header = ["tyre", "speed_m_s", "mode", "frequency_hz", "damping_ratio",
              "amplitude_ratio_rad_m", "phase_deg"]
    rows = []
    for tyre, result in results.items():
        t = result.tracks
        for i, speed in enumerate(t.values):
            for j in range(t.num_modes):
                rows.append([tyre, speed, j + 1, t.frequency_hz[i, j], t.damping_ratio[i, j],
                             t.amplitude_ratio[i, j], t.phase_deg[i, j]])
    return write_csv(path, header, rows)


def _report(system: System, results: dict[str, TyreResult], speeds: Sequence[float]) -> str:
    lines = [
        f"# Shimmy analysis: {system.name}",
        "",
        f"Nominal speed V = {system.speed:g} m/s, caster {system.axle.caster_deg:g} deg, "
        f"yaw stiffness {system.axle.yaw_stiffness:g} N m/rad, "
        f"lateral stiffness {system.axle.lateral_stiffness:g} N/m.",
        "",
        "## Modes at the nominal speed",
        "",
        "| tyre model | mode | eigenvalue [1/s] | frequency [Hz] | damping ratio [-] "
        "| eta [rad/m] | xi [deg] |",
        "|---|---|---|---|---|---|---|",
    ]
    for tyre, result in results.items():
        for mode in result.nominal.modes:
            value = mode.eigenvalue
            lines.append(
                f"| {tyre_label(tyre)} | {mode.kind} | {value.real:.4g} {value.imag:+.4g}j "
                f"| {mode.frequency_hz:.3f} | {mode.damping_ratio:.4f} "
                f"| {mode.amplitude_ratio:.3f} | {mode.phase_deg:.1f} |"
            )
    lines += ["", "| tyre model | stable at nominal speed | largest real part [1/s] |",
              "|---|---|---|"]
    lines += [f"| {tyre_label(t)} | {'yes' if r.nominal.stable else 'no'} "
              f"| {r.nominal.max_real:.4g} |" for t, r in results.items()]
    lines += ["", f"## Critical speeds in {speeds[0]:g}-{speeds[-1]:g} m/s", "",
              "Speeds where the largest real part of the eigenvalues crosses zero "
              "(refined by Brent's method).", ""]
    for tyre, result in results.items():
        start = "stable" if result.stable_at_start else "unstable"
        found = ", ".join(f"{v:.3f} m/s ({'stable' if s else 'unstable'} above)"
                          for v, s in result.critical) or f"none ({start} throughout)"
        lines.append(f"- {tyre_label(tyre)}: {start} at {speeds[0]:g} m/s; crossings: {found}")
    lines += ["", "## Figures", "", "![suspension modes against speed](speed_sweep.png)", "",
              "![eigenvalues at the nominal speed](eigenvalues.png)", "",
              "Tables: `modes.csv` (nominal speed), `speed_sweep.csv` (tracked suspension modes).",
              ""]
    return "\n".join(lines)
