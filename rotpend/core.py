"""Numba core shared by statics and dynamics: the context array, Gauss-Legendre nodes
on [0, eta_A], mode shapes at the nodes, kernel calls, and the constraint solve
eta_A(q).

The context ``ctx`` is one flat float64 array holding everything a kernel call needs
(parameters, basis, quadrature rule) plus a private workspace, so that hot loops never
allocate. Its layout::

    ctx[0:HDR]      header (sizes, basis code, damping, hub section, warm start)
    par             kernel parameter vector, layout derive.energies.PARAMS:
                    (M, EI, rho, g, R, J, L, theta)
    bpar            basis parameters (rotpend.modes.basis_parameters)
    xi, wi          Gauss-Legendre nodes and weights on [-1, 1]
    eta, wts        nodes mapped to [0, eta_A] and weights scaled by eta_A / 2
    B               phi_i^(d) at the nodes, shape (3, N, n)
    tip             phi_i^(d) at eta_A, shape (4, n)
    out, x, xd      kernel output and argument scratch
    scratch         for callers (SCRATCH floats)

A context is private to one computation at a time: batch runs copy it per task.

Integrals: int_0^eta_A f(eta) d eta = (eta_A / 2) sum_k w_k f(eta_A (1 + xi_k) / 2)
(Gauss-Legendre, exact for polynomials of degree 2N - 1).
"""
from __future__ import annotations

import numpy as np
from numba import njit

from .modes import eval_modes

HDR = 32
# header slots
H_N, H_NODES, H_CODE, H_NB, H_NX, H_NOUT = 0, 1, 2, 3, 4, 5
H_CQ, H_CTH = 6, 7
H_HUB0 = 8          # slots 8..23 belong to the dynamics layer (hub kind, profile, gains)
H_HUB1 = 24
H_EWARM = 24        # warm start for the eta_A Newton solve
H_NSCR = 25
SCRATCH = 64
NPAR = 8
P_M, P_EI, P_RHO, P_G, P_R, P_J, P_L, P_THETA = range(8)


def gauss_legendre(nodes):
    """Gauss-Legendre nodes and weights on [-1, 1] (numpy.polynomial.legendre.leggauss)."""
    xi, wi = np.polynomial.legendre.leggauss(int(nodes))
    return np.ascontiguousarray(xi), np.ascontiguousarray(wi)


def ctx_size(n, N, nb, nx, nout):
    """Length of a context array for n modes, N nodes, nb basis parameters."""
    return HDR + NPAR + nb + 4 * N + 3 * N * n + 4 * n + nout + 2 * nx + SCRATCH


def make_ctx(par, code, bpar, n, nodes, nx, nout, c_q=0.0, c_theta=0.0):
    """Build a context array.

    Parameters
    ----------
    par : array_like, shape (8,)
        (M [kg], EI [N m^2], rho [kg/m], g [m/s^2], R [m], J [kg m^2], L [m], theta [rad]).
    code, bpar : int, ndarray
        Basis code and parameters (rotpend.modes.basis_parameters).
    n, nodes : int
        Number of modes and of Gauss-Legendre nodes.
    nx : int
        Number of kernel coordinates (n + 1, or n + 2 with a hub coordinate).
    nout : int
        Largest kernel output size used with this context.
    c_q, c_theta : float
        Damping coefficients (q row [N m s], theta row [N m s / rad]).
    """
    bpar = np.ascontiguousarray(bpar, dtype=np.float64)
    nb = bpar.size
    ctx = np.zeros(ctx_size(n, nodes, nb, nx, nout))
    ctx[H_N], ctx[H_NODES], ctx[H_CODE], ctx[H_NB] = n, nodes, code, nb
    ctx[H_NX], ctx[H_NOUT], ctx[H_CQ], ctx[H_CTH] = nx, nout, c_q, c_theta
    ctx[H_NSCR] = SCRATCH
    ctx[H_EWARM] = 0.9 * par[P_L]
    o = HDR
    ctx[o:o + NPAR] = par
    o += NPAR
    ctx[o:o + nb] = bpar
    o += nb
    xi, wi = gauss_legendre(nodes)
    ctx[o:o + nodes] = xi
    ctx[o + nodes:o + 2 * nodes] = wi
    return ctx


@njit(cache=True, inline="always")
def geometry(ctx):
    """The arrays a kernel call needs: (par, bpar, xi, wi, eta, wts, B, tip3, tip, out).

    ``tip3`` and ``tip`` are two views of the same tip values, shaped (4, 1, n) for
    :func:`rotpend.modes.eval_modes` and (4, n) for the kernels. Inlined, so that hot
    loops build these views once (each view is a reference-counted object)."""
    n = int(ctx[H_N])
    N = int(ctx[H_NODES])
    nb = int(ctx[H_NB])
    nout = int(ctx[H_NOUT])
    o = HDR
    par = ctx[o:o + NPAR]
    o += NPAR
    bpar = ctx[o:o + nb]
    o += nb
    xi = ctx[o:o + N]
    o += N
    wi = ctx[o:o + N]
    o += N
    eta = ctx[o:o + N]
    o += N
    wts = ctx[o:o + N]
    o += N
    B = ctx[o:o + 3 * N * n].reshape((3, N, n))
    o += 3 * N * n
    tip3 = ctx[o:o + 4 * n].reshape((4, 1, n))
    tip = ctx[o:o + 4 * n].reshape((4, n))
    o += 4 * n
    out = ctx[o:o + nout]
    return par, bpar, xi, wi, eta, wts, B, tip3, tip, out


