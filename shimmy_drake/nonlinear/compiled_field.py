"""The continuation's vector field on the compiled model: f(x, p) and its exact Jacobian
df/dx, for a parameter p (issue 17; :func:`~shimmy_drake.nonlinear.vector_field.
axle_vector_field`).

f is the compiled right-hand side (:mod:`~shimmy_drake.nonlinear.compiled`) as one
``SymbolicVectorSystem``, its parameters compiled in but those p has moved, which stay
Context parameters; a step that moves another parameter, the geometry or an inertia builds
anew (cached).

df/dx by the chain rule through the kinematics. The right-hand side's trigonometry is all
in the plant's positions q (the rim's yaw and camber from the tilted steering axis, an
``atan2`` each, and their rates), and Drake's symbolic derivative of it repeats every such
term in every entry it reaches (the rigid ring's Jacobian: 6 800 expression nodes). So the
maximal subexpressions in q alone, the kinematic atoms k(q), become variables:
R(x) = R~(x, k(q)) for the generalized forces r and the tyre's derivatives, and

    dR/dx = dR~/dx + dR~/dk dk/dq        (dk/dq in the q columns only),

each factor a small symbolic system (1 800 nodes for the ring), evaluated in turn and
multiplied in numpy. The plant's rows dv/dt = M^-1 r follow as M^-1 (dr/dx - dM/dx_j a),
a = M^-1 r, rather than through the closed form of the inverse. Drake's symbolic
derivative takes an ``if_then_else`` (the Fiala law's sliding) branch by branch.
"""

import dataclasses
import math
from collections.abc import Callable, Sequence
from itertools import pairwise

import numpy as np
from pydrake.symbolic import (
    Expression,
    ExpressionKind,
    Jacobian,
    MakeVectorVariable,
    Variables,
)
from pydrake.systems.primitives import SymbolicVectorSystem

from shimmy_drake.diagrams import FrontAxleModel
from shimmy_drake.nonlinear.compiled import (
    RightHandSide,
    bounded,
    parameter_values,
    right_hand_side,
)

_LEAVES = (ExpressionKind.Constant, ExpressionKind.Var)


class CompiledDerivatives:
    """f(x, p) and df/dx of ``model`` for a parameter p that ``system_at(p)`` turns into a
    system."""

    def __init__(self, model: FrontAxleModel, system_at: Callable):
        self._model, self._system_at = model, system_at
        self._builds: dict[tuple, FieldBuild] = {}
        self._p: object = None
        self._key: tuple | None = None
        self._free: frozenset[int] = frozenset()
        self._base: tuple | None = None  # the parameter values the builds started from
        self._build: FieldBuild | None = None

    def _at(self, p) -> None:
        if p is self._p and isinstance(p, float | tuple):  # immutable, the same value
            return
        key = tuple(np.atleast_1d(np.asarray(p, float)).tolist())
        if self._build is not None and key == self._key:
            self._p = p
            return
        system = self._system_at(key[0] if len(key) == 1 else key)
        expressions = right_hand_side(self._model, system)
        values = parameter_values(self._model.axle, self._model.tyre, system)
        if self._base is None:
            self._base = tuple(values)
        self._free |= {i for i, (a, b) in enumerate(zip(values, self._base, strict=True))
                       if a != b}
        fixed = tuple(v for i, v in enumerate(self._base) if i not in self._free)
        build = (expressions.key, self._free, fixed)
        self._build = bounded(self._builds, build, lambda: field_build(
            expressions, self._base, sorted(self._free)))
        self._build.set_parameters([values[i] for i in sorted(self._free)])
        self._p, self._key = p, key

    def __call__(self, x: np.ndarray, p) -> np.ndarray:
        self._at(p)
        return self._build.f(x)

    def jacobian(self, x: np.ndarray, p) -> np.ndarray | None:
        """df/dx at (x, p); None where the symbolic derivative is NaN (on a switch of the
        slip law, or where an absolute value's argument is zero)."""
        self._at(p)
        value = self._build.jacobian(np.asarray(x, float))
        return value if math.isfinite(value.sum()) else None  # NaN and inf reach the sum


