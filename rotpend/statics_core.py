"""Numba core of the statics: the reduced potential on the constraint manifold, its
derivatives, equilibrium Newton solves, the branch of equilibria and its folds.

Reduced potential (model-notes item 6): V(q, theta) = U(q, eta_A(q), theta) with
eta_A(q) solving F(q, eta_A) = 0. With lambda = G_eta / A_eta (the static multiplier),
Z = [I; -A_q / A_eta] (a basis of the constraint's tangent space):

    dV/dq      = G_q - lambda A_q                         (so A1 G2 - A2 G1 = -A2 dV/dq)
    d2V/dq2    = Z^T (H_U - lambda H_F) Z                 (the reduced Hessian, exact on
                                                           the manifold, not only at rest)
    d(dV/dq)/dtheta = dG_q/dtheta - (dG_eta/dtheta / A_eta) A_q

An equilibrium solves dV/dq = 0; it is stable when the reduced Hessian is positive
definite; a fold (saddle node) has in addition det(d2V/dq2) = 0.

Branch parametrisation: the first-mode branch of equilibria is single valued in q_1
(as the elastica's is in its tip angle), so it is followed with q_1 as the parameter,
solving for (q_2..q_n, theta): this passes through the folds without the turning
points a theta-parametrised continuation meets there.

The static kernel's output layout (derive/equations.py, hub "static"), mc = n + 1:
U, G[mc], G_theta, H_U[mc*mc], dG_dtheta[mc], F, A[mc], H_F[mc*mc].
"""
from __future__ import annotations

import numpy as np
from numba import float64, int64, njit, types

from .core import H_EWARM, H_N, P_G, P_L, P_M, P_THETA, call, solve_eta, views
from .linalg import det_small, is_positive_definite, solve_inplace
from .nbtypes import A1, A2, KernelType

# res layout of `reduced`
R_EA, R_V, R_HOLD, R_LAM, R_ZA, R_STABLE, R_DET, R_WA = 0, 1, 2, 3, 4, 5, 6, 7
R_DV = 8


def res_size(n):
    """Length of the `reduced` result vector for n modes."""
    return R_DV + 2 * n + n * n


@njit(cache=True)
def _offsets(n):
    mc = n + 1
    oG = 1
    oGth = 1 + mc
    oHU = oGth + 1
    odG = oHU + mc * mc
    oF = odG + mc
    oA = oF + 1
    oHF = oA + mc
    return oG, oGth, oHU, odG, oF, oA, oHF


@njit(cache=True)
def reduced(ks, kc, ctx, q, theta, res):
    """Reduced potential and its derivatives at (q, theta), into res.

    res = [eta_A, V, hold torque G_theta, lambda, zeta_A, stable, det(H),
           A_eta = w(eta_A), dV/dq (n), d(dV/dq)/dtheta (n), H (n*n, row major)]
    Units: V [J], dV/dq [J], H [J], hold torque [N m], eta_A and zeta_A [m].
    """
    par, bpar, xi, wi, eta, wts, B, tip, out, x, xd, scratch = views(ctx)
    n = int(ctx[H_N])
    mc = n + 1
    par[P_THETA] = theta
    eA = solve_eta(kc, ctx, q, ctx[H_EWARM], 1e-15)
    ctx[H_EWARM] = eA
    for i in range(n):
        x[i] = q[i]
    x[n] = eA
    call(ks, ctx, x, xd, out)
    oG, oGth, oHU, odG, oF, oA, oHF = _offsets(n)
    Ae = out[oA + n]
    lam = out[oG + n] / Ae
    res[R_EA] = eA
    res[R_V] = out[0]
    res[R_HOLD] = out[oGth]
    res[R_LAM] = lam
    res[R_WA] = Ae
    za = 0.0
    for i in range(n):
        za += tip[0, i] * q[i]
    res[R_ZA] = za
    oDV = R_DV
    oDT = R_DV + n
    oH = R_DV + 2 * n
    dGe = out[odG + n] / Ae
    for i in range(n):
        res[oDV + i] = out[oG + i] - lam * out[oA + i]
        res[oDT + i] = out[odG + i] - dGe * out[oA + i]
    # K = H_U - lam H_F ; Hred = Z^T K Z with Z = [I; z], z_j = -A_j / A_e
    K = np.empty((mc, mc))
    for a in range(mc):
        for b in range(mc):
            K[a, b] = out[oHU + a * mc + b] - lam * out[oHF + a * mc + b]
    H = np.empty((n, n))
    for i in range(n):
        zi = -out[oA + i] / Ae
        for j in range(n):
            zj = -out[oA + j] / Ae
            H[i, j] = K[i, j] + zi * K[n, j] + zj * K[i, n] + zi * zj * K[n, n]
            res[oH + i * n + j] = H[i, j]
    work = np.empty((n, n))
    res[R_DET] = det_small(H, work)
    res[R_STABLE] = 1.0 if is_positive_definite(H, work) else 0.0


