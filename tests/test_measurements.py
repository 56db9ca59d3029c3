"""Measurement files: what is written reads back, and every malformed file is refused with
an error that names the file, the line and the column."""

import math

import numpy as np
import pytest
from conftest import assert_file_refused

from shimmy_drake.io.measurements import (
    MeasuredResponse,
    StepMeasurement,
    read_frequency_measurement,
    read_measurement,
    read_step_measurement,
    write_frequency_measurement,
    write_step_measurement,
)

FREQUENCY_HEAD = ("# input: yaw\n"
                  "speed [m/s],frequency [Hz],Fy_re [N/rad],Fy_im [N/rad]\n")


def test_frequency_response_round_trip(tmp_path):
    frequency = np.array([1.0, 2.0, 5.0])
    responses = [MeasuredResponse(v, frequency, {"Fy": (1 + 2j) * v * frequency,
                                                 "Mz": (-3 + 0.5j) * frequency})
                 for v in (5.0, 10.0)]
    path = write_frequency_measurement(tmp_path / "m.csv", "yaw", responses, "a test")
    measured = read_measurement(path)
    assert measured.input == "yaw" and measured.outputs == ("Fy", "Mz")
    for written, read in zip(responses, measured.responses, strict=True):
        assert read.speed == written.speed
        np.testing.assert_array_equal(read.frequency_hz, frequency)
        for key in ("Fy", "Mz"):
            np.testing.assert_allclose(read.loads[key], written.loads[key], rtol=1e-8)


def test_magnitude_and_phase_columns_equal_real_and_imaginary(tmp_path):
    path = tmp_path / "polar.csv"
    path.write_text("# input: side_slip\n# speed: 20 m/s\n"
                    "frequency [Hz],Fy_mag [N/rad],Fy_phase [deg],Mz_mag [N m/rad],"
                    "Mz_phase [rad]\n"
                    "1,2,90,4,3.141592653589793\n2,1,-45,1,0\n")
    (response,) = read_frequency_measurement(path).responses
    assert response.speed == 20.0
    np.testing.assert_allclose(response.loads["Fy"], [2j, math.sqrt(0.5) * (1 - 1j)],
                               atol=1e-12)
    np.testing.assert_allclose(response.loads["Mz"], [-4.0, 1.0], atol=1e-12)


def test_step_response_round_trip_in_degrees(tmp_path):
    step = StepMeasurement(tmp_path / "s.csv", "turn_slip", 0.05, math.radians(2.0),
                           np.array([0.0, 0.5, 1.0]), {"Fy": np.array([0.0, 1.5, 2.0])})
    read = read_step_measurement(write_step_measurement(step.path, step, "synthetic"))
    assert read.input == "turn_slip" and read.speed == 0.05
    assert math.isclose(read.amplitude, math.radians(2.0))  # written in deg/m
    np.testing.assert_array_equal(read.loads["Fy"], [0.0, 1.5, 2.0])


@pytest.mark.parametrize("text, message", [
    # The units header absent: the header's column has no [unit].
    ("# input: yaw\nspeed,frequency [Hz],Fy_re [N/rad],Fy_im [N/rad]\n5,1,1,1\n",
     "line 2, column 1 'speed': the header names each column with its unit"),
    # A missing column.
    ("# input: yaw\nspeed [m/s],Fy_re [N/rad],Fy_im [N/rad]\n5,1,1\n",
     "no column 'frequency [Hz]'"),
    (FREQUENCY_HEAD.replace(",Fy_im [N/rad]", "") + "5,1,1\n", "no column 'Fy_im [N/rad]'"),
    # Non-monotonic frequency, within one speed.
    (FREQUENCY_HEAD + "5,1,1,1\n5,3,1,1\n5,2,1,1\n",
     "line 5, column 'frequency [Hz]': 2 does not increase from 3 on line 4 (speed 5 m/s)"),
    # NaN and text.
    (FREQUENCY_HEAD + "5,1,1,1\n5,2,nan,1\n", "line 4, column 'Fy_re [N/rad]': 'nan' is not "
                                             "a finite number"),
    (FREQUENCY_HEAD + "5,1,1,x\n", "line 3, column 'Fy_im [N/rad]': 'x' is not a number"),
    (FREQUENCY_HEAD + "5,1,1\n", "line 3: 3 values, but the header has 4 columns"),
    # A wrong unit, a wrong input, a missing speed.
    (FREQUENCY_HEAD.replace("Fy_re [N/rad]", "Fy_re [N]") + "5,1,1,1\n",
     "column 'Fy_re [N]': unit must be N/rad"),
    (FREQUENCY_HEAD.replace("yaw", "camber") + "5,1,1,1\n", "'# input: NAME' must name one"),
    ("# input: yaw\nfrequency [Hz],Fy_re [N/rad],Fy_im [N/rad]\n1,1,1\n",
     "missing the line '# speed: VALUE m/s'"),
    (FREQUENCY_HEAD + "0,1,1,1\n", "line 3, column 'speed [m/s]': must be positive"),
    ("# input: yaw\n", "no header line"),
])
def test_malformed_frequency_file_names_line_and_column(tmp_path, text, message):
    assert_file_refused(tmp_path, read_frequency_measurement, text, message)


@pytest.mark.parametrize("text, message", [
    ("# input: side_slip\n# speed: 0.05 m/s\n# amplitude: 1 deg\ndistance [m],Fy [N]\n"
     "0,0\n0.2,5\n0.1,6\n", "line 7, column 'distance [m]': 0.1 does not increase from 0.2"),
    ("# input: side_slip\n# speed: 0.05 m/s\n# amplitude: 1 rad\ndistance [m],Fy [N]\n0,0\n",
     "'# amplitude: 1 rad': unit must be deg"),
    ("# input: side_slip\n# speed: 0.05 m/s\n# amplitude: 1 deg\ndistance [m],Fz [N]\n0,0\n",
     "no measured load"),
    ("# input: side_slip\n# speed: -1 m/s\n# amplitude: 1 deg\ndistance [m],Fy [N]\n0,0\n",
     "must be positive"),
    ("# input: yaw\n# speed: 1 m/s\n# amplitude: 1 deg\ndistance [m],Fy [N],Fy [N]\n0,0,0\n",
     "line 4: column 'Fy' appears twice"),
])
def test_malformed_step_file_is_refused(tmp_path, text, message):
    assert_file_refused(tmp_path, read_step_measurement, text, message)


def test_a_file_that_is_neither_kind_is_refused(tmp_path):
    assert_file_refused(tmp_path, read_measurement, "# input: yaw\ntime [s],Fy [N]\n0,0\n",
                        "'distance [m]' (step response) or")
