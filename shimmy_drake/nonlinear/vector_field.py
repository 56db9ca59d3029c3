"""The vector field dx/dt = f(x, p) of a Drake system in one parameter p, for continuation.

Everything in :mod:`shimmy_drake.nonlinear` that follows equilibria, Hopf points and
periodic orbits sees a system only through :class:`VectorField`: ``f(x, p)`` and
``jacobian(x, p)`` (f and df/dx). :func:`axle_vector_field` builds it from the front axle
diagram (``FrontAxleModel``) with p a parameter key or ``speed`` written into the Context,
so a faster compiled evaluation can replace it behind the same two methods.

The Jacobian comes from Drake's scalar conversion: the diagram is converted once to
AutoDiffXd and evaluated with the state seeded as the independent variables (the same
derivative Drake's ``Linearize`` takes, without rebuilding a linear system).
"""

from collections.abc import Callable, Sequence

import numpy as np
from pydrake.autodiffutils import ExtractGradient, ExtractValue, InitializeAutoDiff
from pydrake.systems.framework import Context, System

from shimmy_drake.diagrams import FrontAxleModel
from shimmy_drake.parameters import with_values


class VectorField:
    """f(x, p) and df/dx of ``system`` (a Drake System with continuous state only), the
    parameter written into a Context by ``set_parameter(context, p)``; p is a number, or a
    tuple of numbers for a field in several parameters."""

    def __init__(self, system: System, set_parameter: Callable[[Context, float], None],
                 state_names: tuple[str, ...], context: Context | None = None):
        self.state_names = tuple(state_names)
        self._system, self._set = system, set_parameter
        self._context = context if context is not None else system.CreateDefaultContext()
        self._derivatives = system.AllocateTimeDerivatives()
        self._autodiff = system.ToAutoDiffXd()
        self._autodiff_context = self._autodiff.CreateDefaultContext()
        self._autodiff_derivatives = self._autodiff.AllocateTimeDerivatives()
        self._parameter: tuple | None = None
        self.evaluations = 0  # calls of f and of jacobian, for benchmarks

    @property
    def size(self) -> int:
        return len(self.state_names)

    def _at(self, p) -> None:
        key = tuple(np.atleast_1d(np.asarray(p, float)).tolist())
        if key != self._parameter:
            self._set(self._context, key[0] if len(key) == 1 else key)
            self._autodiff_context.SetTimeStateAndParametersFrom(self._context)
            self._parameter = key

    def f(self, x: np.ndarray, p: float) -> np.ndarray:
        """dx/dt at state ``x`` and parameter value ``p``."""
        self._at(p)
        self.evaluations += 1
        self._context.SetContinuousState(x)
        self._system.CalcTimeDerivatives(self._context, self._derivatives)
        return self._derivatives.CopyToVector()

    def jacobian(self, x: np.ndarray, p: float) -> tuple[np.ndarray, np.ndarray]:
        """(f, df/dx) at ``x`` and ``p`` by AutoDiff of the converted system."""
        self._at(p)
        self.evaluations += 1
        self._autodiff_context.SetContinuousState(InitializeAutoDiff(np.asarray(x, float)))
        self._autodiff.CalcTimeDerivatives(self._autodiff_context, self._autodiff_derivatives)
        value = self._autodiff_derivatives.CopyToVector()
        gradient = ExtractGradient(value)
        if gradient.shape != (self.size, self.size):  # a derivative that ignores the state
            gradient = np.zeros((self.size, self.size))
        return ExtractValue(value).ravel(), gradient


class Slice:
    """The field in one of its parameters, the others fixed: p -> field at
    (fixed with p at ``index``)."""

    def __init__(self, field: VectorField, fixed: Sequence[float], index: int):
        self.field, self.fixed, self.index = field, list(fixed), index
        self.state_names, self.size = field.state_names, field.size

    def _p(self, p: float) -> tuple:
        values = list(self.fixed)
        values[self.index] = p
        return tuple(values)

    def f(self, x, p):
        return self.field.f(x, self._p(p))

    def jacobian(self, x, p):
        return self.field.jacobian(x, self._p(p))


def axle_vector_field(model: FrontAxleModel, key: str | Sequence[str],
                      system=None) -> VectorField:
    """The vector field of ``model`` in the parameter ``key`` (a parameter key or
    ``speed`` [m/s]; or a sequence of keys, p then a tuple), the other parameters those of
    ``system`` (default: the model's)."""
    system = model.system if system is None else system
    context = model.create_context(system)
    keys = (key,) if isinstance(key, str) else tuple(key)

    def set_parameter(context: Context, value) -> None:
        values = dict(zip(keys, np.atleast_1d(value).tolist(), strict=True))
        speed = values.pop("speed", None)
        if values:
            model.set_parameters(context, with_values(
                system, values, source=f"continuation in {', '.join(keys)}"))
        if speed is not None:
            model.set_speed(context, speed)

    return VectorField(model.diagram, set_parameter, model.state_names, context)