@njit(cache=True)
def _energy_scale(ctx):
    par = views(ctx)[0]
    s = par[P_M] * par[P_G] * par[P_L]
    return s if s > 0.0 else 1.0


@njit(cache=True)
def slow_point(ks, kc, ctx, q, theta, res, maxit):
    """With q[0] fixed, solve dV/dq_i = 0 for i >= 1 (Newton on q[1:]); res at the end.
    Returns True when converged (always True for one mode)."""
    n = q.shape[0]
    reduced(ks, kc, ctx, q, theta, res)
    if n == 1:
        return True
    m = n - 1
    scale = _energy_scale(ctx)
    J = np.empty((m, m))
    r = np.empty(m)
    qs = np.empty(m)
    for it in range(maxit):
        err = 0.0
        for i in range(m):
            r[i] = -res[R_DV + 1 + i]
            err = max(err, abs(r[i]))
            for j in range(m):
                J[i, j] = res[R_DV + 2 * n + (i + 1) * n + (j + 1)]
        if err <= 1e-14 * scale:
            return True
        if not solve_inplace(J, r):
            return False
        # damped step: at most 0.25 per amplitude, halved until |dV/dq_rest| decreases
        big = 0.0
        for i in range(m):
            big = max(big, abs(r[i]))
        if big <= 1e-13 and err <= 1e-12 * scale:
            return True  # converged to rounding (ill-conditioned Hessian, many modes)
        t = 1.0 if big <= 0.25 else 0.25 / big
        for i in range(m):
            qs[i] = q[1 + i]
        for ls in range(20):
            for i in range(m):
                q[1 + i] = qs[i] + t * r[i]
            reduced(ks, kc, ctx, q, theta, res)
            e2 = 0.0
            for i in range(m):
                e2 = max(e2, abs(res[R_DV + 1 + i]))
            if e2 < err:
                break
            t *= 0.5
    return False


@njit(cache=True)
def slow_slope(res, n):
    """Total derivative of dV/dq_1 along the slow curve (Schur complement of H)."""
    oH = R_DV + 2 * n
    h11 = res[oH]
    if n == 1:
        return h11
    m = n - 1
    J = np.empty((m, m))
    v = np.empty(m)
    for i in range(m):
        v[i] = res[oH + (i + 1) * n]
        for j in range(m):
            J[i, j] = res[oH + (i + 1) * n + (j + 1)]
    w = v.copy()
    if not solve_inplace(J, w):
        return h11
    s = h11
    for i in range(m):
        s -= res[oH + (i + 1)] * w[i]
    return s


@njit(float64(KernelType, KernelType, A1, A1, float64, A1, int64), cache=True)
def branch_point(ks, kc, ctx, q, theta, res, maxit):
    """With q[0] fixed, solve dV/dq = 0 for (q[1:], theta) by Newton, starting from
    (q[1:], theta). Returns theta [rad] (NaN when Newton fails); res at the solution."""
    n = q.shape[0]
    scale = _energy_scale(ctx)
    J = np.empty((n, n))
    r = np.empty(n)
    th = theta
    for it in range(maxit):
        reduced(ks, kc, ctx, q, th, res)
        err = 0.0
        for i in range(n):
            r[i] = -res[R_DV + i]
            err = max(err, abs(r[i]))
            for j in range(n - 1):
                J[i, j] = res[R_DV + 2 * n + i * n + (j + 1)]
            J[i, n - 1] = res[R_DV + n + i]
        if err <= 1e-14 * scale:
            return th
        if not solve_inplace(J, r):
            return np.nan
        big = 0.0
        for j in range(n):
            big = max(big, abs(r[j]))
        if big <= 1e-13 and err <= 1e-12 * scale:
            return th  # converged to rounding (ill-conditioned Hessian, many modes)
        for j in range(n - 1):
            q[1 + j] += r[j]
        step = r[n - 1]
        if step > 0.5:
            step = 0.5
        elif step < -0.5:
            step = -0.5
        th += step
    return np.nan


