"""Dynamics of the pendulum: locked, prescribed and torque-driven hub.

Equations of motion (paper, eq:dynamics; model-notes "State, frame and energies")::

    D(x) x_dd + h(x, xd) + Rdamp xd + G(x) = B tau + lambda A(x),
    F(x) = 0,   A . xd = 0,   A . x_dd = -Adot_xd,

with x = (q_1..q_n, eta_A[, theta]), A = (A_q, A_eta, 0) = dF/dx, Rdamp = diag(c_q (each
q row), 0 (eta_A row), c_theta (theta row)), B = e_theta. ``h`` collects the velocity
terms (the paper's C(x, xd) xd). D, h, G, F, A and Adot_xd come from the generated
kernels of one scene per hub kind (``load_scene("locked" | "prescribed" | "driven", n,
beam_gravity)``; their output layouts are the modules' ``OUTPUTS``):

``locked``      x = (q, eta_A); theta = par[7] is a constant; no theta row, no J.
``prescribed``  x = (q, eta_A, theta) with theta(t) an input: the state rows only; the
                ``torque`` kernel gives the theta row, from which the hub torque
                tau = D_theta . x_dd + h_theta + G_theta + c_theta theta_dot is reported.
``driven``      x = (q, eta_A, theta), theta a state and tau an input, all rows.

Two formulations of the constraint (both in Numba; see docs/dynamics.md):

``"embedded"``   eta_A eliminated. States (q[, theta], qd[, theta_dot]); eta_A(q) solves
                 F = 0 (Newton on a local increment rule, see :func:`_eta_local`, from
                 the first-order predictor eta_A + (d eta_A / dq) . dq of the previous
                 call; safeguarded full Newton as fallback), eta_A_d =
                 -A_q . qd / A_eta. With the null-space basis S of A (columns e_j - (A_j /
                 A_eta) e_eta for each q_j, plus e_theta for the driven hub) and
                 x_dd = S u + s, s = -Adot_xd / A_eta e_eta, the multiplier drops out:
                 S^T D S u = S^T (B tau - h - Rdamp xd - G - D s). The constraint holds
                 to the Newton tolerance (4e-15 L) at every evaluation: no drift.
``"multiplier"`` States (q, eta_A[, theta], qd, eta_A_d[, theta_dot]); the index-1 KKT
                 system [[D, -A], [A^T, 0]] [x_dd; lambda] = [B tau - h - Rdamp xd - G;
                 -Adot_xd] is solved at every evaluation; after each accepted step the
                 state is projected back onto F = 0 (Newton on eta_A) and A . xd = 0
                 (eta_A_d = -A_q . qd / A_eta), through the integrator's post-step hook.
                 The default with the Numba integrator (faster; see
                 ``DEFAULT_FORMULATION``); "embedded" is the default with scipy.

Energy: ``energy`` = T + U (the scene's ``energy`` kernel); the state is augmented with
the dissipated energy W_d = int (c_q |qd|^2 + c_theta theta_dot^2) dt and, for a moving
hub, the input work W = int tau theta_dot dt, so that E(t) + W_d(t) - W(t) = E(0)
exactly for the exact solution (d(T + U)/dt = xd . (D x_dd + h + G), with A . xd = 0).

Header slots 8..23 of the context (rotpend.core, ``H_HUB0``) hold the hub kind, the
formulation, the hub profile or torque law and its parameters, the workspace offset
and the event data; a private workspace is appended after the context proper.
"""
from __future__ import annotations

import math
import numbers
import weakref
from collections import namedtuple

import numpy as np
from numba import boolean, float64, int64, njit, prange, types, void
from scipy.optimize import OptimizeResult

from . import integrate as _ig
from .core import (
    HDR,
    H_CQ,
    H_CTH,
    H_CODE,
    H_EWARM,
    H_HUB0,
    H_HUB1,
    H_N,
    H_NOUT,
    P_L,
    P_THETA,
    fill_nodes,
    geometry,
    make_ctx,
    newton_eta,
)
from .linalg import solve_inplace
from .modes import eval_modes
from .nbtypes import (
    A1,
    A2,
    EVENT_SIG,
    POST_SIG,
    RHS_SIG,
    EventType,
    KernelType,
    PostType,
    RhsType,
)
from .params import check_real
from .scenes import load_scene

__all__ = [
    "Prescribed",
    "Driven",
    "HubState",
    "simulate",
    "simulate_many",
    "basins",
    "SimulationResult",
    "ManyResult",
    "BasinMap",
    "METHODS",
    "FORMULATIONS",
    "DEFAULT_FORMULATION",
]

METHODS = ("DOP853", "RK45", "scipy-DOP853", "scipy-RK45", "scipy-Radau", "scipy-BDF")
FORMULATIONS = ("embedded", "multiplier")
#: Default formulation with the Numba integrator. The benchmark
#: (benchmarks/bench_dynamics.py, docs/dynamics.md) measures both: on the paper's case
#: the multiplier form is about 1.6x faster per run (one full-node kernel evaluation per
#: right-hand side instead of a constraint solve plus the evaluation), equally accurate,
#: and after the post-step projection its constraint residual is at rounding level.
DEFAULT_FORMULATION = "multiplier"
#: Default with the scipy methods: solve_ivp has no post-step hook, so the multiplier
#: form would drift there; the embedded form satisfies the constraint at every
#: evaluation.
DEFAULT_FORMULATION_SCIPY = "embedded"


def _default_formulation(formulation, method):
    if formulation is not None:
        return formulation
    if isinstance(method, str) and method.startswith("scipy-"):
        return DEFAULT_FORMULATION_SCIPY
    return DEFAULT_FORMULATION

# ----------------------------------------------------------------------------------
# Context layout: header slots H_HUB0..H_HUB1-1 (8..23) belong to this module
# ----------------------------------------------------------------------------------
H_KIND = H_HUB0 + 0    # hub kind: KIND_LOCKED / KIND_PRESCRIBED / KIND_DRIVEN
H_FORM = H_HUB0 + 1    # formulation: FORM_EMBEDDED / FORM_MULTIPLIER
H_PROF = H_HUB0 + 2    # hub profile (prescribed) or torque law (driven) code
H_PP = H_HUB0 + 3      # 6 profile / torque-law parameters (slots 11..16)
NPP = 6
H_WOFF = H_HUB0 + 9    # offset of the workspace appended to the context
H_OF = H_HUB0 + 10     # offset of F in kernel_a's output (the eta_A Newton kernel)
H_OA = H_HUB0 + 11     # offset of A[0] in kernel_a's output (A_eta = A[n])
H_Q1U = H_HUB0 + 12    # q_1 of the unstable equilibrium (switch event)
H_EBAR = H_HUB0 + 13   # barrier energy: U at the unstable equilibrium [J]
H_E0 = H_HUB0 + 14     # E(0) = T + U at t = 0 [J]
H_IW = H_HUB0 + 15     # index of the dissipated-energy state in y
assert H_IW < H_HUB1

KIND_LOCKED, KIND_PRESCRIBED, KIND_DRIVEN = 0, 1, 2
KIND_NAMES = ("locked", "prescribed", "driven")
FORM_EMBEDDED, FORM_MULTIPLIER = 0, 1

# hub profiles (prescribed) and torque laws (driven)
PROF_CONST, PROF_SINE, PROF_RAMP, PROF_SMOOTH, PROF_EXTERNAL = 0, 1, 2, 3, 9
TORQUE_CONST, TORQUE_PD, TORQUE_EXTERNAL = 0, 1, 9

# workspace layout (offsets from ctx[H_WOFF])
NXMAX = 8
W_X = 0                 # positions x (NXMAX)
W_XD = 8                # velocities xd
W_XDD = 16              # accelerations x_dd
W_QW = 24               # q at the last eta_A solve (predictor base)
W_GW = 32               # d eta_A / dq there (= -A_q / A_eta)
W_G = 40                # row right-hand sides (NXMAX)
W_RHS = 48              # linear system right-hand side (NXMAX + 1)
W_MAT = 57              # linear system matrix ((NXMAX + 1)^2 = 81)
W_TAU = 138             # hub torque of the last evaluation [N m]
W_LAM = 139             # Lagrange multiplier of the last evaluation [N]
W_HAVEW = 140           # 1 when W_QW / W_GW hold a valid predictor
W_NEWTON = 141          # number of full-node kernel evaluations spent on eta_A
W_ENODES = 142          # eta_A the main quadrature nodes belong to (<= 0: unknown)
W_EE = 143              # one-point scratch (tip position)
W_AQ = 144              # A(q, eta_A) from the local solve (n + 1 <= 7 entries)
W_NLOCAL = 151          # number of local-rule iterations (diagnostics)
NLOC = 8                # Gauss-Legendre points of the local increment rule
W_E8 = 152              # local nodes
W_WT8 = 160             # local weights
W_B8 = 168              # local mode shapes (3, NLOC, n <= 6): 144
W_TP = 312              # tip mode shapes (4, n): 24
W_OUT2 = 336            # second kernel output (torque kernel), then the local output
MAX_MODES = NXMAX - 2

ETA_RTOL = 4e-15        # |F| <= ETA_RTOL * L ends the eta_A Newton iteration
ETA_CHECK = 1e-13       # |F| allowed at the main nodes after a local solve (else Newton)
_GLX, _GLW = np.polynomial.legendre.leggauss(NLOC)

# per-point output layout of _outputs_many
O_EA, O_EAD, O_TH, O_THD, O_TIPX, O_TIPY, O_T, O_U, O_F, O_AXD, O_TAU, O_LAM = range(12)
NO = 12


# ----------------------------------------------------------------------------------
# Hub laws inside Numba
# ----------------------------------------------------------------------------------
@njit(cache=True)
def _hub_motion(ctx, t):
    """Prescribed hub angle, rate and acceleration at t: (theta [rad], theta_dot [rad/s],
    theta_ddot [rad/s^2]) from the profile code and parameters in the context."""
    code = int(ctx[H_PROF])
    p0 = ctx[H_PP]
    p1 = ctx[H_PP + 1]
    p2 = ctx[H_PP + 2]
    p3 = ctx[H_PP + 3]
    if code == PROF_CONST:
        return p0, 0.0, 0.0
    elif code == PROF_SINE:
        # theta0 + a sin(omega t + phase); p2 = omega = 2 pi f
        arg = p2 * t + p3
        s = math.sin(arg)
        return p0 + p1 * s, p1 * p2 * math.cos(arg), -p1 * p2 * p2 * s
    elif code == PROF_RAMP:
        return p0 + p1 * t, p1, 0.0
    elif code == PROF_SMOOTH:
        # theta0 -> theta1 over [t0, t0 + T] with the C3 septic 35s^4 - 84s^5 + 70s^6 - 20s^7
        d = p1 - p0
        s = (t - p2) / p3
        if s <= 0.0:
            return p0, 0.0, 0.0
        if s >= 1.0:
            return p1, 0.0, 0.0
        s2 = s * s
        u = 1.0 - s
        S = s2 * s2 * (35.0 - 84.0 * s + 70.0 * s2 - 20.0 * s2 * s)
        S1 = 140.0 * s2 * s * u * u * u
        S2 = 420.0 * s2 * u * u * (1.0 - 2.0 * s)
        return p0 + d * S, d * S1 / p3, d * S2 / (p3 * p3)
    else:  # PROF_EXTERNAL: values written by the Python caller
        return p0, p1, p2


