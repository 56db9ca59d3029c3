"""Poles of a sampled response by the matrix pencil method over all logged states.

Samples x_k = x(t_0 + k dt) of a linear(ized) response are sums of modes, x_k = sum_i c_i z_i^k
with z_i = exp(lambda_i dt). Every state is a channel: each is divided by its RMS (so no unit
dominates), the channels are stacked into a block Hankel matrix of L + 1 lags, and the pencil
(Y_1, Y_0) of its shifted columns, reduced to its r leading singular directions, has the z_i
as eigenvalues (Hua and Sarkar 1990; the multi-channel form is ESPRIT's). No starting guess is
needed, and a mode that has died out only lowers r: r counts the singular values above the
noise, and never exceeds the number of states (a linear system of n states has n poles).
The amplitudes c_i follow by linear least squares.
"""

import dataclasses

import numpy as np

# Singular values below this share of the largest are noise (integrator accuracy ~1e-6).
RANK_TOLERANCE = 1e-6


@dataclasses.dataclass(frozen=True)
class Poles:
    """Poles lambda_i [1/s] of a sampled response and each one's amplitude per channel at
    the last sample (|c_i z_i^(N-1)| in RMS units of that channel; zero for a channel that
    is zero throughout)."""

    values: np.ndarray  # (r,) complex
    final_amplitude: np.ndarray  # (r, channels)


def matrix_pencil(time: np.ndarray, signals: np.ndarray, order: int,
                  tolerance: float = RANK_TOLERANCE) -> Poles:
    """The poles of ``signals`` (channels x samples at uniform ``time`` [s]), at most
    ``order`` of them (the number of states)."""
    signals = np.asarray(signals, dtype=float)
    rms = np.sqrt(np.mean(signals**2, axis=1))
    live = rms > 0.0
    x = signals[live] / rms[live, None]
    channels, samples = x.shape
    lags = max(1, min(samples // 3, -(-2 * order // channels)))  # L (c (L + 1) >= 2 order)
    hankel = np.vstack([x[:, i:samples - lags + i] for i in range(lags + 1)])
    y0, y1 = hankel[:, :-1], hankel[:, 1:]
    u, singular, vh = np.linalg.svd(y0, full_matrices=False)
    rank = min(order, int(np.sum(singular > tolerance * singular[0])))
    u, singular, vh = u[:, :rank], singular[:rank], vh[:rank]
    z = np.linalg.eigvals(u.conj().T @ y1 @ vh.conj().T / singular).astype(complex)
    dt = time[1] - time[0]
    with np.errstate(divide="ignore"):  # z = 0: a mode gone within one sample, -inf 1/s
        values = np.log(z) / dt
    powers = z[None, :] ** np.arange(samples)[:, None]
    amplitude, *_ = np.linalg.lstsq(powers, x.T.astype(complex), rcond=None)
    final = np.zeros((rank, len(signals)))
    final[:, live] = np.abs(amplitude) * np.abs(z[:, None]) ** (samples - 1)
    return Poles(values, final)
