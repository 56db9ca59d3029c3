"""The map's everyday paths against its engine, each measured in one run (issue 20):

    python benchmarks/bench_map_paths.py [--size 201] [--files-size 1001] [--repeat 3]

For the passenger car's straight tangent caster x yaw stiffness map, in this process:

- files: ``write_map`` (NPZ, CSV, PNG) of a files-size^2 map against the map's engine time
  (target <= 2x; before issue 20 the CSV loop was O(N^2): 65x at 1001^2);
- JSON: ``dumps(map.document())`` against the eigenvalue floor (``numpy.linalg.eigvals``
  on the stack of the size^2 matrices, one thread);
- threads: the map on every available core against one thread (target >= 1.7x on 2 cores),
  with its serial part (the state-matrix pieces from Drake, which hold the GIL) and the
  bound that part sets (Amdahl), and the ceiling of the run: ``eigvals`` alone on the same
  stack split over the same threads (below 2 when other processes take a core);
- stable-only: the Routh-Hurwitz kernel alone against eigvals on the same stack, and the
  whole ``stable_region`` (the state matrices' pieces from Drake, the kernel, the
  eigenvalues next to the boundary) on one thread against the floor (target <= 0.3x for
  the straight tangent), per tyre model (the rule of when it pays), and the extra cost of
  bisecting the boundary to 1e-3 of a grid step.

Times are the best of ``--repeat`` rounds, the candidates taking turns within a round.
"""

import argparse
import os
import tempfile
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402
from timing import best, best_each  # noqa: E402

from shimmy_drake import build_front_axle, load_system  # noqa: E402
from shimmy_drake.analysis.maps import stability_map  # noqa: E402
from shimmy_drake.analysis.parallel import Workers, available_cores  # noqa: E402
from shimmy_drake.analysis.routh_hurwitz import hurwitz_stable  # noqa: E402
from shimmy_drake.analysis.stable_region import stable_region  # noqa: E402
from shimmy_drake.analysis.state_space import StateMatrixGrid  # noqa: E402
from shimmy_drake.commands.maps import write_map  # noqa: E402
from shimmy_drake.io.number_text import dumps  # noqa: E402


def axes(size: int, model) -> tuple:
    stiffness = model.system.axle.yaw_stiffness
    return (("axle.caster_deg", np.linspace(-20.0, 20.0, size)),
            ("axle.yaw_stiffness", np.linspace(0.0, 2.0 * stiffness, size)))


def floor(model, x, y, repeat: int) -> float:
    A = StateMatrixGrid(model).matrices([y, x])
    return best(lambda: np.linalg.eigvals(A), repeat)


def kernel(model, x, y, repeat: int) -> tuple[float, float]:
    """The eigenvalue floor and the Routh-Hurwitz kernel alone on the same stack."""
    A = StateMatrixGrid(model).matrices([y, x])
    return tuple(best_each([lambda: np.linalg.eigvals(A), lambda: hurwitz_stable(A)],
                           repeat))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", type=int, default=201)
    parser.add_argument("--files-size", type=int, default=1001)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    system = load_system("passenger_car")
    model = build_front_axle(system)
    x, y = axes(args.size, model)
    eig_floor = floor(model, x, y, args.repeat)
    one, every = best_each([lambda: stability_map(model, x, y, threads=1),
                            lambda: stability_map(model, x, y)], args.repeat)
    m = stability_map(model, x, y)
    json_time = best(lambda: dumps(m.document()), args.repeat)
    print(f"{args.size}^2 straight tangent: eigenvalue floor {eig_floor:.3f} s; map on 1 "
          f"thread {one:.3f} s ({one / eig_floor:.2f}x floor)")
    print(f"threads: {available_cores()} cores {every:.3f} s, speed-up {one / every:.2f}x "
          "(target >= 1.7 on 2 cores)")
    matrices = StateMatrixGrid(model).matrices([y, x])
    with Workers() as workers:
        alone = best_each([lambda: np.linalg.eigvals(matrices),
                           lambda: workers.over(np.linalg.eigvals, matrices)], args.repeat)
    print(f"  ceiling: eigvals alone split over {workers.count} threads "
          f"{alone[0] / alone[1]:.2f}x (what the machine gives this run)")
    axes3 = [("speed", np.array([system.speed])), y, x]
    pieces = best(lambda: StateMatrixGrid(model).pieces(axes3), args.repeat)
    cores = available_cores()
    bound = one / (pieces + (one - pieces) / cores)
    print(f"  serial part: the state-matrix pieces from Drake {pieces:.3f} s "
          f"({pieces / one:.0%} of one thread): at most {bound:.2f}x on {cores} cores "
          "(Amdahl)")
    print(f"JSON: dumps {json_time:.3f} s, {json_time / eig_floor:.2f}x floor")
    eigvals_time, kernel_time = kernel(model, x, y, args.repeat)
    print(f"Routh-Hurwitz kernel alone (no pieces, no boundary check): {kernel_time:.3f} s = "
          f"{kernel_time / eigvals_time:.2f}x eigvals {eigvals_time:.3f} s")
    for tyre in ("straight_tangent", "von_schlippe", "rigid_ring"):
        tyre_model = build_front_axle(system, tyre)
        size = args.size if tyre != "rigid_ring" else args.size // 3
        tx, ty = axes(size, tyre_model)
        tyre_floor = floor(tyre_model, tx, ty, args.repeat)
        only, refined = best_each([lambda m=tyre_model, a=tx, b=ty: stable_region(m, a, b,
                                                                                 threads=1),
                                   lambda m=tyre_model, a=tx, b=ty: stable_region(
                                       m, a, b, refine=1e-3, threads=1)], args.repeat)
        region = stable_region(tyre_model, tx, ty, threads=1)
        print(f"stable-only {tyre:16s} {size}^2 ({len(tyre_model.state_names)} states, "
              f"{region.method}): {only:.3f} s = {only / tyre_floor:.2f}x floor "
              f"{tyre_floor:.3f} s; eigenvalues at {region.eigenvalue_points} points; "
              f"bisection to 1e-3: +{refined - only:.3f} s")
    fx, fy = axes(args.files_size, model)
    start = time.perf_counter()
    big = stability_map(model, fx, fy)
    engine = time.perf_counter() - start
    with tempfile.TemporaryDirectory() as out:
        start = time.perf_counter()
        write_map(big, system, out)
        files = time.perf_counter() - start
    print(f"files {args.files_size}^2: engine {engine:.2f} s, write_map {files:.2f} s, "
          f"{files / engine:.2f}x (target <= 2)")


if __name__ == "__main__":
    main()
