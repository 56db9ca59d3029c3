"""Stability of a stack of state matrices without their eigenvalues: the characteristic
polynomial by the Faddeev-LeVerrier recursion and the Routh-Hurwitz criterion, batched.

For A (n x n) the recursion M_1 = I, c_1 = -tr(A), M_k = A M_(k-1) + c_(k-1) I,
c_k = -tr(A M_k) / k gives det(s I - A) = s^n + c_1 s^(n-1) + ... + c_n
(Gantmacher, *The Theory of Matrices*, vol. 1, ch. IV sec. 4). A is first divided by a
positive scale (its largest entry), which scales the roots alike and leaves their half plane
unchanged. The polynomial is Hurwitz, every root in the open left half plane, exactly when
every entry of the first column of its Routh array is positive (Gantmacher vol. 2, ch. XV
sec. 6); thesis sec. 4.3 applies the same criterion to the straight tangent axle's quintic
(eq. 4.39-4.44).

Each first-column entry is compared with the rounding it carries: both recursions are
followed by a magnitude m of the terms summed (the same recursions on absolute values, for
the Routh array the errors of its divisor included), and the
first-order rounding error of an entry is about n u m (u = 1.1e-16; Higham, *Accuracy and
Stability of Numerical Algorithms*, sec. 3.1). An entry below ``_SAFETY`` times that, or a
non-finite one, leaves the flag *uncertain*: the caller decides those by the eigenvalues.
Before the recursion A is balanced by one diagonal similarity (LAPACK's ``gebal`` on the
entrywise largest |A| of the stack), which leaves the polynomial unchanged and its rounding
smaller.
"""

import numpy as np
import scipy.linalg

# Factor above the first-order rounding bound n u m below which a first-column entry counts
# as zero [-].
_SAFETY = 1.0e3


def characteristic_polynomial(A: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Coefficients [1, c_1, ..., c_n] of det(s I - A / scale) for a stack of matrices, the
    magnitude of the terms each was summed from (its rounding is about n u times that), and
    the scale (the largest entry of A balanced); det(s I - A) has c_k scale^k.

    The magnitudes are the same recursion on |A| and the magnitudes of the c_k; a bound
    needs no more than a digit, so it runs in single precision, at half the cost."""
    A = np.asarray(A, dtype=float)
    n = A.shape[-1]
    _, (d, _) = scipy.linalg.matrix_balance(np.max(np.abs(A.reshape(-1, n, n)), axis=0),
                                            permute=False, separate=True)
    A = A * (d[None, :] / d[:, None])
    scale = np.max(np.abs(A), axis=(-2, -1))
    scale = np.where(scale > 0.0, scale, 1.0)
    A = A / scale[..., None, None]
    absolute = np.abs(A).astype(np.float32)
    batch = A.shape[:-2]
    c = np.empty(batch + (n + 1,))
    magnitude = np.empty(batch + (n + 1,), np.float32)
    c[..., 0] = magnitude[..., 0] = 1.0
    # M_1 = I, so A M_1 = A; the last step needs only the trace of A M_n, not the product:
    # n - 2 products a matrix (and as many on the magnitudes). C order for _diagonal.
    AM, AM_magnitude = np.array(A, order="C"), np.array(absolute, order="C")
    c[..., 1] = -_diagonal(AM).sum(axis=-1)
    magnitude[..., 1] = _diagonal(AM_magnitude).sum(axis=-1)
    for k in range(2, n + 1):
        M, M_magnitude = AM, AM_magnitude
        _diagonal(M)[...] += c[..., k - 1, None]
        _diagonal(M_magnitude)[...] += magnitude[..., k - 1, None]
        if k < n:
            AM, AM_magnitude = A @ M, absolute @ M_magnitude
            c[..., k] = -_diagonal(AM).sum(axis=-1) / k
            magnitude[..., k] = _diagonal(AM_magnitude).sum(axis=-1) / k
        else:  # tr(A M_n) = sum_ij A_ij (M_n)_ji
            c[..., k] = -np.einsum("...ij,...ji->...", A, M) / k
            magnitude[..., k] = np.einsum("...ij,...ji->...", absolute, M_magnitude) / k
    return c, magnitude.astype(float), scale


def _diagonal(matrices: np.ndarray) -> np.ndarray:
    """A writable view of the diagonals of a C-contiguous stack of square matrices."""
    n = matrices.shape[-1]
    if not matrices.flags.c_contiguous:  # reshape would copy, and the writes be lost
        raise ValueError("_diagonal: the stack must be C-contiguous")
    return matrices.reshape(matrices.shape[:-2] + (n * n,))[..., ::n + 1]


def hurwitz_stable(A: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """For each matrix of a stack: (stable, certain). ``stable``: every eigenvalue has a
    negative real part, by the Routh-Hurwitz criterion; ``certain``: no first-column entry
    of the Routh array is within rounding of zero (elsewhere use the eigenvalues)."""
    c, bound, _ = characteristic_polynomial(A)
    return routh_stable(c, bound)


def routh_stable(c: np.ndarray, bound: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(stable, certain) of polynomials c_0 s^n + ... + c_n (c_0 > 0), stacked along the
    last axis, whose coefficients carry a rounding of about n u ``bound``: the Routh array's
    first column, each entry compared with the rounding it carries."""
    n = c.shape[-1] - 1
    margin = _SAFETY * n * np.finfo(float).eps
    width = n // 2 + 1
    rows = [_padded(c[..., 0::2], width), _padded(c[..., 1::2], width)]
    bounds = [_padded(bound[..., 0::2], width), _padded(bound[..., 1::2], width)]
    stable = np.ones(c.shape[:-1], bool)
    certain = np.ones(c.shape[:-1], bool)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        for k in range(1, n + 1):  # rows 1..n of the array; row 0 starts with c_0
            first, first_bound = rows[-1][..., 0], bounds[-1][..., 0]
            certain &= np.isfinite(first) & (np.abs(first) > margin * first_bound)
            stable &= first > 0.0
            if k == n:
                break
            (above, row), (above_bound, row_bound) = rows[-2:], bounds[-2:]
            ratio = above[..., :1] / row[..., :1]
            following = above[..., 1:] - ratio * row[..., 1:]
            following_bound = (above_bound[..., 1:] + np.abs(ratio) * row_bound[..., 1:]
                               + np.abs(ratio / row[..., :1]) * row_bound[..., :1]
                               * np.abs(row[..., 1:]))
            rows.append(_padded(following, width))
            bounds.append(_padded(following_bound, width))
    return stable & certain, certain


def _padded(array: np.ndarray, width: int) -> np.ndarray:
    """``array`` with zero columns appended up to ``width``."""
    missing = width - array.shape[-1]
    return np.concatenate([array, np.zeros(array.shape[:-1] + (missing,))], axis=-1)
