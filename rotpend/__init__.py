"""rotpend: a post-buckled ultra-flexible inverted pendulum on a rotating hub.

SymPy derives the constrained Lagrange equations from the energies (derive/), prints
them as Numba kernels (generated/, installed as rotpend.generated), and this runtime
uses them for equilibria, folds, continuation and dynamics. Angles are radians and
all quantities SI throughout the API.
"""
from .params import ModelAssumptionWarning, Params

__all__ = ["Params", "ModelAssumptionWarning"]
__version__ = "0.1.0"