@njit(types.void(KernelType, KernelType, A1, A2, float64, A1, A1, A1, A1), cache=True)
def scan(ks, kc, ctx, Q, theta, g, dg, ok, eA):
    """Along the slow curve at fixed theta: Q[k, 0] given (q_1 grid), Q[k, 1:] filled
    (Q[0, 1:] is the initial guess, then warm-started from the previous point);
    g = dV/dq_1, dg its total slope."""
    n = Q.shape[1]
    q = np.empty(n)
    res = np.empty(R_DV + 2 * n + n * n)
    for i in range(1, n):
        q[i] = Q[0, i]
    for k in range(Q.shape[0]):
        q[0] = Q[k, 0]
        good = slow_point(ks, kc, ctx, q, theta, res, 50)
        for i in range(n):
            Q[k, i] = q[i]
        g[k] = res[R_DV]
        dg[k] = slow_slope(res, n)
        ok[k] = 1.0 if good else 0.0
        eA[k] = res[R_EA]
        if not good:
            # the slow curve ended (or Newton lost it): a diverged point must not seed
            # the next ones; the rest of this sweep is marked invalid
            for j in range(k + 1, Q.shape[0]):
                ok[j] = 0.0
                g[j] = np.nan
                dg[j] = np.nan
            break


@njit(int64(KernelType, KernelType, A1, A1, float64, A1, int64), cache=True)
def newton_eq(ks, kc, ctx, q, theta, res, maxit):
    """Full Newton on dV/dq(q) = 0 at fixed theta, q updated in place (damped by a
    backtracking line search on |dV/dq|). Returns the iteration count, or -1."""
    n = q.shape[0]
    scale = _energy_scale(ctx)
    J = np.empty((n, n))
    r = np.empty(n)
    qt = np.empty(n)
    reduced(ks, kc, ctx, q, theta, res)
    for it in range(maxit):
        err = 0.0
        for i in range(n):
            r[i] = -res[R_DV + i]
            err = max(err, abs(r[i]))
            for j in range(n):
                J[i, j] = res[R_DV + 2 * n + i * n + j]
        if err <= 1e-13 * scale:
            return it
        if not solve_inplace(J, r):
            return -1
        big = 0.0
        for i in range(n):
            big = max(big, abs(r[i]))
        if big <= 1e-13 and err <= 1e-12 * scale:
            return it
        t = 1.0
        for ls in range(30):
            for i in range(n):
                qt[i] = q[i] + t * r[i]
            reduced(ks, kc, ctx, qt, theta, res)
            e2 = 0.0
            for i in range(n):
                e2 = max(e2, abs(res[R_DV + i]))
            if e2 < err or t < 1e-6:
                break
            t *= 0.5
        for i in range(n):
            q[i] = qt[i]
    return -1


@njit(types.void(KernelType, KernelType, A1, A2, A1, A2, A1), cache=True)
def branch(ks, kc, ctx, Q, TH, RES, ok):
    """The branch of equilibria parametrised by q_1 = Q[k, 0]: fills Q[k, 1:], TH[k]
    (hub angle, rad) and RES[k] (the `reduced` vector). TH[0] is the initial guess."""
    n = Q.shape[1]
    q = np.empty(n)
    for i in range(n):
        q[i] = Q[0, i]
    th = TH[0]
    for k in range(Q.shape[0]):
        q[0] = Q[k, 0]
        t = branch_point(ks, kc, ctx, q, th, RES[k], 40)
        TH[k] = t
        for i in range(n):
            Q[k, i] = q[i]
        if np.isfinite(t):
            th = t
            ok[k] = 1.0
        else:  # the branch ended: stop (a diverged point must not seed the next)
            for j in range(k, Q.shape[0]):
                ok[j] = 0.0
                TH[j] = np.nan
            break


