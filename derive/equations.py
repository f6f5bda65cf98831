"""Constrained Lagrange equations derived from the energies (SymPy only).

For coordinates x and velocities xd the equations of motion are (paper eq:dynamics)

    D(x) x_dd + h(x, xd) + R xd + G(x) = B tau + lambda A(x),

obtained from the augmented Lagrangian L + lambda F:

* D_ij = d^2 T / d xd_i d xd_j (T is quadratic in the velocities);
* h_i = sum_jk (dD_ij/dx_k - 1/2 dD_jk/dx_i) xd_j xd_k (Christoffel form of
  d/dt dT/dxd - dT/dx without the D x_dd part);
* G = grad U, A = grad F (A_theta = 0: the constraint does not involve theta);
* the velocity-constraint term (dA/dt) . xd = xd^T (d^2 F / dx^2) xd, for the index-1
  form A . x_dd = -(dA/dt) . xd.

The damping R xd is diagonal (C_q, C_theta) and is added at run time. Derivatives with
respect to eta_A of integrals over [0, eta_A] use the Leibniz rule (SymPy's
``Integral._eval_derivative``), so no tip term is typed by hand.
"""
from __future__ import annotations

import sympy as sp

from .energies import Symbols, energies, make_symbols
from .scenes import Scene


def coordinates(S: Symbols, scene: Scene):
    """Coordinates and velocities of the scene (lists of symbols)."""
    x = list(S.q) + [S.eA]
    xd = list(S.qd) + [S.eAd]
    if scene.has_theta_coordinate:
        x.append(S.th)
        xd.append(S.thd)
    return x, xd


JACOBIAN_MAX_MODES = 2


def velocity_monomials(xd):
    """The monomials xd_j xd_k, j <= k, in a fixed order (pairs of indices)."""
    m = len(xd)
    return [(j, k) for j in range(m) for k in range(j, m)]


