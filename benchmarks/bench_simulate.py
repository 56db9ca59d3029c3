"""Wall time of a transient with Drake's Simulator on each simulation path, against scipy's
solve_ivp at equal achieved accuracy, same duration, same process.

    python benchmarks/bench_simulate.py [--duration 2] [--repeat 3]

What is compared, for the truck's front axle from psi_a = 1 mrad over 2 s with 1001 output
samples, RK3 (``runge_kutta3``) at accuracy 1e-6:

- paths: ``python``, the reference Diagram (MultibodyPlant with its springs, rim adapters,
  tyre LeafSystem, steering moments, all Python but the plant); ``compiled``, the compiled
  diagram of :mod:`shimmy_drake.nonlinear.compiled` (one ``SymbolicVectorSystem``, its
  parameters compiled in); ``linear``, the ``LinearSystem`` of the linearization
  (``simulate --linear``).
- per evaluation: a run sampled at its end only (no Python between steps) divided by its
  derivative evaluations (the integrator's own work included); ``Simulator``: the run with
  1001 samples (the Python path returns to Python at each; the compiled and linear paths
  record themselves in Drake and return every 100 samples, ``integration.py``);
  ``simulate()``: the call a user makes, with the
  fit of the oscillation and the linear modes beside it.
- error: the largest deviation over samples and states from exp(A t) x0 (A: the state
  matrix, equal to the thesis's closed form to 1e-12, tests/test_*_axle.py).
- solve_ivp: ``RK23`` on dx/dt = A x with a prebuilt matrix, the cheapest faithful
  right-hand side, at the loosest rtol (steps of 10^(1/4), atol 1e-12 a floor) whose
  error is no larger than the path's: the comparison at equal accuracy. Drake accepts a
  step when the infinity norm of its error estimate is below ``accuracy`` (absolute for
  these mrad states), solve_ivp when the RMS of the error relative to atol + rtol |x| is
  below one, hence the search.
- Fiala: the truck with the saturating law of examples/truck_limit_cycles.py at 16 m/s
  (beyond its critical speed) from 0.02 rad: the error against a reference run of the
  compiled diagram with RK5 at accuracy 1e-12, solve_ivp on the compiled diagram's
  derivatives (the cheapest right-hand side of the nonlinear model in Python).

- limit cycle: one speed of examples/truck_limit_cycles.py (22 m/s, runs from 0.02 and
  0.3 rad of ``--cycle-duration`` s each): ``limit_cycle()`` as it is (compiled diagram,
  runge_kutta5) against the same two runs as at the issue's filing (the Python diagram,
  runge_kutta3), both at accuracy 1e-5, with the bracket each finds.

- floors: what Drake's primitives cost per evaluation on this machine beside the rigid
  ring's compiled system, each a fixed-step RK3 run in the same process, as ratios to a
  bare ``LinearSystem`` of the ring's 20 states (the integrator and framework alone):
  - a ``SymbolicVectorSystem`` whose rows are -x_i: its fixed cost, the environment of
    variables it copies and fills at each evaluation;
  - one whose row i is the plain sum of what the ring's row i reads: its variables and
    its kinematic functions of q (``compiled_field.kinematic_atoms``: cos, sin, the two
    atan2 of the rim's yaw and camber, the rational terms of their rates), each as built.
    No row of a ``SymbolicVectorSystem`` shares with another, so an exact one-system form
    of the ring costs about this much or more;
  - a ``Diagram`` of a 4-state ``SymbolicVectorSystem`` (the plant, trivial rows, its
    output the kinematic functions, each evaluated once) and a 16-state ``LinearSystem``
    (the tyre) in feedback: the floor of a split into a linear tyre and a nonlinear plant,
    before the plant's own rows and J^T F;
  - a Python ``LeafSystem`` of 20 states with rows -x_i (one vector in, one out): the
    floor of any right-hand side with Python on the hot path, compiled code called from
    it included.

The issue's targets (issue 19): per evaluation <= 5 us for the straight tangent, <= 10 us
for the rigid ring; compiled Simulator run <= 0.5 x solve_ivp at equal error; the
limit-cycle example >= 5x faster.
"""

