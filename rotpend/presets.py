"""The paper's parameter choices, and calibration of the unknown cross-section.

Table 1 of the paper gives M = 0.04 kg, L = 0.315 m, R = 0.03 m, E = 130 GPa,
density 8400 kg/m^3 and C_q = 0.000134; it does not give the strip's cross-section.
Assumptions of this preset (stated wherever results are reported):

* strip width b = 12.7 mm (a common BeCu strip width; an assumption);
* thickness t calibrated so that the one-mode critical hub angle equals the paper's
  theta_0,sim = 2.03 deg (model-notes, "Missing or ambiguous"); this gives
  t ~ 0.464 mm, EI ~ 0.01375 N m^2, M / M_cr ~ 1.147;
* the buckling basis 1 - cos(pi eta / (2L)) (the kbar -> pi/2, beta -> 0 limit of
  the paper's eq:modeshape; the straight beam above the first critical load has no real
  first frequency, so the axially loaded vibration mode is not available), one mode;
* beam gravity off, as in the paper's appendix (model-notes correction 3: the beam weighs
  about 0.39 M, and its weight changes the tip deflection by 20-30 %);
* hub inertia J and hub damping c_theta are not given: J = 0, c_theta = 0.
"""
from __future__ import annotations

import math

from .params import Params, check_real

__all__ = ["PAPER", "paper_params", "paper_model", "calibrate", "PAPER_THETA0_DEG"]

PAPER = {
    "M": 0.04, "L": 0.315, "R": 0.03, "E": 130e9, "density": 8400.0, "c_q": 0.000134,
    "width": 0.0127,  # assumption
}
PAPER_THETA0_DEG = 2.03       # theta_0,sim (one mode)
PAPER_THETA0_EXP_DEG = 2.36   # theta_0,exp (experiment)
EXPERIMENT_ANGLES_DEG = (-3, -2.54, -2.36, -2.18, -2, -1, 0, 1, 2, 2.18, 2.36, 2.54, 3)


def _strip(thickness, width=PAPER["width"], **kw):
    args = dict(E=PAPER["E"], density=PAPER["density"], L=PAPER["L"], R=PAPER["R"],
                M=PAPER["M"], c_q=PAPER["c_q"])
    args.update(kw)
    return Params.from_strip(width=width, thickness=thickness, **args)


def calibrate(theta0, free="thickness", *, base=None, basis="buckling", modes=1, nodes=64,
              width=PAPER["width"], beam_gravity=False, xtol=1e-15):
    """Fit one unknown parameter so that the model's critical hub angle equals theta0.

    Parameters
    ----------
    theta0 : float
        Target critical hub angle [rad], in (0, 1.2].
    free : {"thickness", "EI"}
        The parameter fitted: the strip thickness (with ``width``, E and density as in the
        paper, so rho follows) or the bending stiffness EI directly (rho kept from
        ``base``).
    base : Params, optional
        Parameters of the fit for the other quantities (default: the paper's Table 1
        with the assumed width; needed for ``free="EI"``).
    basis, modes, nodes, beam_gravity
        The model whose theta_0 is fitted.
    width : float
        Strip width [m] for ``free="thickness"``.

    Returns
    -------
    Params
        The calibrated parameters (``strip`` records the thickness when fitted).
    """
    from scipy.optimize import brentq

    from .model import Model

    theta0 = check_real("theta0", theta0, low=0.0, high=1.2, low_open=True)
    if free not in ("thickness", "EI"):
        raise ValueError(f"free must be 'thickness' or 'EI', got {free!r}")
    if base is None:
        base = paper_params() if width == PAPER["width"] else _strip(PAPER_THICKNESS, width=width)
    g, M, L = base.g, base.M, base.L

    def params_for_ratio(r):
        EI = M * g * 4 * L**2 / (math.pi**2 * r)
        if free == "EI":
            return base.replace(EI=EI)
        E = base.strip["E"] if base.strip else PAPER["E"]
        dens = base.strip["density"] if base.strip else PAPER["density"]
        t = (12 * EI / (E * width)) ** (1 / 3)
        return Params.from_strip(width=width, thickness=t, E=E, density=dens, L=L, R=base.R,
                                 M=M, g=g, J=base.J, c_q=base.c_q, c_theta=base.c_theta)

    def f(r):
        m = Model(params_for_ratio(r), basis=basis, modes=modes, nodes=nodes,
                  beam_gravity=beam_gravity)
        return m.critical_angle() - theta0

    lo, hi = 1.0 + 1e-6, 8.9
    flo, fhi = f(lo), f(hi)
    if flo * fhi > 0:
        raise ValueError(f"theta0 = {math.degrees(theta0):.4g} deg is outside what loads "
                         f"M/M_cr in [1, 8.9] give ({math.degrees(flo + theta0):.3g} .. "
                         f"{math.degrees(fhi + theta0):.3g} deg)")
    r = brentq(f, lo, hi, xtol=xtol * 10, rtol=1e-14)
    return params_for_ratio(r)


def paper_params() -> Params:
    """The paper preset's parameters (Table 1 + the calibrated thickness, see module doc).

    The thickness is calibrated once (to theta_0 = 2.03 deg at 64 nodes) and stored here;
    ``tests/test_presets.py`` re-runs the calibration and checks the stored value.
    """
    return _strip(PAPER_THICKNESS)


def paper_model(nodes=None, accuracy="default", **kw):
    """The paper's model: paper_params(), buckling basis, one mode, beam gravity off.

    ``accuracy="default"`` means 16 Gauss-Legendre nodes: theta_0 is converged there to
    1e-12 deg (the calibration itself used 64; see docs/accuracy-speed.md).
    """
    from .model import Model

    kw.setdefault("basis", "buckling")
    kw.setdefault("modes", 1)
    kw.setdefault("beam_gravity", False)
    return Model(paper_params(), nodes=nodes, accuracy=accuracy, **kw)


# calibrate(math.radians(2.03)) -> thickness [m] (reproduce: tests/test_presets.py)
PAPER_THICKNESS = 4.6411507704827604e-4