def derive(scene: Scene) -> dict:
    """All symbolic outputs of a scene, as a dict name -> list of expressions.

    Returns
    -------
    dict
        ``{"symbols": S, "x": x, "xd": xd, "kernels": {kernel_name: [(label, expr), ...]}}``
        Each kernel's list fixes the layout of its ``out`` array.
    """
    S = make_symbols(scene.modes)
    T, U, F = energies(S, scene.beam_gravity)
    if scene.hub in ("static", "locked"):
        # theta is a parameter; no hub velocity (and so no hub inertia J).
        T = T.subs(S.thd, 0)
    x, xd = coordinates(S, scene)
    m = len(x)
    mc = S.n + 1  # coordinates the constraint depends on: q, eta_A
    xc = x[:mc]

    kernels = {}
    A = [sp.diff(F, v) for v in xc]
    kernels["constraint"] = [("F", F)] + [(f"A[{i}]", a) for i, a in enumerate(A)]

    if scene.hub == "static":
        G = [sp.diff(U, v) for v in xc]
        G_th = sp.diff(U, S.th)
        H_U = [[sp.diff(G[i], xc[j]) for j in range(mc)] for i in range(mc)]
        dG_dth = [sp.diff(Gi, S.th) for Gi in G]
        H_F = [[sp.diff(A[i], xc[j]) for j in range(mc)] for i in range(mc)]
        out = [("U", U)]
        out += [(f"G[{i}]", e) for i, e in enumerate(G)]
        out += [("G_theta", G_th)]
        out += [(f"H_U[{i},{j}]", H_U[i][j]) for i in range(mc) for j in range(mc)]
        out += [(f"dG_dtheta[{i}]", e) for i, e in enumerate(dG_dth)]
        out += [("F", F)] + [(f"A[{i}]", a) for i, a in enumerate(A)]
        out += [(f"H_F[{i},{j}]", H_F[i][j]) for i in range(mc) for j in range(mc)]
        kernels["statics"] = out
        return {"symbols": S, "x": x, "xd": xd, "kernels": kernels}

    # Mass matrix: Hessian of T in the velocities.
    D = [[sp.diff(T, xd[i], xd[j]) for j in range(m)] for i in range(m)]
    # Derivatives of D with respect to the coordinates (Leibniz rule for eta_A).
    dD = [[[sp.diff(D[i][j], x[k]) for k in range(m)] for j in range(m)] for i in range(m)]
    h = []
    for i in range(m):
        hi = 0
        for j in range(m):
            for k in range(m):
                hi += (dD[i][j][k] - sp.Rational(1, 2) * dD[j][k][i]) * xd[j] * xd[k]
        h.append(hi)
    G = [sp.diff(U, v) for v in x]
    H_F = [[sp.diff(A[i], xc[j]) for j in range(mc)] for i in range(mc)]
    Adot_xd = sum(H_F[i][j] * xd[i] * xd[j] for i in range(mc) for j in range(mc))

    # Rows the right-hand side needs: all of them, except for a prescribed hub, whose
    # theta row (the torque the hub must supply) is only needed for reporting and goes
    # into its own "torque" kernel.
    rows = range(mc) if scene.hub == "prescribed" else range(m)
    out = [(f"D[{i},{j}]", D[i][j]) for i in rows for j in range(m)]
    out += [(f"h[{i}]", h[i]) for i in rows]
    out += [(f"G[{i}]", G[i]) for i in rows]
    out += [("F", F)] + [(f"A[{i}]", a) for i, a in enumerate(A)]
    out += [("Adot_xd", Adot_xd)]
    kernels["dynamics"] = out
    if scene.hub == "prescribed":
        it = m - 1
        kernels["torque"] = ([(f"D[{it},{j}]", D[it][j]) for j in range(m)]
                             + [(f"h[{it}]", h[it]), (f"G[{it}]", G[it])])
    kernels["energy"] = [("T", T), ("U", U)]

    # Partial derivatives an implicit integrator needs (Newton on the stage equations):
    # with f = -h - G the generalised forces, the right-hand side of the index-1 system
    # [D, -A; A^T, 0][x_dd; lambda] = [f + B tau - R xd; -Adot_xd] has the Jacobian
    # d/dz = KKT^-1 (d rhs/dz - dKKT/dz [x_dd; lambda]), assembled at run time from:
    # df/dx, df/dxd, dD/dx (tensor), dA/dx = H_F, d(Adot_xd)/dx, d(Adot_xd)/dxd.
    # Only up to two modes: beyond, SymPy needs minutes and the kernel grows past 100 kB
    # (an implicit method with more modes falls back to finite differences at run time).
    fvec = [-(h[i] + G[i]) for i in rows] if scene.modes <= JACOBIAN_MAX_MODES else []
    jac = []
    for a, fi in zip(rows, fvec):
        jac += [(f"df_dx[{a},{k}]", sp.diff(fi, x[k])) for k in range(m)]
    for a, fi in zip(rows, fvec):
        jac += [(f"df_dxd[{a},{k}]", sp.diff(fi, xd[k])) for k in range(m)]
    for a in rows:
        for j in range(m):
            jac += [(f"dD_dx[{a},{j},{k}]", dD[a][j][k]) for k in range(m)]
    if fvec:
        for i in range(mc):
            jac += [(f"dA_dx[{i},{k}]", H_F[i][k]) for k in range(mc)]
        jac += [(f"dAdot_dx[{k}]", sp.diff(Adot_xd, x[k])) for k in range(mc)]
        jac += [(f"dAdot_dxd[{k}]", sp.diff(Adot_xd, xd[k])) for k in range(mc)]
    if jac:
        kernels["jacobian"] = jac

    if scene.hub != "driven":
        return {"symbols": S, "x": x, "xd": xd, "kernels": kernels}
    # Coefficients of the velocity monomials in h (the appendix's C_ij for n = 1), only
    # in the full (driven) scene: they serve the appendix check and control design.
    # h_i = sum_{j<=k} Cm[i, (j,k)] xd_j xd_k, Cm = Gamma_ijk + Gamma_ikj (j<k) or Gamma_ijj.
    pairs = velocity_monomials(xd)
    cm = []
    for i in range(m):
        for (j, k) in pairs:
            gam_jk = dD[i][j][k] - sp.Rational(1, 2) * dD[j][k][i]
            if j == k:
                cm.append((f"Cm[{i},{j}{k}]", gam_jk))
            else:
                gam_kj = dD[i][k][j] - sp.Rational(1, 2) * dD[k][j][i]
                cm.append((f"Cm[{i},{j}{k}]", gam_jk + gam_kj))
    kernels["coriolis"] = cm
    return {"symbols": S, "x": x, "xd": xd, "kernels": kernels}