import argparse
import time

import numpy as np
import scipy.linalg
from pydrake.symbolic import Expression, MakeVectorVariable
from pydrake.systems.analysis import ResetIntegratorFromFlags, Simulator
from pydrake.systems.framework import DiagramBuilder, LeafSystem
from pydrake.systems.primitives import LinearSystem, SymbolicVectorSystem
from scipy.integrate import solve_ivp
from timing import best_each

from shimmy_drake import build_front_axle, load_system, state_matrix, with_values
from shimmy_drake.nonlinear.compiled import compiled_model
from shimmy_drake.nonlinear.compiled_field import kinematic_atoms
from shimmy_drake.nonlinear.integration import integrate
from shimmy_drake.nonlinear.limit_cycles import limit_cycle
from shimmy_drake.nonlinear.linear_model import linear_setup
from shimmy_drake.nonlinear.simulation import reference_setup, simulate

ACCURACY = 1e-6
STEERING = 1e-3  # initial psi_a [rad]
FIALA = ["tyre.slip_law=fiala", "tyre.vertical_load=34814", "tyre.friction_coefficient=0.9",
         "axle.lateral_damping=500", "axle.yaw_damping=10", "speed=16"]
RTOLS = ACCURACY * 10.0 ** (np.arange(16, -25, -1) / 4)


def solve(fun, x0: np.ndarray, times: np.ndarray, rtol: float) -> np.ndarray:
    """x at ``times`` from solve_ivp's RK23."""
    return solve_ivp(fun, (0.0, times[-1]), x0, method="RK23", rtol=rtol, atol=1e-12,
                     t_eval=times).y


def setups(model, system) -> dict:
    """The simulation paths of ``model`` (the linear one for a linear model only)."""
    paths = {"python": reference_setup(model, system),
             "compiled": compiled_model(model, system).setup()}
    if system.tyre.slip_law == "linear":
        paths["linear"] = linear_setup(model, system)
    return paths