@njit(cache=True)
def _hub_torque(ctx, t, th, thd):
    """Driven hub torque [N m] from the torque-law code and parameters in the context."""
    code = int(ctx[H_PROF])
    if code == TORQUE_PD:
        # tau0 + kp (theta_ref - theta) - kd theta_dot
        return ctx[H_PP + 3] + ctx[H_PP] * (ctx[H_PP + 2] - th) - ctx[H_PP + 1] * thd
    return ctx[H_PP]  # TORQUE_CONST, TORQUE_EXTERNAL


@njit(cache=True)
def _dyn_offsets(n, kind):
    """Layout of a scene's ``dynamics`` output: rows nr, columns nc and the offsets of
    h, G, F, A, Adot_xd (D is row major at 0)."""
    nr = n + 2 if kind == KIND_DRIVEN else n + 1
    nc = n + 1 if kind == KIND_LOCKED else n + 2
    oh = nr * nc
    oG = oh + nr
    oF = oG + nr
    oA = oF + 1
    oAd = oA + n + 1
    return nr, nc, oh, oG, oF, oA, oAd


@njit(cache=True, inline="always")
def _nodes(ctx, g, pt, eA):
    """Nodes and mode shapes for eA (rotpend.core.fill_nodes); records eA in the
    workspace (W_ENODES)."""
    fill_nodes(ctx, g, pt, eA)
    ctx[int(ctx[H_WOFF]) + W_ENODES] = eA


@njit(cache=True, inline="always")
def _kcall(kern, g, x, xd, out):
    """One kernel evaluation on the present nodes."""
    kern(x, xd, g[0], g[4], g[5], g[6], g[8], out)


@njit(cache=True)
def _eta_newton(kern, ctx, g, x, xd, pt, e0, oF, oA):
    """eta_A solving F(q, eta_A) = 0 for q = x[:n] (rotpend.core.newton_eta, tolerance
    |F| <= ETA_RTOL L), counting the kernel evaluations in the workspace (W_NEWTON) and
    recording the nodes' eta_A (W_ENODES). On return the nodes and the output (g[9])
    belong to the returned eta_A."""
    e, nev = newton_eta(kern, ctx, g, x, xd, pt, e0, oF, oA, ETA_RTOL)
    wo = int(ctx[H_WOFF])
    ctx[wo + W_NEWTON] += nev
    ctx[wo + W_ENODES] = e
    return e


@njit(cache=True)
def _eta_local(kern, ctx, g, x, xd, e_guess, oF, oA):
    """eta_A solving F(q, eta_A) = 0 without moving the main quadrature nodes.

    The main nodes belong to e_old = W_ENODES (the previous solve). With
    F(q, e) = F_N(q, e_old) + int_{e_old}^{e} w d eta, the first term is one kernel call
    on the present nodes and the increment an 8-point Gauss-Legendre rule on
    [e_old, e] evaluated by the *same* generated kernel (called with the local nodes,
    weights and mode shapes), so no formula is duplicated; Newton on e then costs 8
    mode-shape evaluations per iteration instead of N. The increment rule is exact to
    rounding for |e - e_old| up to several percent of L (checked: 1e-16 m). A(q, e)
    = A_N(q, e_old) + the increment of A (A_eta = w(e) from the tip) is left in the
    workspace at W_AQ (n + 1 values). Returns e, or -1.0 when it cannot (the caller then
    uses _eta_newton).
    """
    par, bpar, xi, wi, eta, wts, B, tip3, tip, out = g
    n = int(ctx[H_N])
    L = par[P_L]
    code = int(ctx[H_CODE])
    nout = int(ctx[H_NOUT])
    wo = int(ctx[H_WOFF])
    eo = ctx[wo + W_ENODES]
    if not (eo > 0.0 and eo <= L):
        return -1.0
    x[n] = eo
    _kcall(kern, g, x, xd, out)
    F0 = out[oF]
    oq = wo + W_AQ
    for i in range(n):
        ctx[oq + i] = out[oA + i]
    eta8 = ctx[wo + W_E8:wo + W_E8 + NLOC]
    wt8 = ctx[wo + W_WT8:wo + W_WT8 + NLOC]
    B8 = ctx[wo + W_B8:wo + W_B8 + 3 * NLOC * n].reshape((3, NLOC, n))
    tp = ctx[wo + W_TP:wo + W_TP + 4 * n].reshape((4, 1, n))
    tp2 = ctx[wo + W_TP:wo + W_TP + 4 * n].reshape((4, n))
    pt = ctx[wo + W_EE:wo + W_EE + 1]
    o8 = ctx[wo + W_OUT2 + nout:wo + W_OUT2 + 2 * nout]
    e = e_guess
    if not (e > 0.0 and e <= L):
        e = eo
    tol = ETA_RTOL * L
    for it in range(12):
        h = 0.5 * (e - eo)
        for k in range(NLOC):
            eta8[k] = eo + h * (1.0 + _GLX[k])
            wt8[k] = h * _GLW[k]
        eval_modes(code, bpar, L, n, eta8, B8)
        pt[0] = e
        eval_modes(code, bpar, L, n, pt, tp)
        x[n] = e
        kern(x, xd, par, eta8, wt8, B8, tp2, o8)
        ctx[wo + W_NLOCAL] += 1.0
        G = F0 + (o8[oF] + L)
        we = o8[oA + n]
        if abs(G) <= tol:
            for i in range(n):
                ctx[oq + i] += o8[oA + i]
            ctx[oq + n] = we
            return e
        en = e - G / we
        if not (en > 0.0 and en <= L) or abs(en - eo) > 0.1 * L:
            return -1.0
        e = en
    return -1.0


# ----------------------------------------------------------------------------------
# Right-hand sides
# ----------------------------------------------------------------------------------
@njit(cache=True, inline="always")
def _power_terms(kb, g, x, xd, ctx, wo, oxdd, n, kind, cth, thd, tau, diss, dydt):
    """The energy-bookkeeping rows shared by both formulations: dissipated power, the
    hub torque (prescribed hub: tau = D_theta . x_dd + h_theta + G_theta + c_theta
    theta_dot from the torque kernel) and the hub's power tau theta_dot."""
    iw = int(ctx[H_IW])
    dydt[iw] = diss
    if kind == KIND_PRESCRIBED:
        o2 = ctx[wo + W_OUT2:wo + W_OUT2 + int(ctx[H_NOUT])]
        _kcall(kb, g, x, xd, o2)
        tau = o2[n + 2] + o2[n + 3] + cth * thd
        for c in range(n + 2):
            tau += o2[c] * ctx[oxdd + c]
    ctx[wo + W_TAU] = tau
    if kind != KIND_LOCKED:
        dydt[iw + 1] = tau * thd


@njit(cache=True)
def _embedded(ka, kb, t, y, ctx, dydt):
    """Embedded formulation: y = (q, [theta], qd, [theta_dot], W_d, [W]).

    kernel_a: the eta_A kernel (``constraint``; for the prescribed hub the ``dynamics``
    kernel, which also holds F and A); kernel_b: ``dynamics`` (prescribed: ``torque``).
    """
    g = geometry(ctx)
    par = g[0]
    out = g[9]
    n = int(ctx[H_N])
    kind = int(ctx[H_KIND])
    wo = int(ctx[H_WOFF])
    x = ctx[wo + W_X:wo + W_X + NXMAX]
    xd = ctx[wo + W_XD:wo + W_XD + NXMAX]
    pt = ctx[wo + W_EE:wo + W_EE + 1]
    oqw = wo + W_QW
    ogw = wo + W_GW
    ogv = wo + W_G
    oxdd = wo + W_XDD
    cq = ctx[H_CQ]
    cth = ctx[H_CTH]
    nr, nc, oh, oG, oF, oA, oAd = _dyn_offsets(n, kind)
    nf = n + 1 if kind == KIND_DRIVEN else n      # reduced coordinates
    if kind == KIND_LOCKED:
        th = par[P_THETA]
        thd = 0.0
        thdd = 0.0
    elif kind == KIND_PRESCRIBED:
        th, thd, thdd = _hub_motion(ctx, t)
    else:
        th = y[n]
        thd = y[nf + n]
        thdd = 0.0
    for i in range(n):
        x[i] = y[i]
        xd[i] = y[nf + i]
    x[n + 1] = th
    xd[n + 1] = thd
    # eta_A(q): first-order predictor from the previous solve, then the local Newton
    e0 = ctx[H_EWARM]
    if ctx[wo + W_HAVEW] > 0.0:
        for i in range(n):
            e0 += ctx[ogw + i] * (x[i] - ctx[oqw + i])
    oFn = int(ctx[H_OF])
    oAn = int(ctx[H_OA])
    kd = ka if kind == KIND_PRESCRIBED else kb
    e = _eta_local(ka, ctx, g, x, xd, e0, oFn, oAn)
    ok = False
    if e > 0.0:
        oq = wo + W_AQ
        Ae = ctx[oq + n]
        ed = 0.0
        for i in range(n):
            ed -= ctx[oq + i] / Ae * xd[i]
        xd[n] = ed
        x[n] = e
        _nodes(ctx, g, pt, e)
        _kcall(kd, g, x, xd, out)
        ok = abs(out[oF]) <= ETA_CHECK * par[P_L]
    if not ok:
        # Newton with the main nodes (start, or the local solve refused)
        e = _eta_newton(ka, ctx, g, x, xd, pt, e0, oFn, oAn)
        Ae = out[oAn + n]
        ed = 0.0
        for i in range(n):
            ed -= out[oAn + i] / Ae * xd[i]
        xd[n] = ed
        _kcall(kd, g, x, xd, out)
    # the null-space basis from the dynamics kernel's own A (exactly A . x_dd = -Adot_xd)
    Ae = out[oA + n]
    for i in range(n):
        ctx[oqw + i] = x[i]
        ctx[ogw + i] = -out[oA + i] / Ae
    ctx[H_EWARM] = e
    ctx[wo + W_HAVEW] = 1.0
    se = -out[oAd] / Ae
    tau = 0.0
    if kind == KIND_DRIVEN:
        tau = _hub_torque(ctx, t, th, thd)
    # g = B tau - h - Rdamp xd - G - D s  (- D[:, theta] theta_dd for the prescribed hub)
    for r in range(nr):
        f = -out[oh + r] - out[oG + r] - out[r * nc + n] * se
        if r < n:
            f -= cq * xd[r]
        elif r == n + 1:
            f += tau - cth * thd
        if kind == KIND_PRESCRIBED:
            f -= out[r * nc + n + 1] * thdd
        ctx[ogv + r] = f
    # S^T D S u = S^T g
    m = nf
    oM = wo + W_MAT
    Mm = ctx[oM:oM + m * m].reshape((m, m))
    rr = ctx[wo + W_RHS:wo + W_RHS + m]
    for a in range(m):
        ra = a if a < n else n + 1
        za = ctx[ogw + a] if a < n else 0.0
        rr[a] = ctx[ogv + ra] + za * ctx[ogv + n]
        for b in range(m):
            cb = b if b < n else n + 1
            zb = ctx[ogw + b] if b < n else 0.0
            dsa = out[ra * nc + cb] + zb * out[ra * nc + n]
            dse = out[n * nc + cb] + zb * out[n * nc + n]
            Mm[a, b] = dsa + za * dse
    solve_inplace(Mm, rr)
    # accelerations of all coordinates
    acc = se
    for i in range(n):
        ctx[oxdd + i] = rr[i]
        acc += ctx[ogw + i] * rr[i]
    ctx[oxdd + n] = acc
    if kind == KIND_DRIVEN:
        ctx[oxdd + n + 1] = rr[n]
    else:
        ctx[oxdd + n + 1] = thdd
    # multiplier from the eta_A row: lambda A_eta = D_eta . x_dd + h_eta + G_eta
    lam = out[oh + n] + out[oG + n]
    for c in range(nc):
        lam += out[n * nc + c] * ctx[oxdd + c]
    ctx[wo + W_LAM] = lam / Ae
    # derivatives
    diss = cth * thd * thd
    for i in range(n):
        dydt[i] = xd[i]
        dydt[nf + i] = rr[i]
        diss += cq * xd[i] * xd[i]
    if kind == KIND_DRIVEN:
        dydt[n] = thd
        dydt[nf + n] = rr[n]
    _power_terms(kb, g, x, xd, ctx, wo, oxdd, n, kind, cth, thd, tau, diss, dydt)


