"""The energies and the constraint of the rotating-hub pendulum, declared symbolically.

Everything here is SymPy and is used only by the generator (never at run time).

Sources
-------
* Kinetic energy T = T_A + T_h + T_p, potential U = U_A + U_p^e + U_p^g and the length
  constraint F: the paper's section "System Energy" and eq. (eq:lengthconst).
* Kinematics (model-notes, "State, frame and energies"): a beam point sits at
  (R + eta) e_n + zeta e_t with e_n = (sin th, cos th), e_t = (cos th, -sin th); its
  velocity is (eta_dot - zeta th_dot) e_n + ((R + eta) th_dot + zeta_dot) e_t.
* ASSUMPTION_INTERIOR_ETA_FIXED (the paper's, named here on purpose): interior beam
  points have no radial velocity (eta_dot = 0 at fixed eta, zeta_dot = sum phi_i q_i_dot);
  only the tip carries eta_A_dot, so v_A = (eta_A_dot - zeta_A th_dot) e_n +
  ((R + eta_A) th_dot + sum phi_i(eta_A) q_i_dot + zeta'(eta_A) eta_A_dot) e_t.
  This is what reproduces the appendix's D and C; it is not the only possible choice.
* Arc element dl = w d eta, w = sqrt(1 + zeta'^2): the beam's kinetic energy, its
  weight and its length are integrals over eta in [0, eta_A] weighted by w.
* Bending energy in eta form: U_e = EI/2 int_0^eta_A zeta''^2 / w^5 d eta
  (curvature zeta'' / w^3 times ds = w d eta).
* rho is mass per unit length [kg/m] (model-notes).

The mode shapes phi_i are abstract functions of eta; integrals over [0, eta_A] stay
SymPy ``Integral`` objects, so that differentiating with respect to eta_A applies the
Leibniz rule and the tip terms of the appendix come out of the derivation.
"""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

ASSUMPTION_INTERIOR_ETA_FIXED = (
    "interior beam points have no radial velocity; only the tip carries eta_A_dot"
)

# Parameter vector layout shared by every generated module (par[i] in the kernels).
PARAMS = ("M", "EI", "rho", "g", "R", "J", "L", "theta")


@dataclass
class Symbols:
    """The symbols of an n-mode model."""

    n: int
    eta: sp.Symbol                 # integration variable (radial coordinate) [m]
    q: list                        # modal amplitudes q_1..q_n
    qd: list
    eA: sp.Symbol                  # tip radial coordinate eta_A [m]
    eAd: sp.Symbol
    th: sp.Symbol                  # hub angle theta [rad]
    thd: sp.Symbol
    par: dict                      # name -> Symbol, in PARAMS order
    phi: list                      # abstract mode-shape functions phi_i(.)


def make_symbols(n: int) -> Symbols:
    """Declare the symbols for ``n`` modes (all real)."""
    eta = sp.Symbol("eta", real=True)
    q = [sp.Symbol(f"q{i}", real=True) for i in range(n)]
    qd = [sp.Symbol(f"qd{i}", real=True) for i in range(n)]
    par = {name: sp.Symbol(name, real=True) for name in PARAMS}
    phi = [sp.Function(f"phi{i}", real=True) for i in range(n)]
    return Symbols(
        n=n, eta=eta, q=q, qd=qd,
        eA=sp.Symbol("eA", real=True), eAd=sp.Symbol("eAd", real=True),
        th=par["theta"], thd=sp.Symbol("thd", real=True),
        par=par, phi=phi,
    )


def _field(S: Symbols, at):
    """zeta, zeta', zeta'', and sum phi_i q_i_dot at the point ``at`` (eta or eta_A)."""
    e = S.eta
    if at is S.eta:
        ph = [f(e) for f in S.phi]
        dph = [sp.Derivative(f(e), e) for f in S.phi]
        ddph = [sp.Derivative(f(e), (e, 2)) for f in S.phi]
    else:  # values at the tip: phi_i(eta_A) and Subs(d phi_i/d eta, eta, eta_A)
        ph = [f(at) for f in S.phi]
        dph = [sp.Subs(sp.Derivative(f(e), e), e, at) for f in S.phi]
        ddph = [sp.Subs(sp.Derivative(f(e), (e, 2)), e, at) for f in S.phi]
    z = sum(p * qi for p, qi in zip(ph, S.q))
    zp = sum(p * qi for p, qi in zip(dph, S.q))
    zpp = sum(p * qi for p, qi in zip(ddph, S.q))
    zdot = sum(p * qi for p, qi in zip(ph, S.qd))
    return z, zp, zpp, zdot


def energies(S: Symbols, beam_gravity: bool):
    """Return (T, U, F): kinetic energy, potential energy, length constraint.

    Parameters
    ----------
    S : Symbols
    beam_gravity : bool
        Include the beam's own weight U_p^g (the paper's text has it; its appendix
        omits it -- model-notes correction 3).
    """
    P = S.par
    M, EI, rho, g, R, J, L = (P[k] for k in ("M", "EI", "rho", "g", "R", "J", "L"))
    e, eA, th, thd, eAd = S.eta, S.eA, S.th, S.thd, S.eAd
    z, zp, zpp, zdot = _field(S, e)
    w = sp.sqrt(1 + zp**2)

    # Beam kinetic energy (interior eta fixed, see ASSUMPTION_INTERIOR_ETA_FIXED).
    T_p = sp.Integral(rho / 2 * w * ((z * thd) ** 2 + ((R + e) * thd + zdot) ** 2), (e, 0, eA))
    # Tip mass.
    zA, zpA, _, zdotA = _field(S, eA)
    v_n = eAd - zA * thd
    v_t = (R + eA) * thd + zdotA + zpA * eAd
    T_A = M / 2 * (v_n**2 + v_t**2)
    # Hub.
    T_h = J / 2 * thd**2
    T = T_A + T_h + T_p

    U_A = M * g * ((R + eA) * sp.cos(th) - zA * sp.sin(th))
    U_e = sp.Integral(EI / 2 * zpp**2 / w**5, (e, 0, eA))
    U = U_A + U_e
    if beam_gravity:
        U = U + sp.Integral(rho * g * ((R + e) * sp.cos(th) - z * sp.sin(th)) * w, (e, 0, eA))

    F = sp.Integral(w, (e, 0, eA)) - L
    return T, U, F
