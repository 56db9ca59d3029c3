"""Pade approximants of the transport delay exp(-s tau) (thesis sec. 2.4, appendix A).

The [n/n] approximant is P_n(-s tau) / P_n(s tau) with
P_n(x) = sum_k c_k x^k,  c_k = (2n - k)! n! / ((2n)! k! (n - k)!).
For n = 2 this is Kluiters' filter (eq. 2.16): with tau = 2a/V,
(1 - a s/V + a^2 s^2 / (3 V^2)) / (1 + a s/V + a^2 s^2 / (3 V^2)).
"""

from math import factorial

import numpy as np


def pade_coefficients(order: int) -> np.ndarray:
    """[c_0, ..., c_n] of P_n, so that exp(-x) ~ P_n(-x) / P_n(x)."""
    if order < 1:
        raise ValueError(f"Pade order must be >= 1, got {order}")
    n = order
    return np.array([
        factorial(2 * n - k) * factorial(n) / (factorial(2 * n) * factorial(k) * factorial(n - k))
        for k in range(n + 1)
    ])


def pade_delay(s: complex | np.ndarray, tau: float, order: int) -> complex | np.ndarray:
    """The [n/n] Pade approximant of exp(-s tau) at Laplace variable(s) ``s``."""
    c = pade_coefficients(order)
    x = np.asarray(s) * tau
    numerator = sum(ck * (-x) ** k for k, ck in enumerate(c))
    denominator = sum(ck * x**k for k, ck in enumerate(c))
    return numerator / denominator