@njit(RHS_SIG, cache=True)
def rhs_embedded(kernel_a, kernel_b, t, y, ctx, dydt):
    """Right-hand side of the embedded formulation (``nbtypes.RHS_SIG``)."""
    _embedded(kernel_a, kernel_b, t, y, ctx, dydt)


@njit(cache=True)
def _multiplier(ka, kb, t, y, ctx, dydt):
    """Multiplier (index-1 KKT) formulation: y = (q, eta_A, [theta], qd, eta_A_d,
    [theta_dot], W_d, [W]). kernel_a: ``constraint`` (prescribed: ``dynamics``),
    kernel_b: ``dynamics`` (prescribed: ``torque``)."""
    g = geometry(ctx)
    par = g[0]
    out = g[9]
    n = int(ctx[H_N])
    kind = int(ctx[H_KIND])
    wo = int(ctx[H_WOFF])
    x = ctx[wo + W_X:wo + W_X + NXMAX]
    xd = ctx[wo + W_XD:wo + W_XD + NXMAX]
    pt = ctx[wo + W_EE:wo + W_EE + 1]
    oxdd = wo + W_XDD
    cq = ctx[H_CQ]
    cth = ctx[H_CTH]
    nr, nc, oh, oG, oF, oA, oAd = _dyn_offsets(n, kind)
    ns = n + 2 if kind == KIND_DRIVEN else n + 1
    for i in range(ns):
        x[i] = y[i]
        xd[i] = y[ns + i]
    if kind == KIND_LOCKED:
        th = par[P_THETA]
        thd = 0.0
        thdd = 0.0
    elif kind == KIND_PRESCRIBED:
        th, thd, thdd = _hub_motion(ctx, t)
        x[n + 1] = th
        xd[n + 1] = thd
    else:
        th = y[n + 1]
        thd = y[ns + n + 1]
        thdd = 0.0
    _nodes(ctx, g, pt, x[n])
    if kind == KIND_PRESCRIBED:
        _kcall(ka, g, x, xd, out)
    else:
        _kcall(kb, g, x, xd, out)
    tau = 0.0
    if kind == KIND_DRIVEN:
        tau = _hub_torque(ctx, t, th, thd)
    m = ns + 1
    oM = wo + W_MAT
    K = ctx[oM:oM + m * m].reshape((m, m))
    rr = ctx[wo + W_RHS:wo + W_RHS + m]
    for r in range(ns):
        f = -out[oh + r] - out[oG + r]
        if r < n:
            f -= cq * xd[r]
        elif r == n + 1:
            f += tau - cth * thd
        if kind == KIND_PRESCRIBED:
            f -= out[r * nc + n + 1] * thdd
        rr[r] = f
        for c in range(ns):
            K[r, c] = out[r * nc + c]
        K[r, ns] = -out[oA + r] if r <= n else 0.0
    for c in range(ns):
        K[ns, c] = out[oA + c] if c <= n else 0.0
    K[ns, ns] = 0.0
    rr[ns] = -out[oAd]
    solve_inplace(K, rr)
    ctx[wo + W_LAM] = rr[ns]
    for c in range(ns):
        ctx[oxdd + c] = rr[c]
    if kind == KIND_PRESCRIBED:
        ctx[oxdd + n + 1] = thdd
    diss = cth * thd * thd
    for i in range(ns):
        dydt[i] = xd[i]
        dydt[ns + i] = rr[i]
    for i in range(n):
        diss += cq * xd[i] * xd[i]
    _power_terms(kb, g, x, xd, ctx, wo, oxdd, n, kind, cth, thd, tau, diss, dydt)


@njit(RHS_SIG, cache=True)
def rhs_multiplier(kernel_a, kernel_b, t, y, ctx, dydt):
    """Right-hand side of the multiplier formulation (``nbtypes.RHS_SIG``)."""
    _multiplier(kernel_a, kernel_b, t, y, ctx, dydt)


@njit(POST_SIG, cache=True)
def post_project(kernel_a, kernel_b, t, y, ctx):
    """Post-step projection of the multiplier formulation: eta_A onto F(q, eta_A) = 0
    and eta_A_d = -A_q . qd / A_eta, so that A . xd = 0 (coordinate projection: q, qd
    and theta are left untouched). The eta_A solve uses the local rule of
    :func:`_eta_local` from the current nodes (those of the last stage), falling back
    to Newton on the main nodes."""
    g = geometry(ctx)
    out = g[9]
    n = int(ctx[H_N])
    kind = int(ctx[H_KIND])
    wo = int(ctx[H_WOFF])
    x = ctx[wo + W_X:wo + W_X + NXMAX]
    xd = ctx[wo + W_XD:wo + W_XD + NXMAX]
    pt = ctx[wo + W_EE:wo + W_EE + 1]
    ns = n + 2 if kind == KIND_DRIVEN else n + 1
    for i in range(ns):
        x[i] = y[i]
        xd[i] = y[ns + i]
    if kind == KIND_PRESCRIBED:
        th, thd, thdd = _hub_motion(ctx, t)
        x[n + 1] = th
        xd[n + 1] = thd
    oFn = int(ctx[H_OF])
    oAn = int(ctx[H_OA])
    e = _eta_local(kernel_a, ctx, g, x, xd, y[n], oFn, oAn)
    if e > 0.0:
        oq = wo + W_AQ
        s = 0.0
        for i in range(n):
            s += ctx[oq + i] * y[ns + i]
        y[n] = e
        y[ns + n] = -s / ctx[oq + n]
    else:
        e = _eta_newton(kernel_a, ctx, g, x, xd, pt, y[n], oFn, oAn)
        y[n] = e
        s = 0.0
        for i in range(n):
            s += out[oAn + i] * y[ns + i]
        y[ns + n] = -s / out[oAn + n]


@njit(EVENT_SIG, cache=True)
def events_fixed_hub(kernel_a, kernel_b, t, y, ctx, g):
    """Events for a fixed hub angle: g[0] = q_1 - q_1,unstable (a switch between the
    wells), g[1] = E - U_saddle with E = E(0) - W_d + W (the energy balance, exact for
    the exact solution; no kernel needed): E below the barrier = trapped in a well."""
    iw = int(ctx[H_IW])
    g[0] = y[0] - ctx[H_Q1U]
    E = ctx[H_E0] - y[iw]
    if int(ctx[H_KIND]) != KIND_LOCKED:
        E += y[iw + 1]
    g[1] = E - ctx[H_EBAR]


# ----------------------------------------------------------------------------------
# Initial state, outputs, Jacobian
# ----------------------------------------------------------------------------------
@njit(float64(KernelType, KernelType, KernelType, A1, A1, A1, float64, float64, A1),
      cache=True)
def initial_state(ka, kb, ken, ctx, q0, qd0, th0, thd0, y0):
    """Consistent initial state y0 (eta_A solving F = 0, eta_A_d = -A_q . qd / A_eta,
    integrals 0) for the formulation in the context. Stores and returns E(0) = T + U [J]
    (``ken``: the scene's ``energy`` kernel) and resets the eta_A warm start."""
    g = geometry(ctx)
    par = g[0]
    out = g[9]
    n = int(ctx[H_N])
    kind = int(ctx[H_KIND])
    form = int(ctx[H_FORM])
    wo = int(ctx[H_WOFF])
    x = ctx[wo + W_X:wo + W_X + NXMAX]
    xd = ctx[wo + W_XD:wo + W_XD + NXMAX]
    pt = ctx[wo + W_EE:wo + W_EE + 1]
    for i in range(n):
        x[i] = q0[i]
        xd[i] = qd0[i]
    if kind == KIND_LOCKED:
        th0 = par[P_THETA]
        thd0 = 0.0
    x[n + 1] = th0
    xd[n + 1] = thd0
    xd[n] = 0.0
    oFn = int(ctx[H_OF])
    oAn = int(ctx[H_OA])
    e = _eta_newton(ka, ctx, g, x, xd, pt, 0.9 * par[P_L], oFn, oAn)
    Ae = out[oAn + n]
    ed = 0.0
    for i in range(n):
        gi = -out[oAn + i] / Ae
        ctx[wo + W_GW + i] = gi
        ctx[wo + W_QW + i] = x[i]
        ed += gi * xd[i]
    xd[n] = ed
    ctx[H_EWARM] = e
    ctx[wo + W_HAVEW] = 1.0
    for i in range(y0.shape[0]):
        y0[i] = 0.0
    if form == FORM_EMBEDDED:
        nf = n + 1 if kind == KIND_DRIVEN else n
        for i in range(n):
            y0[i] = q0[i]
            y0[nf + i] = qd0[i]
        if kind == KIND_DRIVEN:
            y0[n] = th0
            y0[nf + n] = thd0
    else:
        ns = n + 2 if kind == KIND_DRIVEN else n + 1
        for i in range(n):
            y0[i] = q0[i]
            y0[ns + i] = qd0[i]
        y0[n] = e
        y0[ns + n] = ed
        if kind == KIND_DRIVEN:
            y0[n + 1] = th0
            y0[ns + n + 1] = thd0
    _kcall(ken, g, x, xd, out)
    E0 = out[0] + out[1]
    ctx[H_E0] = E0
    return E0


