"""Figures (matplotlib, Agg backend): beam shapes, S-curves, the critical angle against
the load, the equilibrium function and potential wells, dynamics, sweeps.

The drawing functions take computed data (from the API, see :mod:`rotpend.paper`) and a
file path, draw one figure and save it as PNG. All angles are *drawn* in degrees and
lengths in millimetres; the data passed in is SI (radians, metres).

Conventions of every figure: the one-mode assumed-modes model (AMM) in blue, the exact
elastica in orange; stable equilibria solid, unstable dashed; saddle nodes (folds) as
black diamonds.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

__all__ = ["amm_shape", "plot_shapes", "plot_scurve", "plot_theta0_vs_load",
           "plot_equilibrium_function", "plot_dynamics", "plot_experiment", "plot_heatmap",
           "plot_sweep_1d", "plot_eigenvalues", "AMM_COLOR", "ELASTICA_COLOR"]

AMM_COLOR = "tab:blue"
ELASTICA_COLOR = "tab:orange"
FOLD_STYLE = dict(marker="D", color="k", ms=6, ls="none", zorder=5)
MM = 1e3


def _plt():
    import matplotlib
    if matplotlib.get_backend().lower() != "agg":
        matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt
    return plt


def _save(fig, path):
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=130, bbox_inches="tight")
    _plt().close(fig)
    return path


def amm_shape(model, eq, npts=101, frame="global"):
    """Deformed shape of an AMM equilibrium.

    Parameters
    ----------
    model : rotpend.Model
        The model the equilibrium belongs to (basis, modes, L).
    eq : rotpend.Equilibrium
        The equilibrium (q, eta_A, theta).
    npts : int
        Points along eta in [0, eta_A].
    frame : {"global", "local"}
        ``"global"``: (x, y) from the hub centre [m]; ``"local"``: (eta, zeta) from the
        clamp [m].

    Returns
    -------
    tuple of ndarray
        zeta(eta) = sum_i phi_i(eta) q_i, and in the global frame
        x = (R + eta) sin th + zeta cos th, y = (R + eta) cos th - zeta sin th.
    """
    if hasattr(model, "shape"):
        return model.shape(eq, npts=int(npts), frame=frame)
    from .modes import mode_shapes

    eta = np.linspace(0.0, eq.eta_A, int(npts))
    kw = {}
    if model.basis == "loaded":
        kw = {"kbar": model._bpar[0], "beta_L": model._bpar[1:]}
    phi = mode_shapes(model.basis, model.modes, model.params.L, eta, derivatives=0, **kw)[0]
    zeta = phi @ np.asarray(eq.q, dtype=float)
    if frame == "local":
        return eta, zeta
    if frame != "global":
        raise ValueError(f"frame must be 'global' or 'local', got {frame!r}")
    th, R = eq.theta, model.params.R
    x = (R + eta) * math.sin(th) + zeta * math.cos(th)
    y = (R + eta) * math.cos(th) - zeta * math.sin(th)
    return x, y


def _draw_hub(ax, R, theta):
    plt = _plt()
    if R > 0:
        ax.add_patch(plt.Circle((0, 0), R * MM, facecolor="0.85", edgecolor="0.3", lw=1.2,
                                zorder=1))
    # the radial line through the clamp, and the vertical for reference
    ax.plot([0, R * MM * math.sin(theta)], [0, R * MM * math.cos(theta)], color="0.3", lw=1.5,
            zorder=2)
    ax.plot([0], [0], "k+", ms=8, zorder=3)


def _shape_panel(ax, panel, R, L, title):
    th = panel["theta"]
    _draw_hub(ax, R, th)
    for kind, color, lw in (("amm", AMM_COLOR, 2.0), ("elastica", ELASTICA_COLOR, 1.6)):
        for x, y, stable in panel.get(kind, []):
            ax.plot(np.asarray(x) * MM, np.asarray(y) * MM, color=color, lw=lw,
                    ls="-" if stable else "--", zorder=4)
            ax.plot(x[-1] * MM, y[-1] * MM, "o", color=color, ms=6 if stable else 5,
                    mfc=color if stable else "white", zorder=5)
    # the undeformed radial beam direction (thin dotted)
    ext = (R + L) * MM
    ax.plot([0, ext * math.sin(th)], [0, ext * math.cos(th)], ":", color="0.6", lw=0.8)
    ax.set_title(title, fontsize=10)
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.grid(alpha=0.3)


def plot_shapes(panels, R, L, path, suptitle=None):
    """Equilibrium shapes in the global frame, one panel per hub angle (paper Fig. 2).

    Parameters
    ----------
    panels : list of dict
        Each ``{"theta": rad, "amm": [(x, y, stable), ...], "elastica": [...]}``; x, y
        arrays [m] from the hub centre.
    R, L : float
        Hub radius and beam length [m] (hub drawn to scale).
    path : path-like
        Output PNG.
    """
    plt = _plt()
    n = len(panels)
    ncol = 2 if n > 1 else 1
    nrow = math.ceil(n / ncol)
    size = (5.2 * ncol, 4.6 * nrow) if n > 1 else (6.6, 6.2)
    fig, axes = plt.subplots(nrow, ncol, figsize=size, squeeze=False)
    xs = [np.asarray(x) for p in panels for k in ("amm", "elastica") for x, _, _ in p.get(k, [])]
    ys = [np.asarray(y) for p in panels for k in ("amm", "elastica") for _, y, _ in p.get(k, [])]
    if xs:
        xm = max(np.max(np.abs(x)) for x in xs) * MM * 1.1
        xm = max(xm, R * MM * 1.2)
        ymax = max(np.max(y) for y in ys) * MM * 1.05
    else:
        xm, ymax = (R + L) * MM, (R + L) * MM
    for ax, panel in zip(axes.flat, panels):
        na = len(panel.get("amm", []))
        ne = len(panel.get("elastica", []))
        title = (f"hub angle theta = {math.degrees(panel['theta']):g} deg: "
                 f"{na} AMM / {ne} elastica equilibria")
        _shape_panel(ax, panel, R, L, title)
        ax.set_xlim(-xm, xm)
        ax.set_ylim(-R * MM * 1.2, ymax)
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    from matplotlib.lines import Line2D
    handles = [Line2D([], [], color=AMM_COLOR, lw=2, label="AMM (one mode), stable"),
               Line2D([], [], color=AMM_COLOR, lw=2, ls="--", label="AMM, unstable"),
               Line2D([], [], color=ELASTICA_COLOR, lw=1.6, label="exact elastica, stable"),
               Line2D([], [], color=ELASTICA_COLOR, lw=1.6, ls="--", label="elastica, unstable"),
               Line2D([], [], marker="o", color="0.3", ls="none", label="tip mass M")]
    fig.legend(handles=handles, loc="lower center", ncol=3, fontsize=9, frameon=False,
               bbox_to_anchor=(0.5, -0.01))
    fig.suptitle(suptitle or "Equilibrium shapes of the buckled beam on the hub "
                 "(hub drawn grey, clamp at its rim)", fontsize=11)
    fig.tight_layout(rect=(0, 0.06, 1, 0.97))
    return _save(fig, path)


def _branch_lines(ax, x, y, stable, color, label, lw=2.0):
    """Plot a branch split into stable (solid) and unstable (dashed) runs."""
    x = np.asarray(x); y = np.asarray(y); stable = np.asarray(stable, bool)
    first = {True: True, False: True}
    start = 0
    for k in range(1, len(x) + 1):
        if k == len(x) or stable[k] != stable[start]:
            # include the next point so that runs join up
            end = min(k + 1, len(x))
            s = bool(stable[start])
            lab = None
            if first[s]:
                lab = f"{label}, {'stable' if s else 'unstable'}"
                first[s] = False
            ax.plot(x[start:end], y[start:end], color=color, lw=lw, ls="-" if s else "--",
                    label=lab)
            start = k


def plot_scurve(amm, elastica_curve, path, theta_lim_deg=(-4.0, 4.0), mark_deg=(0, 1, 2, 3),
                title=None):
    """The S-curve zeta_A vs theta with stable/unstable branches and folds (paper Fig. 3).

    Parameters
    ----------
    amm : rotpend.SCurve
        AMM branch (theta [rad], zeta_A [m], stable, folds).
    elastica_curve : dict or None
        :func:`rotpend.elastica.scurve` output.
    path : path-like
    theta_lim_deg : (float, float)
        Hub-angle window drawn [deg].
    mark_deg : sequence of float
        Hub angles marked by thin vertical lines (the paper's four cases).
    """
    plt = _plt()
    fig, ax = plt.subplots(figsize=(7.5, 5.2))
    lo, hi = theta_lim_deg
    for th in mark_deg:
        ax.axvline(th, color="0.75", lw=0.8, zorder=0)
    _branch_lines(ax, np.degrees(amm.theta), amm.zeta_A * MM, amm.stable, AMM_COLOR,
                  "AMM (one mode)")
    notes = []
    for k, f in enumerate(amm.folds):
        ax.plot(math.degrees(f.theta), f.zeta_A * MM, **FOLD_STYLE,
                label="saddle nodes (folds)" if k == 0 else None)
        if f.theta > 0:
            notes.append((f"AMM theta_0 = {math.degrees(f.theta):.3f} deg",
                          math.degrees(f.theta), f.zeta_A * MM, AMM_COLOR))
    if elastica_curve is not None:
        e = elastica_curve
        _branch_lines(ax, np.degrees(e["theta"]), np.asarray(e["zeta_A"]) * MM, e["stable"],
                      ELASTICA_COLOR, "exact elastica", lw=1.6)
        for th, z, _psi in e["folds"]:
            if lo <= math.degrees(th) <= hi:
                ax.plot(math.degrees(th), z * MM, **FOLD_STYLE)
                if th > 0:
                    notes.append((f"elastica theta_0 = {math.degrees(th):.3f} deg",
                                  math.degrees(th), z * MM, ELASTICA_COLOR))
    # fold labels in the empty region right of the folds, with arrows
    if notes:
        xt = hi - 0.02 * (hi - lo)
        for k, (txt, x, y, col) in enumerate(sorted(notes, key=lambda n: n[1])):
            ax.annotate(txt, (x, y), xytext=(xt, y * (-0.35 + 0.5 * k)), fontsize=9, color=col,
                        ha="right", arrowprops=dict(arrowstyle="->", color=col, lw=0.8))
    ax.set_xlim(lo, hi)
    ax.axhline(0, color="0.5", lw=0.6)
    ax.set_xlabel("hub angle theta [deg]")
    ax.set_ylabel("tip tangential displacement zeta_A [mm]")
    ax.set_title(title or "S-curve of the equilibria: tip displacement vs hub angle")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    return _save(fig, path)


def plot_theta0_vs_load(ratios, theta0_amm, theta0_el, path, preset=None, exp_deg=None,
                        fold_back=None, title=None):
    """Critical hub angle theta_0 against the load ratio M / M_cr (paper Fig. 4).

    Parameters
    ----------
    ratios : array_like
        M / M_cr.
    theta0_amm, theta0_el : array_like
        theta_0 [rad] of the AMM and of the elastica (NaN where not available).
    preset : (float, float), optional
        (M / M_cr, theta_0 [rad]) of the paper preset, marked.
    exp_deg : float, optional
        The experimental theta_0 [deg], drawn as a horizontal line.
    fold_back : float, optional
        Load ratio beyond which the exact elastica folds back past 90 deg (the one-mode
        eta-parametrised model cannot follow): the region is shaded.
    """
    plt = _plt()
    fig, ax = plt.subplots(figsize=(7.0, 4.8))
    ax.plot(ratios, np.degrees(theta0_amm), "-", color=AMM_COLOR, lw=2, label="AMM (one mode)")
    if theta0_el is not None:
        ax.plot(ratios, np.degrees(theta0_el), "-", color=ELASTICA_COLOR, lw=1.6,
                label="exact elastica")
    if preset is not None:
        ax.plot(preset[0], math.degrees(preset[1]), "o", color="k", ms=6,
                label=f"paper preset: M/M_cr = {preset[0]:.3f}, theta_0 = "
                      f"{math.degrees(preset[1]):.2f} deg")
    if exp_deg is not None:
        ax.axhline(exp_deg, color="0.4", ls=":", lw=1.2,
                   label=f"experiment (paper): theta_0 ~ {exp_deg:g} deg")
    if fold_back is not None and np.max(ratios) > fold_back:
        ax.axvspan(fold_back, np.max(ratios), color="0.92", zorder=0,
                   label=f"M/M_cr > {fold_back:.3f}: elastica folds back past 90 deg "
                         "(one-mode AMM not valid)")
    ax.set_xlabel("load ratio M / M_cr  (M_cr = pi^2 EI / (4 L^2 g))")
    ax.set_ylabel("critical hub angle theta_0 [deg]")
    ax.set_title(title or "Critical hub angle (saddle node) vs tip mass")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    return _save(fig, path)


def plot_equilibrium_function(q, curves, path, roots=None, title=None):
    """A1 G2 - A2 G1 vs q (a) and the reduced potential V(q) (b) (paper Fig. 5).

    Parameters
    ----------
    q : ndarray
        Modal amplitudes (dimensionless).
    curves : list of dict
        ``{"theta": rad, "f": A1 G2 - A2 G1 [N] on q, "V": V(q) [J] on q}``, optionally
        ``"label"``.
    roots : list of list of (q, stable), optional
        Equilibria per curve (marked).
    """
    plt = _plt()
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.8))
    cmap = plt.get_cmap("viridis")
    n = len(curves)
    for k, c in enumerate(curves):
        col = cmap(k / max(n - 1, 1) * 0.9)
        lab = c.get("label") or f"theta = {math.degrees(c['theta']):.4g} deg"
        a1.plot(q, c["f"] * MM, color=col, lw=1.8, label=lab)
        a2.plot(q, c["V"] * MM, color=col, lw=1.8, label=lab)
        if roots is not None:
            for qr, stable, f_r, V_r in roots[k]:
                a1.plot(qr, 0.0, "o", color=col, mfc=col if stable else "white", ms=6)
                a2.plot(qr, V_r * MM, "o", color=col, mfc=col if stable else "white", ms=6)
    a1.axhline(0, color="k", lw=0.8)
    a1.set_xlabel("modal amplitude q [-]")
    a1.set_ylabel("A1 G2 - A2 G1 [mN]")
    a1.set_title("(a) equilibrium function A1 G2 - A2 G1 (zeros = equilibria)")
    a2.set_xlabel("modal amplitude q [-]")
    a2.set_ylabel("potential energy V(q) - V(0) [mJ]")
    a2.set_title("(b) reduced potential energy wells V(q)")
    from matplotlib.lines import Line2D
    extra = [Line2D([], [], marker="o", color="0.3", ls="none", label="stable equilibrium"),
             Line2D([], [], marker="o", color="0.3", mfc="white", ls="none",
                    label="unstable equilibrium")]
    for ax in (a1, a2):
        ax.grid(alpha=0.3)
        h, _ = ax.get_legend_handles_labels()
        ax.legend(handles=h + extra, fontsize=8)
    fig.suptitle(title or "Equilibrium condition and potential energy of the one-mode AMM",
                 fontsize=11)
    fig.tight_layout()
    return _save(fig, path)


def plot_dynamics(t, q, qdot, path, eq_q=None, eq_stable=None, t_settle=None, t_trapped=None,
                  switches=None, title=None):
    """Time series q(t) (a) and phase plot q vs qdot (b) (paper Fig. 6).

    Parameters
    ----------
    t, q, qdot : ndarray
        Time [s], modal amplitude and its rate [1/s] (first mode).
    eq_q, eq_stable : sequence, optional
        q of the static equilibria at the hub angle, and their stability (marked).
    t_settle : float, optional
        Settling time [s], marked.
    t_trapped : float, optional
        Time [s] from which the motion stays in one well, marked.
    switches : sequence of float, optional
        Times [s] of crossings of the unstable equilibrium (marked on q(t)).
    """
    plt = _plt()
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12.5, 4.8))
    a1.plot(t, q, color=AMM_COLOR, lw=0.9, label="q(t)")
    a2.plot(q, qdot, color=AMM_COLOR, lw=0.6, label="trajectory")
    a2.plot(q[0], qdot[0], "s", color="tab:green", ms=7, label="start", zorder=5)
    a2.plot(q[-1], qdot[-1], "*", color="tab:red", ms=11, label="end", zorder=5)
    if eq_q is not None:
        for k, (qe, st) in enumerate(zip(eq_q, eq_stable)):
            a1.axhline(qe, color="0.4" if st else "tab:red", ls="-" if st else "--", lw=0.9,
                       label=("stable equilibria" if st else "unstable equilibrium")
                       if k in (0, 1) else None)
            a2.plot(qe, 0.0, "o", color="k", mfc="k" if st else "white", ms=7, zorder=6)
    if switches is not None and len(switches) and eq_q is not None:
        qu = [qe for qe, st in zip(eq_q, eq_stable) if not st]
        if qu:
            a1.plot(switches, np.full(len(switches), qu[0]), "x", color="tab:red", ms=7,
                    label=f"{len(switches)} crossings of the unstable equilibrium")
    if t_trapped is not None and np.isfinite(t_trapped):
        a1.axvline(t_trapped, color="tab:purple", ls="-.", lw=1.2,
                   label=f"trapped in one well from t = {t_trapped:.3g} s")
    if t_settle is not None and np.isfinite(t_settle):
        a1.axvline(t_settle, color="tab:green", ls=":", lw=1.4,
                   label=f"settled (2 % band) at t = {t_settle:.3g} s")
    a1.set_xlabel("time t [s]")
    a1.set_ylabel("modal amplitude q [-]")
    a1.set_title("(a) q(t)")
    a2.set_xlabel("modal amplitude q [-]")
    a2.set_ylabel("dq/dt [1/s]")
    a2.set_title("(b) phase plot (equilibria: filled stable, open unstable)")
    for ax in (a1, a2):
        ax.grid(alpha=0.3)
    h, lab = a1.get_legend_handles_labels()
    uniq = dict(zip(lab, h))
    a1.legend(uniq.values(), uniq.keys(), fontsize=8, loc="center right")
    a2.legend(fontsize=8, loc="lower right")
    fig.suptitle(title or "Dynamics with the hub locked", fontsize=11)
    fig.tight_layout()
    return _save(fig, path)


def plot_experiment(angles_deg, amm, el, path, amm_curve=None, el_curve=None, title=None):
    """Stable equilibria at the experimental hub angles: zeta_A and eta_A (paper Fig. 7).

    Parameters
    ----------
    angles_deg : sequence of float
        The hub angles [deg].
    amm, el : list of list of (eta_A, zeta_A)
        Stable equilibria [m] per angle, AMM and elastica.
    amm_curve, el_curve : optional
        The S-curves (rotpend.SCurve / elastica.scurve dict) drawn as thin lines.
    """
    plt = _plt()
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12.5, 4.8))
    lo, hi = min(angles_deg) - 0.5, max(angles_deg) + 0.5
    if amm_curve is not None:
        th = np.degrees(amm_curve.theta)
        m = (th > lo - 1) & (th < hi + 1)
        _branch_lines(a1, th[m], amm_curve.zeta_A[m] * MM, amm_curve.stable[m], AMM_COLOR,
                      "AMM S-curve", lw=0.8)
        _branch_lines(a2, th[m], amm_curve.eta_A[m] * MM, amm_curve.stable[m], AMM_COLOR,
                      "AMM S-curve", lw=0.8)
    if el_curve is not None:
        th = np.degrees(el_curve["theta"])
        m = (th > lo - 1) & (th < hi + 1)
        _branch_lines(a1, th[m], np.asarray(el_curve["zeta_A"])[m] * MM,
                      np.asarray(el_curve["stable"])[m], ELASTICA_COLOR, "elastica S-curve",
                      lw=0.8)
        _branch_lines(a2, th[m], np.asarray(el_curve["eta_A"])[m] * MM,
                      np.asarray(el_curve["stable"])[m], ELASTICA_COLOR, "elastica S-curve",
                      lw=0.8)
    for data, color, mk, lab in ((amm, AMM_COLOR, "o", "AMM stable equilibria"),
                                 (el, ELASTICA_COLOR, "s", "elastica stable equilibria")):
        xs = [a for a, eqs in zip(angles_deg, data) for _ in eqs]
        et = [e[0] for eqs in data for e in eqs]
        ze = [e[1] for eqs in data for e in eqs]
        a1.plot(xs, np.asarray(ze) * MM, mk, color=color, ms=6, label=lab, zorder=5)
        a2.plot(xs, np.asarray(et) * MM, mk, color=color, ms=6, label=lab, zorder=5)
    a1.set_ylabel("tip tangential displacement zeta_A [mm]")
    a2.set_ylabel("tip radial coordinate eta_A [mm]")
    a1.set_title("(a) zeta_A of the stable equilibria")
    a2.set_title("(b) eta_A of the stable equilibria")
    for ax in (a1, a2):
        ax.set_xlim(lo, hi)
        ax.set_xlabel("hub angle theta [deg]")
        ax.grid(alpha=0.3)
    h, lab = a1.get_legend_handles_labels()
    fig.legend(h, lab, loc="lower center", ncol=3, fontsize=9, frameon=False,
               bbox_to_anchor=(0.5, -0.01))
    fig.suptitle(title or "Equilibria at the paper's experimental hub angles "
                 "(no measured data available: model predictions only)", fontsize=11)
    fig.tight_layout(rect=(0, 0.1, 1, 1))
    return _save(fig, path)


def plot_heatmap(x, y, Z, path, xlabel, ylabel, zlabel, title=None, discrete=False):
    """A heat map of a 2-D sweep: Z[i, j] at (x[j], y[i]).

    Parameters
    ----------
    x, y : sequence of float
        Grid values along the two axes (drawn as cell centres).
    Z : ndarray (len(y), len(x))
        Values (NaN drawn blank).
    discrete : bool
        Integer-valued quantity: one colour per value and the value printed in each cell.
    """
    plt = _plt()
    Z = np.asarray(Z, dtype=float)
    fig, ax = plt.subplots(figsize=(7.2, 5.4))
    xi = np.arange(len(x)); yi = np.arange(len(y))
    if discrete and np.isfinite(Z).any():
        vals = np.unique(Z[np.isfinite(Z)])
        cmap = plt.get_cmap("viridis", max(len(vals), 2))
        im = ax.imshow(Z, origin="lower", aspect="auto", cmap=cmap,
                       vmin=vals.min() - 0.5, vmax=vals.max() + 0.5)
        cb = fig.colorbar(im, ax=ax, ticks=vals)
    else:
        im = ax.imshow(Z, origin="lower", aspect="auto", cmap="viridis")
        cb = fig.colorbar(im, ax=ax)
    cb.set_label(zlabel)
    if Z.size <= 400:
        for i in yi:
            for j in xi:
                if np.isfinite(Z[i, j]):
                    txt = f"{Z[i, j]:.0f}" if discrete else f"{Z[i, j]:.3g}"
                    r, g, b, _ = im.cmap(im.norm(Z[i, j]))
                    col = "k" if 0.299 * r + 0.587 * g + 0.114 * b > 0.5 else "w"
                    ax.text(j, i, txt, ha="center", va="center", fontsize=7, color=col)
    step_x = max(1, len(x) // 10); step_y = max(1, len(y) // 10)
    ax.set_xticks(xi[::step_x]); ax.set_xticklabels([f"{v:.4g}" for v in list(x)[::step_x]])
    ax.set_yticks(yi[::step_y]); ax.set_yticklabels([f"{v:.4g}" for v in list(y)[::step_y]])
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title or f"Sweep: {zlabel} over {ylabel} and {xlabel}"
                 + (" (blank: undefined)" if not np.isfinite(Z).all() else ""))
    fig.tight_layout()
    return _save(fig, path)


def plot_sweep_1d(x, y, path, xlabel, ylabel, title=None):
    """A 1-D sweep: y against x (markers, NaN gaps)."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(7.0, 4.6))
    ax.plot(x, y, "o-", color=AMM_COLOR, lw=1.5, ms=5)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title or f"Sweep: {ylabel} vs {xlabel}"
                 + (" (gaps: undefined)" if not np.all(np.isfinite(y)) else ""))
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return _save(fig, path)


def plot_eigenvalues(entries, path, title=None):
    """Eigenvalues of linearisations in the complex plane.

    Parameters
    ----------
    entries : list of (label, eigenvalues, stable)
    """
    plt = _plt()
    fig, ax = plt.subplots(figsize=(6.8, 5.0))
    markers = "oxs^v<>"
    for k, (label, ev, stable) in enumerate(entries):
        ev = np.asarray(ev, dtype=complex)
        ax.plot(ev.real, ev.imag, markers[k % len(markers)], ms=8, mfc="none",
                label=f"{label}, statically {'stable' if stable else 'unstable'}")
    ax.axvline(0, color="k", lw=0.8)
    ax.axhline(0, color="k", lw=0.8)
    ax.set_xlabel("Re(lambda) [1/s]  (> 0: unstable)")
    ax.set_ylabel("Im(lambda) [rad/s]")
    ax.set_title(title or "Eigenvalues of the linearised dynamics")
    ax.grid(alpha=0.3)
    fig.legend(*ax.get_legend_handles_labels(), loc="lower center", fontsize=8, frameon=False,
               bbox_to_anchor=(0.5, 0.0))
    fig.tight_layout(rect=(0, 0.04 + 0.035 * len(entries), 1, 1))
    return _save(fig, path)
