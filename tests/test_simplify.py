"""The compiled model's cheaper expression forms (issue 19) and the kinematic atoms of the
field's chain-rule Jacobian (issue 17): equal values, by identities written out here."""

import numpy as np
from pydrake.symbolic import (
    Expression,
    ExpressionKind,
    Jacobian,
    MakeVectorVariable,
    atan2,
    cos,
    sin,
)

from shimmy_drake.nonlinear.compiled_field import kinematic_atoms
from shimmy_drake.nonlinear.simplify import simplified

x = MakeVectorVariable(4, "x")


def _value(expression: Expression, point) -> float:
    return expression.Evaluate(dict(zip(x, point, strict=True)))


def _nodes(expression: Expression) -> int:
    if expression.get_kind() in (ExpressionKind.Constant, ExpressionKind.Var):
        return 1
    return 1 + sum(_nodes(a) if isinstance(a, Expression) else 1
                   for a in expression.Unapply()[1])


def test_sine_squared_and_cosine_squared_merge_into_a_constant():
    """a sin^2 t + a cos^2 t = a (the inertia about a tilted axis), and with a rest factor R:
    2 sin^2 t R + 5 cos^2 t R = 2 R + 3 cos^2 t R."""
    a = 0.22062805817854408
    merged = simplified(14.0 + a * sin(x[1]) ** 2 + (a - 5e-17) * cos(x[1]) ** 2)
    assert merged.get_kind() == ExpressionKind.Constant
    assert abs(merged.Evaluate() - (14.0 + a)) < 1e-15
    rest = simplified(2.0 * sin(x[1]) ** 2 * x[3] + 5.0 * cos(x[1]) ** 2 * x[3])
    assert "sin" not in rest.to_string()
    for point in np.random.default_rng(3).uniform(-2, 2, (5, 4)):
        expected = 2.0 * point[3] + 3.0 * np.cos(point[1]) ** 2 * point[3]
        assert abs(_value(rest, point) - expected) <= 1e-14 * max(1.0, abs(expected))


def test_rounding_sized_terms_go_and_small_physical_ones_stay():
    """1e-18 against 8.9 is rounding (the caster rotation's zero products); 1e-9 is kept."""
    junk = simplified(-1.7347234759768071e-18 + 8.9391954411863974 * cos(x[1])
                      - 2.1684043449710089e-19 * x[3] ** 2 * sin(x[1]))
    assert junk.to_string() == (8.9391954411863974 * cos(x[1])).to_string()
    kept = simplified(1e-9 * x[0] + 1e3 * x[2])
    assert kept.GetVariables().size() == 2


def test_nested_expressions_keep_their_values_with_fewer_nodes():
    """A quotient of sums with both kinds of terms inside: the same value at random points,
    fewer nodes."""
    inertia = 0.2206 * sin(x[1]) ** 2 + 0.2206 * cos(x[1]) ** 2 + 14.37 + 1e-19 * cos(x[1])
    expression = (x[0] * inertia - 8.94 * cos(x[1]) * x[2]) / (370 * inertia
                                                             - (8.94 * cos(x[1])) ** 2)
    cheaper = simplified(expression)
    assert _nodes(cheaper) < _nodes(expression)
    for point in np.random.default_rng(4).uniform(-1, 1, (10, 4)):
        expected = _value(expression, point)
        assert abs(_value(cheaper, point) - expected) <= 1e-13 * abs(expected)


def test_kinematic_atoms_are_the_nonlinear_functions_of_the_positions():
    """In x2 cos(x1) + atan2(sin x1, 2 + cos x1) x3 - 5 x0 the atoms are cos(x1) and the
    atan2 (not the linear -5 x0); the chain rule through them gives the Jacobian."""
    expression = x[2] * cos(x[1]) + atan2(sin(x[1]), 2.0 + cos(x[1])) * x[3] - 5.0 * x[0]
    (replaced,), variables, atoms = kinematic_atoms([expression], x[:2])
    assert sorted(a.to_string() for a in atoms) == sorted(
        [cos(x[1]).to_string(), atan2(sin(x[1]), 2.0 + cos(x[1])).to_string()])
    assert not replaced.GetVariables().include(x[1])  # the steering angle only via atoms
    point = np.array([0.3, 0.7, -1.1, 0.4])
    values = dict(zip(x, point, strict=True))
    k = np.array([a.Evaluate(values) for a in atoms])
    at = {**values, **dict(zip(variables, k, strict=True))}
    partial_x = np.array([d.Evaluate(at) for d in Jacobian([replaced], x)[0]])
    partial_k = np.array([d.Evaluate(at) for d in Jacobian([replaced], variables)[0]])
    dk_dq = np.array([[d.Evaluate(values) for d in row] for row in Jacobian(atoms, x[:2])])
    chain = partial_x.copy()
    chain[:2] += partial_k @ dk_dq
    s, c = np.sin(point[1]), np.cos(point[1])
    d_atan2 = (c * (2.0 + c) + s * s) / ((2.0 + c) ** 2 + s * s)  # d/dt atan2(sin t, 2 + cos t)
    np.testing.assert_allclose(chain, [-5.0, -point[2] * s + d_atan2 * point[3], c,
                                       np.arctan2(s, 2.0 + c)], rtol=1e-14)


def test_sums_flatten_divisors_fold_and_shared_factors_come_out():
    """2 (x0 + 3 x1) + x0 = 3 x0 + 6 x1; (x0 + x1) / 4 = 0.25 x0 + 0.25 x1; the rim's yaw
    rate Q, shared by two terms, is evaluated once: 2 Q cos(x1) + 5 Q = Q (2 cos(x1) + 5)."""
    flat = simplified(2.0 * (x[0] + 3.0 * x[1]) + x[0])
    assert flat.to_string() == (3.0 * x[0] + 6.0 * x[1]).to_string()
    folded = simplified((x[0] + x[1]) / 4.0)
    assert folded.to_string() == (0.25 * x[0] + 0.25 * x[1]).to_string()
    d = 0.0037269241793389824 + 0.99627307582066094 * cos(x[1])
    rate = -0.061048539534856873 * x[3] * d / (d ** 2 + (0.99813479842186692 * sin(x[1])) ** 2)
    shared = 2.0 * rate * cos(x[1]) + 5.0 * rate
    once = simplified(shared)
    assert once.to_string().count("0.061048539534856873") == 1
    for point in np.random.default_rng(5).uniform(-1, 1, (10, 4)):
        expected = _value(shared, point)
        assert abs(_value(once, point) - expected) <= 1e-14 * max(1.0, abs(expected))
