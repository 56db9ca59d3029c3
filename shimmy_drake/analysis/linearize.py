"""Linearization of a front axle diagram with Drake (thesis eq. 4.22: dx/dt = A x)."""

import numpy as np
from pydrake.systems.framework import Context, InputPortSelection, OutputPortSelection
from pydrake.systems.primitives import Linearize

from shimmy_drake.diagrams import FrontAxleModel


def state_matrix(model: FrontAxleModel, context: Context | None = None) -> np.ndarray:
    """The state matrix A about the state in ``context`` (default: zero state, as built).

    Rows and columns follow ``model.state_names``. Drake converts the diagram to AutoDiffXd
    and differentiates it: no matrix is derived by hand.
    """
    if context is None:
        context = model.create_context()
    linear = Linearize(
        model.diagram, context,
        input_port_index=InputPortSelection.kNoInput,
        output_port_index=OutputPortSelection.kNoOutput,
    )
    return np.array(linear.A())
