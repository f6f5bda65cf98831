"""Which generated module serves which scene, and loading it (runtime side).

The generated modules live in the subpackage ``rotpend.generated`` (source folder
``generated/``), one per scene, named ``{hub}_n{modes}_{bg|nobg}``.
"""
from __future__ import annotations

import importlib

from .generated import SCENES
from .staleness import check_module

__all__ = ["scene_name", "load_scene", "available_modes"]


def scene_name(hub: str, modes: int, beam_gravity: bool) -> str:
    return f"{hub}_n{modes}_{'bg' if beam_gravity else 'nobg'}"


def available_modes(hub: str, beam_gravity: bool = False) -> tuple:
    """Mode counts that have a generated module for this hub kind."""
    return tuple(sorted(v["modes"] for v in SCENES.values()
                        if v["hub"] == hub and v["beam_gravity"] == bool(beam_gravity)))


def load_scene(hub: str, modes: int, beam_gravity: bool = False):
    """Import the generated module of a scene.

    Raises
    ------
    ValueError
        When no module was generated for it (the message lists what exists).
    """
    name = scene_name(hub, modes, beam_gravity)
    if name not in SCENES:
        avail = available_modes(hub, beam_gravity)
        raise ValueError(
            f"modes={modes} has no generated {hub!r} module "
            f"(beam_gravity={bool(beam_gravity)}); available modes: {list(avail)}. "
            "Add the scene to derive/scenes.py and run `make regenerate`.")
    mod = importlib.import_module(f"rotpend.generated.{name}")
    check_module(mod)
    return mod


def evaluate_kernel(mod, name, x, xd, par, code, bpar, nodes):
    """Call one generated kernel from Python and return its outputs by label.

    A convenience for inspection and tests (the hot paths call kernels from Numba).

    Parameters
    ----------
    mod : module
        A generated module (``load_scene``).
    name : str
        Kernel name, one of ``mod.KERNELS``.
    x, xd : array_like
        Coordinates and velocities (layout ``mod.COORDINATES``; SI).
    par : array_like (8,)
        (M, EI, rho, g, R, J, L, theta), SI.
    code, bpar : int, ndarray
        Basis (rotpend.modes.basis_parameters).
    nodes : int
        Gauss-Legendre nodes.

    Returns
    -------
    dict
        label -> value, in the order of ``mod.OUTPUTS[name]``.
    """
    import numpy as np

    from .core import gauss_legendre
    from .modes import eval_modes

    if name not in mod.KERNELS:
        raise ValueError(f"kernel must be one of {sorted(mod.KERNELS)}, got {name!r}")
    n = mod.SCENE["modes"]
    x = np.ascontiguousarray(x, dtype=np.float64)
    xd = np.ascontiguousarray(xd, dtype=np.float64)
    par = np.ascontiguousarray(par, dtype=np.float64)
    bpar = np.ascontiguousarray(bpar, dtype=np.float64)
    eA = x[n]
    xi, wi = gauss_legendre(nodes)
    eta = np.ascontiguousarray(0.5 * eA * (1 + xi))
    wts = np.ascontiguousarray(0.5 * eA * wi)
    B = np.empty((3, nodes, n))
    eval_modes(code, bpar, par[6], n, eta, B)
    tip3 = np.empty((4, 1, n))
    eval_modes(code, bpar, par[6], n, np.array([eA]), tip3)
    out = np.empty(len(mod.OUTPUTS[name]))
    mod.KERNELS[name](x, xd, par, eta, wts, B, np.ascontiguousarray(tip3[:, 0, :]), out)
    return dict(zip(mod.OUTPUTS[name], out))
