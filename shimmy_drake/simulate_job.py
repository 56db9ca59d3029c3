"""The ``shimmy-drake simulate`` command: a transient of the front axle (or castered wheel),
as JSON, or as a CSV table and PNG figures."""

from pathlib import Path

import matplotlib.pyplot as plt

from shimmy_drake.output import save_figure, write_csv
from shimmy_drake.plotting import plot_transient
from shimmy_drake.simulation import Transient


def document(transient: Transient) -> dict:
    """The contract JSON of ``simulate --json`` (rates in 1/s)."""
    def oscillation(o):
        return (None if o is None else {"growth_rate": o.growth_rate,
                                        "frequency_hz": o.frequency_hz})

    empty = {"growth_rate": None, "frequency_hz": None}
    return {
        "time": transient.time.tolist(),
        "states": {name: values.tolist() for name, values in transient.states.items()},
        "rim_force": {key: transient.rim_force[i].tolist()
                      for i, key in enumerate(("Fy", "Mx", "Mz"))},
        "fitted": oscillation(transient.fitted) or empty,
        "linear": oscillation(transient.linear) or empty,
    }


def write(transient: Transient, system, tyre: str, out: Path) -> list[Path]:
    """simulate.csv (time, states, rim force) and simulate.png."""
    out = Path(out)
    names = list(transient.states)
    rows = [[t, *(transient.states[n][k] for n in names), *transient.rim_force[:, k]]
            for k, t in enumerate(transient.time)]
    paths = [write_csv(out / "simulate.csv",
                       ["time_s", *names, "Fy_N", "Mx_Nm", "Mz_Nm"], rows)]
    figure = plot_transient(transient, system.name, tyre, system.speed)
    paths.append(save_figure(figure, out / "simulate.png"))
    plt.close(figure)
    return paths
