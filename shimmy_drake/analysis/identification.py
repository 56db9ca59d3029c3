"""Tyre parameters identified from measured frequency responses (thesis appendix C).

The thesis fits the rigid ring to the pure yaw responses of F_y and M_z at three speeds with
Matlab's ``fmincon``: objective eq. C.1 (per vector of complex values, the squared
differences of real and imaginary parts relative to the measured part plus 10), the wheel's
measured totals kept by equality constraints (eq. C.2: m_r + m_b = 9.3 kg, I_rpsi + I_bpsi =
I_rgamma + I_bgamma = 0.391 kg m^2, I_romega + I_bomega = 0.736 kg m^2), and bounds as
fractions of the starting values (75-125 %, the rim-belt dampers 1-100 %, table C.1).

Here the objective's residuals go to ``scipy.optimize.least_squares`` (trust region
reflective, bounds). The unknowns are factors on the starting values, one per
:class:`FreeParameter`, which may scale several keys together (table C.1 ties c_bpsi and
c_bgamma, I_bpsi and I_bgamma). An equality constraint that links two factors (as each of
eq. C.2 does) is solved for the second, whose bounds then narrow the first's: the optimum
satisfies the constraints exactly. The rig is built once per tyre model and its Context
parameters reset for each evaluation (:class:`~shimmy_drake.analysis.rig_response.
RigLinearization`).
"""

import dataclasses
from collections.abc import Sequence

import numpy as np
from scipy.optimize import least_squares

from shimmy_drake.analysis.free_parameters import FreeParameter, SumConstraint
from shimmy_drake.analysis.model_error import OBJECTIVE_FLOOR, OBJECTIVES
from shimmy_drake.analysis.rig_response import OUTPUTS, RigLinearization
from shimmy_drake.errors import ShimmyError
from shimmy_drake.io.measurements import FrequencyMeasurement
from shimmy_drake.parameters import System, field_of, value_of, with_values
from shimmy_drake.rig import mounting_parameters
from shimmy_drake.tyres import tyre_class

# A fitted factor this close to a bound (share of its range) is reported on it.
_ON_BOUND = 1e-3


@dataclasses.dataclass(frozen=True)
class FittedParameter:
    """A row of table C.1: start and fitted value of the first key, and the range."""

    keys: tuple[str, ...]
    start: float
    fitted: float
    lower: float  # [-], fraction of start
    upper: float
    bound: str  # "lower", "upper" or "" (inside the range)
    constrained: bool  # solved from an equality constraint

    @property
    def ratio(self) -> float:
        return self.fitted / self.start


@dataclasses.dataclass(frozen=True)
class Fit:
    """The result of :func:`fit_parameters`."""

    tyre: str
    objective: str  # "c1" (eq. C.1) or "relative"
    start: System
    fitted: System
    parameters: list[FittedParameter]
    objective_start: float  # the objective (eq. C.1 by default) summed over every vector
    objective_fitted: float
    evaluations: int
    message: str

    def table(self) -> str:
        """The result as Markdown, as table C.1."""
        lines = ["| parameter | start | fitted | range [% of start] | fitted [% of start] |",
                 "|---|---|---|---|---|"]
        for p in self.parameters:
            note = {"lower": " (lower bound)", "upper": " (upper bound)", "": ""}[p.bound]
            note += " (constraint)" if p.constrained else ""
            lines.append(f"| {', '.join(p.keys)} | {p.start:.4g} | {p.fitted:.4g} | "
                         f"{100 * p.lower:g}-{100 * p.upper:g} | {100 * p.ratio:.0f}{note} |")
        return "\n".join(lines)


@dataclasses.dataclass(frozen=True)
class _Link:
    """Factor ``dependent`` = offset - slope * factor ``independent`` (a constraint)."""

    independent: int
    dependent: int
    offset: float
    slope: float


