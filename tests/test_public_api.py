"""``shimmy_drake`` lists its public API in ``__all__``: every name resolves, is documented,
and importing the package alone loads no Drake (the command line's start-up depends on it)."""

import subprocess
import sys

import shimmy_drake


def test_every_public_name_resolves_with_a_docstring():
    assert len(shimmy_drake.__all__) >= 15
    for name in shimmy_drake.__all__:
        value = getattr(shimmy_drake, name)
        assert (value.__doc__ or "").strip(), f"shimmy_drake.{name} has no docstring"
        assert name in dir(shimmy_drake)


def test_importing_the_package_loads_no_drake():
    code = "import sys, shimmy_drake, shimmy_drake.cli; print('pydrake' in sys.modules)"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          check=True)
    assert done.stdout.strip() == "False"
