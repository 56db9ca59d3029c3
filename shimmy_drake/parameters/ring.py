"""Parameter files of the in-plane flexible ring tyre (I. La Paglia, L. Rapino, F. Ripamonti,
R. Corradi, S. Baro, "An in-plane flexible ring model for the analysis of the free and forced
response of a rolling tyre", Politecnico di Milano / Pirelli; "the paper" below).

A thin ring (tread and belt) on a radial and circumferential elastic foundation (sidewalls)
around a rigid wheel, rotating at Omega (paper sec. 2, fig. 1). The ring's stiffnesses are per
unit width (K = E h / (1 - nu^2), D = E h^3 / (12 (1 - nu^2))) and the foundation's per unit
area of the ring, as in the paper's table 1, so that the ring's own frequencies do not depend
on its width b; b enters through the ring's mass against the wheel's and the point loads.
A file with a top-level ``ring`` section is loaded into :class:`FlexibleRingSystem` by
:func:`shimmy_drake.parameters.load_system`.
"""

import dataclasses

from shimmy_drake.parameters.fields import param, section
from shimmy_drake.parameters.validation import Rule


@dataclasses.dataclass
class Ring:
    """The thin ring: tread and belt (paper sec. 2, table 1)."""

    # Mean radius a [m].
    mean_radius: float = param("a", "m", Rule.POSITIVE)
    # Width b [m] over which pressure and foundation act.
    width: float = param("b", "m", Rule.POSITIVE)
    # Mass per unit area rho h [kg/m^2].
    mass_per_area: float = param("rho h", "kg/m^2", Rule.POSITIVE)
    # Axial (membrane) stiffness per unit width K [N/m].
    axial_stiffness: float = param("K", "N/m", Rule.POSITIVE)
    # Bending stiffness per unit width D [N m].
    bending_stiffness: float = param("D", "N m", Rule.POSITIVE)
    # Structural loss factor eta [-] of the complex modulus E (1 + i eta), frequency response
    # only (paper sec. 4.2).
    loss_factor: float = param("eta", "-", Rule.NON_NEGATIVE, 0.0)
    # Inflation pressure p0 [Pa] (gauge): pretension N0 = p0 a + rho h a^2 Omega^2.
    pressure: float = param("p0", "Pa", Rule.NON_NEGATIVE)


@dataclasses.dataclass
class Foundation:
    """The sidewalls: distributed springs and dampers from ring to wheel (table 1, sec. 4.2)."""

    # Radial stiffness k_r [N/m^3] (force per unit area per unit radial displacement).
    radial_stiffness: float = param("k_r", "N/m^3", Rule.NON_NEGATIVE)
    # Circumferential stiffness k_theta [N/m^3].
    circumferential_stiffness: float = param("k_theta", "N/m^3", Rule.NON_NEGATIVE)
    # Radial damping c_r [N s/m^3], in parallel with k_r.
    radial_damping: float = param("c_r", "N s/m^3", Rule.NON_NEGATIVE, 0.0)
    # Circumferential damping c_theta [N s/m^3], in parallel with k_theta.
    circumferential_damping: float = param("c_theta", "N s/m^3", Rule.NON_NEGATIVE, 0.0)


@dataclasses.dataclass
class Wheel:
    """The rigid, symmetric wheel (rim) inside the ring (paper sec. 2)."""

    # "clamped": the wheel is held (the paper's modal test, sec. 3, fig. 2); "free": its
    # in-plane freedoms x_w, z_w, theta_w are states.
    support: str = param("", "", Rule.SUPPORT, "clamped")
    # Mass m_w [kg].
    mass: float = param("m_w", "kg", Rule.POSITIVE)
    # Moment of inertia about the spin axis I_w [kg m^2].
    spin_inertia: float = param("I_w", "kg m^2", Rule.POSITIVE)


@dataclasses.dataclass
class FlexibleRingSystem:
    """A flexible ring tyre on its wheel, rotating at Omega."""

    # Human-readable name of the system.
    name: str = param("", "", Rule.TEXT)
    # Angular speed Omega [rad/s] of the rotating case (paper: 67.3 rad/s, 80 km/h).
    angular_speed: float = param("Omega", "rad/s", Rule.NON_NEGATIVE)
    # Highest circumferential harmonic N of the modal expansion, n = 0..N.
    harmonics: int = param("N", "-", Rule.HARMONICS, 16)
    ring: Ring = section(Ring)
    foundation: Foundation = section(Foundation)
    wheel: Wheel = section(Wheel)
