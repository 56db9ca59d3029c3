"""Shared fixtures: the built-in systems and their front axle models."""

import math
import os
import sys
from pathlib import Path

# One OpenBLAS thread per pytest-xdist worker (pyproject.toml runs two): set before numpy is
# imported here and inherited by the workers, which the controller starts after loading this.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402
import pytest  # noqa: E402
from scipy.optimize import linear_sum_assignment  # noqa: E402

sys.path.insert(0, str(Path(__file__).parent))

from closed_form import AxleSymbols, RingSymbols  # noqa: E402

from shimmy_drake.analysis.linearize import state_matrix  # noqa: E402
from shimmy_drake.diagrams import FrontAxleModel, build_front_axle  # noqa: E402
from shimmy_drake.parameters import System, load_system, with_values  # noqa: E402

SYSTEMS = ("passenger_car", "truck")


@pytest.fixture(scope="session", params=SYSTEMS)
def straight_tangent_axle(request) -> FrontAxleModel:
    """The front axle with the straight tangent tyre, built once per system."""
    return build_front_axle(load_system(request.param), "straight_tangent")


def drake_state_matrix(model: FrontAxleModel, values: dict) -> np.ndarray:
    """A from Drake's linearization with ``values`` set in the Context (no rebuild)."""
    system = with_values(model.system, values)
    return state_matrix(model, model.create_context(system))


def symbols(system: System, *, rim_only: bool = False) -> AxleSymbols:
    """Thesis symbols of a system file for the front axle. For the straight tangent and Von
    Schlippe models the steered wheel is rim plus belt (m_w = m_r + m_b,
    I_wpsi = I_rpsi + I_bpsi; table 3.1 lists m_w = 9.30 = 1.66 + 7.64 kg); for the rigid
    ring (``rim_only``) it is the rim (eq. 4.36)."""
    tyre, rim, axle = system.tyre, system.rim, system.axle
    belt_share = 0.0 if rim_only else 1.0
    sigma = tyre.relaxation_length
    if sigma is None:  # eq. 2.41-2.44 as issue 14 derives them, written out here
        c_y_total = 1.0 / (1.0 / tyre.belt.lateral_stiffness
                           + 1.0 / tyre.contact_patch.lateral_stiffness
                           + tyre.loaded_radius**2 / tyre.belt.camber_stiffness)
        c_psi_total = 1.0 / (1.0 / tyre.belt.yaw_stiffness
                             + 1.0 / tyre.contact_patch.yaw_stiffness)
        share = 1.0 - tyre.cornering_stiffness * tyre.pneumatic_trail / c_psi_total  # C/C_c
        sigma = tyre.half_contact_length * share + tyre.cornering_stiffness / c_y_total
    return AxleSymbols(
        m_a=axle.mass, m_w=rim.mass + belt_share * tyre.belt.mass,
        I=rim.yaw_inertia + belt_share * tyre.belt.yaw_inertia,
        q=rim.cg_offset, n=axle.steering_axis_offset, eps=math.radians(axle.caster_deg),
        R=tyre.loaded_radius, t_p=tyre.pneumatic_trail, C=tyre.cornering_stiffness,
        a=tyre.half_contact_length, sigma=sigma, V=system.speed, c_y=axle.lateral_stiffness,
        c_psi=axle.yaw_stiffness, k_y=axle.lateral_damping, k_psi=axle.yaw_damping,
    )


def assert_same_spectrum(actual: np.ndarray, expected: np.ndarray, rtol: float) -> None:
    """The two sets of eigenvalues agree one to one, each within ``rtol`` of its modulus."""
    assert actual.shape == expected.shape
    cost = np.abs(actual[:, None] - expected[None, :])
    rows, cols = linear_sum_assignment(cost)
    error = cost[rows, cols] / np.maximum(np.abs(expected[cols]), 1e-300)
    assert np.max(error) <= rtol, (actual, expected, error)


def ring_symbols(system: System) -> RingSymbols:
    """Rigid ring symbols, with C_cFalpha = C_Falpha / (1 - C_Falpha t_p / c_psi,total)
    (eq. 2.42) and c_psi,total the rim-belt and residual yaw springs in series (eq. 2.41)."""
    tyre, belt, patch = system.tyre, system.tyre.belt, system.tyre.contact_patch
    c_psi_total = 1.0 / (1.0 / belt.yaw_stiffness + 1.0 / patch.yaw_stiffness)
    C = tyre.cornering_stiffness
    return RingSymbols(
        R_e=tyre.effective_radius, C_cF=C / (1.0 - C * tyre.pneumatic_trail / c_psi_total),
        C_cFphi=tyre.turn_slip_force_stiffness, C_cMphi=tyre.turn_slip_moment_stiffness,
        m_b=belt.mass, I_bpsi=belt.yaw_inertia, I_bgamma=belt.camber_inertia,
        I_bomega=belt.spin_inertia, c_by=belt.lateral_stiffness, k_by=belt.lateral_damping,
        c_bpsi=belt.yaw_stiffness, k_bpsi=belt.yaw_damping, c_bgamma=belt.camber_stiffness,
        k_bgamma=belt.camber_damping, m_c=patch.mass, I_cpsi=patch.yaw_inertia,
        c_cy=patch.lateral_stiffness, k_cy=patch.lateral_damping,
        c_cpsi=patch.yaw_stiffness, k_cpsi=patch.yaw_damping,
    )


def assert_file_refused(tmp_path: Path, reader, text: str, message: str) -> None:
    """``reader`` refuses a file holding ``text`` with an error naming it and ``message``."""
    from shimmy_drake.errors import ShimmyError

    path = tmp_path / "bad.csv"
    path.write_text(text)
    with pytest.raises(ShimmyError) as error:
        reader(path)
    assert str(path) in str(error.value) and message in str(error.value)
