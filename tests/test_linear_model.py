"""The diagram's ports and its named (A, B, C, D), checked against simulations of the
nonlinear diagram and an independent evaluation of the frequency response."""

from pathlib import Path

import numpy as np
import pytest
from pydrake.systems.analysis import ResetIntegratorFromFlags, Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource, Linearize, Sine, VectorLogSink

from shimmy_drake import build_front_axle, linearize, load_system, with_values

# Axle dampers [N s/m, N m s/rad] added to the truck so that every mode decays faster than
# 29 1/s at 25 m/s: a sine's transient is below 1e-6 of its steady state after 0.5 s.
DAMPED = {"axle.lateral_damping": 2.0e4, "axle.yaw_damping": 1.0e3}


@pytest.fixture()
def truck():
    """A new model per test: a diagram can be added to one outer diagram only."""
    return build_front_axle(load_system("truck"), "straight_tangent")


def _simulate(model, source, period=None, accuracy=1e-10, max_step=None):
    """A simulator of ``model`` with ``source`` = (input port, Drake source system) feeding
    that input and a log of steering_angle; returns (simulator, diagram, model's system in
    it, log)."""
    builder = DiagramBuilder()
    axle = builder.AddSystem(model.diagram)
    port, system = source
    added = builder.AddSystem(system)
    builder.Connect(added.get_output_port(0), axle.GetInputPort(port))
    log = builder.AddSystem(VectorLogSink(1, publish_period=period) if period
                            else VectorLogSink(1))
    builder.Connect(axle.GetOutputPort("steering_angle"), log.get_input_port(0))
    diagram = builder.Build()
    simulator = Simulator(diagram)
    context = simulator.get_mutable_context()
    model.set_parameters(context)
    ResetIntegratorFromFlags(simulator, "runge_kutta5", max_step_size=max_step or 1e-3)
    simulator.get_mutable_integrator().set_target_accuracy(accuracy)
    simulator.Initialize()
    return simulator, diagram, axle, log


def test_ports_are_named_and_drake_linearize_gives_b_for_each(truck):
    diagram = truck.diagram
    names_in = [diagram.get_input_port(i).get_name() for i in range(diagram.num_input_ports())]
    names_out = [diagram.get_output_port(i).get_name()
                 for i in range(diagram.num_output_ports())]
    assert names_in == ["steering_moment", "lateral_force"]
    assert names_out == ["state", "rim_force", "steering_angle"]
    linear = linearize(truck)
    context = truck.create_context()
    for port in ("steering_moment", "lateral_force"):
        diagram.GetInputPort(port).FixValue(context, [0.0])
    drake = Linearize(diagram, context,
                      input_port_index=diagram.GetInputPort("lateral_force").get_index(),
                      output_port_index=diagram.GetOutputPort("steering_angle").get_index())
    np.testing.assert_array_equal(drake.B()[:, 0], linear.B[:, 1])
    np.testing.assert_array_equal(drake.C()[0], linear.C[-1])


@pytest.mark.parametrize("port", ["steering_moment", "lateral_force"])
def test_b_and_d_equal_finite_differences_of_the_simulated_response(truck, port):
    """From zero state, a constant input u: x(h) = h B u + h^2/2 A B u + O(h^3), so
    (4 x(h) - x(2 h)) / (2 h u) = B + O(h^2); and the outputs at t = 0 are D u."""
    amplitude, h = 100.0, 1e-5  # N m or N; s
    linear = linearize(truck)
    column = linear.inputs.index(port)
    simulator, diagram, axle, _ = _simulate(
        truck, (port, ConstantVectorSource([amplitude])), max_step=h / 8,
        accuracy=1e-12)
    context = simulator.get_mutable_context()
    axle_context = axle.GetMyContextFromRoot(context)
    outputs = np.concatenate([axle.GetOutputPort(name).Eval(axle_context)
                              for name in ("state", "rim_force", "steering_angle")])
    simulator.AdvanceTo(h)
    x_h = context.get_continuous_state_vector().CopyToVector()
    simulator.AdvanceTo(2 * h)
    x_2h = context.get_continuous_state_vector().CopyToVector()
    difference = (4 * x_h - x_2h) / (2 * h * amplitude)
    b = linear.B[:, column]
    scale = np.max(np.abs(b))
    np.testing.assert_allclose(difference, b, rtol=0, atol=1e-5 * scale)
    np.testing.assert_allclose(outputs / amplitude, linear.D[:, column], rtol=0, atol=1e-12)
    # The force at the contact centre, R below the wheel centre: [F, R F, 0] on the rim.
    R = truck.system.tyre.loaded_radius
    expected = [1.0, R, 0.0] if port == "lateral_force" else [0.0, 0.0, 0.0]
    rows = [linear.outputs.index(k) for k in ("F_y", "M_x", "M_z")]
    np.testing.assert_allclose(linear.D[rows, column], expected, atol=1e-12)
    print(f"{port}: |B - finite difference| / max|B| = "
          f"{np.max(np.abs(difference - b)) / scale:.2e}")


