"""Throughput of the study execution layer with 2 local Dask workers against 1, and its
per-point overhead against calling the engine directly (issue: >= 1.8x with 2 workers,
overhead <= 10 %).

    python benchmarks/bench_studies.py [--samples 100000] [--overhead-samples 10000]
                                       [--grid 40] [--nonlinear 4x2] [--duration 1.0]
                                       [--repeat 3] [--cpu]

1. Linear Monte Carlo of the passenger car with the rigid ring tyre (caster and yaw
   stiffness random, 20 states): points per second on a LocalCluster of 1 and of 2 worker
   processes (workers started and warmed up before the clock starts; building the diagram
   on each worker counts).
2. Grid of three axes (rigid ring, yaw stiffness x speed x caster): the same two
   throughputs, the basis of the README's extrapolation to 10^8 points.
3. Nonlinear map (truck, straight tangent tyre with Fiala's law, two simulations a point):
   the same two throughputs.
4. Overhead: the serial executor (sampling, task dispatch, chunk files, summary) against
   ``LinearEngine.scattered`` called on the same blocks in a loop, same process (best of
   ``--repeat`` rounds, taking turns).

``--cpu`` prints only the CPU time a point of each workload (engine alone, one process):
the basis of the README's extrapolation to a large cluster.
"""

import argparse
import logging
import tempfile
import time
from pathlib import Path

from timing import best_each

from shimmy_drake.studies import prepare, run_study
from shimmy_drake.studies.engines import engine
from shimmy_drake.studies.execution import WORKER_ENVIRONMENT, Executor

MONTE_CARLO = """
system: passenger_car
tyre: rigid_ring
speeds: [25]
monte_carlo:
  samples: {samples}
  seed: 1
  chunk: 2000
  parameters:
    axle.caster_deg: {{distribution: normal, mean: 6.46, std: 1.0}}
    axle.yaw_stiffness: {{distribution: uniform, low: 1.5e4, high: 2.3e4}}
"""

GRID = """
system: passenger_car
tyre: rigid_ring
grid:
  axes:
    - {{key: axle.yaw_stiffness, start: 5.0e+3, stop: 3.5e+4, count: {n}}}
    - {{key: speed, start: 5, stop: 45, count: {n}}}
    - {{key: axle.caster_deg, start: -10, stop: 10, count: {n}}}
"""

NONLINEAR = """
system: truck
tyre: straight_tangent
speeds: [22]
set: {{tyre.slip_law: fiala, tyre.vertical_load: 34814, tyre.friction_coefficient: 0.9,
       axle.lateral_damping: 500, axle.yaw_damping: 10}}
nonlinear_map:
  duration: {duration}
  window: {window}
  chunk: 1
  x: {{key: axle.caster_deg, start: 0.0, stop: 6.0, count: {nx}}}
  y: {{key: axle.yaw_stiffness, start: 1.0e5, stop: 4.0e5, count: {ny}}}
"""


def throughput(path: Path, workers: int, folder: Path) -> float:
    """Points per second of the study on a fresh LocalCluster of ``workers`` processes."""
    from dask.distributed import Client, LocalCluster

    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                      dashboard_address=":0", env=WORKER_ENVIRONMENT,
                      silence_logs=logging.ERROR) as cluster, Client(cluster) as client:
        client.run(lambda: __import__("shimmy_drake.studies.engines"))  # imports: warm
        points = sum(prepare(path).plan.sizes)
        start = time.perf_counter()
        run_study(path, folder / f"w{workers}", client=client, quiet=True)
        return points / (time.perf_counter() - start)


def overhead(path: Path, folder: Path, repeat: int) -> tuple[float, float]:
    """Best wall times [s] of the serial executor and of the engine alone on the same
    blocks, taking turns (a change of load hits both alike)."""
    prepared = prepare(path)
    engine(prepared.spec)  # built once for both

    def direct() -> None:
        for index in range(len(prepared.plan.sizes)):
            method, *arguments = prepared.plan.block(index)
            getattr(engine(prepared.spec), method)(*arguments)

    def serial() -> None:
        run_study(path, folder / "serial", Executor.serial(), quiet=True)

    return tuple(best_each([serial, direct], repeat))


def cpu_per_point(path: Path, chunks: int) -> float:
    """CPU seconds [s] a point of the engine alone, over the first ``chunks`` blocks (on a
    shared machine the wall time measures the other jobs; CPU time extrapolates)."""
    prepared = prepare(path)
    engine(prepared.spec)
    start = time.process_time()
    for index in range(min(chunks, len(prepared.plan.sizes))):
        method, *arguments = prepared.plan.block(index)
        getattr(engine(prepared.spec), method)(*arguments)
    return (time.process_time() - start) / sum(prepared.plan.sizes[:chunks])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=100_000)
    parser.add_argument("--overhead-samples", type=int, default=10_000)
    parser.add_argument("--repeat", type=int, default=3, help="rounds of the overhead")
    parser.add_argument("--grid", type=int, default=40, help="values per grid axis")
    parser.add_argument("--nonlinear", default="4x2", help="points NXxNY of the map")
    parser.add_argument("--duration", type=float, default=1.0, help="simulated time [s]")
    parser.add_argument("--cpu", action="store_true",
                        help="only the CPU time a point of each workload, no clusters")
    args = parser.parse_args()
    nx, ny = (int(n) for n in args.nonlinear.split("x"))
    with tempfile.TemporaryDirectory() as scratch:
        folder = Path(scratch)
        linear = folder / "linear.yaml"
        linear.write_text(MONTE_CARLO.format(samples=args.samples))
        nonlinear = folder / "nonlinear.yaml"
        nonlinear.write_text(NONLINEAR.format(duration=args.duration,
                                              window=args.duration / 4, nx=nx, ny=ny))
        grid = folder / "grid.yaml"
        grid.write_text(GRID.format(n=args.grid))
        small = folder / "overhead.yaml"
        small.write_text(MONTE_CARLO.format(samples=args.overhead_samples))
        if args.cpu:
            for name, path, chunks in (("linear Monte Carlo", linear, 2), ("grid", grid, 4),
                                       ("nonlinear map", nonlinear, 2)):
                print(f"{name}: {1e3 * cpu_per_point(path, chunks):.4g} ms CPU a point")
            return
        serial, direct = overhead(small, folder, args.repeat)
        print(f"overhead, {args.overhead_samples} rigid ring samples: serial executor "
              f"{serial:.2f} s, engine alone {direct:.2f} s, "
              f"overhead {100 * (serial / direct - 1):+.1f} % "
              f"({1e3 * (serial - direct) / args.overhead_samples:.3f} ms a point)")
        for name, path in (("linear Monte Carlo", linear), ("grid", grid),
                           ("nonlinear map", nonlinear)):
            one, two = (throughput(path, w, folder / name.replace(" ", "_")) for w in (1, 2))
            print(f"{name}: 1 worker {one:.4g} points/s, 2 workers {two:.4g} points/s, "
                  f"ratio {two / one:.2f}")


if __name__ == "__main__":
    main()
