"""Derived quantities: wheel totals and the thesis's parameter corrections (eq. 2.40-2.44).

All of them are computed here and only here, from a :class:`~shimmy_drake.parameters.System`.
"""

import dataclasses
import math

from shimmy_drake.parameters.front_axle import System


@dataclasses.dataclass(frozen=True)
class SteeredBody:
    """Mass properties of the body that turns about the steering axis.

    For the straight tangent and Von Schlippe models the wheel is rigid and the steered body
    is the whole wheel, rim plus belt (thesis sec. 4.5, 5.1: m_w = m_r + m_b, I_w = I_r + I_b,
    as table 3.1's m_w = 9.30 = 1.66 + 7.64 kg shows); for the rigid ring it is the rim alone
    (tables 4.1, 5.2), the belt being a state of the tyre model.
    """

    # Mass [kg].
    mass: float
    # Centre of gravity offset q behind the wheel centre [m] (thesis eq. 4.10: N = q + n).
    cg_offset: float
    # Moments of inertia about the centre of gravity [kg m^2]: yaw (z), camber (x), spin (y).
    yaw_inertia: float
    camber_inertia: float
    spin_inertia: float


def steered_body(system: System, *, include_belt: bool) -> SteeredBody:
    """The steered body: rim plus belt when ``include_belt`` (rigid wheel), else the rim."""
    rim, belt = system.rim, system.tyre.belt
    share = 1.0 if include_belt else 0.0
    return SteeredBody(
        mass=rim.mass + share * belt.mass,
        cg_offset=rim.cg_offset,
        yaw_inertia=rim.yaw_inertia + share * belt.yaw_inertia,
        camber_inertia=rim.camber_inertia + share * belt.camber_inertia,
        spin_inertia=rim.spin_inertia + share * belt.spin_inertia,
    )


def total_yaw_stiffness(system: System) -> float:
    """Yaw stiffness between rim and contact patch, c_psi,total [N m/rad] (eq. 2.41).

    The rim-belt yaw spring c_bpsi and the residual belt-contact patch spring c_cpsi in series.
    """
    belt, patch = system.tyre.belt, system.tyre.contact_patch
    return 1.0 / (1.0 / belt.yaw_stiffness + 1.0 / patch.yaw_stiffness)


def total_lateral_stiffness(system: System) -> float:
    """Lateral stiffness between rim and contact patch, c_y,total [N/m] (eq. 2.44).

    Rim-belt lateral spring c_by, residual spring c_cy and the belt camber spring c_bgamma
    seen at the contact, R below the wheel centre, in series: 1/c = 1/c_by + 1/c_cy + R^2/c_bgamma.
    """
    tyre = system.tyre
    compliance = (
        1.0 / tyre.belt.lateral_stiffness
        + 1.0 / tyre.contact_patch.lateral_stiffness
        + tyre.loaded_radius**2 / tyre.belt.camber_stiffness
    )
    return 1.0 / compliance


def contact_cornering_stiffness(system: System) -> float:
    """Cornering stiffness of the rigid ring contact patch, C_cFalpha [N/rad] (eq. 2.42).

    C_cFalpha = C_Falpha / (1 - C_Falpha t_p / c_psi,total): the patch yaws less than the rim
    under the aligning moment (eq. 2.40), so the patch needs a larger stiffness to give the
    whole tyre its measured C_Falpha.
    """
    tyre = system.tyre
    ratio = tyre.cornering_stiffness * tyre.pneumatic_trail / total_yaw_stiffness(system)
    return tyre.cornering_stiffness / (1.0 - ratio)


def relaxation_length(system: System) -> float:
    """Relaxation length sigma [m] of the straight tangent and Von Schlippe models.

    The file's ``tyre.relaxation_length`` when given; otherwise eq. 2.43 as the thesis used
    it: the relaxation length of the rigid ring seen from the rim at low speed. A massless
    ring: the contact patch (relaxation length sigma_c = a, eq. 2.24-2.25; force
    F = C_cFalpha alpha', aligning moment -t_p F) sits behind the quasi-static lateral
    compliance 1/c_y,total (eq. 2.44) and yaw compliance 1/c_psi,total (eq. 2.41). Over the
    travelled distance s, with alpha_rim the rim's slip angle, the patch yaws by
    -t_p F / c_psi and moves laterally by F / c_y relative to the rim, so its slip is
    alpha_c = alpha_rim - t_p F / c_psi - d(F / c_y)/ds, and sigma_c d(alpha')/ds + alpha'
    = alpha_c becomes::

        (sigma_c + C_cFalpha / c_y) d(alpha')/ds + (1 + k) alpha' = alpha_rim,
        k = C_cFalpha t_p / c_psi,total,

    a first-order lag with C_Falpha = C_cFalpha / (1 + k) (that is eq. 2.42) and

        sigma = (sigma_c + C_cFalpha / c_y) / (1 + k)
              = sigma_c C_Falpha / C_cFalpha + C_Falpha / c_y,total.

    Table 3.1 gives 0.4828 m with eq. 2.42's C_cFalpha = 95 783 N/rad and 0.4832 m with the
    thesis's 94 560 N/rad, where the thesis states 0.4833 m; tables 5.1-5.2 give 0.4053 m.
    """
    tyre = system.tyre
    if tyre.relaxation_length is not None:
        return tyre.relaxation_length
    C = tyre.cornering_stiffness
    return (tyre.half_contact_length * C / contact_cornering_stiffness(system)
            + C / total_lateral_stiffness(system))


def steering_axis_inertia(system: System, *, include_belt: bool = True) -> float:
    """Moment of inertia of the steered body about the steering axis [kg m^2].

    The axis is tilted by the caster eps in the wheel plane and passes N = q + n from the
    centre of gravity horizontally (eq. 4.10), so N cos(eps) from it: the yaw and camber
    inertias about the centre of gravity projected on the axis plus the parallel-axis term,
    I_psi cos^2 eps + I_gamma sin^2 eps + m_w (N cos eps)^2 (the psi_a term of eq. 4.9).
    """
    body = steered_body(system, include_belt=include_belt)
    eps = system.axle.caster
    offset = (body.cg_offset + system.axle.steering_axis_offset) * math.cos(eps)
    return (body.yaw_inertia * math.cos(eps) ** 2 + body.camber_inertia * math.sin(eps) ** 2
            + body.mass * offset**2)