@njit(void(RhsType, KernelType, KernelType, KernelType, KernelType, A1, A2, A1, A2),
      cache=True)
def outputs_many(rhs, ka, kb, kc, ken, T, Y, ctx, RES):
    """Derived quantities at states Y[k] (rows) and times T[k], into RES[k]:
    eta_A, eta_A_d, theta, theta_dot, tip x, tip y (global frame), T, U, F, A . xd,
    tau, lambda (layout O_*). ``kc``: ``constraint`` kernel, ``ken``: ``energy``.

    Tip position (model-notes): (R + eta_A) e_n + zeta_A e_t with e_n = (sin th,
    cos th), e_t = (cos th, -sin th), zeta_A = sum_i phi_i(eta_A) q_i.
    """
    g = geometry(ctx)
    par = g[0]
    tip = g[8]
    out = g[9]
    n = int(ctx[H_N])
    kind = int(ctx[H_KIND])
    wo = int(ctx[H_WOFF])
    x = ctx[wo + W_X:wo + W_X + NXMAX]
    xd = ctx[wo + W_XD:wo + W_XD + NXMAX]
    pt = ctx[wo + W_EE:wo + W_EE + 1]
    dydt = np.empty(Y.shape[1])
    yk = np.empty(Y.shape[1])
    R = par[4]
    for k in range(Y.shape[0]):
        for i in range(Y.shape[1]):
            yk[i] = Y[k, i]
        rhs(ka, kb, T[k], yk, ctx, dydt)     # fills x, xd (as used), tau, lambda
        res = RES[k]
        if kind == KIND_LOCKED:
            th = par[P_THETA]
            thd = 0.0
        else:
            th = x[n + 1]
            thd = xd[n + 1]
        res[O_EA] = x[n]
        res[O_EAD] = xd[n]
        res[O_TH] = th
        res[O_THD] = thd
        res[O_TAU] = ctx[wo + W_TAU]
        res[O_LAM] = ctx[wo + W_LAM]
        _nodes(ctx, g, pt, x[n])
        _kcall(kc, g, x, xd, out)
        res[O_F] = out[0]
        s = 0.0
        for i in range(n + 1):
            s += out[1 + i] * xd[i]
        res[O_AXD] = s
        za = 0.0
        for i in range(n):
            za += tip[0, i] * x[i]
        r = R + x[n]
        sn = math.sin(th)
        cs = math.cos(th)
        res[O_TIPX] = r * sn + za * cs
        res[O_TIPY] = r * cs - za * sn
        _kcall(ken, g, x, xd, out)
        res[O_T] = out[0]
        res[O_U] = out[1]


@njit(void(RhsType, KernelType, KernelType, float64, A1, A1, A2), cache=True)
def jac_fd(rhs, ka, kb, t, y, ctx, J):
    """Jacobian d rhs / d y by central differences (step eps^(1/3) max(1, |y_j|))."""
    m = y.shape[0]
    yp = y.copy()
    fp = np.empty(m)
    fm = np.empty(m)
    for j in range(m):
        hstep = 6.055454452393343e-06 * max(1.0, abs(y[j]))
        yp[j] = y[j] + hstep
        rhs(ka, kb, t, yp, ctx, fp)
        yp[j] = y[j] - hstep
        rhs(ka, kb, t, yp, ctx, fm)
        yp[j] = y[j]
        for i in range(m):
            J[i, j] = (fp[i] - fm[i]) / (2.0 * hstep)


# ----------------------------------------------------------------------------------
# Batch driver: the integrator core per task, in parallel
# ----------------------------------------------------------------------------------
CoreType = types.FunctionType(_ig.CORE_SIG)
I_CODE, I_TF, I_NFEV, I_NSTEPS, I_NSW, I_TSW, I_TSET, I_WELL = range(8)
NINFO = 8


@njit(void(CoreType, RhsType, KernelType, KernelType, KernelType, EventType, PostType,
           boolean, A1, A2, A2, float64, float64, float64, float64, A1, float64, float64,
           int64, int64, int64, int64, boolean, A2, A2), cache=True, parallel=True)
def batch_driver(core, rhs, ka, kb, ken, ev, post, use_post, ctx, Q0, QD0, th0, thd0,
                 t_end, rtol, atol, first_step, max_step, method, n_events,
                 settle_terminal, max_steps, stiffness_check, INFO, YF):
    """Integrate one task per row of Q0/QD0 in parallel (prange), each with its own copy
    of the context; INFO[k] = (core code, t_final, nfev, nsteps, number of switches,
    first switch time, settle time (NaN if none), well sign at the end (0 if not
    settled)); YF[k] = final state."""
    m = Q0.shape[0]
    ny = YF.shape[1]
    for k in prange(m):
        c = ctx.copy()
        y0 = np.empty(ny)
        q0 = Q0[k].copy()
        qd0 = QD0[k].copy()
        initial_state(ka, kb, ken, c, q0, qd0, th0, thd0, y0)
        if n_events == 2 and settle_terminal > 0 and c[H_E0] < c[H_EBAR]:
            # already trapped at t = 0: nothing to integrate
            for i in range(ny):
                YF[k, i] = y0[i]
            INFO[k, I_CODE] = 1
            INFO[k, I_TF] = 0.0
            INFO[k, I_NFEV] = 0
            INFO[k, I_NSTEPS] = 0
            INFO[k, I_NSW] = 0
            INFO[k, I_TSW] = np.nan
            INFO[k, I_TSET] = 0.0
            INFO[k, I_WELL] = 1.0 if y0[0] > c[H_Q1U] else -1.0
            continue
        direction = np.zeros(n_events, dtype=np.int64)
        terminal = np.zeros(n_events, dtype=np.int64)
        if n_events == 2:
            direction[1] = -1
            terminal[1] = settle_terminal
        res = core(rhs, ka, kb, c, 0.0, t_end, y0, rtol, atol, first_step, max_step,
                   method, np.empty(0), ev, direction, terminal, post, use_post,
                   max_steps, stiffness_check, False)
        code = res[0]
        nts = res[6]
        ys = res[8]
        nev = res[16]
        ev_comp = res[17]
        ev_t = res[18]
        for i in range(ny):
            YF[k, i] = ys[nts - 1, i]
        nsw = 0
        tsw = np.nan
        tset = np.nan
        if n_events == 2:
            if c[H_E0] < c[H_EBAR]:
                tset = 0.0
            for j in range(nev):
                if ev_comp[j] == 0:
                    if nsw == 0:
                        tsw = ev_t[j]
                    nsw += 1
                elif ev_comp[j] == 1 and np.isnan(tset):
                    tset = ev_t[j]
        well = 0.0
        if not np.isnan(tset):
            well = 1.0 if ys[nts - 1, 0] > c[H_Q1U] else -1.0
        INFO[k, I_CODE] = code
        INFO[k, I_TF] = res[1]
        INFO[k, I_NFEV] = res[3]
        INFO[k, I_NSTEPS] = res[4]
        INFO[k, I_NSW] = nsw
        INFO[k, I_TSW] = tsw
        INFO[k, I_TSET] = tset
        INFO[k, I_WELL] = well


# ----------------------------------------------------------------------------------
# Hub descriptions (Python side)
# ----------------------------------------------------------------------------------
HubState = namedtuple("HubState", ["q", "qdot", "theta", "theta_dot"])
HubState.__doc__ = """State passed to a Python torque law ``torque(t, state)``:
q (n,), qdot (n,), theta [rad], theta_dot [rad/s]."""


def _real(name, v, **kw):
    return check_real(name, v, **kw)


class Prescribed:
    """A prescribed hub motion theta(t).

    Parameters
    ----------
    theta, theta_dot, theta_ddot : callable
        Python callables of t [s] returning the hub angle [rad], rate [rad/s] and
        acceleration [rad/s^2]; they must be mutually consistent (the derivatives of
        each other). With Python callables the scipy integrator runs (the Numba
        integrator cannot call Python): ``sim.message`` says so. The built-in profiles
        below run entirely in Numba.

    Built-in profiles (encoded into context slots, Numba path)
    -----------------------------------------------------------
    ``Prescribed.constant(theta)``, ``Prescribed.sine(theta0, amplitude, frequency_hz,
    phase=0)``, ``Prescribed.ramp(theta0, rate)``, ``Prescribed.smooth_step(theta0,
    theta1, t0, duration)`` (C3 septic 35s^4 - 84s^5 + 70s^6 - 20s^7).
    """

    def __init__(self, theta, theta_dot, theta_ddot):
        for name, f in (("theta", theta), ("theta_dot", theta_dot),
                        ("theta_ddot", theta_ddot)):
            if not callable(f):
                raise ValueError(f"Prescribed: {name} must be a callable of t (s), got "
                                 f"{type(f).__name__}; or use Prescribed.constant/sine/"
                                 "ramp/smooth_step")
        self._f = (theta, theta_dot, theta_ddot)
        self.code = PROF_EXTERNAL
        self.params = np.zeros(NPP)
        self.kind = "callable"

    @classmethod
    def _builtin(cls, kind, code, params):
        self = cls.__new__(cls)
        self._f = None
        self.kind = kind
        self.code = code
        p = np.zeros(NPP)
        p[:len(params)] = params
        self.params = p
        return self

    @classmethod
    def constant(cls, theta):
        """Hub held at ``theta`` [rad] (equivalent to the locked hub, other scene)."""
        th = _real("theta", theta, low=-math.pi, high=math.pi)
        return cls._builtin("constant", PROF_CONST, [th])

    @classmethod
    def sine(cls, theta0, amplitude, frequency_hz, phase=0.0):
        """theta = theta0 + amplitude sin(2 pi f t + phase) [rad]."""
        th0 = _real("theta0", theta0, low=-math.pi, high=math.pi)
        a = _real("amplitude", amplitude)
        f = _real("frequency_hz", frequency_hz, low=0.0)
        ph = _real("phase", phase)
        return cls._builtin("sine", PROF_SINE, [th0, a, 2 * math.pi * f, ph])

    @classmethod
    def ramp(cls, theta0, rate):
        """theta = theta0 + rate t [rad] (constant rate [rad/s])."""
        th0 = _real("theta0", theta0, low=-math.pi, high=math.pi)
        return cls._builtin("ramp", PROF_RAMP, [th0, _real("rate", rate)])

    @classmethod
    def smooth_step(cls, theta0, theta1, t0, duration):
        """theta0 -> theta1 [rad] during [t0, t0 + duration] [s], at rest outside, with
        continuous rate, acceleration and jerk (septic polynomial)."""
        th0 = _real("theta0", theta0, low=-math.pi, high=math.pi)
        th1 = _real("theta1", theta1, low=-math.pi, high=math.pi)
        t0 = _real("t0", t0)
        T = _real("duration", duration, low=0.0, low_open=True)
        return cls._builtin("smooth_step", PROF_SMOOTH, [th0, th1, t0, T])

    @property
    def is_numba(self):
        return self._f is None

    def __call__(self, t):
        """(theta, theta_dot, theta_ddot) at t [s]."""
        if self._f is not None:
            return tuple(float(f(t)) for f in self._f)
        c = np.zeros(H_HUB1)
        c[H_PROF] = self.code
        c[H_PP:H_PP + NPP] = self.params
        return tuple(float(v) for v in _hub_motion(c, float(t)))

    def __repr__(self):
        return f"Prescribed.{self.kind}({', '.join(f'{v:g}' for v in self.params[:4])})" \
            if self.is_numba else "Prescribed(<callables>)"


