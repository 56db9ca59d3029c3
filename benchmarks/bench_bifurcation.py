"""Wall time of a full limit-cycle branch by continuation, against simulating one period.

    python benchmarks/bench_bifurcation.py [--steps 50] [--tyre rigid_ring] [--python]

The truck's front axle (tables 5.1, 5.2) with the straight tangent tyre (or ``--tyre``) and
the Fiala law of examples/truck_limit_cycles.py, speed 5-40 m/s: Hopf points located on a
36-point grid and refined, then the branch from the Hopf point (``--steps``
pseudo-arclength steps, cycles converged to 1e-8, Floquet multipliers from the variational
equations). The field is the compiled one (f of one symbolic system, df/dx by the chain rule,
:class:`~shimmy_drake.nonlinear.compiled_field.CompiledDerivatives`); ``--python`` runs the Python
diagram's field (f, and df/dx by AutoDiff) instead, the reference. Printed: the time of
the Hopf search and of the branch, the time per converged cycle, vector-field evaluations
per cycle and the cost of one, and the ratio of the time per cycle to one period
simulated with Drake's Simulator (runge_kutta3, accuracy 1e-8) at the branch's middle
speed, all in this process. The issue's targets: the branch in at most 60 s (straight
tangent), 5 min (rigid ring).
"""

import argparse
import time

import numpy as np
from timing import best

from shimmy_drake import build_front_axle, load_system
from shimmy_drake.nonlinear.continuation import continue_branch, start_branch
from shimmy_drake.nonlinear.hopf import hopf_points
from shimmy_drake.nonlinear.simulation import simulate
from shimmy_drake.nonlinear.vector_field import axle_vector_field
from shimmy_drake.parameters import with_values

SETTINGS = ["tyre.slip_law=fiala", "tyre.vertical_load=34814", "tyre.friction_coefficient=0.9",
            "axle.lateral_damping=500", "axle.yaw_damping=10"]
# With the rigid ring the truck of table 5.2 is stable over 5-40 m/s (the ring's damping):
# a soft axle, c_ay = 1e5 N/m, has Hopf points near 11 and 25 m/s; the branch starts at
# the first.
RING = ["tyre.slip_law=fiala", "tyre.vertical_load=34814", "tyre.friction_coefficient=0.9",
        "axle.lateral_stiffness=1e5"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=50)
    parser.add_argument("--tyre", default="straight_tangent")
    parser.add_argument("--python", action="store_true", help="the reference field")
    args = parser.parse_args()
    steps = args.steps
    settings = RING if args.tyre == "rigid_ring" else SETTINGS
    model = build_front_axle(load_system("truck", settings), args.tyre)
    field = axle_vector_field(model, "speed", compiled=not args.python)
    print(f"truck, {args.tyre}, {', '.join(settings)}; "
          f"{'Python diagram' if args.python else 'compiled'} field")
    start = time.perf_counter()
    hopf = hopf_points(field, np.linspace(5.0, 40.0, 36))[0]
    search = time.perf_counter() - start
    evaluations = field.evaluations
    start = time.perf_counter()
    branch = start_branch(field, hopf, (5.0, 40.0), 0.1 / (2 * abs(hopf.eigenvector[1])), 0.02)
    continue_branch(field, branch, steps=steps, ds_max=0.5, max_amplitude={"psi_a": 0.5})
    elapsed = time.perf_counter() - start
    cycles = len(branch.cycles)
    per_cycle = elapsed / cycles
    middle = branch.cycles[cycles // 2]
    system = with_values(model.system, {"speed": middle.value})
    initial = dict(zip(model.state_names, middle.state, strict=True))
    period = best(lambda: simulate(model, duration=middle.period, initial=initial,
                                   system=system, accuracy=1e-8, samples=2), 3)
    one_f = best(lambda: field.f(middle.state, middle.value), 200)
    one_jacobian = best(lambda: field.flow_jacobian(middle.state, middle.value), 50)
    print(f"Hopf point {hopf.value:.6f} m/s ({hopf.criticality}), search {search:.2f} s")
    print(f"branch: {cycles} cycles, {branch.status}, to V = {branch.cycles[-1].value:.2f} "
          f"m/s and |psi_a| = {branch.cycles[-1].amplitudes['psi_a']:.4f} rad, "
          f"{elapsed:.1f} s (target {'5 min' if args.tyre == 'rigid_ring' else '60 s'})")
    print(f"time per converged cycle: {per_cycle:.2f} s; "
          f"{(field.evaluations - evaluations) / cycles:.0f} evaluations of f or df/dx each")
    print(f"one f: {one_f * 1e3:.3f} ms, one (f, df/dx): {one_jacobian * 1e3:.3f} ms")
    print(f"one period ({middle.period * 1e3:.2f} ms) with Drake's Simulator: "
          f"{period * 1e3:.1f} ms; ratio per cycle / one period: {per_cycle / period:.1f}")


if __name__ == "__main__":
    main()