@njit(cache=True)
def views(ctx):
    """Views into a context: (par, bpar, xi, wi, eta, wts, B, tip, out, x, xd, scratch)."""
    par, bpar, xi, wi, eta, wts, B, tip3, tip, out = geometry(ctx)
    n = int(ctx[H_N])
    N = int(ctx[H_NODES])
    nb = int(ctx[H_NB])
    nx = int(ctx[H_NX])
    nout = int(ctx[H_NOUT])
    o = HDR + NPAR + nb + 4 * N + 3 * N * n + 4 * n + nout
    x = ctx[o:o + nx]
    o += nx
    xd = ctx[o:o + nx]
    o += nx
    scratch = ctx[o:o + SCRATCH]
    return par, bpar, xi, wi, eta, wts, B, tip, out, x, xd, scratch


@njit(cache=True, inline="always")
def fill_nodes(ctx, g, pt, eA):
    """Map the quadrature rule to [0, eA] and evaluate the mode shapes at the nodes and
    at the tip. g: the tuple of :func:`geometry`; pt: a 1-element scratch array."""
    par, bpar, xi, wi, eta, wts, B, tip3, tip, out = g
    n = int(ctx[H_N])
    h = 0.5 * eA
    for k in range(xi.shape[0]):
        eta[k] = h * (1.0 + xi[k])
        wts[k] = h * wi[k]
    code = int(ctx[H_CODE])
    L = par[P_L]
    eval_modes(code, bpar, L, n, eta, B)
    pt[0] = eA
    eval_modes(code, bpar, L, n, pt, tip3)


@njit(cache=True)
def _scratch_pt(ctx):
    n = int(ctx[H_N])
    N = int(ctx[H_NODES])
    o = (HDR + NPAR + int(ctx[H_NB]) + 4 * N + 3 * N * n + 4 * n + int(ctx[H_NOUT])
         + 2 * int(ctx[H_NX]))
    return ctx[o:o + 1]


@njit(cache=True)
def set_nodes(ctx, eA):
    """Map the quadrature rule to [0, eA] and evaluate the mode shapes there."""
    fill_nodes(ctx, geometry(ctx), _scratch_pt(ctx), eA)


@njit(cache=True)
def call(kern, ctx, x, xd, out):
    """Evaluate one generated kernel at (x, xd) into out (nodes set from x[n] = eta_A)."""
    g = geometry(ctx)
    n = int(ctx[H_N])
    fill_nodes(ctx, g, _scratch_pt(ctx), x[n])
    kern(x, xd, g[0], g[4], g[5], g[6], g[8], out)


@njit(cache=True)
def call_same_nodes(kern, ctx, x, xd, out):
    """Like :func:`call` but reuses the nodes of the previous call (same eta_A)."""
    g = geometry(ctx)
    kern(x, xd, g[0], g[4], g[5], g[6], g[8], out)


@njit(cache=True, inline="always")
def newton_eta(kern, ctx, g, x, xd, pt, e0, oF, oA, tol):
    """eta_A solving the length constraint F(q, eta_A) = 0 for q = x[:n] (safeguarded
    Newton), with any kernel whose output holds F at ``oF`` and A[0..n] from ``oA`` (the
    ``constraint`` kernel, or a ``dynamics`` kernel).

    F increases with eta_A (dF/deta_A = w(eta_A) >= 1), F(0) = -L < 0 and F(L) >= 0, so
    the root is unique and bracketed by [0, L]; Newton steps leaving the bracket are
    replaced by bisection. e0 outside (0, L] starts from 0.9 L. Stops when |F| <= tol L
    or the step is below rounding. On return x[n] = eta_A, and the nodes (in g) and the
    output g[9] belong to it (it is the last evaluated point), so callers may reuse both.

    Returns
    -------
    (eta_A [m], number of kernel evaluations)
    """
    par = g[0]
    out = g[9]
    n = int(ctx[H_N])
    L = par[P_L]
    lo = 0.0
    hi = L
    e = e0
    if not (e > 0.0 and e <= L):
        e = 0.9 * L
    for it in range(100):
        x[n] = e
        fill_nodes(ctx, g, pt, e)
        kern(x, xd, par, g[4], g[5], g[6], g[8], out)
        F = out[oF]
        if abs(F) <= tol * L:
            return e, it + 1
        if F > 0.0:
            hi = e
        else:
            lo = e
        en = e - F / out[oA + n]
        if not (en > lo and en < hi):
            en = 0.5 * (lo + hi)
        if abs(en - e) <= 4e-16 * e:
            return e, it + 1
        e = en
    return e, 100


@njit(cache=True)
def solve_eta(kc, ctx, q, eA0, tol):
    """eta_A solving F(q, eta_A) = 0 with the scene's ``constraint`` kernel (out = F,
    A_1..A_n, A_eta), using the context's own x, xd and output workspace
    (:func:`newton_eta`).

    Parameters
    ----------
    kc : KernelType
    ctx : ndarray
    q : ndarray (n,)
        Modal amplitudes.
    eA0 : float
        Starting guess [m] (warm start).
    tol : float
        Tolerance on |F| relative to L.

    Returns
    -------
    eA : float
        Tip radial coordinate [m], in (0, L].
    """
    par, bpar, xi, wi, eta, wts, B, tip, out, x, xd, scratch = views(ctx)
    n = int(ctx[H_N])
    for i in range(n):
        x[i] = q[i]
    for i in range(n + 1, x.shape[0]):
        x[i] = par[P_THETA]
    e, nev = newton_eta(kc, ctx, geometry(ctx), x, xd, _scratch_pt(ctx), eA0, 0, 1, tol)
    return e