class Driven:
    """A torque-driven hub: theta is a state, tau(t, state) [N m] an input.

    Parameters
    ----------
    torque : callable
        ``torque(t, state) -> float`` [N m], ``state`` a :class:`HubState` (q, qdot,
        theta, theta_dot). Python callables run with the scipy integrator; the built-in
        laws ``Driven.pd(kp, kd, theta_ref, tau0=0)`` (tau = tau0 + kp (theta_ref -
        theta) - kd theta_dot) and ``Driven.constant(tau)`` run in Numba.

    Notes
    -----
    The hub inertia J and damping c_theta come from Params. J = 0 is allowed: the
    reduced mass matrix stays positive definite as long as the tip or beam has mass
    (the tip's rotary inertia M (R + eta_A)^2 alone makes the theta row regular); the
    simulation checks its condition number at t = 0 and raises ValueError if it is
    singular (> 1e12).
    """

    def __init__(self, torque):
        if not callable(torque):
            raise ValueError(f"Driven: torque must be a callable torque(t, state) -> N m, "
                             f"got {type(torque).__name__}; or use Driven.pd/constant")
        self._f = torque
        self.code = TORQUE_EXTERNAL
        self.params = np.zeros(NPP)
        self.kind = "callable"

    @classmethod
    def _builtin(cls, kind, code, params):
        self = cls.__new__(cls)
        self._f = None
        self.kind = kind
        self.code = code
        p = np.zeros(NPP)
        p[:len(params)] = params
        self.params = p
        return self

    @classmethod
    def pd(cls, kp, kd, theta_ref, tau0=0.0):
        """PD law tau = tau0 + kp (theta_ref - theta) - kd theta_dot; kp [N m/rad] >= 0,
        kd [N m s/rad] >= 0, theta_ref [rad], tau0 [N m]."""
        kp = _real("kp", kp, low=0.0)
        kd = _real("kd", kd, low=0.0)
        ref = _real("theta_ref", theta_ref, low=-math.pi, high=math.pi)
        return cls._builtin("pd", TORQUE_PD, [kp, kd, ref, _real("tau0", tau0)])

    @classmethod
    def constant(cls, tau):
        """Constant torque tau [N m]."""
        return cls._builtin("constant", TORQUE_CONST, [_real("tau", tau)])

    @property
    def is_numba(self):
        return self._f is None

    def torque(self, t, state):
        if self._f is not None:
            return float(self._f(t, state))
        c = np.zeros(H_HUB1)
        c[H_PROF] = self.code
        c[H_PP:H_PP + NPP] = self.params
        return float(_hub_torque(c, float(t), float(state.theta), float(state.theta_dot)))

    def __repr__(self):
        return f"Driven.{self.kind}({', '.join(f'{v:g}' for v in self.params[:4])})" \
            if self.is_numba else "Driven(<callable>)"


# ----------------------------------------------------------------------------------
# Per-model setup (scenes, kernels, context template), cached
# ----------------------------------------------------------------------------------
_SETUPS = weakref.WeakKeyDictionary()


class _Setup:
    """Kernels and a context template for (model, hub kind, formulation)."""

    def __init__(self, model, kind, form):
        n = model.modes
        if n > MAX_MODES:
            raise ValueError(f"modes must be <= {MAX_MODES} for the dynamics, got {n}")
        hub = KIND_NAMES[kind]
        mod = load_scene(hub, n, model.beam_gravity)
        self.model = model
        self.mod = mod
        self.kind = kind
        self.form = form
        self.n = n
        K = mod.KERNELS
        outs = mod.OUTPUTS
        self.kc = K["constraint"]
        self.kdyn = K["dynamics"]
        self.ken = K["energy"]
        self.ktq = K.get("torque")
        nx = n + 1 if kind == KIND_LOCKED else n + 2
        self.nx = nx
        # check the dynamics layout against the module's labels
        nr = n + 2 if kind == KIND_DRIVEN else n + 1
        nc = nx
        lab = outs["dynamics"]
        oh = nr * nc
        ok = (lab[0] == "D[0,0]" and lab[oh] == "h[0]" and lab[oh + nr] == "G[0]"
              and lab[oh + 2 * nr] == "F" and lab[oh + 2 * nr + 1] == "A[0]"
              and lab[oh + 2 * nr + 2 + n] == "Adot_xd"
              and outs["constraint"][:2] == ("F", "A[0]") and outs["energy"] == ("T", "U"))
        if kind == KIND_PRESCRIBED:
            tl = outs["torque"]
            ok = ok and (tl[0] == f"D[{n + 1},0]" and tl[n + 2] == f"h[{n + 1}]"
                         and tl[n + 3] == f"G[{n + 1}]")
            self.ka, self.kb = self.kdyn, self.ktq
            self.oF, self.oA = oh + 2 * nr, oh + 2 * nr + 1
        else:
            self.ka, self.kb = self.kc, self.kdyn
            self.oF, self.oA = 0, 1
        if not ok:
            raise RuntimeError(f"the output layout of {mod.__name__} is not the one "
                               "rotpend.dynamics expects (D, h, G, F, A, Adot_xd; torque "
                               "D_theta, h_theta, G_theta; energy T, U): update _dyn_offsets")
        nout = max(len(v) for v in outs.values())
        self.nout = nout
        p = model.params
        ctx = make_ctx(model._par(0.0), model._code, model._bpar, n, model.nodes, nx, nout,
                       c_q=p.c_q, c_theta=p.c_theta)
        base = ctx.shape[0]
        ctx = np.concatenate([ctx, np.zeros(W_OUT2 + 2 * nout + 8)])
        ctx[H_WOFF] = base
        ctx[H_KIND] = kind
        ctx[H_FORM] = form
        ctx[H_OF] = self.oF
        ctx[H_OA] = self.oA
        if form == FORM_EMBEDDED:
            nm = 2 * (n + 1) if kind == KIND_DRIVEN else 2 * n
            self.rhs = rhs_embedded
            self.post = None
        else:
            nm = 2 * (n + 2) if kind == KIND_DRIVEN else 2 * (n + 1)
            self.rhs = rhs_multiplier
            self.post = post_project
        ctx[H_IW] = nm
        self.nmech = nm
        self.ny = nm + (1 if kind == KIND_LOCKED else 2)
        self.ctx = ctx
        self.state_names = self._names()

    def _names(self):
        n = self.n
        q = [f"q{i + 1}" for i in range(n)]
        qd = [f"q{i + 1}_dot" for i in range(n)]
        if self.form == FORM_EMBEDDED:
            if self.kind == KIND_DRIVEN:
                names = q + ["theta"] + qd + ["theta_dot"]
            else:
                names = q + qd
        else:
            if self.kind == KIND_DRIVEN:
                names = q + ["eta_A", "theta"] + qd + ["eta_A_dot", "theta_dot"]
            else:
                names = q + ["eta_A"] + qd + ["eta_A_dot"]
        names.append("dissipated")
        if self.kind != KIND_LOCKED:
            names.append("work")
        return tuple(names)

    def new_ctx(self, theta_par=0.0, prof=0, params=None):
        c = self.ctx.copy()
        c[HDR + P_THETA] = theta_par
        c[H_PROF] = prof
        if params is not None:
            c[H_PP:H_PP + NPP] = params
        return c

    # index helpers into y
    def iq(self):
        return slice(0, self.n)

    def iqd(self):
        n = self.n
        if self.form == FORM_EMBEDDED:
            o = n + 1 if self.kind == KIND_DRIVEN else n
        else:
            o = n + 2 if self.kind == KIND_DRIVEN else n + 1
        return slice(o, o + n)


def _setup(model, kind, form):
    d = _SETUPS.get(model)
    if d is None:
        d = {}
        _SETUPS[model] = d
    key = (kind, form)
    if key not in d:
        d[key] = _Setup(model, kind, form)
    return d[key]


def _fixed_hub_events(model, theta):
    """(q1_unstable, U_saddle, stable equilibria (minus, plus)) at a fixed hub angle, or
    None when there is no unstable equilibrium (a single well)."""
    d = _SETUPS.get(model)
    if d is None:
        d = {}
        _SETUPS[model] = d
    key = ("eq", float(theta))
    if key not in d:
        eqs = model.equilibria(theta)
        uns = [e for e in eqs if not e.stable]
        if not uns:
            d[key] = None
        else:
            u = min(uns, key=lambda e: e.energy)
            q1u = float(u.q[0])
            minus = [e for e in eqs if e.stable and e.q[0] < q1u]
            plus = [e for e in eqs if e.stable and e.q[0] > q1u]
            d[key] = (q1u, float(u.energy), u,
                      min(minus, key=lambda e: e.energy) if minus else None,
                      min(plus, key=lambda e: e.energy) if plus else None)
    return d[key]


# ----------------------------------------------------------------------------------
# Validation helpers
# ----------------------------------------------------------------------------------
def _check_model(model):
    from .model import Model
    if not isinstance(model, Model):
        raise ValueError(f"model must be a rotpend.model.Model, got {type(model).__name__}")


