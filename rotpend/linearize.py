"""State-space linearisation of the pendulum at a static equilibrium.

At an equilibrium (q*, theta*) from :meth:`rotpend.model.Model.equilibria` the system is
at rest, so every velocity-quadratic term (h, Adot_xd) has zero first variation and the
linearised equations of the embedded formulation (eta_A eliminated, see
:mod:`rotpend.dynamics`) are::

    M_r dz_dd + C_r dz_d + K_r dz = B_r du,

with the reduced mass matrix M_r = S^T D S (S the null-space basis of the constraint
gradient A: columns e_j - (A_j / A_eta) e_eta for each q_j, plus e_theta for the driven
hub; D from the scene's ``dynamics`` kernel at rest), the damping C_r = S^T Rdamp S =
diag(c_q, .., c_q[, c_theta]) (paper eq:dynamics) and the stiffness K_r = the Hessian of
the reduced potential V(q, theta) = U(q, eta_A(q), theta) (model-notes item 6):

* V_qq       = Z^T (H_U - lambda H_F) Z        (rotpend.statics_core.reduced, exact)
* V_q,theta  = dG_q/dtheta - (dG_eta/dtheta / A_eta) A_q   (statics_core.reduced)
* V_theta,theta = U_theta,theta = G_theta(q*, eta_A*, theta* + pi/2): the gravitational
  energy of tip and beam is a pure first harmonic a cos(theta) - b sin(theta) and the
  elastic energy does not depend on theta, so U_theta(theta + pi/2) = U_theta,theta(theta)
  exactly (the driven ``dynamics`` kernel's G[theta] at the rotated angle).

Hubs:

``"driven"``      state (q_1..q_n, theta, q_1_dot..q_n_dot, theta_dot), input the torque
                  deviation du = tau - tau* (tau* = hold torque G_theta at the equilibrium).
``"prescribed"``  state (q, q_dot), inputs (theta_ddot, theta - theta*): the q rows
                  M_qq q_dd + c_q q_d + V_qq dq = -m_q,theta theta_dd - V_q,theta dtheta,
                  m_q,theta = S_q^T D[:, theta] (the inertial coupling). ``B[:, :1]`` is
                  the pure hub-acceleration input.
``"locked"``      state (q, q_dot), no input (the same A as "prescribed").

Both an analytic form (above) and central finite differences of the nonlinear
embedded right-hand side (:func:`rotpend.dynamics.rhs_embedded`) are provided; the
tests check they agree to 1e-6.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from . import dynamics as dyn
from .scenes import evaluate_kernel

__all__ = ["Linearization", "linearize", "HUBS"]

HUBS = ("driven", "prescribed", "locked")


@dataclass
class Linearization:
    """x_dot = A x + B u, y = C x + D u at an equilibrium.

    Attributes
    ----------
    A, B, C, D : ndarray
        State-space matrices (C = identity, D = zeros).
    eigenvalues : ndarray (complex)
        Eigenvalues of A [1/s], sorted by natural frequency.
    natural_frequencies : ndarray
        |lambda| / (2 pi) [Hz].
    damped_frequencies : ndarray
        |Im lambda| / (2 pi) [Hz].
    damping_ratios : ndarray
        -Re(lambda) / |lambda| (NaN for lambda = 0); negative: unstable.
    state_names, input_names : tuple of str
    hub, method : str
    equilibrium : Equilibrium
    mass, damping, stiffness : ndarray
        Reduced M_r [kg m^2 ...], C_r, K_r [J] in the reduced coordinates
        (q[, theta]).
    hold_torque : float
        tau* [N m], the torque that holds the equilibrium (driven hub).
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    eigenvalues: np.ndarray
    natural_frequencies: np.ndarray
    damped_frequencies: np.ndarray
    damping_ratios: np.ndarray
    state_names: tuple
    input_names: tuple
    hub: str
    method: str
    equilibrium: object = None
    mass: np.ndarray = None
    damping: np.ndarray = None
    stiffness: np.ndarray = None
    hold_torque: float = 0.0
    extra: dict = field(default_factory=dict)

    @property
    def stable(self) -> bool:
        """All eigenvalues in the open left half plane."""
        return bool(np.all(self.eigenvalues.real < 0))


def _eig(A):
    lam = np.linalg.eigvals(A)
    wn = np.abs(lam)
    order = np.lexsort((lam.imag, wn))
    lam = lam[order]
    wn = wn[order]
    with np.errstate(invalid="ignore", divide="ignore"):
        zeta = np.where(wn > 0, -lam.real / np.where(wn > 0, wn, 1.0), np.nan)
    return lam, wn / (2 * math.pi), np.abs(lam.imag) / (2 * math.pi), zeta