class _Problem:
    """The factors, their bounds and links, and the residuals of eq. C.1."""

    def __init__(self, system: System, tyre: str, measurements: Sequence[FrequencyMeasurement],
                 free: Sequence[FreeParameter], constraints: Sequence[SumConstraint],
                 floor: float, objective: str):
        if objective not in OBJECTIVES:
            raise ShimmyError(f"fit: objective '{objective}': choose {' or '.join(OBJECTIVES)}")
        self.system, self.free, self.floor = system, list(free), floor
        self.residuals_of = OBJECTIVES[objective]
        self.measurements = list(measurements)
        self.starts = [[_start_value(system, key) for key in p.keys] for p in self.free]
        _check_free(system, tyre, self.free, self.starts)
        self.links = _links(self.free, self.starts, constraints)
        self.rig = RigLinearization(system, tyre)

    def full_factors(self, x: np.ndarray) -> np.ndarray:
        """Every factor from the independent ones ``x``."""
        factors = np.ones(len(self.free))
        factors[self.independent] = x
        for link in self.links:
            factors[link.dependent] = link.offset - link.slope * factors[link.independent]
        return factors

    @property
    def independent(self) -> list[int]:
        dependent = {link.dependent for link in self.links}
        return [i for i in range(len(self.free)) if i not in dependent]

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        lower = np.array([p.lower for p in self.free])
        upper = np.array([p.upper for p in self.free])
        for link in self.links:  # lower_d <= offset - slope x_i <= upper_d
            i, d = link.independent, link.dependent
            lower[i] = max(lower[i], (link.offset - upper[d]) / link.slope)
            upper[i] = min(upper[i], (link.offset - lower[d]) / link.slope)
            if lower[i] >= upper[i]:
                raise ShimmyError(
                    f"fit: the constraint on {', '.join(self.free[i].keys + self.free[d].keys)}"
                    " leaves no values inside both parameters' bounds")
        return lower[self.independent], upper[self.independent]

    def system_at(self, factors: np.ndarray) -> System:
        values = {key: start * factor
                  for p, starts, factor in zip(self.free, self.starts, factors, strict=True)
                  for key, start in zip(p.keys, starts, strict=True)}
        return with_values(self.system, values, source="fit")

    def residuals(self, x: np.ndarray) -> np.ndarray:
        return np.concatenate(self.vectors(self.system_at(self.full_factors(x))))

    def vectors(self, system: System) -> list[np.ndarray]:
        """Eq. C.1 residuals of each measured load at each speed."""
        result = []
        for measurement in self.measurements:
            for data in measurement.responses:
                model = self.rig.response(system, measurement.input, speed=data.speed,
                                          frequency_hz=data.frequency_hz)
                result += [self.residuals_of(model.response[OUTPUTS.index(key)], values,
                                             self.floor)
                           for key, values in data.loads.items()]
        return result


def _start_value(system: System, key: str) -> float:
    field = field_of(key, "fit", type(system))
    value = value_of(system, key)
    if "float" not in str(field.type) or value is None:
        raise ShimmyError(f"fit: key '{key}' = {value!r}: a fitted parameter must be a "
                          "number set in the system file")
    if value <= 0.0:
        raise ShimmyError(f"fit: key '{key}' = {value:g}: bounds are fractions of the "
                          "starting value, which must be positive")
    return float(value)


def _rig_parameters(system: System, tyre: str) -> np.ndarray:
    model = tyre_class(tyre)
    return np.concatenate([model.parameter_values(system),
                           mounting_parameters(system, model.rigid_wheel)])


def _check_free(system: System, tyre: str, free: Sequence[FreeParameter],
                starts: list[list[float]]) -> None:
    keys = [key for p in free for key in p.keys]
    if not keys:
        raise ShimmyError("fit: no free parameter: give at least one --free KEY")
    for key in {k for k in keys if keys.count(k) > 1}:
        raise ShimmyError(f"fit: key '{key}' is free twice")
    base = _rig_parameters(system, tyre)
    for p, values in zip(free, starts, strict=True):
        if not 0.0 <= p.lower < p.upper:
            raise ShimmyError(f"fit: bounds {p.lower:g}:{p.upper:g} of {', '.join(p.keys)}: "
                              "need 0 <= LOWER < UPPER (fractions of the start)")
        for key, value in zip(p.keys, values, strict=True):
            changed = _rig_parameters(with_values(system, {key: 1.1 * value}), tyre)
            if np.array_equal(changed, base):
                raise ShimmyError(f"fit: key '{key}' does not enter the {tyre} tyre on the "
                                  "rig, so the measurement cannot tell its value")