def compare(model, system, x0, times, exact, fun, repeat: int) -> None:
    """One row per path: per evaluation, run times, error, ratio at equal error."""
    steering = model.state_names.index("psi_a")
    initial = {"psi_a": x0[steering]}
    paths = setups(model, system)

    def runner(setup, samples=times.size):
        return lambda: integrate(setup, x0, duration=times[-1], samples=samples,
                                 steering=steering, accuracy=ACCURACY)

    errors, evaluations, unsampled = {}, {}, {}
    for name, setup in paths.items():
        run = runner(setup)()
        errors[name] = np.max(np.abs(run.states - exact))
        evaluations[name] = run.derivative_evaluations
        unsampled[name] = runner(setup, 2)().derivative_evaluations
    equal = {name: next((r for r in RTOLS
                         if np.max(np.abs(solve(fun, x0, times, r) - exact)) <= error),
                        RTOLS[-1]) for name, error in errors.items()}
    functions = [runner(setup) for setup in paths.values()]
    functions += [runner(setup, 2) for setup in paths.values()]
    functions += [lambda p=name: simulate(model, duration=times[-1], initial=initial,
                                          system=system, path=p) for name in paths]
    functions += [lambda r=rtol: solve(fun, x0, times, r) for rtol in equal.values()]
    timed = best_each(functions, repeat)
    n = len(paths)
    for k, name in enumerate(paths):
        run_time, pure_time, call_time, ivp_time = (timed[j * n + k] for j in range(4))
        print(f"{system.name[:14]:14s} {model.tyre_name:16s} {name:8s} "
              f"{pure_time / unsampled[name] * 1e6:9.2f} {evaluations[name]:6d} "
              f"{run_time:9.3f} {call_time:10.3f} {errors[name]:9.1e} {equal[name]:8.1e} "
              f"{ivp_time:9.3f} {run_time / ivp_time:7.2f}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=2.0)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--cycle-duration", type=float, default=3.0)
    args = parser.parse_args()
    times = np.linspace(0.0, args.duration, 1001)
    print(f"{'system':14s} {'tyre':16s} {'path':8s} {'eval [us]':>9s} {'evals':>6s} "
          f"{'Simulator':>9s} {'simulate()':>10s} {'error':>9s} {'ivp rtol':>8s} "
          f"{'ivp [s]':>9s} {'ratio':>7s}")
    for tyre in ("straight_tangent", "rigid_ring"):
        system = load_system("truck")
        model = build_front_axle(system, tyre)
        A = state_matrix(model)
        x0 = np.zeros(A.shape[0])
        x0[model.state_names.index("psi_a")] = STEERING
        exact = np.array([scipy.linalg.expm(A * t) @ x0 for t in times]).T
        compare(model, system, x0, times, exact, lambda t, x, A=A: A @ x, args.repeat)

    system = load_system("truck", FIALA)
    model = build_front_axle(system)
    compiled = compiled_model(model, system)
    x0 = np.zeros(len(model.state_names))
    x0[model.state_names.index("psi_a")] = 0.02
    reference = integrate(compiled.setup(), x0, duration=args.duration,
                          samples=times.size, steering=model.state_names.index("psi_a"),
                          integrator="runge_kutta5", accuracy=1e-12).states
    context = compiled.create_context()

    def derivatives(t, x):
        context.SetContinuousState(x)
        return compiled.diagram.EvalTimeDerivatives(context).CopyToVector()

    compare(model, system, x0, times, reference, derivatives, args.repeat)
    limit_cycles(model, args.cycle_duration)
    floors(build_front_axle(load_system("truck"), "rigid_ring"), args.repeat)
    for change in ({"speed": 17.0}, {"axle.caster_deg": 4.0}):
        start = time.perf_counter()
        compiled_model(model, with_values(system, change))
        key, value = next(iter(change.items()))
        print(f"build of the compiled diagram for {key} = {value:g} (parameters compiled in"
              f"{'' if key == 'speed' else '; another geometry'}): "
              f"{time.perf_counter() - start:.3f} s")


def limit_cycles(model, duration: float) -> None:
    """The limit-cycle row (see the module's docstring)."""
    system = with_values(model.system, {"speed": 22.0})
    steering = model.state_names.index("psi_a")

    def before() -> list[float]:
        peaks = []
        for start in (0.02, 0.3):
            x0 = np.zeros(len(model.state_names))
            x0[steering] = start
            run = integrate(reference_setup(model, system), x0, duration=duration,
                            samples=int(200 * duration) + 1, steering=steering,
                            accuracy=1e-5)
            peaks.append(float(np.max(np.abs(run.states[steering][run.time >=
                                                                  duration - 0.5]))))
        return peaks

    now, then = best_each([lambda: limit_cycle(model, 22.0, small=0.02, large=0.3,
                                               duration=duration, accuracy=1e-5), before], 1)
    cycle = limit_cycle(model, 22.0, small=0.02, large=0.3, duration=duration,
                        accuracy=1e-5)
    low, high = before()
    print(f"limit cycle at 22 m/s, 2 runs of {duration:g} s: now {now:.2f} s (bracket "
          f"{cycle.psi_from_below:.4f}-{cycle.psi_from_above:.4f} rad), at the issue's filing "
          f"{then:.2f} s (bracket {low:.4f}-{high:.4f} rad): {then / now:.1f}x")


FLOOR_STEP = 1e-4  # [s] fixed RK3 step of the floor runs
FLOOR_DURATION = 0.1  # [s]