def _check_eq(model, equilibrium):
    from .model import Equilibrium, Model
    if not isinstance(model, Model):
        raise ValueError(f"model must be a rotpend.model.Model, got {type(model).__name__}")
    if not isinstance(equilibrium, Equilibrium):
        raise ValueError("equilibrium must be a rotpend.model.Equilibrium (from "
                         f"model.equilibria(theta)), got {type(equilibrium).__name__}")
    q = np.atleast_1d(np.asarray(equilibrium.q, dtype=float))
    if q.shape != (model.modes,):
        raise ValueError(f"equilibrium.q must have {model.modes} entries, got {q.shape}")
    red = model.reduced(q, equilibrium.theta)
    scale = model._energy_scale()
    if np.max(np.abs(red["dV"])) > 1e-8 * scale:
        raise ValueError("equilibrium is not an equilibrium of this model: "
                         f"max |dV/dq| = {np.max(np.abs(red['dV'])):.3g} J")
    return q, float(equilibrium.theta), red


def _kernel_at(model, hub, name, x):
    mod = dyn.load_scene(hub, model.modes, model.beam_gravity)
    return evaluate_kernel(mod, name, x, np.zeros(len(x)), model._par(x[-1]), model._code,
                           model._bpar, model.nodes)


def _analytic(model, hub, q, th, red):
    n = model.modes
    p = model.params
    eA = red["eta_A"]
    Vqq = red["H"]
    Vqt = red["dV_dtheta"]
    if hub == "driven":
        x = np.r_[q, eA, th]
        d = _kernel_at(model, "driven", "dynamics", x)
        D = np.array([[d[f"D[{i},{j}]"] for j in range(n + 2)] for i in range(n + 2)])
        A = np.array([d[f"A[{i}]"] for i in range(n + 1)])
        S = np.zeros((n + 2, n + 1))
        S[:n, :n] = np.eye(n)
        S[n, :n] = -A[:n] / A[n]
        S[n + 1, n] = 1.0
        Mr = S.T @ D @ S
        Vtt = _kernel_at(model, "driven", "dynamics", np.r_[q, eA, th + math.pi / 2])[
            f"G[{n + 1}]"]
        K = np.zeros((n + 1, n + 1))
        K[:n, :n] = Vqq
        K[:n, n] = Vqt
        K[n, :n] = Vqt
        K[n, n] = Vtt
        C = np.diag(np.r_[np.full(n, p.c_q), p.c_theta])
        Minv = np.linalg.inv(Mr)
        m = n + 1
        Am = np.zeros((2 * m, 2 * m))
        Am[:m, m:] = np.eye(m)
        Am[m:, :m] = -Minv @ K
        Am[m:, m:] = -Minv @ C
        Bm = np.zeros((2 * m, 1))
        Bm[m:, 0] = Minv[:, n]
        return Am, Bm, Mr, C, K
    x = np.r_[q, eA, th]
    d = _kernel_at(model, "prescribed", "dynamics", x)
    D = np.array([[d[f"D[{i},{j}]"] for j in range(n + 2)] for i in range(n + 1)])
    A = np.array([d[f"A[{i}]"] for i in range(n + 1)])
    z = -A[:n] / A[n]
    S = np.zeros((n + 1, n))
    S[:n, :n] = np.eye(n)
    S[n, :] = z
    Mr = S.T @ D[:, :n + 1] @ S
    mqt = S.T @ D[:, n + 1]
    C = np.eye(n) * p.c_q
    Minv = np.linalg.inv(Mr)
    Am = np.zeros((2 * n, 2 * n))
    Am[:n, n:] = np.eye(n)
    Am[n:, :n] = -Minv @ Vqq
    Am[n:, n:] = -Minv @ C
    Bm = np.zeros((2 * n, 2))
    Bm[n:, 0] = -Minv @ mqt
    Bm[n:, 1] = -Minv @ Vqt
    return Am, Bm, Mr, C, Vqq


