"""Wall time of a transient with Drake's Simulator against scipy's solve_ivp on the same
system's linear ODE, same duration, same tolerance, same process.

    python benchmarks/bench_simulate.py [--duration 2] [--repeat 3]

What is compared, for the truck's front axle with the straight tangent and the rigid ring
tyre, from psi_a = 1 mrad over 2 s with 1001 output samples:

- Drake: :func:`shimmy_drake.nonlinear.simulation.simulate` as a user calls it: the Simulator
  (``runge_kutta3``) on the front-axle Diagram (MultibodyPlant, rim adapters, tyre
  LeafSystem), AdvanceTo each sample time, plus its fit of the oscillation.
- scipy: ``solve_ivp(method="RK23")`` on dx/dt = A x, with A the state matrix (it equals the
  thesis's closed form, eq. 4.22 and appendix E, to 1e-12: tests/test_*_axle.py), a
  prebuilt matrix: the cheapest faithful right-hand side. ``t_eval`` gives the samples.

The tolerance: Drake's ``accuracy`` is, by its documentation, roughly the number of
significant digits (1e-6: six); here it maps to scipy's ``rtol``, with ``atol = 1e-12`` only
as a floor. The error norms differ, which is why the numbers of steps differ: Drake accepts a
step when the infinity norm of its error estimate, with unit state weights (pydrake does not
expose the weights), is below ``accuracy`` -- an absolute bound, loose for these mrad states;
solve_ivp when the RMS norm of the error relative to atol + rtol |x| is below one. At this
mapping RK3 takes about half the derivative evaluations of RK23 for the straight tangent
(a third for the rigid ring) but ends less accurate, so the table also gives each run's
largest error against exp(A t) x0 over the samples and states, and the ratio against
solve_ivp at the loosest rtol (in steps of 10^(1/4)) whose error is no larger than Drake's:
the comparison at equal accuracy.

The issue's target is a ratio <= 3 at the same tolerance for both axles.
"""

import argparse

import numpy as np
import scipy.linalg
from scipy.integrate import solve_ivp
from timing import best_each

from shimmy_drake import build_front_axle, load_system, state_matrix
from shimmy_drake.nonlinear.simulation import simulate

ACCURACY = 1e-6
STEERING = 1e-3  # initial psi_a [rad]


def solve(A: np.ndarray, x0: np.ndarray, times: np.ndarray, rtol: float) -> np.ndarray:
    """x at ``times`` from solve_ivp's RK23 on dx/dt = A x."""
    return solve_ivp(lambda t, x: A @ x, (0.0, times[-1]), x0, method="RK23", rtol=rtol,
                     atol=1e-12, t_eval=times).y


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=2.0)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    print(f"{'system':8s} {'tyre':17s} {'Simulator [s]':>13s} {'solve_ivp [s]':>13s} "
          f"{'ratio':>6s} {'error Drake':>11s} {'error scipy':>11s} {'ratio, equal error':>18s}")
    for tyre in ("straight_tangent", "rigid_ring"):
        model = build_front_axle(load_system("truck"), tyre)
        A = state_matrix(model)
        x0 = np.zeros(A.shape[0])
        x0[model.state_names.index("psi_a")] = STEERING
        times = np.linspace(0.0, args.duration, 1001)
        exact = np.array([scipy.linalg.expm(A * t) @ x0 for t in times]).T

        def drake_run(model=model, duration=args.duration):
            return simulate(model, duration=duration, initial={"psi_a": STEERING},
                            accuracy=ACCURACY)

        drake_error = np.max(np.abs(np.array(list(drake_run().states.values())) - exact))
        scipy_error = np.max(np.abs(solve(A, x0, times, ACCURACY) - exact))
        equal = next(rtol for rtol in ACCURACY * 10.0 ** (np.arange(16, -17, -1) / 4)
                     if np.max(np.abs(solve(A, x0, times, rtol) - exact)) <= drake_error)
        drake, scipy_time, equal_time = best_each([
            drake_run,
            lambda A=A, x0=x0, times=times: solve(A, x0, times, ACCURACY),
            lambda A=A, x0=x0, times=times, rtol=equal: solve(A, x0, times, rtol),
        ], args.repeat)
        print(f"{'truck':8s} {tyre:17s} {drake:13.3f} {scipy_time:13.3f} "
              f"{drake / scipy_time:6.2f} {drake_error:11.1e} {scipy_error:11.1e} "
              f"{drake / equal_time:18.2f}")


if __name__ == "__main__":
    main()