def test_frf_equals_the_modal_sum_and_a_simulated_sine():
    """G(s) = C (sI - A)^-1 B + D against the modal sum C V diag(1/(s - lambda)) V^-1 B + D,
    and against the steady state of the nonlinear diagram driven by a sine."""
    system = with_values(load_system("truck"), DAMPED)
    model = build_front_axle(system, "straight_tangent")
    linear = linearize(model)
    frequencies = np.array([5.0, 15.0])  # Hz: below and at the suspension modes
    values, vectors = np.linalg.eig(linear.A)
    row = linear.outputs.index("steering_angle")
    projected = np.linalg.solve(vectors, linear.B)
    for f in frequencies:
        s = 2j * np.pi * f
        modal = (linear.C[row] @ vectors) @ (projected / (s - values)[:, None]) + linear.D[row]
        np.testing.assert_allclose(linear.frequency_response([f])[:, 0], modal, rtol=1e-9)
    amplitude = 100.0  # N m
    response = linear.frequency_response(frequencies, input="steering_moment")
    for f, expected in zip(frequencies, response, strict=True):
        omega = 2 * np.pi * f
        source = ("steering_moment", Sine(amplitude, omega, 0.0, 1))
        simulator, _, _, log = _simulate(build_front_axle(system, "straight_tangent"), source,
                                         period=2e-3, accuracy=1e-7, max_step=0.01)
        simulator.AdvanceTo(0.6)
        data = log.FindLog(simulator.get_context())
        t, y = data.sample_times(), data.data()[0]
        keep = t >= 0.4
        basis = np.column_stack([np.sin(omega * t[keep]), np.cos(omega * t[keep]),
                                 np.ones(keep.sum())])
        a, b, _ = np.linalg.lstsq(basis, y[keep], rcond=None)[0]
        simulated = (a + 1j * b) / amplitude
        error = abs(simulated - expected) / abs(expected)
        print(f"{f:g} Hz: |G| = {abs(expected):.5e} rad/(N m), phase "
              f"{np.degrees(np.angle(expected)):.2f} deg; simulated sine: relative error "
              f"{error:.2e}")
        assert error < 1e-4


def test_to_control_and_files_keep_the_matrices_and_names(tmp_path):
    """python-control's own evaluation of the transfer function agrees with ours; the
    .mat and .npz files hold the same matrices and names."""
    import scipy.io

    from shimmy_drake.io.output import write_mat, write_npz

    linear = linearize(build_front_axle(load_system("collins_18x5.5_775lb"), "point_contact"))
    system = linear.to_control()
    assert list(system.input_labels) == ["steering_moment", "lateral_force"]
    assert system.output_labels[-1] == "steering_angle"
    f = 3.0  # Hz
    np.testing.assert_allclose(system(2j * np.pi * f)[-1], linear.frequency_response([f])[:, 0],
                               rtol=1e-9)
    mat = scipy.io.loadmat(write_mat(tmp_path / "a.mat", **linear.arrays(cells=True)))
    np.testing.assert_array_equal(mat["B"], linear.B)
    assert [str(v[0]) for v in mat["states"].ravel()] == list(linear.states)
    with np.load(write_npz(tmp_path / "a.npz", **linear.arrays())) as npz:
        np.testing.assert_array_equal(npz["C"], linear.C)
        assert list(npz["outputs"]) == list(linear.outputs)


def test_linearize_command_follows_the_contract(capsys, tmp_path):
    import json

    import jsonschema
    from test_cli import run, schema

    code, out, _ = run(capsys, "linearize", "--system", "truck", "--tyre", "rigid_ring",
                       "--speed", "20")
    assert code == 0
    document = json.loads(out)
    jsonschema.validate(document, schema("linearize"))
    A = np.array(document["A"])
    assert A.shape == (len(document["states"]),) * 2
    assert np.array(document["D"]).shape == (len(document["outputs"]), 2)
    assert document["speed"] == 20.0
    code, out, _ = run(capsys, "linearize", "--system", "truck", "--tyre", "straight_tangent",
                       "--format", "mat", "--out", str(tmp_path))
    assert code == 0 and Path(out.strip()).is_file()
    code, out, _ = run(capsys, "frf", "--system", "truck", "--tyre", "straight_tangent",
                       "--speed", "10,25", "--frequency", "1:40:50", "--out", str(tmp_path))
    assert code == 0 and (tmp_path / "frf_straight_tangent.png").is_file()
