"""rotpend: a post-buckled ultra-flexible inverted pendulum on a rotating hub.

SymPy derives the constrained Lagrange equations from the energies (derive/), prints
them as Numba kernels (generated/, installed as rotpend.generated), and this runtime
uses them for equilibria, folds, continuation and dynamics. Angles are radians and
all quantities SI throughout the API.

>>> from rotpend import paper_model
>>> m = paper_model()
>>> [e.stable for e in m.equilibria(0.0)]
[True, False, True]
"""
from . import config, elastica, sweep
from .model import Equilibrium, Fold, Model, SCurve
from .paper import reproduce
from .sweep import SweepResult
from .params import ModelAssumptionWarning, Params
from .presets import calibrate, paper_model, paper_params

__all__ = ["Params", "ModelAssumptionWarning", "Model", "Equilibrium", "Fold", "SCurve",
           "elastica", "paper_model", "paper_params", "calibrate", "Prescribed", "Driven",
           "SimulationResult", "sweep", "SweepResult", "reproduce", "config"]
__version__ = "0.1.0"

_DYNAMICS = ("Driven", "Prescribed", "SimulationResult")


def __getattr__(name):
    # The dynamics module compiles its Numba functions on import (a cold cache costs
    # ~25 s); import it only when a dynamics name is used (PEP 562).
    if name in _DYNAMICS:
        from . import dynamics
        return getattr(dynamics, name)
    raise AttributeError(f"module 'rotpend' has no attribute {name!r}")
