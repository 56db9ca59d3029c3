"""Free and forced response of the flexible ring tyre (La Paglia et al., sec. 4.1-4.2,
figs 6 and 7).

Forced response: the transfer inertance between a radial point force at theta_in and the
radial acceleration at theta_out, both fixed in space (the cleat, a sensor beside the
rolling tyre), from Drake's linearization (A, B) of :class:`FlexibleRingTyre`::

    I(omega) = -omega^2 C (i omega 1 - A_eta)^-1 B_r,   C q = w(theta_out)
    A_eta = A + i eta (A - A|K=D=0)                                                  (7)

The ring's structural damping enters as the complex modulus E (1 + i eta) of the paper's
sec. 4.2: K and D, both proportional to E, take the factor (1 + i eta), so the elastic part
of A, A minus A linearized with K = D = 0 in the Context, is multiplied by it. Eq. 7 holds
in the frequency domain only (omega > 0); a time simulation sees the viscous dampers alone.

Free response: the ring released from the standing shape of the rest mode of harmonic n
(w = A cos n theta with its own v), integrated by Drake's ``Simulator`` and shown, as in the
paper's fig. 6, in the frame rotating with the wheel: w_rot(theta, t) = w(theta + Omega t, t).
"""

import dataclasses
import math

import numpy as np
from pydrake.systems.analysis import Simulator

from shimmy_drake.analysis.ring_modes import linearize_ring
from shimmy_drake.errors import ShimmyError
from shimmy_drake.parameters.ring import FlexibleRingSystem
from shimmy_drake.tyres.flexible_ring import PARAMETERS, FlexibleRingTyre, field_matrices

# The paper's cleat test (sec. 4.2, fig. 7): radial impulse at 0 deg, response at 100 deg.
PAPER_INPUT_ANGLE = 0.0  # [rad]
PAPER_OUTPUT_ANGLE = math.radians(100.0)  # [rad]
# The paper's rotating case: 80 km/h (sec. 4.1) [rad/s].
PAPER_ANGULAR_SPEED = 67.3


@dataclasses.dataclass(frozen=True)
class Inertance:
    """Radial acceleration per unit radial force against frequency [m/s^2/N]."""

    system_name: str
    angular_speed: float  # Omega [rad/s]
    frequency_hz: np.ndarray
    values: np.ndarray  # complex
    input_angle: float  # [rad]
    output_angle: float  # [rad]
    loss_factor: float  # eta [-]
    harmonics: int

    def magnitude(self) -> np.ndarray:
        return np.abs(self.values)

    def phase_deg(self) -> np.ndarray:
        return np.degrees(np.angle(self.values))


def _ring_at(system: FlexibleRingSystem, angular_speed: float, harmonics: int | None,
             load_angle: float = 0.0):
    ring = FlexibleRingTyre.from_system(system, harmonics)
    context = ring.CreateDefaultContext()
    ring.set_parameters(context, system, load_angle)
    ring.set_speed(context, angular_speed)
    return ring, context


def radial_output(ring, angle: float) -> np.ndarray:
    """The row C with C x = w(angle) for the state x [m]."""
    W, _ = field_matrices(ring.harmonics, ring.wheel_free, angle)
    return np.hstack([W[0], np.zeros(W.shape[1])])


def inertance(system: FlexibleRingSystem, frequency_hz, *, angular_speed: float,
              input_angle: float = PAPER_INPUT_ANGLE, output_angle: float = PAPER_OUTPUT_ANGLE,
              harmonics: int | None = None, loss_factor: float | None = None) -> Inertance:
    """Eq. 7 at ``frequency_hz`` (> 0), with the ring's loss factor unless one is given."""
    frequency_hz = np.asarray(frequency_hz, dtype=float)
    if np.any(frequency_hz <= 0.0):
        raise ShimmyError("inertance: frequencies must be positive (Hz)")
    eta = system.ring.loss_factor if loss_factor is None else loss_factor
    ring, context = _ring_at(system, angular_speed, harmonics, input_angle)
    A, B = linearize_ring(ring, context)
    if eta:
        rigid = context.Clone()
        for name in ("axial_stiffness", "bending_stiffness"):
            rigid.get_mutable_numeric_parameter(0)[PARAMETERS.index(name)] = 0.0
        A = A + 1j * eta * (A - linearize_ring(ring, rigid)[0])
    # C (i omega - A)^-1 B = sum_k (C v_k)(V^-1 B)_k / (i omega - lambda_k), A = V Lambda V^-1
    poles, vectors = np.linalg.eig(A)
    residues = (radial_output(ring, output_angle) @ vectors) * np.linalg.solve(vectors, B[:, 0])
    omega = 2.0 * np.pi * frequency_hz
    values = -omega**2 * np.sum(residues / (1j * omega[:, None] - poles), axis=1)
    return Inertance(system.name, angular_speed, frequency_hz, values, input_angle,
                     output_angle, eta, ring.harmonics)