def _vec(name, v, n, broadcast=False):
    """A finite (n,) float vector; a scalar is accepted for one mode (and broadcast to
    all modes when ``broadcast``)."""
    if isinstance(v, (str, bytes)):
        raise ValueError(f"{name} must be real numbers, got {v!r}")
    try:
        a = np.asarray(v, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be real numbers, got {v!r}") from None
    if a.ndim == 0 and (n == 1 or broadcast):
        a = np.full(n, float(a))
    if a.shape != (n,):
        raise ValueError(f"{name} must have shape ({n},) (one entry per mode; a scalar is "
                         f"accepted for one mode), got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite, got {a}")
    return np.ascontiguousarray(a)


def _check_common(method, formulation, rtol, atol, max_step, first_step, max_steps):
    if method not in METHODS:
        raise ValueError(f"method must be one of {list(METHODS)}, got {method!r}")
    if formulation not in FORMULATIONS:
        raise ValueError(f"formulation must be one of {list(FORMULATIONS)}, got "
                         f"{formulation!r}")
    rtol = _real("rtol", rtol, low=100 * np.finfo(float).eps, high=0.1)
    a = np.asarray(atol, dtype=float)
    if a.ndim != 0:
        raise ValueError(f"atol must be a scalar > 0, got shape {a.shape}")
    atol = _real("atol", float(a), low=0.0, low_open=True)
    ms = float(max_step)
    if not ms > 0:
        raise ValueError(f"max_step must be > 0 (inf allowed), got {max_step!r}")
    if first_step is not None:
        first_step = _real("first_step", first_step, low=0.0, low_open=True)
    if isinstance(max_steps, bool) or not isinstance(max_steps, numbers.Integral) \
            or max_steps <= 0:
        raise ValueError(f"max_steps must be a positive integer, got {max_steps!r}")
    return rtol, atol, ms, first_step


def _hub_kind(hub):
    if hub is None or (isinstance(hub, str) and hub == "locked"):
        return KIND_LOCKED
    if isinstance(hub, Prescribed):
        return KIND_PRESCRIBED
    if isinstance(hub, Driven):
        return KIND_DRIVEN
    raise ValueError("hub must be None or 'locked' (hub locked at theta), a "
                     f"rotpend.dynamics.Prescribed or a rotpend.dynamics.Driven, got {hub!r}")


# ----------------------------------------------------------------------------------
# Results
# ----------------------------------------------------------------------------------
class SimulationResult(OptimizeResult):
    """Result of :func:`simulate`, shaped like scipy's ``OdeResult`` (a dict with
    attribute access).

    Attributes
    ----------
    t : ndarray (m,)
        Output times [s] (accepted steps, or ``t_eval``).
    y : ndarray (ny, m)
        Integrator states (names in ``state_names``; formulation dependent).
    sol : callable or None
        Dense output: ``sol(t)`` -> states (ny,) or (ny, k), like ``y``.
    status, message, success, nfev, njev, nlu, t_events, y_events
        As in ``scipy.integrate.solve_ivp`` (t_events: [switch times, settle times]
        when events are on).
    q, qdot : ndarray (m, n)
        Modal amplitudes and rates.
    eta_A, eta_A_dot : ndarray (m,)
        Tip radial coordinate [m] and rate [m/s].
    theta, theta_dot : ndarray (m,)
        Hub angle [rad] and rate [rad/s].
    tip : ndarray (m, 2)
        Tip position (X, Y) in the global frame [m] (Y up, X along e_t at theta = 0).
    kinetic, potential, energy : ndarray (m,)
        T, U and E = T + U [J] (energy kernel).
    dissipated : ndarray (m,)
        int (c_q |qd|^2 + c_theta theta_dot^2) dt [J].
    work : ndarray (m,)
        Hub input work int tau theta_dot dt [J] (0 for the locked hub).
    energy_error : ndarray (m,)
        E(t) + dissipated - work - E(0) [J].
    constraint_residual : ndarray (m, 2)
        |F| [m] and |A . xd| [m/s] of the returned states.
    torque : ndarray (m,)
        Hub torque [N m] (prescribed: the torque the hub must supply, incl. J theta_dd
        and c_theta theta_dot; driven: the input; locked: 0).
    multiplier : ndarray (m,)
        Constraint force lambda [N].
    switches : ndarray
        Times [s] at which q_1 crossed the unstable equilibrium (fixed hub only).
    t_settle : float or None
        First time [s] the energy dropped below the barrier U_saddle (trapped).
    settled_well : int
        -1 / +1: the well (sign of q_1 - q_1,unstable) the motion is trapped in;
        0 if it did not settle (or no events).
    settled_equilibrium : Equilibrium or None
        The stable equilibrium of that well.
    """


class ManyResult(OptimizeResult):
    """Result of :func:`simulate_many` (one entry per run).

    Attributes
    ----------
    q0, qdot0 : ndarray (m, n)
        Initial conditions.
    status : ndarray (m,) int
        As ``SimulationResult.status``.
    success : ndarray (m,) bool
    t_final : ndarray (m,) [s]
    y_final : ndarray (m, ny)
        Final integrator states.
    q, qdot : ndarray (m, n); eta_A, theta, theta_dot, energy : ndarray (m,)
        Final values (SI).
    switches : ndarray (m,) int
        Number of crossings of the unstable equilibrium.
    t_first_switch, t_settle : ndarray (m,) [s] (NaN when none)
    settled_well : ndarray (m,) int
        -1 / +1 / 0 (not settled).
    nfev, nsteps : ndarray (m,) int
    """


class BasinMap(OptimizeResult):
    """Result of :func:`basins`.

    Attributes
    ----------
    q0 : ndarray (nq,)
        Initial q_1 values (axis 1 of ``well``).
    qdot0 : ndarray (nqd,)
        Initial q_1 rates [1/s] (axis 0 of ``well``).
    well : ndarray (nqd, nq) int8
        -1 / +1: the well the run settled in (sign of q_1 - q_1,unstable); 0: not
        settled by ``t_end``.
    t_settle : ndarray (nqd, nq) [s]
    theta : float
        Hub angle [rad].
    equilibria : list of Equilibrium
        All equilibria at theta; ``minus`` / ``plus``: the stable one of each well.
    """


# ----------------------------------------------------------------------------------
# simulate
# ----------------------------------------------------------------------------------
def _prepare(model, hub, theta, theta_dot0, formulation):
    """Kind, setup, context, (theta0, theta_dot0) and notes for a run."""
    kind = _hub_kind(hub)
    form = FORM_EMBEDDED if formulation == "embedded" else FORM_MULTIPLIER
    st = _setup(model, kind, form)
    notes = []
    thd0 = 0.0
    if kind == KIND_LOCKED:
        th = 0.0 if theta is None else _real("theta", theta, low=-math.pi, high=math.pi)
        ctx = st.new_ctx(theta_par=th)
        th0 = th
        if theta_dot0 not in (None, 0, 0.0):
            raise ValueError("theta_dot0 must be 0 (or None) for the locked hub")
    elif kind == KIND_PRESCRIBED:
        if theta is not None:
            raise ValueError("theta must be None with a Prescribed hub (the profile gives "
                             "theta(t))")
        if theta_dot0 not in (None, 0, 0.0):
            raise ValueError("theta_dot0 must be None with a Prescribed hub")
        ctx = st.new_ctx(prof=hub.code, params=hub.params)
        th0, thd0, _ = hub(0.0)
    else:
        ref = hub.params[2] if hub.kind == "pd" else 0.0
        th0 = ref if theta is None else _real("theta", theta, low=-math.pi, high=math.pi)
        thd0 = 0.0 if theta_dot0 is None else _real("theta_dot0", theta_dot0)
        ctx = st.new_ctx(prof=hub.code, params=hub.params)
    return kind, st, ctx, float(th0), float(thd0), notes


def _check_driven_mass(st, ctx, q0, th0):
    """Condition number of the reduced mass matrix S^T D S at t = 0 (driven hub)."""
    n = st.n
    x = np.zeros(st.nx)
    x[:n] = q0
    x[n + 1] = th0
    y = np.zeros(st.ny)
    c = ctx.copy()
    E0 = initial_state(st.ka, st.kb, st.ken, c, q0, np.zeros(n), th0, 0.0, y)
    from .scenes import evaluate_kernel
    w0 = int(c[H_WOFF])
    x[n] = c[w0 + W_X + n]
    m = st.model
    dyn = evaluate_kernel(st.mod, "dynamics", x, np.zeros(st.nx), m._par(th0), m._code,
                          m._bpar, m.nodes)
    D = np.array([dyn[f"D[{i},{j}]"] for i in range(n + 2) for j in range(n + 2)])
    D = D.reshape(n + 2, n + 2)
    A = np.array([dyn[f"A[{i}]"] for i in range(n + 1)])
    S = np.zeros((n + 2, n + 1))
    S[:n, :n] = np.eye(n)
    S[n, :n] = -A[:n] / A[n]
    S[n + 1, n] = 1.0
    Mr = S.T @ D @ S
    cond = np.linalg.cond(Mr)
    if not np.isfinite(cond) or cond > 1e12 or np.linalg.eigvalsh(Mr).min() <= 0:
        raise ValueError(
            f"the driven hub's reduced mass matrix is singular (condition number "
            f"{cond:.3g}): with J = {m.params.J:g} kg m^2 the hub needs inertia; set "
            "Params.J > 0 (or a tip/beam mass)")
    return cond, E0


def simulate(model, t_end, q0, qdot0=0.0, *, theta=None, hub=None, theta_dot0=None,
             method="DOP853", formulation=None, rtol=None, atol=None, t_eval=None,
             max_step=np.inf, first_step=None, dense_output=True, detect_switch=None,
             stop_on_settle=False, max_steps=1_000_000, stiffness_check=None,
             project=True):
    """Simulate the pendulum (paper, eq:dynamics).

    Parameters
    ----------
    model : rotpend.model.Model
    t_end : float
        End time [s], > 0 and finite (the run starts at t = 0).
    q0 : float or array_like (n,)
        Initial modal amplitudes (a scalar for one mode).
    qdot0 : float or array_like (n,)
        Initial modal rates [1/s] (a scalar is broadcast).
    theta : float, optional
        Locked hub: the hub angle [rad] (default 0). Driven hub: theta(0) (default
        theta_ref for ``Driven.pd``, else 0). Must be None for a Prescribed hub.
    hub : None, "locked", Prescribed or Driven
        Hub kind (default: locked at ``theta``).
    theta_dot0 : float, optional
        Driven hub: theta_dot(0) [rad/s] (default 0).
    method : str
        "DOP853" (default) or "RK45": the Numba integrator (rotpend.integrate);
        "scipy-DOP853", "scipy-RK45", "scipy-Radau", "scipy-BDF":
        scipy.integrate.solve_ivp on the same compiled right-hand side (Radau/BDF get
        a central-difference Jacobian computed in Numba). Python hub callables force
        the scipy path (noted in ``message``).
    formulation : {"embedded", "multiplier"}, optional
        Constraint treatment (module docstring). Default: "multiplier" with the Numba
        integrator, "embedded" with the scipy methods (solve_ivp has no post-step
        hook: a multiplier run there is not projected and drifts; the drift is
        reported in ``constraint_residual``).
    rtol, atol : float
        Tolerances (rtol in [100 eps, 0.1], atol > 0); default: the model's accuracy
        level (Model(..., accuracy="fast"|"default"|"fine"): 1e-6/1e-8, 1e-8/1e-10, 1e-11/1e-13).
    t_eval : array_like, optional
        Output times within [0, t_end], increasing (dense output).
    max_step, first_step : float, optional
        Step limits [s].
    dense_output : bool
        Keep ``sol`` (costs 3 evaluations per DOP853 step).
    detect_switch : bool, optional
        Events for a fixed hub angle (locked or Prescribed.constant): crossings of the
        unstable equilibrium (``switches``) and settling (``t_settle``,
        ``settled_well``). Default: on when the hub angle is fixed and there are two
        wells.
    stop_on_settle : bool
        Stop when the energy drops below the barrier (terminal event).
    max_steps : int
        Step limit of the integrator.
    stiffness_check : bool, optional
        Hairer's stiffness test of the Numba integrator. Default: on, except for the
        driven hub: there the test (an unweighted estimate of h ||df/dy||) reports
        false positives, because a PD law's gain kp / J enters the Jacobian norm while
        the eigenvalues stay ~ sqrt(kp / J) (a non-normal Jacobian).
    project : bool
        Multiplier form with the Numba integrator: project onto the constraint after
        every accepted step (default; False gives the plain index-1 ODE, e.g. to
        compare with solve_ivp step for step).

    Returns
    -------
    SimulationResult
    """
    _check_model(model)
    formulation = _default_formulation(formulation, method)
    t_end = _real("t_end", t_end, low=0.0, low_open=True)
    rtol = model.rtol if rtol is None else rtol
    atol = model.atol if atol is None else atol
    rtol, atol, max_step, first_step = _check_common(method, formulation, rtol, atol,
                                                     max_step, first_step, max_steps)
    n = model.modes
    q0 = _vec("q0", q0, n)
    qd0 = _vec("qdot0", qdot0, n, broadcast=True)
    kind, st, ctx, th0, thd0, notes = _prepare(model, hub, theta, theta_dot0, formulation)
    if t_eval is not None:
        t_eval = np.ascontiguousarray(np.asarray(t_eval, dtype=float).reshape(-1))
        if not np.all(np.isfinite(t_eval)) or np.any(t_eval < 0) or np.any(t_eval > t_end):
            raise ValueError(f"t_eval must lie within [0, t_end] = [0, {t_end:g}]")
        if np.any(np.diff(t_eval) <= 0):
            raise ValueError("t_eval must be strictly increasing")
    external = kind != KIND_LOCKED and not hub.is_numba
    if external and not method.startswith("scipy-"):
        notes.append(f"hub given by Python callables: integrated with scipy-{method} "
                     "instead of the Numba integrator")
        method = "scipy-" + method
    if kind == KIND_DRIVEN:
        _check_driven_mass(st, ctx, q0, th0)
    # fixed hub angle -> events
    fixed = kind == KIND_LOCKED or (kind == KIND_PRESCRIBED and hub.kind == "constant")
    th_fixed = th0 if fixed else None
    evinfo = _fixed_hub_events(model, th_fixed) if fixed else None
    if detect_switch is None:
        detect_switch = evinfo is not None
    elif detect_switch and evinfo is None:
        raise ValueError("detect_switch=True needs a fixed hub angle (locked hub or "
                         "Prescribed.constant) with an unstable equilibrium (two wells)")
    if stop_on_settle and not detect_switch:
        raise ValueError("stop_on_settle=True needs the fixed-hub events (detect_switch)")
    if detect_switch:
        ctx[H_Q1U] = evinfo[0]
        ctx[H_EBAR] = evinfo[1]
    # initial state
    if external:
        _set_external(hub, kind, ctx, 0.0, q0, qd0, th0, thd0)
    y0 = np.zeros(st.ny)
    E0 = initial_state(st.ka, st.kb, st.ken, ctx, q0, qd0, th0, thd0, y0)
    use_post = st.post is not None and not method.startswith("scipy-") and bool(project)
    if st.post is not None and method.startswith("scipy-"):
        notes.append("scipy path: no post-step projection (multiplier form drifts)")
    if stop_on_settle and E0 < evinfo[1]:
        # already below the barrier at t = 0: trapped, nothing to integrate
        res = OptimizeResult(
            t=np.zeros(1), y=y0.reshape(-1, 1).copy(), sol=None, status=1, nfev=0,
            message="The energy is below the barrier at t = 0 (stop_on_settle).",
            t_events=[np.zeros(0), np.zeros(1)], y_events=[np.zeros((0, st.ny)),
                                                           y0.reshape(1, -1).copy()])
    elif method.startswith("scipy-"):
        res = _run_scipy(st, ctx, hub, kind, external, method[6:], t_end, y0, rtol, atol,
                         t_eval, max_step, first_step, dense_output, detect_switch,
                         stop_on_settle)
    else:
        ev = events_fixed_hub if detect_switch else None
        res = _ig.solve(st.rhs, (0.0, t_end), y0, kernels=(st.ka, st.kb), ctx=ctx,
                        method=method, rtol=rtol, atol=atol, first_step=first_step,
                        max_step=max_step, t_eval=t_eval, dense_output=dense_output,
                        events=ev, direction=np.array([0, -1]) if ev else None,
                        terminal=np.array([0, 1 if stop_on_settle else 0]) if ev else None,
                        n_events=2 if ev else None, post=st.post if use_post else None,
                        max_steps=max_steps,
                        stiffness_check=_stiff_default(stiffness_check, kind))
    return _finish(st, ctx, hub, kind, external, res, E0, evinfo if detect_switch else None,
                   method, formulation, notes)


def _stiff_default(flag, kind):
    if flag is None:
        return kind != KIND_DRIVEN
    return bool(flag)


def _set_external(hub, kind, ctx, t, q, qd, th, thd):
    if kind == KIND_PRESCRIBED:
        ctx[H_PP:H_PP + 3] = hub(t)
    else:
        ctx[H_PP] = hub.torque(t, HubState(q, qd, th, thd))


def _state_parts(st, y):
    """(q, qd, theta, theta_dot) from a state vector (theta None when not a state)."""
    n = st.n
    q = y[:n]
    qd = y[st.iqd()]
    if st.kind != KIND_DRIVEN:
        return q, qd, None, None
    if st.form == FORM_EMBEDDED:
        return q, qd, y[n], y[2 * n + 1]
    return q, qd, y[n + 1], y[2 * n + 3]


def _run_scipy(st, ctx, hub, kind, external, meth, t_end, y0, rtol, atol, t_eval,
               max_step, first_step, dense_output, detect_switch, stop_on_settle):
    from scipy.integrate import solve_ivp

    rhs, ka, kb = st.rhs, st.ka, st.kb
    ny = st.ny

    if external:
        def fun(t, y):
            y = np.ascontiguousarray(y, dtype=np.float64)
            q, qd, th, thd = _state_parts(st, y)
            _set_external(hub, kind, ctx, t, q, qd, th, thd)
            out = np.empty(ny)
            rhs(ka, kb, t, y, ctx, out)
            return out
    else:
        def fun(t, y):
            out = np.empty(ny)
            rhs(ka, kb, t, np.ascontiguousarray(y, dtype=np.float64), ctx, out)
            return out

    kw = {}
    if meth in ("Radau", "BDF") and not external:
        def jac(t, y):
            J = np.empty((ny, ny))
            jac_fd(rhs, ka, kb, t, np.ascontiguousarray(y, dtype=np.float64), ctx, J)
            return J
        kw["jac"] = jac
    if first_step is not None:
        kw["first_step"] = first_step
    evs = None
    if detect_switch:
        def g_switch(t, y):
            g = np.empty(2)
            events_fixed_hub(ka, kb, t, np.ascontiguousarray(y, dtype=np.float64), ctx, g)
            return g[0]

        def g_settle(t, y):
            g = np.empty(2)
            events_fixed_hub(ka, kb, t, np.ascontiguousarray(y, dtype=np.float64), ctx, g)
            return g[1]
        g_settle.direction = -1
        g_settle.terminal = bool(stop_on_settle)
        evs = [g_switch, g_settle]
    r = solve_ivp(fun, (0.0, t_end), y0, method=meth, t_eval=t_eval, rtol=rtol,
                  atol=atol, max_step=max_step, dense_output=dense_output, events=evs,
                  **kw)
    return r


def _finish(st, ctx, hub, kind, external, res, E0, evinfo, method, formulation, notes):
    n = st.n
    t = np.ascontiguousarray(res.t, dtype=float)
    Y = np.ascontiguousarray(np.asarray(res.y, dtype=float).T)
    c = ctx.copy()
    RES = np.empty((t.shape[0], NO))
    if external:
        for k in range(t.shape[0]):
            q, qd, th, thd = _state_parts(st, Y[k])
            _set_external(hub, kind, c, t[k], q, qd, th, thd)
            outputs_many(st.rhs, st.ka, st.kb, st.kc, st.ken, t[k:k + 1], Y[k:k + 1], c,
                         RES[k:k + 1])
    else:
        outputs_many(st.rhs, st.ka, st.kb, st.kc, st.ken, t, Y, c, RES)
    iw = st.nmech
    out = SimulationResult(
        t=t, y=np.asarray(res.y), sol=res.sol, status=int(res.status),
        message=res.message + ("" if not notes else " [" + "; ".join(notes) + "]"),
        success=bool(res.status >= 0), nfev=int(res.nfev), njev=int(getattr(res, "njev", 0)),
        nlu=int(getattr(res, "nlu", 0)), t_events=res.t_events, y_events=res.y_events,
        nsteps=int(res.nsteps) if "nsteps" in res else None,
        method=method, formulation=formulation, hub=KIND_NAMES[kind],
        state_names=st.state_names)
    out.q = Y[:, :n].copy()
    out.qdot = Y[:, st.iqd()].copy()
    out.eta_A = RES[:, O_EA].copy()
    out.eta_A_dot = RES[:, O_EAD].copy()
    out.theta = RES[:, O_TH].copy()
    out.theta_dot = RES[:, O_THD].copy()
    out.tip = RES[:, O_TIPX:O_TIPY + 1].copy()
    out.kinetic = RES[:, O_T].copy()
    out.potential = RES[:, O_U].copy()
    out.energy = out.kinetic + out.potential
    out.dissipated = Y[:, iw].copy()
    out.work = Y[:, iw + 1].copy() if kind != KIND_LOCKED else np.zeros(t.shape[0])
    out.energy0 = float(E0)
    out.energy_error = out.energy + out.dissipated - out.work - E0
    out.constraint_residual = np.abs(RES[:, [O_F, O_AXD]])
    out.torque = RES[:, O_TAU].copy()
    out.multiplier = RES[:, O_LAM].copy()
    out.switches = np.zeros(0)
    out.t_settle = None
    out.settled_well = 0
    out.settled_equilibrium = None
    if evinfo is not None:
        q1u, ebar, unstable, eq_minus, eq_plus = evinfo
        out.unstable_equilibrium = unstable
        out.barrier_energy = ebar
        te = res.t_events
        out.switches = np.asarray(te[0], dtype=float) if te is not None else np.zeros(0)
        ts = None
        if E0 < ebar:
            ts = 0.0
        elif te is not None and len(te[1]):
            ts = float(te[1][0])
        out.t_settle = ts
        if ts is not None:
            # trapped: the well is the side of the unstable equilibrium at the end
            out.settled_well = 1 if out.q[-1, 0] > q1u else -1
            out.settled_equilibrium = eq_plus if out.settled_well > 0 else eq_minus
    return out


# ----------------------------------------------------------------------------------
# simulate_many and basins
# ----------------------------------------------------------------------------------
def _ic_array(name, v, n, m=None):
    a = np.asarray(v, dtype=float)
    if a.ndim == 0:
        if m is None:
            raise ValueError(f"{name} must be an array of initial conditions")
        a = np.full((m, n), float(a))
    elif a.ndim == 1 and n == 1:
        a = a.reshape(-1, 1)
    elif a.ndim == 1 and a.shape[0] == n and m is not None and m != n:
        a = np.tile(a, (m, 1))
    if a.ndim != 2 or a.shape[1] != n or (m is not None and a.shape[0] != m):
        want = f"({m if m is not None else 'm'}, {n})"
        raise ValueError(f"{name} must have shape {want} (or (m,) for one mode), got "
                         f"{np.shape(v)}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite")
    return np.ascontiguousarray(a)


def simulate_many(model, t_end, q0s, qdot0s=0.0, *, theta=None, hub=None, theta_dot0=None,
                  method="DOP853", formulation=None, rtol=None, atol=None,
                  max_step=np.inf, first_step=None, detect_switch=None,
                  stop_on_settle=False, max_steps=1_000_000, project=True,
                  stiffness_check=None):
    """Many simulations of the same model and hub from different initial conditions,
    in parallel: a Numba ``prange`` over the tasks, each calling the integrator core
    with its own copy of the context (no Python in the loop).

    Parameters
    ----------
    q0s : array_like (m,) for one mode, or (m, n)
    qdot0s : float or array_like like q0s
    Other parameters as :func:`simulate` (``method``: "DOP853" or "RK45" run in
    parallel; scipy methods and Python hub callables run :func:`simulate` in a loop).

    Returns
    -------
    ManyResult
        Final states and the outcome (switches, settling, well) per run.
    """
    _check_model(model)
    formulation = _default_formulation(formulation, method)
    t_end = _real("t_end", t_end, low=0.0, low_open=True)
    rtol = model.rtol if rtol is None else rtol
    atol = model.atol if atol is None else atol
    rtol, atol, max_step, first_step = _check_common(method, formulation, rtol, atol,
                                                     max_step, first_step, max_steps)
    n = model.modes
    Q0 = _ic_array("q0s", q0s, n)
    m = Q0.shape[0]
    if m == 0:
        raise ValueError("q0s must hold at least one initial condition")
    QD0 = _ic_array("qdot0s", qdot0s, n, m)
    kind, st, ctx, th0, thd0, notes = _prepare(model, hub, theta, theta_dot0, formulation)
    fixed = kind == KIND_LOCKED or (kind == KIND_PRESCRIBED and hub.kind == "constant")
    evinfo = _fixed_hub_events(model, th0) if fixed else None
    if detect_switch is None:
        detect_switch = evinfo is not None
    elif detect_switch and evinfo is None:
        raise ValueError("detect_switch=True needs a fixed hub angle with two wells")
    if stop_on_settle and not detect_switch:
        raise ValueError("stop_on_settle=True needs the fixed-hub events (detect_switch)")
    external = kind != KIND_LOCKED and not hub.is_numba
    if external or method.startswith("scipy-"):
        return _many_loop(model, t_end, Q0, QD0, theta, hub, theta_dot0, method,
                          formulation, rtol, atol, max_step, first_step, detect_switch,
                          stop_on_settle, max_steps)
    if kind == KIND_DRIVEN:
        _check_driven_mass(st, ctx, Q0[0], th0)
    if detect_switch:
        ctx[H_Q1U] = evinfo[0]
        ctx[H_EBAR] = evinfo[1]
    INFO = np.zeros((m, NINFO))
    YF = np.zeros((m, st.ny))
    use_post = st.post is not None and bool(project)
    core = _ig.core_dispatcher()
    batch_driver(core, st.rhs, st.ka, st.kb, st.ken,
                 events_fixed_hub if detect_switch else _ig.dummy_event,
                 st.post if use_post else _ig.dummy_post, use_post, ctx, Q0, QD0, th0,
                 thd0, t_end, rtol, np.full(st.ny, atol),
                 0.0 if first_step is None else first_step, max_step,
                 _ig.METHODS[method], 2 if detect_switch else 0,
                 1 if stop_on_settle else 0, int(max_steps),
                 _stiff_default(stiffness_check, kind), INFO, YF)
    code = INFO[:, I_CODE].astype(int)
    status = np.select([code == 0, code == 1, code == 4, code == 5], [0, 1, -2, -3], -1)
    RES = np.empty((m, NO))
    outputs_many(st.rhs, st.ka, st.kb, st.kc, st.ken, INFO[:, I_TF].copy(), YF,
                 ctx.copy(), RES)
    return ManyResult(
        q0=Q0, qdot0=QD0, status=status, success=status >= 0, t_final=INFO[:, I_TF],
        y_final=YF, q=YF[:, :n].copy(), qdot=YF[:, st.iqd()].copy(),
        eta_A=RES[:, O_EA].copy(), theta=RES[:, O_TH].copy(),
        theta_dot=RES[:, O_THD].copy(), energy=RES[:, O_T] + RES[:, O_U],
        switches=INFO[:, I_NSW].astype(int), t_first_switch=INFO[:, I_TSW],
        t_settle=INFO[:, I_TSET], settled_well=INFO[:, I_WELL].astype(int),
        nfev=INFO[:, I_NFEV].astype(int), nsteps=INFO[:, I_NSTEPS].astype(int),
        state_names=st.state_names, method=method, formulation=formulation,
        hub=KIND_NAMES[kind])


def _many_loop(model, t_end, Q0, QD0, theta, hub, theta_dot0, method, formulation, rtol,
               atol, max_step, first_step, detect_switch, stop_on_settle, max_steps):
    rows = []
    for k in range(Q0.shape[0]):
        s = simulate(model, t_end, Q0[k], QD0[k], theta=theta, hub=hub,
                     theta_dot0=theta_dot0, method=method, formulation=formulation,
                     rtol=rtol, atol=atol, max_step=max_step, first_step=first_step,
                     dense_output=False, detect_switch=detect_switch,
                     stop_on_settle=stop_on_settle, max_steps=max_steps)
        rows.append(s)
    f = np.array
    return ManyResult(
        q0=Q0, qdot0=QD0, status=f([s.status for s in rows]),
        success=f([s.success for s in rows]), t_final=f([s.t[-1] for s in rows]),
        y_final=f([s.y[:, -1] for s in rows]), q=f([s.q[-1] for s in rows]),
        qdot=f([s.qdot[-1] for s in rows]), eta_A=f([s.eta_A[-1] for s in rows]),
        theta=f([s.theta[-1] for s in rows]), theta_dot=f([s.theta_dot[-1] for s in rows]),
        energy=f([s.energy[-1] for s in rows]),
        switches=f([len(s.switches) for s in rows]),
        t_first_switch=f([s.switches[0] if len(s.switches) else np.nan for s in rows]),
        t_settle=f([np.nan if s.t_settle is None else s.t_settle for s in rows]),
        settled_well=f([s.settled_well for s in rows]), nfev=f([s.nfev for s in rows]),
        nsteps=f([-1 if s.nsteps is None else s.nsteps for s in rows]),
        state_names=rows[0].state_names,
        method=method, formulation=formulation, hub=rows[0].hub)


def _range3(name, r):
    try:
        lo, hi, k = r
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a tuple (lo, hi, n)") from None
    lo = _real(f"{name}[0]", lo)
    hi = _real(f"{name}[1]", hi)
    if isinstance(k, bool) or not isinstance(k, numbers.Integral) or not 1 <= k <= 100000:
        raise ValueError(f"{name}[2] (number of points) must be an integer in [1, 100000], "
                         f"got {k!r}")
    if not lo <= hi:
        raise ValueError(f"{name} must have lo <= hi, got ({lo:g}, {hi:g})")
    return np.linspace(lo, hi, int(k))


def basins(model, theta, q0_range, qdot0_range, *, t_end=300.0, **kw):
    """Basin-of-attraction map at a locked hub angle: which well each initial condition
    (q_1(0), qdot_1(0)) (other modes at 0) ends in.

    Parameters
    ----------
    theta : float
        Hub angle [rad]; there must be two wells (|theta| below the critical angle).
    q0_range, qdot0_range : (lo, hi, n)
        Grids of q_1(0) and qdot_1(0) [1/s].
    t_end : float
        Longest run [s]; runs stop when they settle (energy below the barrier).
    **kw
        Passed to :func:`simulate_many` (method, formulation, rtol, atol, ...).

    Returns
    -------
    BasinMap
    """
    _check_model(model)
    th = _real("theta", theta, low=-math.pi, high=math.pi)
    qa = _range3("q0_range", q0_range)
    qda = _range3("qdot0_range", qdot0_range)
    ev = _fixed_hub_events(model, th)
    if ev is None:
        raise ValueError(f"theta = {th:g} rad has a single equilibrium (beyond the "
                         "critical angle): no basins to map")
    n = model.modes
    QQ, QD = np.meshgrid(qa, qda)
    Q0 = np.zeros((QQ.size, n))
    Q0[:, 0] = QQ.ravel()
    QD0 = np.zeros((QQ.size, n))
    QD0[:, 0] = QD.ravel()
    kw.setdefault("stop_on_settle", True)
    r = simulate_many(model, t_end, Q0, QD0, theta=th, detect_switch=True, **kw)
    well = r.settled_well.reshape(QQ.shape).astype(np.int8)
    return BasinMap(q0=qa, qdot0=qda, well=well, t_settle=r.t_settle.reshape(QQ.shape),
                    theta=th, equilibria=model.equilibria(th), minus=ev[3], plus=ev[4],
                    unstable=ev[2], runs=r)