@dataclasses.dataclass
class FieldBuild:
    """The field's three symbolic systems with a Context each: ``dynamics`` (f, with the
    free parameters), ``kinematics`` (input q, output [k; dk/dq]) and ``partials`` (input
    [x; k], the free parameters, output the varying entries of r, M, dM/dq, dR~/dx and
    dR~/dk); and the function from their outputs to df/dx."""

    dynamics: SymbolicVectorSystem
    kinematics: SymbolicVectorSystem | None  # None: no kinematic atom
    partials: SymbolicVectorSystem
    assemble: Callable[[np.ndarray, np.ndarray], np.ndarray]
    nq: int

    def __post_init__(self):
        self._contexts = {name: getattr(self, name).CreateDefaultContext()
                          for name in ("dynamics", "kinematics", "partials")
                          if getattr(self, name) is not None}
        self._inputs = {name: system.get_input_port(0).FixValue(
            self._contexts[name], np.zeros(system.get_input_port(0).size()))
            for name, system in (("kinematics", self.kinematics),
                                 ("partials", self.partials)) if system is not None}
        self._outputs = {name: getattr(self, name).get_output_port(0) for name in self._inputs}

    def set_parameters(self, values: Sequence[float]) -> None:
        if len(values):
            for name in ("dynamics", "partials"):
                self._contexts[name].get_mutable_numeric_parameter(0).SetFromVector(values)

    def f(self, x: np.ndarray) -> np.ndarray:
        context = self._contexts["dynamics"]
        context.SetContinuousState(x)
        return self.dynamics.EvalTimeDerivatives(context).CopyToVector()

    def jacobian(self, x: np.ndarray) -> np.ndarray:
        kinematics = self._evaluate("kinematics", x[:self.nq]) if self.kinematics else ()
        atoms = kinematics[:len(kinematics) // (1 + self.nq)]
        return self.assemble(kinematics, self._evaluate("partials", np.concatenate([x, atoms])))

    def _evaluate(self, name: str, value: np.ndarray) -> np.ndarray:
        """The output of the stateless system ``name`` at input ``value``."""
        self._inputs[name].GetMutableData().get_mutable_value().SetFromVector(value)
        return self._outputs[name].Eval(self._contexts[name])


def kinematic_atoms(expressions: Sequence[Expression], positions: Sequence) -> tuple:
    """``expressions`` with their kinematic atoms (maximal subexpressions in ``positions``
    alone that are not linear in them) replaced by new variables; the variables; the
    atoms."""
    inside, positions = Variables(list(positions)), np.asarray(positions)
    atoms: dict[str, tuple] = {}

    def is_atom(e: Expression) -> bool:
        return e.get_kind() != ExpressionKind.Mul and e.GetVariables().IsSubsetOf(inside) \
            and any(d.GetVariables().size() for d in e.Jacobian(positions))

    def replace(e: Expression) -> Expression:
        if e.get_kind() in _LEAVES:
            return e
        if is_atom(e):
            key = e.to_string()
            if key not in atoms:
                atoms[key] = (MakeVectorVariable(1, f"k{len(atoms)}")[0], e)
            return Expression(atoms[key][0])
        function, arguments = e.Unapply()
        return function(*[replace(a) if isinstance(a, Expression) else a
                          for a in arguments])

    replaced = [replace(e) for e in expressions]
    return (replaced, np.array([v for v, _ in atoms.values()]),
            np.array([e for _, e in atoms.values()]))


def field_build(expressions: RightHandSide, values: Sequence[float],
                free: Sequence[int]) -> FieldBuild:
    """The :class:`FieldBuild` of ``expressions`` with the parameters not in ``free``
    (indices) at ``values``."""
    state = expressions.state
    n, nv = len(state), len(expressions.forces)
    nq = nv  # dq/dt = v for these plants' prismatic and revolute joints
    (dynamics, mass, rows), parameters = expressions.substituted(
        values, free, expressions.dynamics, list(expressions.mass.ravel()),
        [*expressions.forces, *expressions.dynamics[nq + nv:]])
    rows, atom_variables, atoms = kinematic_atoms(rows, state[:nq])
    m, nr = len(atoms), len(rows)
    kinematics = None
    if m:
        kinematics = SymbolicVectorSystem(
            input=state[:nq], output=[*atoms, *Jacobian(atoms, state[:nq]).ravel()])
    pieces = np.concatenate([
        rows[:nv], mass, Jacobian(np.array(mass), state[:nq]).ravel(),
        Jacobian(np.array(rows), state).ravel(),
        Jacobian(np.array(rows), atom_variables).ravel() if m else []])
    varying = np.array([i for i, e in enumerate(pieces) if e.GetVariables().size() > 0], int)
    constant = np.array([0.0 if i in varying else e.Evaluate() for i, e in enumerate(pieces)])
    partials = SymbolicVectorSystem(input=np.concatenate([state, atom_variables]),
                                    parameter=parameters, output=list(pieces[varying]))
    r, M, dM, dR, dR_dk = (slice(a, b) for a, b in pairwise(
        np.cumsum([0, nv, nv * nv, nv * nv * nq, nr * n, nr * m])))
    template = np.zeros((n, n))
    template[:nq, nq:nq + nv] = np.eye(nq, nv)  # dq/dt = v

    def assemble(kinematics: np.ndarray, output: np.ndarray) -> np.ndarray:
        full = constant.copy()
        full[varying] = output
        inverse = _inverse(full[M].reshape(nv, nv))
        rows = full[dR].reshape(nr, n)
        if m:
            rows[:, :nq] += full[dR_dk].reshape(nr, m).dot(kinematics[m:].reshape(m, nq))
        rows[:nv, :nq] -= inverse.dot(full[r]).dot(full[dM].reshape(nv, nv, nq))
        jacobian = template.copy()
        jacobian[nq:nq + nv] = inverse.dot(rows[:nv])
        jacobian[nq + nv:] = rows[nv:]
        return jacobian

    return FieldBuild(SymbolicVectorSystem(state=state, parameter=parameters,
                                           dynamics=dynamics),
                      kinematics, partials, assemble, nq)


def _inverse(matrix: np.ndarray) -> np.ndarray:
    """The inverse of a mass matrix, in closed form for 1 and 2 joints (numpy's general
    inverse costs 20 us on a 2 x 2 matrix, 10x the closed form)."""
    if matrix.shape == (1, 1):
        return 1.0 / matrix
    if matrix.shape == (2, 2):
        (a, b), (c, d) = matrix
        return np.array([[d, -b], [-c, a]]) / (a * d - b * c)
    return np.linalg.inv(matrix)
