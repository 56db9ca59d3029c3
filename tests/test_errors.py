"""Never a traceback, nothing lost (issue 15): each reproduction of the issue exits 2 with
one line ``shimmy-drake: error: ...`` naming the option or file, the value and the rule, and
leaves no file behind; Ctrl-C exits 130 with one line naming what was kept; output files
honour the umask; the library raises typed errors worded for Python."""

import errno
import io
import json
import os
import re
from pathlib import Path

import numpy as np
import pytest

from shimmy_drake.cli import main
from shimmy_drake.errors import OutputError, ParameterError, ShimmyError
from shimmy_drake.io import output
from shimmy_drake.parameters import SYSTEMS_DIR, load_system

SWEEP = ["sweep", "--tyre", "straight_tangent", "--param", "speed=1:40:5"]
SIMULATE = ["simulate", "--tyre", "straight_tangent", "--duration", "0.05", "--samples", "11"]


def run(capsys, *argv) -> tuple[int, str, str]:
    code = main([str(a) for a in argv])
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def one_error_line(err: str) -> str:
    """The single line of a refused command."""
    lines = err.splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith("shimmy-drake: error: ") and "Traceback" not in err
    return lines[0]


def no_files(folder: Path) -> bool:
    return not folder.exists() or not any(folder.rglob("*"))


@pytest.fixture
def scratch(tmp_path, monkeypatch) -> Path:
    monkeypatch.chdir(tmp_path)
    (tmp_path / "afile").write_text("not a folder\n")
    (tmp_path / "adir").mkdir()
    return tmp_path


# (argv, words the line must contain, words it must not contain); "OUT" is the --out
# folder, which must stay empty.
REFUSED = [
    # unusable --out
    ([*SWEEP, "--out", "afile"], ["--out afile", "is a file, not a folder"], []),
    ([*SWEEP, "--out", "afile/sub"], ["--out afile/sub", "afile is a file"], []),
    # simulate values Drake cannot integrate, refused before any work
    ([*SIMULATE, "--initial", "psi_a=0.01", "--accuracy", "-1", "--out", "OUT"],
     ["--accuracy -1", "must be positive"], []),
    ([*SIMULATE, "--initial", "psi_a=0.01", "--accuracy", "0", "--out", "OUT"],
     ["--accuracy 0", "must be positive"], []),
    (["simulate", "--tyre", "rigid_ring", "--initial", "psi_a=nan", "--out", "OUT"],
     ["--initial 'psi_a=nan'", "finite number"], []),
    # --html a folder: refused before simulate.csv and .png are written
    ([*SIMULATE, "--initial", "psi_a=0.01", "--html", "adir", "--out", "OUT"],
     ["--html adir", "a folder, not a file name"], []),
    # the rig commands on a castered wheel
    (["step", "--system", "collins_18x5.5_775lb", "--input", "side_slip", "--out", "OUT"],
     ["--system collins_18x5.5_775lb", "a tyre on the rig"], []),
    (["bode", "--system", "collins_18x5.5_775lb", "--input", "yaw", "--out", "OUT"],
     ["--system collins_18x5.5_775lb", "a tyre on the rig"], []),
    # the same key on both axes of a map
    (["map", "--tyre", "straight_tangent", "--x", "axle.caster_deg=1:5:5", "--y",
      "axle.caster_deg=0:3:11", "--out", "OUT"], ["--y", "the same key as --x"], []),
    # --json with --html
    ([*SIMULATE, "--initial", "psi_a=0.01", "--json", "--html", "x.html"],
     ["--html x.html", "--json"], []),
    # a pulse that stops before it starts; no input at all; too few samples
    ([*SIMULATE, "--pulse", "200:1:0", "--out", "OUT"], ["--pulse '200:1:0'", "START < STOP"],
     []),
    ([*SIMULATE, "--out", "OUT"], ["--initial", "--pulse", "all zero"], []),
    *[(["simulate", "--tyre", "straight_tangent", "--initial", "psi_a=0.01",
        f"--samples={n}", "--out", "OUT"], [f"--samples {n}", "whole number from 2"], [])
      for n in (-5, 0, 1)],
    # misleading before: a folder as --system, an initial angle beyond the model's range,
    # an empty --set value, a negative magnification found after the files were written
    (["modes", "--tyre", "straight_tangent", "--system", "adir"], ["'adir'", "a folder"],
     ["no such file"]),
    (["simulate", "--tyre", "rigid_ring", "--initial", "psi_a=2", "--out", "OUT"],
     ["--initial psi_a=2", "0.5 rad"], ["unstable"]),
    (["modes", "--tyre", "straight_tangent", "--set", "axle.mass="],
     ["--set axle.mass=", "'axle.mass' has no value", "must be a positive number"], ["None"]),
    ([*SIMULATE, "--initial", "psi_a=0.01", "--magnify", "-5", "--html", "f.html", "--out",
      "OUT"], ["--magnify -5", "must be positive"], []),
]


@pytest.mark.parametrize(("argv", "words", "absent"), REFUSED,
                         ids=[" ".join(map(str, a[:6])) for a, _, _ in REFUSED])
