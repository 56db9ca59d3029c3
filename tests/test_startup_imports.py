"""Every command's parser and ``--help`` start without the heavy modules (issue 20): building
the parser of a command, as ``shimmy-drake COMMAND ...`` does, and printing its help import
neither Drake, nor scipy, nor matplotlib. Each command in a fresh interpreter (a subprocess),
so that nothing another test imported hides an import."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from shimmy_drake.commands import COMMANDS

HEAVY = ("pydrake", "scipy", "matplotlib")
ROOT = Path(__file__).parents[1]

# Builds the parser as cli.main does for ``COMMAND --help`` (build_parser(argv)), then runs
# main with --help (argparse prints the help and exits 0); reports the heavy modules loaded.
_PROBE = """
import contextlib, io, json, sys
{preamble}
from shimmy_drake import cli
argv = sys.argv[1:]  # [COMMAND], or [] for shimmy-drake --help
parser = cli.build_parser(argv)
built = sorted(m for m in {heavy} if m in sys.modules)
with contextlib.redirect_stdout(io.StringIO()) as text:
    code = cli.main([*argv, "--help"])
print(json.dumps({{"built": built, "code": code, "help": text.getvalue(),
                  "after_help": sorted(m for m in {heavy} if m in sys.modules)}}))
"""


def _probe(command: str, preamble: str = "") -> dict:
    environment = dict(os.environ, PYTHONPATH=f"{ROOT}{os.pathsep}"
                       f"{os.environ.get('PYTHONPATH', '')}")
    code = _PROBE.format(heavy=HEAVY, preamble=preamble)
    done = subprocess.run([sys.executable, "-c", code, *command.split()], capture_output=True,
                          text=True, check=True, env=environment, cwd=ROOT)
    return json.loads(done.stdout.strip().splitlines()[-1])


@pytest.mark.parametrize("command", sorted(COMMANDS))
def test_building_a_commands_parser_and_its_help_import_no_heavy_module(command):
    found = _probe(command)
    assert found["code"] == 0
    # The help is that command's, options included (the parser was really built).
    assert f"usage: shimmy-drake {command}" in found["help"]
    assert "--" in found["help"].split("options:", 1)[-1]
    assert found["built"] == [], f"building the {command} parser imported {found['built']}"
    assert found["after_help"] == [], f"{command} --help imported {found['after_help']}"


def test_the_top_level_help_imports_no_heavy_module():
    found = _probe("")
    assert found["code"] == 0
    assert all(name in found["help"] for name in COMMANDS)  # every command listed
    assert found["built"] == found["after_help"] == []


def test_the_probe_sees_a_heavy_import():
    """The check above can fail: a heavy module imported before the parser is reported
    (the fit identification imports scipy's optimizer and, through the rig, Drake)."""
    found = _probe("modes", preamble="import shimmy_drake.analysis.identification")
    assert {"pydrake", "scipy"} <= set(found["built"])


def _both_lookups():
    """Drake's stack inspection and the fast lookup, called from the same frame."""
    from shimmy_drake.plants import drake_templates

    return drake_templates._DRAKE(), drake_templates._module_of_frame()


def test_the_fast_template_scope_is_the_module_drake_finds():
    """``faster_template_scopes`` replaces Drake's stack inspection by the caller's module:
    the same module for a function's caller, installed once a tyre module is imported, and
    the templates and their scalar instantiations land in the modules Drake would use."""
    from pydrake.autodiffutils import AutoDiffXd
    from pydrake.common import cpp_template
    from pydrake.systems import scalar_conversion

    import shimmy_drake.adapters as adapters
    from shimmy_drake.plants import drake_templates

    drake, fast = _both_lookups()
    assert drake is fast is sys.modules[__name__]
    for module in (cpp_template, scalar_conversion):
        assert module._get_module_from_stack is drake_templates._module_of_frame
    sensor = adapters.RimMotionSensor_[AutoDiffXd]
    assert sensor.__module__ == "shimmy_drake.adapters"
    assert getattr(adapters, sensor.__name__) is sensor  # as Drake registers it
    assert adapters.RimMotionSensor_._scope is adapters
    assert sensor.ToScalarType._scope is scalar_conversion  # the caller's caller of Drake's
