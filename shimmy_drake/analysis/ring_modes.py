"""Natural frequencies of the flexible ring tyre against its angular speed: the Campbell
diagram, with forward and backward waves split (La Paglia et al., sec. 4.1, fig. 5).

The state matrix is Drake's linearization of :class:`FlexibleRingTyre` (written in the frame
fixed in space), so its eigenvalues are the frequencies seen from the fixed frame. Each
oscillatory eigenpair (Im lambda > 0) is assigned to the harmonic n that holds most of its
displacement, the wheel's translation x_w, z_w counting as n = 1 and its rotation a theta_w as
n = 0. Its direction comes from its eigenvector: a field ``c cos n theta + s sin n theta``
(complex amplitudes, time dependence exp(i omega t)) is the forward wave
``(c + i s)/2 exp(i(omega t - n theta))`` plus the backward wave
``(c - i s)/2 exp(i(omega t + n theta))``; the mode's forward share is the forward part's
share of |.|^2 summed over w and v. **Convention**: a forward wave travels in the direction of
rotation as seen from the fixed frame. Of each harmonic, the Campbell diagram follows the two
lowest modes, the radial (flexural) branch that a modal test sees (the circumferential,
extensional branch lies above 500 Hz); the one with the larger forward share is the forward
wave. At rest the two are one double frequency. The rotating frame, in which the paper
writes the equations, sees a harmonic-n wave of fixed-frame frequency f at f -+ n Omega / 2 pi
(forward, backward).
"""

import dataclasses
from collections.abc import Sequence

import numpy as np
from pydrake.systems.framework import OutputPortSelection
from pydrake.systems.primitives import Linearize

from shimmy_drake.errors import ShimmyError
from shimmy_drake.parameters.ring import FlexibleRingSystem
from shimmy_drake.tyres.flexible_ring import FlexibleRingTyre

# The harmonics of the paper's fig. 5.
CAMPBELL_ORDERS = (1, 2, 3, 4)
# Eigenvalues below this frequency are rigid-body motions of a free wheel [Hz].
_RIGID_BODY_HZ = 1e-2


@dataclasses.dataclass(frozen=True)
class RingMode:
    """One oscillatory mode of the ring (its eigenvalue with Im > 0)."""

    eigenvalue: complex  # lambda [1/s]
    harmonic: int  # n, the harmonic holding most of the displacement
    forward_share: float  # share of the forward wave in the mode [-]
    vector: np.ndarray = dataclasses.field(repr=False, compare=False)  # right eigenvector

    @property
    def frequency_hz(self) -> float:
        """Frequency seen from the fixed frame, Im lambda / 2 pi [Hz]."""
        return self.eigenvalue.imag / (2.0 * np.pi)

    @property
    def damping_ratio(self) -> float:
        """-Re lambda / |lambda| [-]."""
        return -self.eigenvalue.real / abs(self.eigenvalue)


def linearize_ring(ring, context) -> tuple[np.ndarray, np.ndarray]:
    """(A, B) of dx/dt = A x + B [F_r, F_theta] about the state in ``context``: Drake's
    linearization (AutoDiffXd), no matrix derived by hand. An unconnected load is zero."""
    port = ring.get_input_port(0)
    if not port.HasValue(context):
        context = context.Clone()
        port.FixValue(context, np.zeros(2))
    linear = Linearize(ring, context, input_port_index=port.get_index(),
                       output_port_index=OutputPortSelection.kNoOutput)
    return np.array(linear.A()), np.array(linear.B())


def _harmonic_amplitudes(ring, positions: np.ndarray, a: float
                         ) -> tuple[np.ndarray, np.ndarray]:
    """Complex [cos, sin] x n amplitudes of the w-like (w; wheel x_w, z_w) and v-like
    (v; wheel a theta_w) fields of an eigenvector's positions, stacked."""
    w, v, wheel = (np.asarray(part, dtype=complex) for part in ring.fields(positions))
    if ring.wheel_free:
        w_wheel, v_wheel = np.zeros_like(w), np.zeros_like(v)
        w_wheel[:, 1] = wheel[:2]
        v_wheel[0, 0] = a * wheel[2]
        return np.concatenate([w, w_wheel, v, v_wheel])
    return np.concatenate([w, v])