def per_evaluation(system) -> float:
    """Wall time [s] per derivative evaluation of a fixed-step RK3 run of ``system`` from
    1e-3 in every state."""
    simulator = Simulator(system)
    context = simulator.get_mutable_context()
    context.SetContinuousState(np.full(context.num_continuous_states(), 1e-3))
    ResetIntegratorFromFlags(simulator, "runge_kutta3", FLOOR_STEP)
    simulator.get_mutable_integrator().set_fixed_step_mode(True)
    simulator.Initialize()
    start = time.perf_counter()
    simulator.AdvanceTo(FLOOR_DURATION)
    return ((time.perf_counter() - start)
            / simulator.get_integrator().get_num_derivative_evaluations())


def split_diagram(x: np.ndarray, tyre_states: int, atoms: list):
    """A ``SymbolicVectorSystem`` of state ``x`` (trivial rows, output x and ``atoms``,
    expressions in x) and a ``LinearSystem`` of ``tyre_states`` (input that output, output
    3 forces to the plant) in feedback."""
    force = MakeVectorVariable(3, "F")
    builder = DiagramBuilder()
    plant = builder.AddSystem(SymbolicVectorSystem(
        state=x, input=force, dynamics=-x + 1e-3 * sum(force),
        output=[*map(Expression, x), *atoms]))
    width = plant.get_output_port(0).size()
    tyre = builder.AddSystem(LinearSystem(
        -np.eye(tyre_states), np.full((tyre_states, width), 1e-2),
        np.full((3, tyre_states), 1e-2), np.zeros((3, width))))
    builder.Connect(plant.get_output_port(0), tyre.get_input_port(0))
    builder.Connect(tyre.get_output_port(0), plant.get_input_port(0))
    return builder.Build()


class PythonRows(LeafSystem):
    """dx/dt = -x in Python, ``size`` continuous states."""

    def __init__(self, size: int):
        super().__init__()
        self.DeclareContinuousState(size)

    def DoCalcTimeDerivatives(self, context, derivatives):
        derivatives.get_mutable_vector().SetFromVector(
            -context.get_continuous_state_vector().CopyToVector())


def floors(model, repeat: int) -> None:
    """The floor rows (see the module's docstring) for ``model``, the rigid ring."""
    numeric = compiled_model(model, model.system).expressions
    x, n = numeric.state, len(numeric.state)
    plant_states = 2 * model.axle.plant.num_positions()
    rows, atom_variables, atoms = kinematic_atoms(numeric.dynamics, x[:plant_states // 2])
    atom_of = {v.get_id(): a for v, a in zip(atom_variables, atoms, strict=True)}
    reads = [[atom_of.get(v.get_id(), Expression(v)) for v in row.GetVariables()]
             for row in rows]
    systems = {
        f"LinearSystem, {n} states (baseline)": LinearSystem(
            -np.eye(n), np.zeros((n, 0)), np.zeros((0, n)), np.zeros((0, 0))),
        f"SymbolicVectorSystem, {n} states, rows -x_i": SymbolicVectorSystem(
            state=x, dynamics=[-Expression(v) for v in x]),
        f"SymbolicVectorSystem, rows the sums of the ring's {sum(map(len, reads))} reads "
        f"({len(atoms)} kinematic functions)":
            SymbolicVectorSystem(state=x, dynamics=[-sum(r) for r in reads]),
        f"Diagram SVS ({plant_states}, trivial, its output the {len(atoms)} functions) + "
        f"LinearSystem ({n - plant_states})": split_diagram(x[:plant_states], n - plant_states,
                                                            atoms),
        f"Python LeafSystem, {n} states, rows -x_i": PythonRows(n),
        "the rigid ring's compiled system": numeric.system(),
    }
    timed = [min(runs) for runs in zip(*[[per_evaluation(s) for s in systems.values()]
                                          for _ in range(repeat)], strict=True)]
    print(f"floors on this machine, fixed-step RK3 (h = {FLOOR_STEP:g} s), per "
          "evaluation [us] and ratio to the baseline:")
    for name, seconds in zip(systems, timed, strict=True):
        print(f"  {name:90s} {seconds * 1e6:7.2f} {seconds / timed[0]:6.2f}")


if __name__ == "__main__":
    main()