def _fd(model, hub, q, th, red, step):
    """Central differences of the embedded nonlinear right-hand side."""
    n = model.modes
    p = model.params
    if hub == "driven":
        st = dyn._setup(model, dyn.KIND_DRIVEN, dyn.FORM_EMBEDDED)
        ctx = st.new_ctx(prof=dyn.TORQUE_EXTERNAL)
        tau0 = red["hold_torque"]
        m = n + 1
        y0 = np.zeros(st.ny)
        y0[:n] = q
        y0[n] = th
        uscale = max(abs(tau0), p.M * p.g * p.L, 1e-300)

        def f(y, u):
            ctx[dyn.H_PP] = tau0 + u[0]
            out = np.empty(st.ny)
            st.rhs(st.ka, st.kb, 0.0, y, ctx, out)
            return out[:2 * m]
        nu = 1
        uscales = [uscale]
    else:
        st = dyn._setup(model, dyn.KIND_PRESCRIBED, dyn.FORM_EMBEDDED)
        ctx = st.new_ctx(prof=dyn.PROF_EXTERNAL)
        m = n
        y0 = np.zeros(st.ny)
        y0[:n] = q

        def f(y, u):
            ctx[dyn.H_PP:dyn.H_PP + 3] = (th + u[1], 0.0, u[0])
            out = np.empty(st.ny)
            st.rhs(st.ka, st.kb, 0.0, y, ctx, out)
            return out[:2 * m]
        nu = 2
        uscales = [1.0, 1.0]
    f0 = f(y0, np.zeros(nu))
    A = np.zeros((2 * m, 2 * m))
    for j in range(2 * m):
        h = step * max(1.0, abs(y0[j]))
        yp = y0.copy()
        ym = y0.copy()
        yp[j] += h
        ym[j] -= h
        A[:, j] = (f(yp, np.zeros(nu)) - f(ym, np.zeros(nu))) / (2 * h)
    B = np.zeros((2 * m, nu))
    for j in range(nu):
        h = step * uscales[j]
        up = np.zeros(nu)
        up[j] = h
        B[:, j] = (f(y0, up) - f(y0, -up)) / (2 * h)
    return A, B, np.max(np.abs(f0))


def linearize(model, equilibrium, hub="driven", method="analytic", step=1e-6):
    """Linearise the dynamics at a static equilibrium.

    Parameters
    ----------
    model : rotpend.model.Model
    equilibrium : rotpend.model.Equilibrium
        From ``model.equilibria(theta)``.
    hub : {"driven", "prescribed", "locked"}
        Which hub model (module docstring for the states and inputs).
    method : {"analytic", "fd"}
        Reduced mass matrix and reduced Hessian (analytic), or central finite
        differences of the nonlinear embedded right-hand side with relative step
        ``step``.
    step : float
        Finite-difference step (relative, in (0, 1e-2]).

    Returns
    -------
    Linearization
    """
    if hub not in HUBS:
        raise ValueError(f"hub must be one of {list(HUBS)}, got {hub!r}")
    if method not in ("analytic", "fd"):
        raise ValueError(f"method must be 'analytic' or 'fd', got {method!r}")
    from .params import check_real
    step = check_real("step", step, low=0.0, high=1e-2, low_open=True)
    q, th, red = _check_eq(model, equilibrium)
    n = model.modes
    kind = "prescribed" if hub == "locked" else hub
    if kind == "driven" and not (model.params.J > 0 or model.params.M > 0
                                 or model.params.rho > 0):
        raise ValueError("the driven hub needs inertia: J, M or rho must be > 0")
    extra = {}
    Mr = Cr = Kr = None
    if method == "analytic":
        A, B, Mr, Cr, Kr = _analytic(model, kind, q, th, red)
    else:
        A, B, res = _fd(model, kind, q, th, red, step)
        extra["rhs_residual_at_equilibrium"] = res
    qn = [f"q{i + 1}" for i in range(n)]
    qdn = [f"q{i + 1}_dot" for i in range(n)]
    if kind == "driven":
        names = tuple(qn + ["theta"] + qdn + ["theta_dot"])
        inputs = ("tau",)
    else:
        names = tuple(qn + qdn)
        inputs = ("theta_ddot", "theta")
    if hub == "locked":
        B = B[:, :0]
        inputs = ()
    lam, fn, fd_, zeta = _eig(A)
    return Linearization(
        A=A, B=B, C=np.eye(A.shape[0]), D=np.zeros((A.shape[0], B.shape[1])),
        eigenvalues=lam, natural_frequencies=fn, damped_frequencies=fd_,
        damping_ratios=zeta, state_names=names, input_names=inputs, hub=hub,
        method=method, equilibrium=equilibrium, mass=Mr, damping=Cr, stiffness=Kr,
        hold_torque=float(red["hold_torque"]), extra=extra)
