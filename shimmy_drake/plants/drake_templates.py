"""Drake's scalar-convertible system templates, defined without inspecting the call stack.

``pydrake.common.cpp_template._get_module_from_stack`` finds the module of its caller's
caller by ``inspect.stack()``, which reads the source file of every frame on the stack and
scans ``sys.modules``: tens of milliseconds a call, and ``TemplateSystem`` calls it at every
definition and twice at every instantiation (its ``ToScalarType`` methods), 31 times in
``shimmy-drake modes``: most of that command's start-up beyond importing Drake. The same
module is the frame's globals' ``__name__`` in ``sys.modules``;
:func:`faster_template_scopes` puts that lookup in its place (falling back to Drake's own for
a frame of no imported module, e.g. code run by ``exec``).
"""

import sys

from pydrake.common import cpp_template
from pydrake.systems import scalar_conversion


def _module_of_frame(frame: int = 2):
    """The module of the ``frame``-th caller, as ``inspect.getmodule(inspect.stack()[frame]
    [0])``: 0 is this function, 1 its caller."""
    module = sys.modules.get(sys._getframe(frame).f_globals.get("__name__"))
    if module is None or getattr(module, "__file__", None) is None:
        return _DRAKE(frame + 1)
    return module


_DRAKE = cpp_template._get_module_from_stack


def faster_template_scopes() -> None:
    """Install :func:`_module_of_frame` where Drake's template classes look it up (once)."""
    for module in (cpp_template, scalar_conversion):
        if getattr(module, "_get_module_from_stack", None) is _DRAKE:
            module._get_module_from_stack = _module_of_frame
