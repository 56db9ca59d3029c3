"""Start-up cost of the command line, and the cost of ``map --json`` around its engine,
measured in one run (issue 20).

    python benchmarks/bench_startup.py [--repeat 5] [--size 201]

Each command runs as a fresh process (the console script's own import), the commands taking
turns within a round so that a change of machine load affects them alike; times are the
best of ``--repeat`` rounds. The processes cache their bytecode, as an installed package has
it, in a temporary folder (``PYTHONPYCACHEPREFIX``) even where the environment sets
``PYTHONDONTWRITEBYTECODE``: without a cache every run compiles the package's modules
again (about 0.1-0.2 s of ``modes`` on this machine), which no installed copy does.
Printed:

- ``--help`` minus ``python -c pass`` (target <= 0.2 s);
- ``modes`` minus ``python -c "import pydrake.multibody.plant"`` (target <= 0.4 s);
- ``map --json`` of a size x size straight tangent caster x yaw stiffness map (as a user
  runs it: every core) minus ``modes``, against the eigenvalue floor:
  ``numpy.linalg.eigvals`` on the stack of the map's matrices, in this process, on one
  thread (target <= 1.5x).
"""

import argparse
import os
import resource
import subprocess
import sys
import tempfile
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402
from timing import best_each  # noqa: E402

PYTHON = sys.executable
CLI = [PYTHON, "-c", "import sys; from shimmy_drake.cli import main; sys.exit(main())"]
CASTER = (-20.0, 20.0)  # deg
YAW_STIFFNESS = (0.0, 5.0e4)  # N m/rad


def _run(command: list[str], environment: dict[str, str], cpu: list[float]):
    """A run of ``command``; appends the process's CPU time [s] (user + system) to ``cpu``."""
    def run() -> None:
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        subprocess.run(command, check=True, stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL, env=environment)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu.append(after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime)
    return run


def _floor(size: int, repeat: int) -> float:
    from shimmy_drake import build_front_axle, load_system
    from shimmy_drake.analysis.state_space import StateMatrixGrid

    model = build_front_axle(load_system("passenger_car"), "straight_tangent")
    A = StateMatrixGrid(model).matrices([("axle.yaw_stiffness", np.linspace(*YAW_STIFFNESS, size)),
                                         ("axle.caster_deg", np.linspace(*CASTER, size))])
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        np.linalg.eigvals(A)
        times.append(time.perf_counter() - start)
    return min(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--size", type=int, default=201)
    args = parser.parse_args()
    n = args.size
    commands = {
        "python -c pass": [PYTHON, "-c", "pass"],
        "shimmy-drake --help": CLI + ["--help"],
        "import pydrake.multibody.plant": [PYTHON, "-c", "import pydrake.multibody.plant"],
        "shimmy-drake modes": CLI + ["modes", "--tyre", "straight_tangent"],
        f"shimmy-drake map --json {n}^2": CLI + [
            "map", "--tyre", "straight_tangent", "--json",
            f"--x=axle.caster_deg={CASTER[0]}:{CASTER[1]}:{n}",
            f"--y=axle.yaw_stiffness={YAW_STIFFNESS[0]}:{YAW_STIFFNESS[1]}:{n}"],
    }
    with tempfile.TemporaryDirectory() as cache:
        environment = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
        environment["PYTHONPYCACHEPREFIX"] = cache
        cpus = {name: [] for name in commands}
        runs = [_run(c, environment, cpus[name]) for name, c in commands.items()]
        for run in runs:  # compile and cache the bytecode once
            run()
        for taken in cpus.values():
            taken.clear()
        times = dict(zip(commands, best_each(runs, args.repeat), strict=True))
    cpu = {name: min(taken) for name, taken in cpus.items()}
    floor = _floor(n, args.repeat)
    print(f"load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores; wall [s], and the "
          "process's CPU time [s] (less sensitive to the load of other processes)")
    for name, seconds in times.items():
        print(f"{name:34s} {seconds:7.3f} s   cpu {cpu[name]:7.3f} s")
    names = list(times)
    for (name, base), target in (((names[1], names[0]), 0.2), ((names[3], names[2]), 0.4)):
        print(f"{name} - {base}: {times[name] - times[base]:.3f} s, cpu "
              f"{cpu[name] - cpu[base]:.3f} s (target <= {target})")
    extra = times[names[4]] - times[names[3]]
    print(f"map --json - modes                  {extra:7.3f} s, eigenvalue floor {floor:.3f} s, "
          f"ratio {extra / floor:.2f} (target <= 1.5)")


if __name__ == "__main__":
    main()