def test_reproductions_exit_2_with_one_line_and_no_file(capsys, scratch, argv, words,
                                                         absent):
    code, out, err = run(capsys, *argv)
    line = one_error_line(err)
    assert code == 2 and out == ""
    for word in words:
        assert word in line
    for word in absent:
        assert word not in line
    assert no_files(scratch / "OUT")
    assert not (scratch / "x.html").exists() and not (scratch / "f.html").exists()


def test_out_in_a_folder_that_cannot_be_made(capsys, scratch):
    if not Path("/proc/self").exists():
        pytest.skip("needs /proc")
    code, _, err = run(capsys, *SWEEP, "--out", "/proc/forbidden")
    assert code == 2 and "--out /proc/forbidden: cannot write" in one_error_line(err)


def test_read_only_file_system_is_refused_before_work(capsys, scratch, monkeypatch):
    def read_only(*args, **kwargs):
        raise OSError(errno.EROFS, os.strerror(errno.EROFS))

    monkeypatch.setattr(output.tempfile, "mkstemp", read_only)
    code, _, err = run(capsys, *SWEEP, "--out", "OUT")
    line = one_error_line(err)
    assert code == 2 and "--out OUT" in line and os.strerror(errno.EROFS) in line
    assert not (scratch / "OUT").exists()  # the folders made to try it are gone again


def test_full_disk_is_one_line_and_leaves_no_partial_file(capsys, scratch, monkeypatch):
    from matplotlib.figure import Figure

    def full(self, target, **kwargs):
        Path(target).write_bytes(b"\x89PNG half")  # what a full disk leaves half written
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(Figure, "savefig", full)
    code, _, err = run(capsys, *SWEEP, "--out", "OUT")
    line = one_error_line(err)
    assert code == 2 and "sweep_speed.png" in line and os.strerror(errno.ENOSPC) in line
    assert sorted(p.name for p in (scratch / "OUT").iterdir()) == ["sweep_speed.csv"]
    rows = (scratch / "OUT" / "sweep_speed.csv").read_text().splitlines()
    assert len(rows) > 5  # complete: the header and every row of the table


def test_drake_integration_failure_names_the_option(capsys, scratch):
    """A target accuracy below what double precision resolves: the error control would need
    a step below Drake's minimum (1e-14 s)."""
    code, _, err = run(capsys, *SIMULATE, "--initial", "psi_a=0.01", "--accuracy", "1e-300",
                       "--out", "OUT")
    line = one_error_line(err)
    assert code == 2 and "--accuracy 1e-300" in line and "Drake" in line
    assert no_files(scratch / "OUT")


def test_grid_beyond_the_limit_is_refused_up_front(capsys, scratch):
    argv = ["map", "--tyre", "straight_tangent", "--x", "axle.caster_deg=-20:20:100000",
            "--y", "axle.yaw_stiffness=0:3e5:100000", "--out", "OUT"]
    code, _, err = run(capsys, *argv)
    line = one_error_line(err)
    assert code == 2 and f"{100000 ** 2} points" in line and "limit of 1000000" in line
    assert "--max-points" in line and no_files(scratch / "OUT")
    small = ["map", "--tyre", "straight_tangent", "--x", "axle.caster_deg=-20:20:3",
             "--y", "axle.yaw_stiffness=0:3e5:2", "--json"]
    code, _, err = run(capsys, *small, "--max-points", "5")
    assert code == 2 and "6 points (1 x 2 x 3)" in one_error_line(err)
    code, out, _ = run(capsys, *small, "--max-points", "6")
    assert code == 0 and np.shape(json.loads(out)["max_real"]) == (1, 2, 3)
    code, _, err = run(capsys, *SWEEP[:-1], "speed=1:40:30000", "--json")
    assert code == 2 and "30000 points" in one_error_line(err)


def test_ctrl_c_in_map_keeps_the_partial_file_and_names_the_resume_command(
        capsys, scratch, monkeypatch):
    from shimmy_drake.io.progress import Progress

    argv = ["map", "--tyre", "straight_tangent", "--x", "axle.caster_deg=-20:20:4",
            "--y", "axle.yaw_stiffness=0:3e5:9", "--out", "OUT"]
    advance, calls = Progress.advance, []

    def interrupted(self, count=1):
        calls.append(count)
        if len(calls) == 4:
            raise KeyboardInterrupt
        advance(self, count)

    monkeypatch.setattr(Progress, "advance", interrupted)
    code, out, err = run(capsys, *argv)
    assert code == 130 and out == ""
    last = err.splitlines()[-1]
    assert "Traceback" not in err and err.endswith("\n")
    partial = Path("OUT") / "map_straight_tangent.partial.npz"
    assert last.startswith("shimmy-drake: interrupted") and str(partial) in last
    assert "shimmy-drake map " in last and last.endswith("--resume")
    with np.load(partial) as saved:
        assert saved["done"].sum() == 4  # the rows done before Ctrl-C (the 4th included)
    monkeypatch.setattr(Progress, "advance", advance)
    code, out, err = run(capsys, *argv, "--resume")
    assert code == 0 and not partial.exists()
    assert re.search(r"9/9 \(100 %\), [0-9.]+ s[^\r\n]*\n$", err)  # the total, line ended


