"""Wall time of a transient with Drake's Simulator against scipy's solve_ivp on the same
system's linear ODE dx/dt = A x (A equals the thesis's closed-form state matrix, eq. 4.22
and appendix E, to 1e-12: tests/test_*_axle.py), same duration, same tolerance, same process.

    python benchmarks/bench_simulate.py [--duration 2] [--repeat 3]

The issue's target is a ratio <= 3 for the straight tangent and rigid ring truck axles.
"""

import argparse

import numpy as np
from scipy.integrate import solve_ivp
from timing import best

from shimmy_drake import build_front_axle, load_system, state_matrix
from shimmy_drake.simulation import simulate


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=2.0)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    accuracy = 1e-6
    print(f"{'system':8s} {'tyre':17s} {'Simulator [s]':>13s} {'solve_ivp [s]':>13s} "
          f"{'ratio':>6s}")
    for tyre in ("straight_tangent", "rigid_ring"):
        model = build_front_axle(load_system("truck"), tyre)
        A = state_matrix(model)
        x0 = np.zeros(A.shape[0])
        x0[model.state_names.index("psi_a")] = 1e-3
        times = np.linspace(0.0, args.duration, 1001)
        drake = best(lambda m=model: simulate(m, duration=args.duration,
                                              initial={"psi_a": 1e-3}, accuracy=accuracy),
                     args.repeat)
        scipy_time = best(lambda A=A, x0=x0, times=times: solve_ivp(
            lambda t, x: A @ x, (0.0, args.duration), x0, method="RK23", rtol=accuracy,
            atol=1e-12, t_eval=times), args.repeat)
        print(f"{'truck':8s} {tyre:17s} {drake:13.3f} {scipy_time:13.3f} "
              f"{drake / scipy_time:6.2f}")


if __name__ == "__main__":
    main()
