"""Every example script runs to the end and writes its figures (they regenerate the thesis's
and Collins's figures; a broken one would rot unnoticed)."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

EXAMPLES = sorted((Path(__file__).parents[1] / "examples").glob("*.py"))
# Examples with a quick mode: the same code paths on fewer points (the test's budget).
QUICK = {"truck_limit_cycles": ["--quick"]}


@pytest.mark.parametrize("script", EXAMPLES, ids=[p.stem for p in EXAMPLES])
def test_example_runs_and_writes_figures(script, tmp_path):
    result = subprocess.run([sys.executable, str(script), str(tmp_path),
                             *QUICK.get(script.stem, [])], capture_output=True, text=True,
                            check=False, timeout=900,
                            env={**os.environ, "SHIMMY_DRAKE_QUICK": "1"})
    assert result.returncode == 0, result.stderr[-2000:]
    assert list(tmp_path.rglob("*.png"))
