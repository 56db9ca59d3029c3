"""Von Schlippe stretched string tyre with Kluiters' Pade delay (thesis sec. 2.2, 2.4,
eq. 2.5-2.19, with eq. 2.46 for the rigid wheel)."""

import numpy as np
from pydrake.systems.framework import LeafSystem_
from pydrake.systems.scalar_conversion import TemplateSystem

from shimmy_drake.parameters import System
from shimmy_drake.parameters.derived import relaxation_length
from shimmy_drake.tyres.interface import (
    STRING_PARAMETERS,
    TyreSystem,
    contact_load_on_rim,
    rigid_wheel_contact,
    slip_law_of,
    string_parameter_values,
)
from shimmy_drake.tyres.pade import pade_coefficients, pade_delay
from shimmy_drake.tyres.slip_laws import SlipLaw


def string_polynomials(order: int, tau, sigma_over_v) -> tuple[list, list]:
    """Coefficients (in powers of s) of y_1 = P(s tau) z and of the leading-point equation.

    Returns (p, q): p_k = c_k tau^k, so that y_1 = sum p_k z^(k) and
    y_2 = sum (-1)^k p_k z^(k) (the Pade delay, eq. 2.17); and q, the coefficients of
    (1 + s sigma/V) P(s tau), so that eq. 2.6, sigma/V dy_1/dt + y_1 = y_c + (sigma + a) psi_c,
    reads sum q_k z^(k) = y_c + (sigma + a) psi_c.
    """
    c = pade_coefficients(order)
    p = [c[k] * tau**k for k in range(order + 1)]
    q = [p[k] + (sigma_over_v * p[k - 1] if k > 0 else 0.0) for k in range(order + 1)]
    q.append(sigma_over_v * p[order])
    return p, q


def string_state_names(order: int) -> tuple[str, ...]:
    """z, dz, ddz, d3z, ...: the Pade state and its derivatives up to ``order``."""
    return tuple(["z", "dz", "ddz"][: order + 1] + [f"d{k}z" for k in range(3, order + 1)])