@dataclasses.dataclass(frozen=True)
class FreeResponse:
    """Radial displacement of the ring at frame times, in the rotating frame [m]."""

    system_name: str
    angular_speed: float  # Omega [rad/s]
    order: int  # harmonic n of the initial shape
    rest_frequency_hz: float  # of the rest mode whose shape starts the response
    time: np.ndarray  # [s]
    angles: np.ndarray  # theta in the rotating frame [rad]
    radial: np.ndarray  # [frame, angle] w_rot [m]
    mean_radius: float  # a [m]


def standing_shape(ring, context, order: int) -> tuple[np.ndarray, float]:
    """Positions of the rest mode w = cos(n theta), v = r sin(n theta) of harmonic ``order``
    (from the (w_cn, v_sn) block of Drake's A with Omega = 0), and its frequency [Hz]."""
    rest = context.Clone()
    ring.set_speed(rest, 0.0)
    A = linearize_ring(ring, rest)[0]
    names = ring.state_names
    index = [names.index(f"w_c{order}"), names.index(f"v_s{order}")]
    half = len(names) // 2
    stiffness = -A[np.ix_([half + i for i in index], index)]
    values, vectors = np.linalg.eig(stiffness)
    lowest = int(np.argmin(values.real))
    positions = np.zeros(half)
    positions[index] = vectors[:, lowest].real / vectors[0, lowest].real
    return positions, math.sqrt(values[lowest].real) / (2.0 * np.pi)


def free_response(system: FlexibleRingSystem, *, angular_speed: float, order: int = 3,
                  amplitude: float = 0.01, frames: int = 9, periods: float = 1.0,
                  harmonics: int | None = None, samples: int = 181) -> FreeResponse:
    """The ring released at rest from the standing rest shape of harmonic ``order`` with
    radial amplitude ``amplitude`` [m], ``frames`` snapshots over ``periods`` periods of
    that rest mode, simulated with Drake's Simulator at ``angular_speed`` [rad/s].

    The harmonics do not couple, so the response stays in harmonic ``order`` and does not
    depend on N >= n; ``harmonics`` defaults to n, which keeps the integration's fastest
    (extensional) mode, and so its steps, as slow as the response allows."""
    harmonics = harmonics or order
    if not 1 <= order <= harmonics:
        raise ShimmyError(f"free response: harmonic n = {order} must lie in 1..N = {harmonics}")
    ring, context = _ring_at(system, angular_speed, harmonics)
    shape, rest_hz = standing_shape(ring, context, order)
    half = shape.size
    context.SetContinuousState(np.concatenate([amplitude * shape, np.zeros(half)]))
    simulator = Simulator(ring, context)
    simulator.get_mutable_integrator().set_target_accuracy(1e-7)
    times = np.linspace(0.0, periods / rest_hz, frames)
    angles = np.linspace(0.0, 2.0 * np.pi, samples)
    radial = np.empty((frames, samples))
    for k, t in enumerate(times):
        simulator.AdvanceTo(t)
        positions = context.get_continuous_state_vector().CopyToVector()[:half]
        W, _ = field_matrices(ring.harmonics, ring.wheel_free, angles + angular_speed * t)
        radial[k] = W @ positions
    return FreeResponse(system.name, angular_speed, order, rest_hz, times, angles, radial,
                        system.ring.mean_radius)