def test_ctrl_c_in_simulate_says_nothing_was_written(capsys, scratch, monkeypatch):
    from shimmy_drake.nonlinear import integration

    def interrupt(*args):
        raise KeyboardInterrupt

    monkeypatch.setattr(integration, "_advance", interrupt)
    code, _, err = run(capsys, *SIMULATE, "--initial", "psi_a=0.01", "--out", "OUT")
    assert code == 130
    assert err == "shimmy-drake: interrupted (Ctrl-C); no file written\n"
    assert no_files(scratch / "OUT")


def test_resumed_progress_counts_the_rows_already_done(tmp_path):
    """After a resume the line starts from the rows in the partial file, so it reaches the
    total and ends with a newline (it stopped at 'k/n' before)."""
    from shimmy_drake.analysis.maps import stability_map
    from shimmy_drake.diagrams import build_front_axle
    from shimmy_drake.io.progress import Progress

    model = build_front_axle(load_system("truck"), "straight_tangent")
    x, y = ("axle.caster_deg", np.linspace(-10, 10, 3)), ("axle.yaw_stiffness",
                                                          np.linspace(1e4, 1e5, 6))
    partial, stream = tmp_path / "map.partial.npz", io.StringIO()
    progress = Progress("map", 6, stream)

    def stop_after_two(count):
        progress.advance(count)
        if progress.done == 2:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        stability_map(model, x, y, partial=partial, on_row=stop_after_two)
    resumed = Progress("map", 6, stream)
    stability_map(model, x, y, partial=partial, resume=True, on_row=resumed.advance)
    assert resumed.done == 6 and stream.getvalue().endswith("\n")
    assert re.search(r"map: 6/6 \(100 %\), [0-9.]+ s[^\r\n]*\n$", stream.getvalue())


YAML_TEXT = (SYSTEMS_DIR / "passenger_car.yaml").read_text()


def test_yaml_duplicate_key_is_refused_with_its_line(capsys, tmp_path):
    lines = YAML_TEXT.splitlines()
    first = next(i for i, line in enumerate(lines) if line.startswith("speed:"))
    lines.insert(first + 1, "speed: 5.0")  # the second one, at line first + 2 (1-based)
    path = tmp_path / "dup.yaml"
    path.write_text("\n".join(lines) + "\n")
    code, _, err = run(capsys, "modes", "--tyre", "straight_tangent", "--system", path)
    line = one_error_line(err)
    assert code == 2 and str(path) in line and "duplicate key 'speed'" in line
    assert f"line {first + 2}" in line and f"line {first + 1}" in line
    nested = YAML_TEXT.replace("  mass: 20.0", "  mass: 20.0\n  mass: 21.0", 1)
    path.write_text(nested)
    with pytest.raises(ShimmyError, match="duplicate key 'mass'"):
        load_system(path)


def test_yaml_syntax_error_is_one_line_with_file_line_and_column(capsys, tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("name: x\nspeed: [1, 2\naxle: {}\n")  # the flow list never closes
    code, _, err = run(capsys, "modes", "--tyre", "straight_tangent", "--system", path)
    line = one_error_line(err)
    assert code == 2 and str(path) in line and "<unicode string>" not in line
    assert re.search(r"line \d+, column \d+", line)
    path.write_text("name: x\n  speed: 3\n")  # bad indentation
    code, _, err = run(capsys, "modes", "--tyre", "straight_tangent", "--system", path)
    assert code == 2 and "line 2, column" in one_error_line(err)


def test_library_errors_are_typed_and_worded_for_python(capsys):
    with pytest.raises(ParameterError) as error:
        load_system("passenger_car", ["tyre.half_contact_length=0"])
    assert error.value.key == "tyre.half_contact_length" and error.value.value == 0.0
    assert error.value.rule == "must be a positive number"
    assert "--set" not in str(error.value) and "tyre.half_contact_length=0" in str(error.value)
    code, _, err = run(capsys, "modes", "--tyre", "straight_tangent", "--set",
                       "tyre.half_contact_length=0")
    line = one_error_line(err)
    assert code == 2 and line.startswith("shimmy-drake: error: --set tyre.half_contact_length=0:")
    with pytest.raises(OutputError):
        output.check_folder(Path(__file__), "--out")


@pytest.mark.parametrize(("mask", "mode"), [(0o022, 0o644), (0o077, 0o600), (0o002, 0o664)])
def test_output_files_honour_the_umask(tmp_path, mask, mode):
    old = os.umask(mask)
    try:
        paths = [output.write_text(tmp_path / "a.txt", "x\n"),
                 output.write_csv(tmp_path / "a.csv", ["h"], [[1]]),
                 output.write_npz(tmp_path / "a.npz", a=np.zeros(2))]
    finally:
        os.umask(old)
    assert [p.stat().st_mode & 0o777 for p in paths] == [mode] * 3
