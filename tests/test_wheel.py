"""The built wheel carries every built-in system file and the shipped tyre data: built from
this checkout, installed into a fresh virtual environment, and loaded from there.

The fresh environment gets the wheel alone (``--no-deps``); Drake, numpy and the other
dependencies come from the test's own environment through a ``.pth`` file, so the test
needs no network. The import must resolve inside the fresh environment, not the checkout.
"""

import importlib.util
import json
import shutil
import site
import subprocess
import sys
import sysconfig
from pathlib import Path

ROOT = Path(__file__).parents[1]

CHECK = """
import json, sys
import shimmy_drake
from shimmy_drake.parameters import builtin_systems, load_system
from shimmy_drake.io.tir import read_tir, tir_path
from shimmy_drake.io.characteristic_table import read_characteristic_table, table_path
names = builtin_systems()
loaded = {name: type(load_system(name)).__name__ for name in names}
read_tir(tir_path("passenger_car_mf52"))
read_characteristic_table(table_path("passenger_car_table"))
print(json.dumps({"file": shimmy_drake.__file__, "loaded": loaded}))
"""


def _run(*command: str, cwd: Path | None = None) -> str:
    done = subprocess.run(command, cwd=cwd, capture_output=True, text=True, check=False)
    assert done.returncode == 0, f"{' '.join(command)}:\n{done.stdout}\n{done.stderr}"
    return done.stdout


def test_wheel_installs_and_finds_every_builtin_system(tmp_path):
    source = tmp_path / "source"  # built from a copy: no build/ folder left in the checkout
    shutil.copytree(ROOT, source, symlinks=True,
                    ignore=shutil.ignore_patterns(".git", "build", "*.egg-info", "__pycache__",
                                                  ".venv", "shimmy-out"))
    wheels = tmp_path / "wheels"
    # Build with this environment's setuptools when it can make wheels, else as pip does by
    # default (an isolated build environment from the package index).
    isolation = ("--no-build-isolation",) if importlib.util.find_spec("wheel") else ()
    _run(sys.executable, "-m", "pip", "wheel", "--quiet", "--no-deps", *isolation,
         "--wheel-dir", str(wheels), str(source))
    (wheel,) = wheels.glob("shimmy_drake-*.whl")
    fresh = tmp_path / "fresh"
    _run(sys.executable, "-m", "venv", "--without-pip", str(fresh))
    python = fresh / "bin" / "python"
    purelib = Path(_run(str(python), "-c", "import sysconfig; print(sysconfig.get_paths()"
                                           "['purelib'])").strip())
    _run(sys.executable, "-m", "pip", "--python", str(python), "install", "--quiet",
         "--no-deps", str(wheel))
    # Dependencies from this environment, after the fresh site-packages on sys.path.
    ours = {sysconfig.get_paths()["purelib"], *site.getsitepackages()}
    (purelib / "dependencies.pth").write_text("\n".join(sorted(ours)) + "\n")

    result = json.loads(_run(str(python), "-c", CHECK, cwd=tmp_path))

    assert Path(result["file"]).is_relative_to(fresh), result["file"]
    expected = sorted(p.stem for p in (ROOT / "systems").glob("*.yaml"))
    assert len(expected) >= 7
    assert sorted(result["loaded"]) == expected
    assert result["loaded"]["collins_18x5.5_775lb"] == "CasteredWheelSystem"
    assert result["loaded"]["flexible_ring_pirelli"] == "FlexibleRingSystem"
    assert result["loaded"]["truck"] == "System"


def test_top_level_systems_folder_holds_the_files():
    files = sorted((ROOT / "systems").glob("*.yaml"))
    assert files and all(f.is_file() and not f.is_symlink() for f in files)
    assert (ROOT / "shimmy_drake" / "systems").resolve() == (ROOT / "systems").resolve()
