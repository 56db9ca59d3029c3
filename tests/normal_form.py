"""Test-only Drake LeafSystem: the Hopf normal form with chosen cubic, quintic and |x|
terms, in Cartesian coordinates (Kuznetsov, *Elements of Applied Bifurcation Theory*, 2004,
eq. 3.18 and sec. 8.3, written with r^2 = x^2 + y^2)::

    dx/dt = g x - omega y,   dy/dt = omega x + g y,   g = mu + c r + a r^2 + b r^4

In polar form dr/dt = r g(r), dtheta/dt = omega. Closed forms used by the tests:

- cycles where g(r) = 0, of period 2 pi / omega, x(t) = r cos(omega t): amplitude r;
- their non-trivial Floquet multiplier exp(2 pi / omega * r g'(r));
- with x = z q + conj(z q), q = (1, -i) / sqrt(2) (<q, q> = 1), |x| = sqrt(2) |z|, so
  d|z|/dt = |z| (mu + sqrt(2) c |z| + 2 a |z|^2 + ...): Kuznetsov's first Lyapunov
  coefficient l1 = 2 a / omega and the |x| x term's a_2 / omega = sqrt(2) c / omega;
- for c = 0, a > 0 > b (subcritical with a quintic term) the fold of cycles where
  dmu/dr = 0 on mu = -a r^2 - b r^4: r^2 = -a / (2 b), mu = a^2 / (4 b).

The parameters mu and (for :func:`two_parameter_field`) a live in the Context.
"""

import numpy as np
from pydrake.systems.framework import BasicVector_, LeafSystem_
from pydrake.systems.scalar_conversion import TemplateSystem

from shimmy_drake.nonlinear.vector_field import VectorField


@TemplateSystem.define("HopfNormalForm_")
def HopfNormalForm_(T):
    class Impl(LeafSystem_[T]):
        def _construct(self, omega=1.0, a=-1.0, b=0.0, c=0.0, converter=None):
            LeafSystem_[T].__init__(self, converter)
            self.constants = (omega, a, b, c)
            self.DeclareContinuousState(2)
            self.DeclareNumericParameter(BasicVector_[T]([0.0, a]))

        def _construct_copy(self, other, converter=None):
            Impl._construct(self, *other.constants, converter=converter)

        def DoCalcTimeDerivatives(self, context, derivatives):
            omega, _, b, c = self.constants
            x, y = context.get_continuous_state_vector().CopyToVector()
            mu, a = context.get_numeric_parameter(0).CopyToVector()
            r2 = x * x + y * y
            g = mu + a * r2 + b * r2 * r2
            if c != 0.0 and r2 != 0.0:
                g = g + c * np.sqrt(r2)
            derivatives.SetFromVector([g * x - omega * y, omega * x + g * y])

    return Impl


def normal_form_field(omega=1.0, a=-1.0, b=0.0, c=0.0) -> VectorField:
    """The field of the normal form in mu."""
    def set_mu(context, mu):
        context.get_mutable_numeric_parameter(0)[0] = mu

    return VectorField(HopfNormalForm_[None](omega, a, b, c), set_mu, ("x", "y"))


def two_parameter_field(omega=1.0, a=1.0, b=-1.0, names=("x", "y")) -> VectorField:
    """The field of the normal form in (mu, a), its states called ``names``."""
    def set_mu_a(context, values):
        context.get_mutable_numeric_parameter(0).SetFromVector(list(values))

    return VectorField(HopfNormalForm_[None](omega, a, b, 0.0), set_mu_a, names)
