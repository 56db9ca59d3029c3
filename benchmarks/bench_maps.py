"""Cost of a 201 x 201 stability map against its floor, numpy.linalg.eigvals on the stack of
its A matrices, measured in the same process (issue: <= 2x the floor).

    python benchmarks/bench_maps.py [--size 201] [--repeat 3]

Prints, for each tyre model and for the caster x yaw stiffness and caster x speed maps of the
passenger car: the map's wall time, the floor, their ratio, and the per-point Drake
Linearize estimate (from a sample) with its ratio to the floor. Times are the best of
``--repeat`` runs.
"""

import argparse
import time

import numpy as np
from timing import best

from shimmy_drake import build_front_axle, load_system, state_matrix, with_values
from shimmy_drake.analysis.maps import stability_map
from shimmy_drake.analysis.state_space import StateMatrixGrid
from shimmy_drake.tyres import tyre_names


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", type=int, default=201)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    n = args.size
    caster = ("axle.caster_deg", np.linspace(-20.0, 20.0, n))
    seconds = {"yaw_stiffness": ("axle.yaw_stiffness", np.linspace(0.0, 5.0e4, n)),
               "speed": ("speed", np.linspace(1.0, 40.0, n))}
    system = load_system("passenger_car")
    print(f"{'tyre':17s} {'map':24s} {'map [s]':>8s} {'floor [s]':>9s} {'ratio':>6s} "
          f"{'Linearize [s]':>13s} {'ratio':>7s}")
    for tyre in tyre_names():
        model = build_front_axle(system, tyre)
        for name, second in seconds.items():
            A = StateMatrixGrid(model).matrices([second, caster])
            floor = best(lambda A=A: np.linalg.eigvals(A), args.repeat)
            wall = best(lambda s=second, m=model: stability_map(m, caster, s), args.repeat)
            sample = [with_values(system, {caster[0]: caster[1][i], second[0]: second[1][j]})
                      for i, j in np.random.default_rng(0).integers(0, n, size=(20, 2))]
            start = time.perf_counter()
            for point in sample:
                np.linalg.eigvals(state_matrix(model, model.create_context(point)))
            linearize = (time.perf_counter() - start) / len(sample) * n * n
            print(f"{tyre:17s} {'caster x ' + name:24s} {wall:8.3f} {floor:9.3f} "
                  f"{wall / floor:6.2f} {linearize:13.1f} {linearize / floor:7.0f}")


if __name__ == "__main__":
    main()