def _links(free: Sequence[FreeParameter], starts: list[list[float]],
           constraints: Sequence[SumConstraint]) -> list[_Link]:
    """Each constraint as a link between the two factors it involves."""
    owner = {key: i for i, p in enumerate(free) for key in p.keys}
    value = {key: v for p, vs in zip(free, starts, strict=True)
             for key, v in zip(p.keys, vs, strict=True)}
    links: dict[tuple[int, int], _Link] = {}
    for constraint in constraints:
        for key in constraint.keys:
            if key not in owner:
                raise ShimmyError(f"fit: constraint {'+'.join(constraint.keys)}: key '{key}' "
                                  "is not free (add it with --free)")
        weights: dict[int, float] = {}
        for key in constraint.keys:
            weights[owner[key]] = weights.get(owner[key], 0.0) + value[key]
        if len(weights) != 2:
            raise ShimmyError(f"fit: constraint {'+'.join(constraint.keys)} links "
                              f"{len(weights)} free parameters; it must link two (as eq. C.2)")
        total = constraint.total if constraint.total is not None else sum(
            value[key] for key in constraint.keys)
        (i, a_i), (d, a_d) = weights.items()
        link = _Link(i, d, total / a_d, a_i / a_d)
        known = links.get((i, d))
        if known is not None and not np.allclose([known.offset, known.slope],
                                                 [link.offset, link.slope], rtol=1e-9):
            raise ShimmyError(f"fit: constraint {'+'.join(constraint.keys)} contradicts "
                              "another on the same parameters")
        if known is None and (d in {k.dependent for k in links.values()}
                              or d in {k.independent for k in links.values()}
                              or i in {k.dependent for k in links.values()}):
            raise ShimmyError(f"fit: constraint {'+'.join(constraint.keys)} shares a "
                              "parameter with another constraint; each may link its own pair")
        links[(i, d)] = link
    return list(links.values())


def fit_parameters(system: System, tyre: str, measurements: Sequence[FrequencyMeasurement],
                   free: Sequence[FreeParameter], constraints: Sequence[SumConstraint] = (),
                   *, floor: float = OBJECTIVE_FLOOR, objective: str = "c1") -> Fit:
    """Fit the ``free`` parameters of ``tyre`` on the rig to the measured frequency
    responses, keeping ``constraints``: the ``objective`` (eq. C.1, or ``relative``; see
    :mod:`~shimmy_drake.analysis.model_error`) summed over every load and speed."""
    problem = _Problem(system, tyre, measurements, free, constraints, floor, objective)
    lower, upper = problem.bounds()
    x0 = np.clip(np.ones(len(lower)), lower, upper)
    start = float(np.sum(problem.residuals(x0) ** 2))
    solution = least_squares(problem.residuals, x0, bounds=(lower, upper), method="trf",
                             x_scale="jac", diff_step=1e-6, xtol=1e-10, ftol=1e-12)
    factors = problem.full_factors(solution.x)
    rows = []
    for i, (p, factor) in enumerate(zip(problem.free, factors, strict=True)):
        span = p.upper - p.lower
        bound = ("lower" if factor - p.lower < _ON_BOUND * span
                 else "upper" if p.upper - factor < _ON_BOUND * span else "")
        rows.append(FittedParameter(p.keys, problem.starts[i][0], problem.starts[i][0] * factor,
                                    p.lower, p.upper, bound, i not in problem.independent))
    return Fit(tyre, objective, system, problem.system_at(factors), rows, start,
               float(2.0 * solution.cost), solution.nfev, solution.message)
