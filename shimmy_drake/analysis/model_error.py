"""How far a tyre model is from a measurement: the thesis's error functions (sec. 3.4) and the
objective of its parameter optimization (appendix C).

Step responses, eq. 3.1, over the n measured points::

    Error = 1/n sum_k |F_model(k) - F_meas(k)| / (|F_meas(k)| + 0.05 max_j |F_meas(j)|)

(the 5 % of the largest measured value keeps the error finite where the response starts
from zero). Frequency responses, eq. 3.2: the magnitude error is relative, the phase error
absolute with the difference wrapped to [-180, 180] deg::

    Magnitude error = 1/n sum_k | |H_model(k)| - |H_meas(k)| | / |H_meas(k)|
    Phase error     = 1/n sum_k |wrap(angle H_model(k) - angle H_meas(k))|   [deg]

Objective, eq. C.1, per vector of complex values (one load at one speed): the squared
differences of real and imaginary parts, each relative to the measured part plus an absolute
floor (the thesis's 10, in the unit of the response)::

    f = sum_k ((Re H_meas - Re H_model) / (|Re H_meas| + 10))^2
      + sum_k ((Im H_meas - Im H_model) / (|Im H_meas| + 10))^2

The thesis writes Re H_meas + 10; a negative real part would make that denominator small or
negative, so its magnitude is used (equal where the part is positive).

Eq. C.1 weights each part by itself, which suits errors proportional to each part. Where
measurement noise is proportional to |H| instead, the points at which Re or Im crosses zero
dominate it; the alternative ``relative`` objective divides both parts by |H_meas| + 10::

    f = sum_k |H_meas - H_model|^2 / (|H_meas| + 10)^2
"""

import numpy as np

# Share of the largest measured value added to each denominator of eq. 3.1 [-].
STEP_ERROR_FLOOR = 0.05
# Absolute floor of eq. C.1, in the unit of the response (N/rad, N m/rad).
OBJECTIVE_FLOOR = 10.0


def step_error(model: np.ndarray, measured: np.ndarray) -> float:
    """Eq. 3.1: the relative step response error of ``model`` against ``measured``."""
    model, measured = np.asarray(model, float), np.asarray(measured, float)
    floor = STEP_ERROR_FLOOR * np.max(np.abs(measured))
    return float(np.mean(np.abs(model - measured) / (np.abs(measured) + floor)))


def wrap_deg(angle_deg: np.ndarray) -> np.ndarray:
    """Angles wrapped to [-180, 180) deg."""
    return (np.asarray(angle_deg, float) + 180.0) % 360.0 - 180.0


def magnitude_error(model: np.ndarray, measured: np.ndarray) -> float:
    """Eq. 3.2: the mean relative magnitude error of complex responses."""
    return float(np.mean(np.abs(np.abs(model) - np.abs(measured)) / np.abs(measured)))


def phase_error_deg(model_phase_deg: np.ndarray, measured_phase_deg: np.ndarray) -> float:
    """Eq. 3.2: the mean absolute phase difference [deg], wrapped to [-180, 180]."""
    return float(np.mean(np.abs(wrap_deg(np.asarray(model_phase_deg)
                                          - np.asarray(measured_phase_deg)))))


def phase_error(model: np.ndarray, measured: np.ndarray) -> float:
    """Eq. 3.2 for complex responses: the phase error [deg] of their angles."""
    return phase_error_deg(np.degrees(np.angle(model)), np.degrees(np.angle(measured)))


def objective_residuals(model: np.ndarray, measured: np.ndarray,
                        floor: float = OBJECTIVE_FLOOR) -> np.ndarray:
    """Eq. C.1 as residuals r, f = sum r^2: real parts, then imaginary parts."""
    model, measured = np.asarray(model, complex), np.asarray(measured, complex)
    return np.concatenate([
        (measured.real - model.real) / (np.abs(measured.real) + floor),
        (measured.imag - model.imag) / (np.abs(measured.imag) + floor),
    ])


def relative_residuals(model: np.ndarray, measured: np.ndarray,
                       floor: float = OBJECTIVE_FLOOR) -> np.ndarray:
    """The ``relative`` objective as residuals: both parts divided by |H_meas| + floor."""
    model, measured = np.asarray(model, complex), np.asarray(measured, complex)
    difference = (measured - model) / (np.abs(measured) + floor)
    return np.concatenate([difference.real, difference.imag])


OBJECTIVES = {"c1": objective_residuals, "relative": relative_residuals}


def objective(model: np.ndarray, measured: np.ndarray, floor: float = OBJECTIVE_FLOOR) -> float:
    """Eq. C.1: f of one vector of complex values."""
    return float(np.sum(objective_residuals(model, measured, floor) ** 2))
