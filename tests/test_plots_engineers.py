"""Figures engineers read: what they show is checked on the matplotlib objects (limits,
legend entries, colour-bar ticks, contour paths), not by eye."""

import matplotlib.pyplot as plt
import numpy as np
import pytest

from shimmy_drake.analysis.maps import StabilityMap
from shimmy_drake.analysis.sweep import modes_at
from shimmy_drake.diagrams import build_front_axle
from shimmy_drake.parameters import load_system
from shimmy_drake.plots.maps import plot_amplitude_ratio, plot_max_real
from shimmy_drake.plots.modes import plot_eigenvalues

CASTER = ("axle.caster_deg", np.linspace(-10, 10, 41))  # deg
YAW = ("axle.yaw_stiffness", np.linspace(0.0, 2.4e5, 31))  # N m/rad


def _map(max_real, amplitude_ratio=None, x=CASTER, y=YAW) -> StabilityMap:
    shape = (1, len(y[1]), len(x[1]))
    return StabilityMap("rigid_ring", "truck", x[0], x[1], y[0], y[1], np.array([25.0]),
                        max_real.reshape(shape), np.zeros(shape, bool),
                        None if amplitude_ratio is None else amplitude_ratio.reshape(shape),
                        np.full(shape, 10.0))


def test_map_marks_the_design_point_and_legends_only_what_is_drawn():
    system = load_system("truck")  # caster 3.5 deg, c_apsi 1.2e5 N m/rad: inside the map
    X, Y = np.meshgrid(CASTER[1], YAW[1])
    stable = _map(-1.0 - 0.1 * X**2 - 1e-5 * Y)  # stable everywhere: no boundary to draw
    figure = plot_max_real(stable, system)
    axis = figure.axes[0]
    assert [t.get_text() for t in axis.get_legend().get_texts()] == [
        "design point (system file)"]
    star = [line for line in axis.get_lines() if line.get_marker() == "*"][0]
    assert tuple(star.get_xydata()[0]) == (3.5, 1.2e5)
    ticks = figure.axes[1].get_yticks()
    assert np.allclose(ticks * 4, np.round(ticks * 4))  # multiples of 0.25 1/s, not 1.428
    plt.close(figure)
    crossing = plot_max_real(_map(0.5 - 0.1 * X), system)  # unstable for caster < 5 deg
    labels = [t.get_text() for t in crossing.axes[0].get_legend().get_texts()]
    assert labels == ["stability boundary", "design point (system file)"]
    plt.close(crossing)


def test_castered_grey_area_ends_on_the_amplitude_ratio_one_line():
    """The grey unstable area and the |A_m+1/A_m| = 1 line come from the same field: every
    vertex of the line lies on the boundary of the grey polygons."""
    x = ("machine.trail", np.linspace(0.02, 0.4, 25))
    y = ("speed", np.linspace(2.0, 100.0, 19))
    X, Y = np.meshgrid(x[1], y[1])
    ratio = np.exp(1.0 - 12.0 * X - Y / 40.0)  # > 1 at short trails and low speeds
    m = _map(np.log(ratio), ratio, x, y)
    figure = plot_amplitude_ratio(m, "castered", design=(0.15, 20.0))
    axis = figure.axes[0]
    grey = [c for c in axis.collections if len(getattr(c, "get_paths", list)()) and
            np.allclose(np.ravel(c.get_facecolor())[:3], 0.85)][0]
    boundary = np.vstack([p.vertices for p in grey.get_paths()])
    thick = [c for c in axis.collections if np.ravel(c.get_linewidth())[0] == 2.5][0]
    line = np.vstack([p.vertices for p in thick.get_paths()])
    scale = np.array([np.ptp(x[1]), np.ptp(y[1])])
    distance = np.min(np.linalg.norm((line[:, None] - boundary[None]) / scale, axis=2), axis=1)
    assert distance.max() < 1e-9
    plt.close(figure)


@pytest.mark.parametrize("tyre", ["straight_tangent", "rigid_ring"])
def test_eigenvalues_zoom_on_the_suspension_modes_with_all_modes_beside(tyre):
    analysis = modes_at(build_front_axle(load_system("truck"), tyre))
    figure = plot_eigenvalues({tyre: analysis}, "truck", 25.0)
    near, far = figure.axes
    suspension = [m.eigenvalue for m in analysis.suspension_modes()]
    left, right = near.get_xlim()
    assert all(left < v.real < right for v in suspension) and left < 0.0 < right
    assert (right - left) < 0.1 * np.ptp(analysis.eigenvalues.real)  # the far modes cut off
    assert far.get_xlim()[0] <= analysis.eigenvalues.real.min()
    plt.close(figure)


def test_mode_shape_phasor_of_psi_a_has_length_eta_at_angle_xi():
    """Thesis ch. 5: eta = |psi_a / y_a| [rad/m], xi its phase [deg]; the phasor drawn is
    psi_a / y_a from the eigenvector."""
    from shimmy_drake.plots.linear import plot_mode_shapes

    analysis = modes_at(build_front_axle(load_system("truck"), "rigid_ring"))
    figure = plot_mode_shapes(analysis, "truck", "rigid_ring", 25.0)
    for row, mode in enumerate(analysis.suspension_modes()):
        angular = figure.axes[2 * row + 1]
        tip = complex(*angular.texts[0].xy)  # the first angular coordinate: psi_a
        assert abs(tip) == pytest.approx(mode.amplitude_ratio, rel=1e-9)
        assert np.degrees(np.angle(tip)) == pytest.approx(mode.phase_deg, abs=1e-7)
    plt.close(figure)