@njit(float64(KernelType, KernelType, A1, float64, float64, A1, float64, A1), cache=True)
def fold_on_branch(ks, kc, ctx, qa, qb, q, theta, res):
    """Refine a fold bracketed by q_1 in [qa, qb] (det of the reduced Hessian changes
    sign) with the Illinois method on det along the branch. q and theta: a branch
    point near the bracket (warm start), updated. Returns the fold's theta [rad]."""
    q[0] = qa
    th = branch_point(ks, kc, ctx, q, theta, res, 40)
    fa = res[R_DET]
    q[0] = qb
    thb = branch_point(ks, kc, ctx, q, th, res, 40)
    fb = res[R_DET]
    a, b = qa, qb
    tha = th
    side = 0
    thc = thb
    for it in range(200):
        c = (a * fb - b * fa) / (fb - fa)
        if not (c > min(a, b) and c < max(a, b)):
            c = 0.5 * (a + b)
        q[0] = c
        thc = branch_point(ks, kc, ctx, q, 0.5 * (tha + thb), res, 40)
        fc = res[R_DET]
        if fc == 0.0 or abs(b - a) < 1e-15 * (1.0 + abs(c)):
            break
        if (fc > 0) == (fb > 0):
            b, fb, thb = c, fc, thc
            if side == 1:
                fa *= 0.5
            side = 1
        else:
            a, fa, tha = c, fc, thc
            if side == -1:
                fb *= 0.5
            side = -1
        if abs(b - a) < 1e-14 * (1.0 + abs(c)):
            break
    return thc


@njit(int64(KernelType, KernelType, A1, A1, A1, int64), cache=True)
def fold_direct(ks, kc, ctx, z, res, maxit):
    """Direct fold solve: Newton on the extended system dV/dq(q, theta) = 0,
    det(d2V/dq2)(q, theta) = 0 for z = (q_1..q_n, theta), in place. The derivatives of
    det are taken by central differences (step 1e-6); the others are analytic.
    Returns the iteration count or -1."""
    n = z.shape[0] - 1
    q = np.empty(n)
    qp = np.empty(n)
    resp = np.empty(res.shape[0])
    J = np.empty((n + 1, n + 1))
    r = np.empty(n + 1)
    scale = _energy_scale(ctx)
    for it in range(maxit):
        for i in range(n):
            q[i] = z[i]
        th = z[n]
        reduced(ks, kc, ctx, q, th, res)
        d0 = res[R_DET]
        err = 0.0
        for i in range(n):
            r[i] = -res[R_DV + i]
            err = max(err, abs(r[i]) / scale)
            for j in range(n):
                J[i, j] = res[R_DV + 2 * n + i * n + j]
            J[i, n] = res[R_DV + n + i]
        r[n] = -d0
        err = max(err, abs(d0) / scale**n)
        # d det / d z by central differences
        for j in range(n + 1):
            hstep = 1e-6
            for i in range(n):
                qp[i] = q[i]
            if j < n:
                qp[j] += hstep
                reduced(ks, kc, ctx, qp, th, resp)
                dp = resp[R_DET]
                qp[j] -= 2 * hstep
                reduced(ks, kc, ctx, qp, th, resp)
                dm = resp[R_DET]
            else:
                reduced(ks, kc, ctx, qp, th + hstep, resp)
                dp = resp[R_DET]
                reduced(ks, kc, ctx, qp, th - hstep, resp)
                dm = resp[R_DET]
            J[n, j] = (dp - dm) / (2 * hstep)
        if err <= 1e-13:
            reduced(ks, kc, ctx, q, th, res)
            return it
        if not solve_inplace(J, r):
            return -1
        small = True
        for i in range(n + 1):
            z[i] += r[i]
            if abs(r[i]) > 1e-15 * (1.0 + abs(z[i])):
                small = False
        if small:
            reduced(ks, kc, ctx, z[:n].copy(), z[n], res)
            return it
    return -1


@njit(types.void(KernelType, KernelType, A1, A2, float64, A2), cache=True)
def reduced_many(ks, kc, ctx, Q, theta, RES):
    """`reduced` at many q (rows of Q), warm-starting the constraint solve."""
    for k in range(Q.shape[0]):
        reduced(ks, kc, ctx, Q[k], theta, RES[k])


@njit(float64(KernelType, KernelType, A1, int64, float64), cache=True)
def q1_range(ks, kc, ctx, n, wmax):
    """|q_1| where the single-mode shape q = (q_1, 0, ..) reaches the tip slope
    w(eta_A) = wmax (bisection on q_1)."""
    q = np.zeros(n)
    res = np.empty(R_DV + 2 * n + n * n)
    lo, hi = 0.0, 0.5
    for _ in range(60):
        q[0] = hi
        reduced(ks, kc, ctx, q, 0.0, res)
        if res[R_WA] >= wmax:
            break
        lo, hi = hi, 2.0 * hi
    for _ in range(20):  # a range, not a result: 1e-6 relative is plenty
        mid = 0.5 * (lo + hi)
        q[0] = mid
        reduced(ks, kc, ctx, q, 0.0, res)
        if res[R_WA] >= wmax:
            hi = mid
        else:
            lo = mid
    return hi


