"""shimmy-drake: shimmy stability of steered wheels with dynamic tyre models, on Drake.

The thesis symbols and equation numbers in the docstrings refer to J.W.L.H. Maas, "A
Comparison of Dynamic Tyre Models for Vehicle Shimmy Stability Analysis", MSc thesis,
TU Eindhoven, 2009.
"""

from shimmy_drake.analysis.linearize import state_matrix
from shimmy_drake.analysis.modes import ModalAnalysis, Mode, modal_analysis
from shimmy_drake.analysis.sweep import critical_speeds, modes_at, speed_sweep
from shimmy_drake.diagrams import FrontAxleModel, build_front_axle
from shimmy_drake.errors import ShimmyError
from shimmy_drake.parameters import System, load_system, with_values

__version__ = "0.1.0"

__all__ = [
    "FrontAxleModel", "ModalAnalysis", "Mode", "ShimmyError", "System", "build_front_axle",
    "critical_speeds", "load_system", "modal_analysis", "modes_at", "speed_sweep",
    "state_matrix", "with_values",
]
