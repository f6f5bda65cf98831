"""Exact (Euler) elastica of the clamped column with a tip dead load, on a tilted hub.

This module is the large-deflection reference for the one-mode model: the static
equilibria of an inextensible, unshearable beam of length ``L`` and bending stiffness
``EI``, clamped at the rim of a hub of radius ``R`` turned by the hub angle ``theta``,
carrying a tip mass ``M`` under gravity (dead load ``P = M g``, pointing along -y).
The beam's own weight is neglected (as in the paper's appendix), except in the optional
``beam_gravity=True`` path of :func:`equilibria`, which is solved numerically.

Sources
-------
* Euler's elastica; the elliptic-integral solution of the clamped-free column under a
  tip dead load: A. E. H. Love, *A Treatise on the Mathematical Theory of Elasticity*,
  4th ed., ch. XIX (sections 260-263, "the elastica"); S. P. Timoshenko and J. M. Gere,
  *Theory of Elastic Stability*, 2nd ed., section 2.7 ("large deflections of buckled
  bars").
* model-notes, item 5 (the exact elastica on the rotating hub: the governing equation,
  the clamp condition ``psi(0) = theta`` with psi measured from the *vertical*, the
  local-frame tip coordinates, and the second variation used for stability).
* The derivation of every closed form used here (tip coordinates through the incomplete
  elliptic integral of the second kind and Jacobi functions, the energy, the
  Sturm-Liouville stability test and the fold asymptotics
  ``theta_0 ~ (pi sqrt(6) / 9) (M/M_cr - 1)^{3/2}``) is written out in
  ``docs/elastica.md``.

Conventions (all SI, angles in radians)
---------------------------------------
* ``s`` in ``[0, L]`` is the arc length from the clamp (s = 0) to the tip (s = L).
* ``psi(s)`` is the tangent angle measured from the global *vertical* (+y), positive
  towards +x (clockwise); the unit tangent is ``(sin psi, cos psi)``.
* ``theta`` is the hub angle, ``theta = 0``: the beam's clamp tangent points straight
  up. Local frame at the clamp: ``e_n = (sin theta, cos theta)`` (radial, along the
  clamp tangent) and ``e_t = (cos theta, -sin theta)``.
* Local tip coordinates: ``eta_A = int_0^L cos(psi - theta) ds`` (radial, along e_n),
  ``zeta_A = int_0^L sin(psi - theta) ds`` (tangential, along e_t).
  Global: ``x = (R + eta) sin theta + zeta cos theta``,
  ``y = (R + eta) cos theta - zeta sin theta``.
* Equilibrium: ``EI psi'' + P sin psi = 0``, ``psi(0) = theta``, ``psi'(L) = 0``.
  Every solution with ``|psi(L)| < pi`` is labelled by its tip angle ``psi_L``; with
  ``k = sin(psi_L / 2)``, ``m = k^2``, ``lambda = sqrt(P / EI)``::

      sin(psi(s) / 2) = k sn(K(m) - lambda (L - s) | m)

  so the hub angle is the single odd function
  ``theta(psi_L) = 2 asin(k sn(K(m) - lambda L | m))`` (:func:`theta_of_tip`), and it
  depends on the parameters only through ``M / M_cr``. For ``theta >= 0`` the pair of
  equilibria that merges at the fold ``theta_0`` (:func:`critical_angle`) has
  ``psi_L < 0`` (bent against the tilt); the surviving branch has ``psi_L > 0``.
* Stability: ``delta^2 E = int_0^L (EI u'^2 - P cos(psi) u^2) ds`` with ``u(0) = 0``;
  an equilibrium is stable iff the lowest eigenvalue of
  ``-EI u'' - P cos(psi) u = mu u``, ``u(0) = 0``, ``u'(L) = 0`` is positive. ``mu``
  has units of N (it is ``P_cr - P`` for the straight column at ``theta = 0``).
* For ``M / M_cr < 9`` (the model's range) all roots of ``theta(psi_L) = theta`` lie on
  the first-mode S-curve; above 9 the same function also carries the higher-mode
  branches, and :func:`equilibria` returns those too.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np
from scipy import special as sp
from scipy.integrate import solve_ivp
from scipy.optimize import brentq, minimize_scalar

from .params import Params, check_real

__all__ = [
    "ElasticaEquilibrium",
    "theta_of_tip",
    "equilibria",
    "critical_angle",
    "scurve",
    "shape",
    "shoot",
    "psi_of_s",
    "ASYMPTOTIC_C",
    "DOUBLE_ROOT_TOL",
]

#: Leading constant of the fold angle, theta_0 ~ C (M/M_cr - 1)^{3/2} [rad]:
#: C = (pi / 6) sqrt(8 / 3) = pi sqrt(6) / 9 (derived in docs/elastica.md).
ASYMPTOTIC_C = math.pi * math.sqrt(6.0) / 9.0

#: A fold is reported as a (single, double) root when |theta - theta_fold| <= this [rad].
DOUBLE_ROOT_TOL = 1e-12

_HALF_PI = 0.5 * math.pi
_N_GLL = 48  # polynomial degree of the spectral-element stability discretisation


@dataclass(frozen=True)
class ElasticaEquilibrium:
    """One static equilibrium of the elastica (SI units, radians).

    Attributes
    ----------
    psi_tip : float
        ``psi_L``, tip tangent angle from the vertical [rad].
    theta : float
        Hub angle [rad].
    eta_A : float
        Tip radial coordinate from the clamp, local frame (along e_n) [m].
    zeta_A : float
        Tip tangential coordinate, local frame (along e_t) [m].
    tip_angle : float
        ``psi_L - theta``, the tip tangent relative to e_n [rad].
    folds_back : bool
        ``|tip_angle| > pi/2``: the tip tangent points back towards the hub side.
    stable : bool
        ``lowest_eigenvalue > 0``.
    energy : float
        ``EI/2 int psi'^2 ds + M g y_A`` [J], ``y_A`` measured from the hub centre
        (it includes ``R cos theta``).
    lowest_eigenvalue : float
        Lowest eigenvalue of the second variation ``-EI u'' - P cos(psi) u``
        (``u(0) = 0``, ``u'(L) = 0``) [N].
    """

    psi_tip: float
    theta: float
    eta_A: float
    zeta_A: float
    tip_angle: float
    folds_back: bool
    stable: bool
    energy: float
    lowest_eigenvalue: float


# --------------------------------------------------------------------------------------
# the closed-form solution
# --------------------------------------------------------------------------------------

def _ellipeinc(phi, m):
    """Incomplete elliptic integral of the 2nd kind E(phi | m), any real phi, 0 <= m <= 1.

    Carlson's symmetric form ``E = s R_F(c^2, 1 - m s^2, 1) - (m/3) s^3 R_D(c^2,
    1 - m s^2, 1)`` after reducing ``phi = n pi + phi_r``, ``|phi_r| <= pi/2``
    (``E(phi) = 2 n E(m) + E(phi_r)``). Used instead of ``scipy.special.ellipeinc``,
    which returns isolated wrong values (jumps of ~0.04 at single doubles, e.g.
    ``ellipeinc(1.1886345680318406, 0.7835818174874849) = 1.0346`` instead of 0.99742;
    scipy issue #19498, still present in scipy 1.17.1).
    """
    phi = np.asarray(phi, dtype=float)
    m = np.asarray(m, dtype=float)
    n = np.round(phi / math.pi)
    r = phi - n * math.pi
    s = np.sin(r)
    c = np.cos(r)
    d = 1.0 - m * s * s
    cc = c * c
    e = s * sp.elliprf(cc, d, 1.0) - (m / 3.0) * s**3 * sp.elliprd(cc, d, 1.0)
    with np.errstate(invalid="ignore"):
        full = np.where(n != 0.0, 2.0 * n * sp.ellipe(m), 0.0)
    return full + e


def _ratio(p: Params) -> float:
    """M / M_cr = P / P_cr (0 without load)."""
    P = p.M * p.g
    return P / p.P_cr if P > 0 else 0.0


def _kminus(psi):
    """K(m) - pi/2 with m = sin^2(psi/2), accurate also for small m (series)."""
    psi = np.asarray(psi, dtype=float)
    k = np.sin(0.5 * psi)
    m = k * k
    c = np.cos(0.5 * psi)
    out = np.empty_like(m)
    small = m < 0.01
    if np.any(small):
        ms = m[small]
        # K(m) = pi/2 sum_n [(2n-1)!!/(2n)!!]^2 m^n; 12 terms: error < 1e-26 for m < 0.01
        term = np.ones_like(ms)
        acc = np.zeros_like(ms)
        coef = 1.0
        for n in range(1, 13):
            coef *= (2 * n - 1) / (2 * n)
            term = term * ms
            acc += coef * coef * term
        out[small] = _HALF_PI * acc
    big = ~small
    if np.any(big):
        out[big] = sp.ellipkm1(c[big] ** 2) - _HALF_PI
    return out


def _lamL_minus(r: float) -> float:
    """lambda L - pi/2 = (pi/2)(sqrt(r) - 1), computed without cancellation."""
    return _HALF_PI * (r - 1.0) / (math.sqrt(r) + 1.0)


def _u0(psi, r):
    """u0 = K(m) - lambda L, the Jacobi argument at the clamp (s = 0)."""
    return _kminus(psi) - _lamL_minus(r)


#: Below this distance of |psi_L| from pi the near-hanging expansion replaces the
#: Jacobi functions (scipy's ellipj loses accuracy for 1 - m < ~1e-9; see docs).
_NH_DELTA = 1e-4


def _nh_phi(eps, x):
    """Near-hanging expansion: psi = sign(psi_L) pi + phi, phi at x = lambda (L - s).

    ``phi'' = lambda^2 sin(phi)`` (in sigma = L - s), ``phi(0) = eps``, ``phi'(0) = 0``:
    ``phi = eps cosh x + eps^3 [(cosh x - cosh 3x)/192 - x sinh x / 16] + O(eps^5)``.
    """
    return eps * np.cosh(x) + eps**3 * ((np.cosh(x) - np.cosh(3.0 * x)) / 192.0
                                         - x * np.sinh(x) / 16.0)


def _nh_split(psi):
    """(near-hanging mask, sign, eps = psi_L - sign pi)."""
    psi = np.asarray(psi, dtype=float)
    sgn = np.where(psi >= 0, 1.0, -1.0)
    nh = math.pi - np.abs(psi) < _NH_DELTA
    return nh, sgn, psi - sgn * math.pi


def _theta_raw(psi, r):
    """theta(psi_L) for |psi_L| <= pi, r = M / M_cr > 0 (vectorised, no checks)."""
    psi = np.asarray(psi, dtype=float)
    nh, sgn, eps = _nh_split(psi)
    pc = np.where(nh, 0.0, psi)
    k = np.sin(0.5 * pc)
    m = k * k
    sn = sp.ellipj(_u0(pc, r), m)[0]
    out = 2.0 * np.arcsin(np.clip(k * sn, -1.0, 1.0))
    if np.any(nh):
        lamL = _HALF_PI * math.sqrt(r)
        out = np.where(nh, sgn * math.pi + _nh_phi(eps, lamL), out)
    return out


def _check_psi(psi_tip, name="psi_tip"):
    a = np.asarray(psi_tip, dtype=float)
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite, in [-pi, pi], got {psi_tip!r}")
    if np.any(np.abs(a) > math.pi):
        raise ValueError(f"{name} must be in [-pi, pi] (tip tangent from the vertical), "
                         f"got max |{name}| = {np.max(np.abs(a)):g}")
    return a


def theta_of_tip(p: Params, psi_tip):
    """Hub angle of the equilibrium whose tip tangent is ``psi_tip``.

    Parameters
    ----------
    p : Params
        Parameters (only ``M / M_cr`` matters).
    psi_tip : float or array_like
        Tip tangent angle(s) from the vertical, ``psi_L`` in ``[-pi, pi]`` [rad].

    Returns
    -------
    float or ndarray
        ``theta = 2 asin(k sn(K(m) - lambda L | m))`` [rad], ``k = sin(psi_L/2)``,
        ``m = k^2``, ``lambda = sqrt(M g / EI)``; odd in ``psi_L``; ``theta(+-pi) = +-pi``
        (the straight hanging beam). Without load (``M g = 0``) it is ``psi_L``.
    """
    a = _check_psi(psi_tip)
    r = _ratio(p)
    if r == 0.0:
        out = a.copy()
    else:
        out = _theta_raw(a, r)
    return float(out) if out.ndim == 0 else out


def _tip_local(p: Params, psi, theta):
    """Closed-form (X, Y) = global tip offset from the clamp, and eta_A, zeta_A [m]."""
    L = p.L
    r = _ratio(p)
    psi = np.asarray(psi, dtype=float)
    if r == 0.0:
        X, Y = L * np.sin(psi), L * np.cos(psi)
    else:
        lamL = _HALF_PI * math.sqrt(r)
        nh, sgn, eps = _nh_split(psi)
        pc = np.where(nh, 0.0, psi)
        k = np.sin(0.5 * pc)
        m = k * k
        sn, cn, dn, ph = sp.ellipj(_u0(pc, r), m)
        # X = int sin psi ds = (2k/lambda) cn(u0);  Y = int cos psi ds
        #   = (2/lambda)(E(m) - E(am u0 | m)) - L
        X = (2.0 * L / lamL) * k * cn
        Y = (2.0 * L / lamL) * (sp.ellipe(m) - _ellipeinc(ph, m)) - L
        if np.any(nh):
            # near hanging: sin psi = -sin phi, cos psi = -cos phi; Gauss quadrature
            xg, wg = _gauss(40)
            xx = 0.5 * lamL * (xg + 1.0)
            phi = _nh_phi(np.atleast_1d(eps)[:, None], xx[None, :])
            Xn = -(0.5 * L) * (np.sin(phi) @ wg)
            Yn = -(0.5 * L) * (np.cos(phi) @ wg)
            X = np.where(nh, Xn.reshape(np.shape(nh)), X)
            Y = np.where(nh, Yn.reshape(np.shape(nh)), Y)
    c, s = math.cos(theta), math.sin(theta)
    eta = s * X + c * Y
    zeta = c * X - s * Y
    return X, Y, eta, zeta


# --------------------------------------------------------------------------------------
# stability: Legendre spectral element (one element, GLL quadrature), symmetric
# --------------------------------------------------------------------------------------

@functools.lru_cache(maxsize=8)
def _gauss(n: int):
    """Gauss-Legendre nodes and weights on [-1, 1]."""
    return np.polynomial.legendre.leggauss(n)


@functools.lru_cache(maxsize=8)
def _gll(N: int):
    """GLL nodes x (ascending, -1..1), weights w and differentiation matrix D."""
    PN = np.polynomial.legendre.Legendre.basis(N)
    x = np.concatenate(([-1.0], np.sort(PN.deriv().roots().real), [1.0]))
    dP = PN.deriv()
    d2P = dP.deriv()
    for _ in range(3):  # Newton polish of the interior nodes
        x[1:-1] -= dP(x[1:-1]) / d2P(x[1:-1])
    Pv = PN(x)
    w = 2.0 / (N * (N + 1) * Pv**2)
    D = np.zeros((N + 1, N + 1))
    for i in range(N + 1):
        for j in range(N + 1):
            if i != j:
                D[i, j] = Pv[i] / (Pv[j] * (x[i] - x[j]))
    D[0, 0] = -N * (N + 1) / 4.0
    D[N, N] = N * (N + 1) / 4.0
    # stiffness on the reference element, clamp node (x = -1) removed, symmetrised
    Kref = D.T @ (w[:, None] * D)
    Kr = Kref[1:, 1:]
    wr = w[1:]
    S = Kr / np.sqrt(np.outer(wr, wr))
    return x, w, D, S


def _sem_nodes(L, N=_N_GLL):
    """Arc-length positions [m] of the free GLL nodes (clamp node excluded)."""
    x = _gll(N)[0]
    return 0.5 * L * (x[1:] + 1.0)


def _lowest_eig_from_cos(p: Params, cospsi, N=_N_GLL):
    """Lowest eigenvalue(s) [N] of -EI u'' - P cos(psi) u given cos(psi) at the free nodes.

    ``cospsi`` has shape (..., N) (values at :func:`_sem_nodes`).
    """
    S = _gll(N)[3]
    P = p.M * p.g
    c = np.asarray(cospsi, dtype=float)
    A = (4.0 * p.EI / p.L**2) * S - P * c[..., :, None] * np.eye(N)
    return np.linalg.eigvalsh(A)[..., 0]


def _cospsi_closed(p: Params, psi, N=_N_GLL):
    """cos(psi(s)) at the free GLL nodes for tip angle(s) psi (closed form)."""
    psi = np.atleast_1d(np.asarray(psi, dtype=float))
    s = _sem_nodes(p.L, N)
    r = _ratio(p)
    if r == 0.0:
        return np.cos(psi)[:, None] * np.ones_like(s)
    lamL = _HALF_PI * math.sqrt(r)
    nh, sgn, eps = _nh_split(psi)
    pc = np.where(nh, 0.0, psi)
    k = np.sin(0.5 * pc)[:, None]
    u = _u0(pc, r)[:, None] + lamL * (s / p.L)[None, :]
    sn = sp.ellipj(u, k * k)[0]
    out = 1.0 - 2.0 * (k * sn) ** 2
    if np.any(nh):
        phi = _nh_phi(eps[:, None], (lamL * (1.0 - s / p.L))[None, :])
        out = np.where(nh[:, None], -np.cos(phi), out)
    return out


def _lowest_eig(p: Params, psi):
    """Lowest second-variation eigenvalue [N] for tip angle(s) psi (closed-form shape)."""
    psi = np.asarray(psi, dtype=float)
    ev = _lowest_eig_from_cos(p, _cospsi_closed(p, psi))
    return ev if psi.ndim else float(ev[0])


def _make_eq(p: Params, psi, theta) -> ElasticaEquilibrium:
    psi = float(psi)
    X, Y, eta, zeta = _tip_local(p, psi, theta)
    P = p.M * p.g
    # EI/2 int psi'^2 = P int (cos psi - cos psi_L) ds  (first integral)
    energy = P * (p.R * math.cos(theta) + 2.0 * float(Y) - p.L * math.cos(psi))
    mu = _lowest_eig(p, psi)
    tip = psi - theta
    return ElasticaEquilibrium(
        psi_tip=psi, theta=float(theta), eta_A=float(eta), zeta_A=float(zeta),
        tip_angle=tip, folds_back=bool(abs(tip) > _HALF_PI), stable=bool(mu > 0.0),
        energy=float(energy), lowest_eigenvalue=float(mu))


# --------------------------------------------------------------------------------------
# folds of theta(psi_L) and root finding
# --------------------------------------------------------------------------------------

def _refine_fold(x, lo, hi, r):
    """Polish a fold location: root of the central difference of theta(psi_L).

    The bounded minimiser locates an extremum to ~sqrt(machine eps); the zero of the
    fourth-order central difference of ``theta`` (step h = 1e-3 x) is accurate to
    ~1e-12 relative (truncation O(h^4), round-off ~ eps / h).
    """
    h = 1e-3 * x

    def g(y):
        t = _theta_raw(np.array([y - 2 * h, y - h, y + h, y + 2 * h]), r)
        return float(8.0 * (t[2] - t[1]) - (t[3] - t[0]))

    w = max(1e-7 * x, 1e-12)
    for _ in range(8):
        a, b = max(lo, x - w), min(hi, x + w)
        ga, gb = g(a), g(b)
        if ga * gb < 0:
            return brentq(g, a, b, xtol=1e-16, rtol=1e-15)
        w *= 10.0
    return x


@functools.lru_cache(maxsize=256)
def _folds_r(r: float):
    """Folds (local extrema) of theta(psi_L) on (-pi, pi) for r = M/M_cr.

    Returns a tuple of (psi_fold, theta_fold), sorted by psi_fold, odd-symmetric.
    """
    if r == 0.0:
        return ()
    grid = [np.linspace(0.0, math.pi, 4001)[1:-1], np.geomspace(1e-9, 0.2, 240)]
    if r > 1.0:
        a = math.sqrt(8.0 * (r - 1.0) / 3.0)  # small-amplitude fold estimate
        grid.append(a * np.array([0.25, 0.5, 0.7, 0.85, 0.95, 1.0, 1.05, 1.2, 1.5, 2.0, 4.0]))
    g = np.unique(np.concatenate(grid))
    g = g[(g > 0) & (g < math.pi)]
    th = _theta_raw(g, r)
    dth = np.diff(th)
    out = []
    for i in np.nonzero(dth[:-1] * dth[1:] < 0)[0] + 1:
        sgn = 1.0 if dth[i - 1] > 0 else -1.0  # +1: local max, -1: local min
        lo, hi = g[i - 1], g[i + 1]
        res = minimize_scalar(lambda x: -sgn * float(_theta_raw(x, r)), bounds=(lo, hi),
                              method="bounded",
                              options={"xatol": 1e-14 * max(1.0, hi), "maxiter": 500})
        x = _refine_fold(float(res.x), lo, hi, r)
        t = float(_theta_raw(x, r))
        # never return a worse value than the grid point itself
        if sgn * t < sgn * th[i]:
            x, t = float(g[i]), float(th[i])
        out.append((x, t))
    folds = [(-x, -t) for x, t in reversed(out)] + out
    return tuple(folds)


def _folds(p: Params):
    return _folds_r(_ratio(p))


def critical_angle(p: Params, beam_gravity: bool = False) -> float:
    """Critical hub angle theta_0 [rad]: the fold (saddle node) of the first-mode S-curve.

    Parameters
    ----------
    p : Params
        Parameters; requires ``M / M_cr > 1``.
    beam_gravity : bool
        If True, include the beam's own weight (numerical shooting, see
        :func:`equilibria`); then the requirement is that the straight column is
        unstable under tip load plus self-weight. Default False.

    Returns
    -------
    float
        ``theta_0 > 0`` [rad]: for ``0 < theta < theta_0`` there are three first-mode
        equilibria, for ``theta > theta_0`` one. It is the maximum of ``theta(psi_L)``
        at the fold nearest ``psi_L = 0`` on the side ``psi_L < 0``. Near the Euler load
        ``theta_0 ~ (pi sqrt 6 / 9) (M/M_cr - 1)^{3/2}``.

    Raises
    ------
    ValueError
        If ``M / M_cr <= 1`` (no fold: the column is not buckled).
    """
    if beam_gravity:
        return _critical_angle_beam_gravity(p)
    r = _ratio(p)
    if not r > 1.0:
        raise ValueError(
            f"critical_angle needs a buckled column, M / M_cr > 1; got M / M_cr = {r:.6g} "
            f"(M = {p.M:g} kg, M_cr = {p.M_cr:g} kg): for M <= M_cr there is no fold")
    cand = [(x, t) for x, t in _folds_r(r) if x < 0 and t > 0]
    if not cand:  # pragma: no cover - would mean the fold was not resolved
        raise RuntimeError(f"no fold found for M / M_cr = {r:g}")
    x, t = max(cand, key=lambda xt: xt[0])  # nearest psi_L = 0 on the negative side
    return t


def _hanging(p: Params, theta) -> ElasticaEquilibrium:
    psi = math.copysign(math.pi, theta)
    return _make_eq(p, psi, theta)


def _tip_roots(p: Params, theta: float, tol: float = DOUBLE_ROOT_TOL):
    """Roots psi_L of theta(psi_L) = theta in (-pi, pi); double roots at folds once."""
    r = _ratio(p)
    if r == 0.0:
        return [theta]
    folds = _folds_r(r)
    pts = [(-math.pi, False)] + [(x, True) for x, _ in folds] + [(math.pi, False)]
    fvals = [-math.pi - theta] + [t - theta for _, t in folds] + [math.pi - theta]
    fvals = [0.0 if (isf and abs(f) <= tol) else f for (_, isf), f in zip(pts, fvals)]

    def f(x):
        return float(_theta_raw(x, r)) - theta

    roots = [x for (x, isf), fv in zip(pts, fvals) if isf and fv == 0.0]  # double roots
    for i in range(len(pts) - 1):
        a, fa = pts[i][0], fvals[i]
        b, fb = pts[i + 1][0], fvals[i + 1]
        if fa * fb < 0.0:
            # theta(+-pi) = +-pi exactly (near-hanging expansion), so f(a) = fa, f(b) = fb
            roots.append(brentq(f, a, b, xtol=1e-15, rtol=1e-15, maxiter=200))
    roots = sorted(set(roots))
    return roots


def equilibria(p: Params, theta, beam_gravity: bool = False, **kw) -> list[ElasticaEquilibrium]:
    """All first-mode equilibria at hub angle ``theta``, sorted by ``zeta_A``.

    Parameters
    ----------
    p : Params
        Parameters.
    theta : float
        Hub angle [rad], in ``[-pi, pi]``.
    beam_gravity : bool
        If True, include the beam's own weight (``rho g`` per length) and solve the
        boundary-value problem numerically (:func:`_equilibria_beam_gravity`); the
        returned energies then include the beam's potential energy. Default False
        (the closed-form elastica, tip load only).
    **kw
        Passed to the beam-gravity solver (``n_scan``).

    Returns
    -------
    list of ElasticaEquilibrium
        The roots of ``theta(psi_L) = theta`` (see :func:`theta_of_tip`), found by
        splitting ``(-pi, pi)`` at the folds of ``theta(psi_L)`` into monotone pieces
        and bracketing each with ``brentq``; at ``|theta - theta_fold| <= 1e-12`` the
        fold is returned once (a double root, ``lowest_eigenvalue ~ 0``). At
        ``theta = +-pi`` the single straight hanging beam is returned.

    Raises
    ------
    ValueError
        If ``theta`` is not finite or ``|theta| > pi``.
    """
    theta = check_real("theta", theta, low=-math.pi, high=math.pi)
    if beam_gravity:
        return _equilibria_beam_gravity(p, theta, **kw)
    if kw:
        raise TypeError(f"unexpected keyword argument(s) {sorted(kw)} (only with beam_gravity=True)")
    if abs(theta) == math.pi:
        return [_hanging(p, theta)]
    eqs = [_make_eq(p, x, theta) for x in _tip_roots(p, theta)]
    eqs.sort(key=lambda e: e.zeta_A)
    return eqs


def scurve(p: Params, npts: int = 2001, psi_max=None) -> dict:
    """The S-curve: all first-mode equilibria parametrised by the tip angle.

    Parameters
    ----------
    p : Params
        Parameters.
    npts : int
        Number of points, uniform in ``psi_L`` over ``[-psi_max, psi_max]``.
    psi_max : float, optional
        Largest ``|psi_L|`` [rad], in ``(0, pi)``; default ``0.95 pi``.

    Returns
    -------
    dict
        ``psi_tip, theta, eta_A, zeta_A`` (arrays [rad], [rad], [m], [m]), ``stable``
        (bool array), ``lowest_eigenvalue`` [N], and ``folds``: a list of
        ``(theta, zeta_A, psi_tip)`` at the folds with ``|psi_tip| <= psi_max``.
    """
    npts = int(npts)
    if npts < 2:
        raise ValueError(f"npts must be an integer >= 2, got {npts}")
    if psi_max is None:
        psi_max = 0.95 * math.pi
    psi_max = check_real("psi_max", psi_max, low=0.0, high=math.pi, low_open=True, high_open=True)
    psi = np.linspace(-psi_max, psi_max, npts)
    th = np.asarray(theta_of_tip(p, psi), dtype=float)
    X, Y, _, _ = _tip_local(p, psi, 0.0)
    c, s = np.cos(th), np.sin(th)
    eta = s * X + c * Y
    zeta = c * X - s * Y
    mu = np.asarray(_lowest_eig(p, psi))
    folds = []
    for x, t in _folds(p):
        if abs(x) <= psi_max:
            folds.append((t, float(_tip_local(p, x, t)[3]), x))
    return {"psi_tip": psi, "theta": th, "eta_A": eta, "zeta_A": zeta,
            "stable": mu > 0.0, "lowest_eigenvalue": mu, "folds": folds}


def shape(p: Params, eq_or_psi_tip, theta=None, npts: int = 201, frame: str = "global"):
    """Exact deformed shape at ``npts`` points uniform in arc length.

    Parameters
    ----------
    p : Params
        Parameters.
    eq_or_psi_tip : ElasticaEquilibrium or float
        An equilibrium (closed-form, tip load only), or its tip angle ``psi_L`` [rad].
    theta : float, optional
        Hub angle [rad]. Default: ``eq.theta``, or ``theta_of_tip(p, psi_L)``. If given,
        it must agree with ``theta_of_tip(p, psi_L)`` to 1e-8 rad (the tip angle fixes
        the equilibrium).
    npts : int
        Number of points (>= 2), s = 0 (clamp) ... L (tip).
    frame : {"global", "local"}
        ``"global"``: return ``(x, y)`` from the hub centre [m];
        ``"local"``: return ``(eta, zeta)`` from the clamp [m].

    Returns
    -------
    tuple of ndarray
        ``(x, y)`` or ``(eta, zeta)``.
    """
    if isinstance(eq_or_psi_tip, ElasticaEquilibrium):
        psi = eq_or_psi_tip.psi_tip
        th0 = eq_or_psi_tip.theta
        if abs(th0 - theta_of_tip(p, psi)) > 1e-8:
            raise ValueError("eq_or_psi_tip is not a closed-form (tip-load-only) equilibrium "
                             "of these parameters (theta != theta_of_tip(psi_tip)); "
                             "beam-gravity shapes are not available in closed form")
    else:
        psi = float(_check_psi(check_real("psi_tip", eq_or_psi_tip)))
        th0 = None
    th_calc = theta_of_tip(p, psi)
    if theta is not None:
        theta = check_real("theta", theta, low=-math.pi, high=math.pi)
        if abs(theta - th_calc) > 1e-8:
            raise ValueError(f"theta = {theta:.12g} is not the hub angle of the equilibrium "
                             f"with psi_tip = {psi:.12g} (theta_of_tip = {th_calc:.12g})")
    else:
        theta = th0 if th0 is not None else th_calc
    if frame not in ("global", "local"):
        raise ValueError(f"frame must be 'global' or 'local', got {frame!r}")
    npts = int(npts)
    if npts < 2:
        raise ValueError(f"npts must be an integer >= 2, got {npts}")
    L = p.L
    s = np.linspace(0.0, L, npts)
    r = _ratio(p)
    if r == 0.0:
        X, Y = s * math.sin(psi), s * math.cos(psi)
    elif math.pi - abs(psi) < _NH_DELTA:
        # near hanging: cumulative Gauss quadrature of sin psi, cos psi between points
        lamL = _HALF_PI * math.sqrt(r)
        eps = psi - math.copysign(math.pi, psi)
        xg, wg = _gauss(16)
        a, b = s[:-1, None], s[1:, None]
        sq = 0.5 * (a + b) + 0.5 * (b - a) * xg[None, :]
        phi = _nh_phi(eps, lamL * (1.0 - sq / L))
        h = 0.5 * (b - a)[:, 0]
        X = np.concatenate(([0.0], np.cumsum(-h * (np.sin(phi) @ wg))))
        Y = np.concatenate(([0.0], np.cumsum(-h * (np.cos(phi) @ wg))))
    else:
        lamL = _HALF_PI * math.sqrt(r)
        k = math.sin(0.5 * psi)
        m = k * k
        u0 = float(_u0(psi, r))
        u = u0 + lamL * s / L
        sn, cn, dn, ph = sp.ellipj(u, m)
        sn0, cn0, dn0, ph0 = sp.ellipj(u0, m)
        X = (2.0 * L / lamL) * k * (cn0 - cn)
        Y = (2.0 * L / lamL) * (_ellipeinc(ph, m) - _ellipeinc(ph0, m)) - s
        X[0] = Y[0] = 0.0
    if frame == "local":
        c, sn_ = math.cos(theta), math.sin(theta)
        return sn_ * X + c * Y, c * X - sn_ * Y
    return p.R * math.sin(theta) + X, p.R * math.cos(theta) + Y


def psi_of_s(p: Params, psi_tip, s):
    """Tangent angle psi(s) [rad] of the closed-form equilibrium with tip angle psi_tip.

    Parameters
    ----------
    p : Params
        Parameters.
    psi_tip : float
        ``psi_L`` [rad], ``|psi_L| < pi``.
    s : array_like
        Arc length(s) in ``[0, L]`` [m].
    """
    psi = float(_check_psi(psi_tip))
    s = np.asarray(s, dtype=float)
    r = _ratio(p)
    if r == 0.0:
        return np.full_like(s, psi)
    lamL = _HALF_PI * math.sqrt(r)
    if math.pi - abs(psi) < _NH_DELTA:
        eps = psi - math.copysign(math.pi, psi)
        return math.copysign(math.pi, psi) + _nh_phi(eps, lamL * (1.0 - s / p.L))
    k = math.sin(0.5 * psi)
    u = float(_u0(psi, r)) + lamL * s / p.L
    return 2.0 * np.arcsin(np.clip(k * sp.ellipj(u, k * k)[0], -1.0, 1.0))


# --------------------------------------------------------------------------------------
# independent check: shooting
# --------------------------------------------------------------------------------------

def _shoot_ivp(p: Params, psi_L: float, t_eval=None):
    """Integrate from the tip (sigma = L - s = 0) to the clamp.

    State: psi, dpsi/dsigma, int sin psi, int cos psi, int (dpsi/ds)^2, v, dv/dsigma
    with v = d psi / d psi_L (the Jacobi field).
    """
    lam2 = p.M * p.g / p.EI

    def rhs(_, y):
        ps, w, _a, _b, _c, v, vw = y
        return [w, -lam2 * math.sin(ps), math.sin(ps), math.cos(ps), w * w,
                vw, -lam2 * math.cos(ps) * v]

    return solve_ivp(rhs, (0.0, p.L), [psi_L, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0],
                     method="DOP853", rtol=1e-11, atol=1e-13, t_eval=t_eval,
                     dense_output=False)


def shoot(p: Params, theta, psi_tip_guess) -> ElasticaEquilibrium:
    """Equilibrium by shooting (independent of the elliptic closed forms).

    Integrates ``EI psi'' + P sin psi = 0`` from the free tip (``psi(L) = psi_L``,
    ``psi'(L) = 0``) to the clamp with ``solve_ivp`` (DOP853, rtol 1e-11) and solves
    ``psi(0) = theta`` for ``psi_L`` (Newton with the Jacobi field, bracketing fallback).

    Parameters
    ----------
    p : Params
        Parameters.
    theta : float
        Hub angle [rad], in ``[-pi, pi]``.
    psi_tip_guess : float
        Starting guess for ``psi_L`` [rad].

    Returns
    -------
    ElasticaEquilibrium
        Tip coordinates, energy (``EI/2 int psi'^2`` by quadrature) and the lowest
        eigenvalue from the shot shape.
    """
    theta = check_real("theta", theta, low=-math.pi, high=math.pi)
    x = check_real("psi_tip_guess", psi_tip_guess, low=-math.pi, high=math.pi)
    if p.M * p.g == 0.0:
        x = theta
    else:
        def res(xx):
            sol = _shoot_ivp(p, xx)
            return sol.y[0, -1] - theta, sol.y[5, -1]

        ok = False
        for _ in range(40):
            r_, d = res(x)
            if abs(r_) < 1e-13:
                ok = True
                break
            if d == 0.0 or not math.isfinite(d):
                break
            step = -r_ / d
            step = max(-0.2, min(0.2, step))
            x = max(-math.pi, min(math.pi, x + step))
            if abs(step) < 1e-14:
                ok = abs(r_) < 1e-9
                break
        if not ok:  # bracket around the guess and bisect
            f = lambda xx: res(xx)[0]  # noqa: E731
            x0 = check_real("psi_tip_guess", psi_tip_guess)
            f0 = f(x0)
            found = False
            for h in (1e-3, 3e-3, 1e-2, 3e-2, 0.1, 0.3):
                for b in (x0 - h, x0 + h):
                    b = max(-math.pi, min(math.pi, b))
                    if f(b) * f0 <= 0:
                        x = brentq(f, min(x0, b), max(x0, b), xtol=1e-15)
                        found = True
                        break
                if found:
                    break
            if not found:
                raise RuntimeError(f"shoot: no equilibrium near psi_tip_guess = {x0:g} "
                                   f"at theta = {theta:g}")
    s_nodes = _sem_nodes(p.L)
    sigma = np.sort(p.L - s_nodes)
    t_eval = np.unique(np.concatenate((sigma, [p.L])))
    if p.M * p.g == 0.0:
        X, Y, bend = p.L * math.sin(x), p.L * math.cos(x), 0.0
        cospsi = np.full(s_nodes.shape, math.cos(x))
    else:
        sol = _shoot_ivp(p, x, t_eval=t_eval)
        X, Y, bend = sol.y[2, -1], sol.y[3, -1], sol.y[4, -1]
        # nodes in s ascending <-> sigma descending
        psi_nodes = np.interp(p.L - s_nodes, sol.t, sol.y[0])  # exact hits (t_eval)
        cospsi = np.cos(psi_nodes)
    c, s = math.cos(theta), math.sin(theta)
    mu = float(_lowest_eig_from_cos(p, cospsi[None, :])[0])
    P = p.M * p.g
    energy = 0.5 * p.EI * bend + P * (p.R * c + Y)
    tip = x - theta
    return ElasticaEquilibrium(
        psi_tip=float(x), theta=theta, eta_A=float(s * X + c * Y), zeta_A=float(c * X - s * Y),
        tip_angle=float(tip), folds_back=bool(abs(tip) > _HALF_PI), stable=bool(mu > 0.0),
        energy=float(energy), lowest_eigenvalue=mu)


# --------------------------------------------------------------------------------------
# optional: the beam's own weight (numerical)
# --------------------------------------------------------------------------------------

def _weights(p: Params):
    """(P, w): tip load M g [N] and distributed beam weight rho g [N/m]."""
    return p.M * p.g, p.rho * p.g


def _scan_beam_gravity(p: Params, psi_L, nsteps: int = 1500):
    """psi(0) for tip angles psi_L with the beam's weight: vectorised fixed-step RK4.

    Integrates ``EI psi'' + (P + rho g (L - s)) sin psi = 0`` from the tip
    (sigma = L - s = 0, psi = psi_L, psi' = 0) to the clamp; used only to bracket roots.
    """
    P, w = _weights(p)
    EI = p.EI
    h = p.L / nsteps
    ps = np.array(psi_L, dtype=float)
    om = np.zeros_like(ps)

    def acc(sig, x):
        return -(P + w * sig) / EI * np.sin(x)

    sig = 0.0
    for _ in range(nsteps):
        k1p, k1o = om, acc(sig, ps)
        k2p, k2o = om + 0.5 * h * k1o, acc(sig + 0.5 * h, ps + 0.5 * h * k1p)
        k3p, k3o = om + 0.5 * h * k2o, acc(sig + 0.5 * h, ps + 0.5 * h * k2p)
        k4p, k4o = om + h * k3o, acc(sig + h, ps + h * k3p)
        ps = ps + h / 6.0 * (k1p + 2 * k2p + 2 * k3p + k4p)
        om = om + h / 6.0 * (k1o + 2 * k2o + 2 * k3o + k4o)
        sig += h
    return ps


def _ivp_beam_gravity(p: Params, psi_L: float, t_eval=None):
    """Accurate tip-to-clamp integration with the beam's weight (DOP853, rtol 1e-11).

    State: psi, dpsi/dsigma, int sin psi, int cos psi, int (dpsi/ds)^2,
    int (L - s) cos psi (= int sigma cos psi dsigma), v, dv/dsigma.
    """
    P, w = _weights(p)
    EI = p.EI

    def rhs(sig, y):
        ps, om, _a, _b, _c, _d, v, vo = y
        W = (P + w * sig) / EI
        c = math.cos(ps)
        return [om, -W * math.sin(ps), math.sin(ps), c, om * om, sig * c, vo, -W * c * v]

    return solve_ivp(rhs, (0.0, p.L), [psi_L, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0],
                     method="DOP853", rtol=1e-11, atol=1e-13, t_eval=t_eval)


def _eq_beam_gravity(p: Params, psi_L: float, theta: float) -> ElasticaEquilibrium:
    P, w = _weights(p)
    s_nodes = _sem_nodes(p.L)
    t_eval = np.unique(np.concatenate((np.sort(p.L - s_nodes), [p.L])))
    sol = _ivp_beam_gravity(p, psi_L, t_eval=t_eval)
    X, Y, bend, mom = sol.y[2, -1], sol.y[3, -1], sol.y[4, -1], sol.y[5, -1]
    c, s = math.cos(theta), math.sin(theta)
    # potential: P y_A + rho g int_0^L y ds, y(s) = R cos theta + int_0^s cos psi
    energy = 0.5 * p.EI * bend + P * (p.R * c + Y) + w * (p.L * p.R * c + mom)
    psi_nodes = np.interp(p.L - s_nodes, sol.t, sol.y[0])
    W = P + w * (p.L - s_nodes)
    S = _gll(_N_GLL)[3]
    A = (4.0 * p.EI / p.L**2) * S - np.diag(W * np.cos(psi_nodes))
    mu = float(np.linalg.eigvalsh(A)[0])
    tip = psi_L - theta
    return ElasticaEquilibrium(
        psi_tip=float(psi_L), theta=theta, eta_A=float(s * X + c * Y),
        zeta_A=float(c * X - s * Y), tip_angle=float(tip),
        folds_back=bool(abs(tip) > _HALF_PI), stable=bool(mu > 0.0), energy=float(energy),
        lowest_eigenvalue=mu)


def _equilibria_beam_gravity(p: Params, theta: float, n_scan: int = 1441):
    """Equilibria with the beam's own weight (numerical; see :func:`equilibria`).

    ``EI psi'' + (M g + rho g (L - s)) sin psi = 0``, ``psi(0) = theta``, ``psi'(L) = 0``.
    The map psi_L -> psi(0) is scanned on ``n_scan`` points of (-pi, pi) (vectorised RK4),
    sign changes are refined with ``brentq`` on the DOP853 shooting residual, and near
    extrema of the scan that come within the scan's resolution of ``theta`` a bounded
    minimisation looks for a close pair / double root.
    """
    if p.M * p.g == 0.0 and p.rho * p.g == 0.0:
        return equilibria(p, theta)
    if abs(theta) == math.pi:
        return [_eq_beam_gravity(p, math.copysign(math.pi, theta), theta)]
    grid = np.linspace(-math.pi, math.pi, int(n_scan))[1:-1]
    th = _scan_beam_gravity(p, grid)

    def f(x):
        return _ivp_beam_gravity(p, float(x)).y[0, -1] - theta

    d = th - theta
    roots = [float(x) for x in grid[d == 0.0]]  # e.g. the straight beam at theta = 0
    for i in np.nonzero(d[:-1] * d[1:] < 0)[0]:
        roots.append(brentq(f, grid[i], grid[i + 1], xtol=1e-14, rtol=1e-14))
    # close pairs hidden between grid points: local extrema of the scan
    dth = np.diff(th)
    for i in np.nonzero(dth[:-1] * dth[1:] < 0)[0] + 1:
        sgn = 1.0 if dth[i - 1] > 0 else -1.0
        lo, hi = grid[i - 1], grid[i + 1]
        gap = -sgn * (th[i] - theta)
        if not 0.0 < gap <= 1e-3:
            continue  # theta is crossed by the grid itself, or far beyond the extremum
        res = minimize_scalar(lambda x: -sgn * f(x), bounds=(lo, hi), method="bounded",
                              options={"xatol": 1e-10})
        fx = f(res.x)
        if abs(fx) <= 1e-10:
            roots.append(float(res.x))
        elif sgn * fx > 0:  # the extremum crosses theta: a pair on either side
            for a, b in ((lo, res.x), (res.x, hi)):
                if f(a) * f(b) < 0:
                    roots.append(brentq(f, a, b, xtol=1e-14, rtol=1e-14))
    roots = sorted(roots)
    uniq = [x for j, x in enumerate(roots) if j == 0 or x - roots[j - 1] > 1e-9]
    eqs = [_eq_beam_gravity(p, x, theta) for x in uniq]
    eqs.sort(key=lambda e: e.zeta_A)
    return eqs


def _critical_angle_beam_gravity(p: Params) -> float:
    """Fold angle with the beam's own weight [rad] (see :func:`critical_angle`)."""
    P, w = _weights(p)
    s_nodes = _sem_nodes(p.L)
    S = _gll(_N_GLL)[3]
    mu0 = np.linalg.eigvalsh((4.0 * p.EI / p.L**2) * S - np.diag(P + w * (p.L - s_nodes)))[0]
    if not mu0 < 0.0:
        raise ValueError(
            "critical_angle(beam_gravity=True) needs a buckled column: the straight column "
            f"is stable under tip load plus self-weight (M / M_cr = {_ratio(p):.6g}, "
            f"lowest eigenvalue {mu0:.4g} N >= 0): no fold")
    grid = np.linspace(-math.pi, 0.0, 2001)[1:-1]
    th = _scan_beam_gravity(p, grid)
    dth = np.diff(th)
    idx = [i for i in np.nonzero(dth[:-1] * dth[1:] < 0)[0] + 1 if dth[i - 1] > 0 and th[i] > 0]
    if not idx:  # pragma: no cover
        raise RuntimeError("no fold found with beam gravity")
    i = max(idx)  # nearest psi_L = 0
    res = minimize_scalar(lambda x: -float(_ivp_beam_gravity(p, float(x)).y[0, -1]),
                          bounds=(grid[i - 1], grid[i + 1]), method="bounded",
                          options={"xatol": 1e-10})
    return float(-res.fun)