@njit(cache=True)
def _half_branch(ks, kc, ctx, grid, Q, TH, RES, ok):
    """Follow the branch along grid (from q_1 = grid[0] ~ 0 outwards); stops at the
    first point without a solution (the branch's end), marking the rest invalid."""
    n = Q.shape[1]
    q = np.zeros(n)
    th = 0.0
    for k in range(grid.shape[0]):
        q[0] = grid[k]
        t = branch_point(ks, kc, ctx, q, th, RES[k], 40)
        TH[k] = t
        for i in range(n):
            Q[k, i] = q[i]
        if np.isfinite(t):
            th = t
            ok[k] = 1.0
        else:
            for j in range(k, grid.shape[0]):
                ok[j] = 0.0
                TH[j] = np.nan
                Q[j, 0] = grid[j]
            break


@njit(float64(KernelType, KernelType, A1, int64, float64, float64), cache=True)
def branch_extent(ks, kc, ctx, n, qmax, side):
    """How far (|q_1|) the branch of equilibria extends on one side (side = -1 or +1),
    at most qmax: every equilibrium at any hub angle lies on the branch, so scans need
    not go beyond. Walks outwards in steps of qmax/40 from q_1 = 0, then bisects between
    the last point with a solution and the first without."""
    q = np.zeros(n)
    res = np.empty(R_DV + 2 * n + n * n)
    th = 0.0
    good = 0.0
    qs = np.zeros(n)
    ths = 0.0
    step = qmax / 40.0
    bad = -1.0
    for k in range(1, 41):
        q[0] = side * k * step
        t = branch_point(ks, kc, ctx, q, th, res, 40)
        if not np.isfinite(t):
            bad = k * step
            break
        th = t
        good = k * step
        for i in range(n):
            qs[i] = q[i]
        ths = th
    if bad < 0:
        return qmax
    for it in range(20):
        mid = 0.5 * (good + bad)
        for i in range(n):
            q[i] = qs[i]
        q[0] = side * mid
        t = branch_point(ks, kc, ctx, q, ths, res, 40)
        if np.isfinite(t):
            good = mid
            for i in range(n):
                qs[i] = q[i]
            ths = t
        else:
            bad = mid
    return bad


@njit(int64(KernelType, KernelType, A1, int64, int64, float64, int64, A2), cache=True)
def find_folds(ks, kc, ctx, n, npts, qmax, sides, FOLDS):
    """Folds of the branch on q_1 in [-qmax, qmax] (npts points per side, denser near 0,
    followed outwards from q_1 = 0), refined with `fold_on_branch`. sides: 0 both,
    -1 or +1 one half of the branch only. FOLDS rows: [theta, eta_A, zeta_A, q_1..q_n].
    Returns the number found."""
    nres = R_DV + 2 * n + n * n
    count = 0
    res = np.empty(nres)
    for side in (-1.0, 1.0):
        if sides != 0 and side != sides:
            continue
        grid = np.empty(npts)
        for k in range(npts):
            u = k / (npts - 1.0)
            grid[k] = side * qmax * np.sinh(3.0 * u) / np.sinh(3.0)
        Q = np.empty((npts, n))
        TH = np.empty(npts)
        RES = np.empty((npts, nres))
        ok = np.empty(npts)
        _half_branch(ks, kc, ctx, grid, Q, TH, RES, ok)
        for k in range(npts - 1):
            if ok[k] > 0 and ok[k + 1] > 0 and RES[k, R_DET] * RES[k + 1, R_DET] < 0:
                if count >= FOLDS.shape[0]:
                    return count
                q = Q[k].copy()
                th = fold_on_branch(ks, kc, ctx, Q[k, 0], Q[k + 1, 0], q, TH[k], res)
                FOLDS[count, 0] = th
                FOLDS[count, 1] = res[R_EA]
                FOLDS[count, 2] = res[R_ZA]
                for i in range(n):
                    FOLDS[count, 3 + i] = q[i]
                count += 1
    return count