@TemplateSystem.define("VonSchlippeTyre_")
def VonSchlippeTyre_(T):
    class Impl(TyreSystem, LeafSystem_[T]):
        """Stretched string whose trailing contact point follows the leading one with the
        delay tau = 2a/V (eq. 2.7-2.8), the delay replaced by an [n/n] Pade approximant
        (Kluiters, eq. 2.16-2.19; n = ``tyre.pade_order``, 2 in the thesis).

        State: z, dz/dt, ..., d^n z/dt^n (eq. 2.17: y_1 = P(s tau) z, y_2 = P(-s tau) z).
        Outputs (eq. 2.12)::

            F_y = C_Falpha / (sigma + a) ((y_1 + y_2)/2 - y_c)
            M_z = C_Malpha (psi_c - (y_1 - y_2) / (2a)),   C_Malpha = -t_p C_Falpha

        Context parameters as the straight tangent model, V, C_Falpha, sigma, t_p, a, R, and
        a lateral damping c_L [N s/m] of the deflection Delta = (y_1 + y_2)/2 - y_c, which
        adds c_L dDelta/dt to F_y (Collins sec. IV; zero for the thesis's tyres).
        """

        PARAMETERS = STRING_PARAMETERS + ("lateral_damping",)
        rigid_wheel = True

        @staticmethod
        def parameter_values(system) -> list[float]:
            damping = getattr(system.tyre, "lateral_damping", 0.0)
            return string_parameter_values(system) + [damping]

        @classmethod
        def from_system(cls, system: System):
            return cls(cls.parameter_values(system), system.tyre.pade_order,
                       slip_law_of(system))

        def _construct(self, parameters=None, order: int = 2, slip_law=None, converter=None):
            LeafSystem_[T].__init__(self, converter)
            self._order = int(order)
            self.slip_law = slip_law or SlipLaw()
            self.state_names = string_state_names(self._order)
            self.declare_tyre_interface(T, parameters, self._order + 1, self._calc_rim_force,
                                         feedthrough=True)

        def _construct_copy(self, other, converter=None):
            Impl._construct(self, other._defaults, other._order, other.slip_law,
                            converter=converter)

        def _polynomials(self, p: dict):
            tau = 2.0 * p["half_contact_length"] / p["speed"]  # eq. 2.8
            return string_polynomials(self._order, tau, p["relaxation_length"] / p["speed"])

        def _evaluate(self, context) -> tuple:
            """Parameters, contact motion, z and its derivatives up to order n + 1."""
            p = self.parameters(context)
            contact = rigid_wheel_contact(self._rim_motion.Eval(context).tolist(),
                                          p["loaded_radius"])
            z = context.get_continuous_state_vector().CopyToVector()
            _, q = self._polynomials(p)
            drive = contact.y + (p["relaxation_length"] + p["half_contact_length"]) * contact.psi
            highest = (drive - sum(q[k] * z[k] for k in range(self._order + 1))) / q[-1]
            return p, contact, np.append(z, highest)

        def DoCalcTimeDerivatives(self, context, derivatives):
            _, _, z = self._evaluate(context)
            derivatives.get_mutable_vector().SetFromVector(z[1:])

        def _calc_rim_force(self, context, output):
            p, contact, z = self._evaluate(context)
            coefficients, _ = self._polynomials(p)
            mean = sum(c * z[k] for k, c in enumerate(coefficients) if k % 2 == 0)  # (y1+y2)/2
            half_gap = sum(c * z[k] for k, c in enumerate(coefficients) if k % 2 == 1)
            d_mean = sum(c * z[k + 1] for k, c in enumerate(coefficients) if k % 2 == 0)
            sigma_a = p["relaxation_length"] + p["half_contact_length"]
            C, t_p = p["cornering_stiffness"], p["pneumatic_trail"]
            # the string's slip angles, so that the slip law sees what C alpha would be
            force_slip = (mean - contact.y) / sigma_a
            moment_slip = contact.psi - half_gap / p["half_contact_length"]
            lateral_force = (self.slip_law.force(force_slip, C)
                             + p["lateral_damping"] * (d_mean - contact.dy))
            moment = self.slip_law.moment(moment_slip, C, t_p)
            output.SetFromVector(contact_load_on_rim(lateral_force, moment, p["loaded_radius"]))

    return Impl


VonSchlippeTyre = VonSchlippeTyre_[None]


def string_transfer(s: np.ndarray, system: System, *, delay_order: int | None = None) -> dict:
    """Transfer functions of the Von Schlippe contact forces to the contact motion.

    ``delay_order=None`` uses the exact delay exp(-s tau); an integer the Pade approximant
    of that order. Returns ``{"Fy_y", "Fy_psi", "Mz_y", "Mz_psi"}``: F_y and M_z per unit
    y_c [N/m, N m/m] and per unit psi_c [N/rad, N m/rad], at the Laplace variables ``s``.
    From eq. 2.6-2.7 and 2.12: y_1 = (y_c + (sigma + a) psi_c) / (1 + s sigma/V),
    y_2 = D(s) y_1.
    """
    tyre = system.tyre
    V, a = system.speed, tyre.half_contact_length
    sigma = relaxation_length(system)
    C, t_p = tyre.cornering_stiffness, tyre.pneumatic_trail
    s = np.asarray(s, dtype=complex)
    tau = 2.0 * a / V
    delay = np.exp(-s * tau) if delay_order is None else pade_delay(s, tau, delay_order)
    lead = 1.0 / (1.0 + s * sigma / V)  # y_1 per unit drive
    mean, half_gap = lead * (1 + delay) / 2, lead * (1 - delay) / (2 * a)
    return {
        "Fy_y": C / (sigma + a) * (mean - 1.0),
        "Fy_psi": C / (sigma + a) * mean * (sigma + a),
        "Mz_y": -t_p * C * (-half_gap),
        "Mz_psi": -t_p * C * (1.0 - half_gap * (sigma + a)),
    }
