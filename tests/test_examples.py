"""Every example script runs to the end and writes its figures (they regenerate the thesis's
and Collins's figures; a broken one would rot unnoticed)."""

import subprocess
import sys
from pathlib import Path

import pytest

EXAMPLES = sorted((Path(__file__).parents[1] / "examples").glob("*.py"))


def _quick(script: Path) -> list[str]:
    """``--quick`` for an example that has a quick mode (its usage line says so): the same
    code paths on fewer points, the test's budget."""
    return ["--quick"] if "[--quick]" in script.read_text() else []


@pytest.mark.parametrize("script", EXAMPLES, ids=[p.stem for p in EXAMPLES])
def test_example_runs_and_writes_figures(script, tmp_path):
    result = subprocess.run([sys.executable, str(script), str(tmp_path), *_quick(script)],
                            capture_output=True, text=True, check=False, timeout=900)
    assert result.returncode == 0, result.stderr[-2000:]
    assert list(tmp_path.rglob("*.png"))