def ring_modes(ring, context) -> list[RingMode]:
    """The oscillatory modes of ``ring`` linearized about ``context``, by frequency."""
    values, vectors = np.linalg.eig(linearize_ring(ring, context)[0])
    a = ring.parameters(context)["mean_radius"]
    half = vectors.shape[0] // 2
    modes = []
    for value, vector in zip(values, vectors.T, strict=True):
        if value.imag <= 2.0 * np.pi * _RIGID_BODY_HZ:
            continue
        fields = _harmonic_amplitudes(ring, vector[:half], a)  # rows: cos, sin; columns: n
        n = int(np.argmax(np.sum(np.abs(fields) ** 2, axis=0)))
        cos, sin = fields[0::2, n], fields[1::2, n]
        forward = np.sum(np.abs(cos + 1j * sin) ** 2)
        backward = np.sum(np.abs(cos - 1j * sin) ** 2)
        modes.append(RingMode(complex(value), n, float(forward / (forward + backward)),
                              vector))
    return sorted(modes, key=lambda mode: mode.frequency_hz)


def flexural_pair(modes: Sequence[RingMode], n: int) -> tuple[RingMode, RingMode]:
    """(forward, backward) of the radial branch of harmonic ``n >= 1``: of its two lowest
    modes, the one with the larger forward share travels forward."""
    lowest = [mode for mode in modes if mode.harmonic == n][:2]
    if len(lowest) < 2:
        raise ValueError(f"harmonic {n} has fewer than two modes")
    return tuple(sorted(lowest, key=lambda mode: -mode.forward_share))


@dataclasses.dataclass(frozen=True)
class Campbell:
    """Radial-branch frequencies against angular speed, forward and backward waves."""

    system_name: str
    speeds_rad_s: np.ndarray  # Omega [rad/s]
    orders: tuple[int, ...]  # harmonics n
    forward_hz: np.ndarray  # [order, speed], seen from the fixed frame [Hz]
    backward_hz: np.ndarray  # [order, speed], seen from the fixed frame [Hz]
    harmonics: int  # truncation N of the model

    def rotating_frame(self) -> tuple[np.ndarray, np.ndarray]:
        """(forward, backward) seen from the frame rotating with the wheel [Hz]."""
        shift = np.outer(self.orders, self.speeds_rad_s) / (2.0 * np.pi)
        return self.forward_hz - shift, self.backward_hz + shift

    def document(self) -> dict:
        """The contract JSON of ``ring --campbell --json`` (fixed-frame frequencies) with the
        rotating-frame ones beside them."""
        forward_rotating, backward_rotating = self.rotating_frame()
        return {
            "system": self.system_name, "harmonics": self.harmonics, "frame": "fixed",
            "speeds_rad_s": self.speeds_rad_s.tolist(),
            "modes": [{"n": n, "forward_hz": self.forward_hz[i].tolist(),
                       "backward_hz": self.backward_hz[i].tolist(),
                       "forward_rotating_frame_hz": forward_rotating[i].tolist(),
                       "backward_rotating_frame_hz": backward_rotating[i].tolist()}
                      for i, n in enumerate(self.orders)],
        }


def campbell(system: FlexibleRingSystem, speeds: Sequence[float],
             orders: Sequence[int] = CAMPBELL_ORDERS, harmonics: int | None = None
             ) -> Campbell:
    """The Campbell diagram over ``speeds`` [rad/s]: one model, its Context's Omega set per
    speed (no rebuild). The harmonics do not couple, so any truncation N >= max(orders)
    gives the same frequencies (tested); ``harmonics`` defaults to that smallest one."""
    harmonics = harmonics or max(orders)
    if harmonics < max(orders):
        raise ShimmyError(f"harmonics N = {harmonics}: the Campbell diagram of n = "
                          f"{', '.join(map(str, orders))} needs N >= {max(orders)}")
    ring = FlexibleRingTyre.from_system(system, harmonics)
    context = ring.CreateDefaultContext()
    speeds = np.asarray(speeds, dtype=float)
    forward = np.empty((len(orders), speeds.size))
    backward = np.empty_like(forward)
    for k, speed in enumerate(speeds):
        ring.set_speed(context, speed)
        modes = ring_modes(ring, context)
        for i, n in enumerate(orders):
            ahead, behind = flexural_pair(modes, n)
            forward[i, k], backward[i, k] = ahead.frequency_hz, behind.frequency_hz
    return Campbell(system.name, speeds, tuple(orders), forward, backward, ring.harmonics)
