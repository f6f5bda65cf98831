"""Assumed-mode bases for the beam deflection zeta(eta) = sum_i phi_i(eta) q_i.

``eta`` in [0, L] is the radial coordinate measured from the clamp [m], ``L`` the beam
length [m]. The generalised coordinates q_i are dimensionless, so every shape function
carries metres: ``phi_i = L * f_i(eta / L)`` with a dimensionless shape ``f_i``. The
d-th derivative with respect to eta therefore has units m^(1-d): m, 1, 1/m, 1/m^2 for
d = 0, 1, 2, 3.

Bases (``BASES`` maps the names to the integer codes used by the Numba evaluator)
-----------------------------------------------------------------------------------
``"buckling"`` (code 0)
    Clamped-free Euler buckling modes, ``phi_i = L (1 - cos(a_i x))``, ``x = eta/L``,
    ``a_i = (2i - 1) pi / 2``. This is the limit kbar -> pi/2, beta L -> 0 of the
    paper's mode shape (eq:modeshape), the basis of the paper preset. Evaluated as
    ``1 - cos(a x) = 2 sin^2(a x / 2)`` (no cancellation near the clamp), with one sin
    and one cos per (node, mode).
``"cantilever"`` (code 1)
    Classical (textbook) clamped-free Euler-Bernoulli vibration modes,
    ``phi_i = L [cosh(b x) - cos(b x) - r_i (sinh(b x) - sin(b x))]``, ``b = beta_i L``
    the roots of ``1 + cos b cosh b = 0`` and
    ``r_i = (cosh b + cos b) / (sinh b + sin b)``.
``"loaded"`` (code 2)
    The paper's axially loaded family (eq:modeshape), with the ratio corrected as in
    model-notes, correction 1 (the paper printed a wrong denominator; the condition
    phi''(L) = 0 gives the one used here)::

        phi = L (cosh(s1 x) - cos(s2 x)) - L R (sinh(s1 x) - (s1/s2) sin(s2 x)),
        R   = (s1^2 cosh s1 + s2^2 cos s2) / (s1^2 sinh s1 + s1 s2 sin s2),
        s1  = sqrt(-kbar^2/2 + sqrt(kbar^4/4 + (beta L)^4)),
        s2  = sqrt( kbar^2/2 + sqrt(kbar^4/4 + (beta L)^4)),

    with ``kbar = L sqrt(P/EI)`` (P the compressive axial load) and one ``beta_i L``
    per mode. ``s1 s2 = (beta L)^2`` and ``s2^2 - s1^2 = kbar^2``; for kbar = 0 the
    family is the cantilever basis. :func:`loaded_beta_L` solves the clamped-free
    frequency equation under the load for the beta_i L.

Numerical evaluation
--------------------
The textbook form ``cosh y - r sinh y`` loses about ``b / ln 10`` digits to
cancellation (r -> 1 and cosh, sinh ~ e^b / 2), which ruins modes beyond the fifth or
so. Here the hyperbolic part is written as::

    cosh y - R sinh y = ((1 - R) e^y + (1 + R) e^-y) / 2,

with ``1 - R`` computed from the exact difference of numerator and denominator
(cantilever: ``1 - r = (sin b - cos b - e^-b) / (sinh b + sin b)``) and the large factor
``e^y / (sinh b + sin b)`` computed as ``e^(y-b) * 2 / (1 - e^-2b + 2 sin(b) e^-b)``,
so nothing larger than O(1) is ever subtracted. In the loaded family ``s1`` is computed
as ``(beta L)^2 / s2`` (no cancellation in ``-kbar^2/2 + sqrt(...)``), and for
``s1 < 1`` (low modes close to the critical load) the shape is written in terms of
``Q = R s1`` and ``sinh(s1 x) / s1``, which stay finite as ``s1 -> 0``: the limit
``beta L -> 0`` at ``kbar = pi/2`` is exactly the first buckling mode.
"""
from __future__ import annotations

import math
import numbers

import numba
import numpy as np
from scipy.optimize import brentq

__all__ = [
    "BUCKLING",
    "CANTILEVER",
    "LOADED",
    "BASES",
    "N_MAX",
    "BETA_L_MAX",
    "cantilever_beta_L",
    "loaded_beta_L",
    "basis_parameters",
    "eval_modes",
    "mode_shapes",
]

BUCKLING, CANTILEVER, LOADED = 0, 1, 2
BASES = {"buckling": BUCKLING, "cantilever": CANTILEVER, "loaded": LOADED}

#: Largest number of modes accepted by the Python-level functions.
N_MAX = 20
#: Largest explicit beta L accepted for the loaded basis (keeps e^(-beta L) normal).
BETA_L_MAX = 500.0

_HALF_PI = 0.5 * math.pi


# --------------------------------------------------------------------------------------
# Input validation
# --------------------------------------------------------------------------------------
def _check_n(n, name="n"):
    if isinstance(n, bool) or not isinstance(n, numbers.Integral):
        raise ValueError(f"{name} must be an int in [1, {N_MAX}], got {n!r}")
    n = int(n)
    if not 1 <= n <= N_MAX:
        raise ValueError(f"{name} must be an int in [1, {N_MAX}], got {n}")
    return n


def _check_float(name, value, rng_text, ok):
    if isinstance(value, bool):
        raise ValueError(f"{name} must be a real number {rng_text}, got {value!r}")
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number {rng_text}, got {value!r}") from None
    if not math.isfinite(v) or not ok(v):
        raise ValueError(f"{name} must be finite and {rng_text}, got {v!r}")
    return v


def _s1_s2(kbar, w):
    """(s1, s2) of the loaded family, computed without cancellation (scalar)."""
    if kbar == 0.0:
        return w, w
    h = 0.5 * kbar * kbar
    s1 = w * w / math.sqrt(h + math.hypot(h, w * w))
    return s1, math.hypot(kbar, s1)


# --------------------------------------------------------------------------------------
# Characteristic equations
# --------------------------------------------------------------------------------------
def _cantilever_char(b):
    # (1 + cos b cosh b) / cosh b, with sech b = 2 e^-b / (1 + e^-2b): O(1), no overflow.
    e = math.exp(-b)
    return math.cos(b) + 2.0 * e / (1.0 + e * e)


def cantilever_beta_L(n):
    """First ``n`` roots ``beta_i L`` of the cantilever frequency equation.

    Solves ``1 + cos b cosh b = 0`` (clamped-free Euler-Bernoulli beam), scaled as
    ``cos b + sech b = 0`` so the function stays O(1). Root i lies in
    ``((i-1) pi, i pi)``; each is found with Brent's method plus one Newton polish, to
    full double precision (correctly rounded in practice).

    Parameters
    ----------
    n : int
        Number of roots, 1 <= n <= N_MAX (20).

    Returns
    -------
    numpy.ndarray
        float64 array (n,) of ``beta_i L`` [dimensionless]: 1.8751040687, 4.6940911330,
        7.8547574382, 10.9955407349, ... (asymptotically (2i - 1) pi / 2).
    """
    n = _check_n(n)
    out = np.empty(n)
    for i in range(1, n + 1):
        lo, hi = (i - 1) * math.pi, i * math.pi
        b = brentq(_cantilever_char, lo, hi, xtol=1e-300, rtol=4 * np.finfo(float).eps, maxiter=200)
        # one Newton polish (Brent stops within a few ulp); keep it only if it helps
        e = math.exp(-b)
        sech = 2.0 * e / (1.0 + e * e)
        bn = b - _cantilever_char(b) / (-math.sin(b) - sech * (1.0 - e * e) / (1.0 + e * e))
        out[i - 1] = bn if abs(_cantilever_char(bn)) <= abs(_cantilever_char(b)) else b
    return out


def _loaded_char(w, kbar):
    """Loaded clamped-free frequency equation, scaled to O(1).

    ``F = 2 w^4 + (kbar^4 + 2 w^4) cosh s1 cos s2 - w^2 kbar^2 sinh s1 sin s2 = 0``
    divided by ``(kbar^4 + 2 w^4) cosh s1`` (positive), ``w = beta L``.
    """
    if w == 0.0:
        return math.cos(kbar) if kbar > 0.0 else 2.0
    s1, s2 = _s1_s2(kbar, w)
    w2 = w * w
    k2 = kbar * kbar
    sech = 1.0 / math.cosh(s1)
    return math.cos(s2) + (2.0 * w2 * w2 * sech - w2 * k2 * math.tanh(s1) * math.sin(s2)) / (
        k2 * k2 + 2.0 * w2 * w2
    )


def loaded_beta_L(kbar, n):
    """First ``n`` frequency parameters ``beta_i L`` of the axially loaded cantilever.

    The beam ``EI phi'''' + P phi'' - rho omega^2 phi = 0`` (compressive load P,
    ``kbar = L sqrt(P/EI)``, ``(beta L)^4 = rho omega^2 L^4 / EI``) clamped at eta = 0
    (``phi = phi' = 0``) and loaded at the free end (``phi''(L) = 0`` and
    ``EI phi'''(L) + P phi'(L) = 0``) has the mode shape of the "loaded" basis, and the
    tip condition on phi''' gives the frequency equation::

        2 (bL)^4 + (kbar^4 + 2 (bL)^4) cosh s1 cos s2 - (bL)^2 kbar^2 sinh s1 sin s2 = 0,

    which reduces to ``1 + cos b cosh b = 0`` at kbar = 0. The roots are bracketed on a
    grid in s2 (the first root has s2 in (kbar, ...), later ones are about pi apart) and
    refined with Brent's method.

    Parameters
    ----------
    kbar : float
        Load parameter ``L sqrt(P/EI)`` [dimensionless], ``0 <= kbar < pi/2``.
    n : int
        Number of roots, 1 <= n <= N_MAX (20).

    Returns
    -------
    numpy.ndarray
        float64 array (n,) of ``beta_i L`` [dimensionless], increasing; ``kbar = 0``
        gives :func:`cantilever_beta_L`.

    Raises
    ------
    ValueError
        If kbar is not finite or not in [0, pi/2), or n is not an int in [1, 20].

    Notes
    -----
    The first root decreases to 0 as kbar -> pi/2 (like ``(cos kbar)^(1/4)``): the
    first critical (Euler) load ``P_cr = pi^2 EI / (4 L^2)`` is where the lowest
    frequency of the straight beam vanishes. Above it (kbar >= pi/2) the straight beam
    is unstable and has no real first frequency, so this family is not defined there by
    a frequency equation; that is why the paper preset, which works in the post-buckled
    regime, uses the "buckling" basis (the kbar -> pi/2, beta L -> 0 limit). The loaded
    basis can still be evaluated at any kbar with explicit ``beta_L`` values (see
    :func:`basis_parameters`). Very close to pi/2 the first root is ill-conditioned with
    respect to kbar itself (it depends on ``cos kbar``), not because of the solver.
    """
    kbar = _check_float("kbar", kbar, "in [0, pi/2) (0 <= kbar < 1.5707963...; above the "
                        "first critical load there is no real first frequency)",
                        lambda v: 0.0 <= v < _HALF_PI)
    n = _check_n(n)
    roots = []
    s2_hi = (n + 1.5) * math.pi + kbar
    while True:
        # Grid in s2 from kbar (w = 0) upwards; w^2 = s2 sqrt(s2^2 - kbar^2).
        s2 = np.linspace(kbar, s2_hi, int(40 * (s2_hi - kbar)) + 2)
        w = np.sqrt(s2 * np.sqrt(np.maximum(s2 * s2 - kbar * kbar, 0.0)))
        if kbar == 0.0:
            w = w[1:]
        g = np.array([_loaded_char(float(wi), kbar) for wi in w])
        roots = []
        for j in range(len(w) - 1):
            if g[j] == 0.0:
                roots.append(float(w[j]))
            elif g[j] * g[j + 1] < 0.0:
                roots.append(brentq(_loaded_char, float(w[j]), float(w[j + 1]), args=(kbar,),
                                    xtol=1e-300, rtol=4 * np.finfo(float).eps, maxiter=200))
            if len(roots) == n:
                return np.array(roots, dtype=np.float64)
        s2_hi *= 2.0  # pragma: no cover - the grid above always holds n roots


# --------------------------------------------------------------------------------------
# Parameters for the Numba evaluator
# --------------------------------------------------------------------------------------
def basis_parameters(basis, n, kbar=None, beta_L=None):
    """Integer code and parameter array of a basis, as :func:`eval_modes` takes them.

    Parameters
    ----------
    basis : str
        One of ``"buckling"``, ``"cantilever"``, ``"loaded"`` (keys of ``BASES``).
    n : int
        Number of modes, 1 <= n <= 20.
    kbar : float, optional
        Load parameter ``L sqrt(P/EI)`` [dimensionless], finite and >= 0. Required by
        the loaded basis; when given to the other bases it is validated but unused.
    beta_L : sequence of float, optional
        Loaded basis only: the n values ``beta_i L`` [dimensionless], each in
        (0, BETA_L_MAX]. When None they are solved with :func:`loaded_beta_L`, which
        needs ``kbar < pi/2``.

    Returns
    -------
    code : int
        ``BASES[basis]``.
    bpar : numpy.ndarray
        C-contiguous float64 parameters: buckling ``zeros(1)`` (unused); cantilever
        ``[beta_1 L, ..., beta_n L]``; loaded ``[kbar, beta_1 L, ..., beta_n L]``.

    Raises
    ------
    ValueError
        Unknown basis name (the message lists the allowed names), n not an int in
        [1, 20], kbar negative or not finite (or >= pi/2 when beta_L must be solved),
        beta_L given for a basis other than "loaded", beta_L of the wrong length or with
        values outside (0, BETA_L_MAX], or a (kbar, beta L) pair for which the ratio R
        of the loaded shape is undefined (``s1 sinh s1 + s2 sin s2 = 0``).
    """
    if not isinstance(basis, str) or basis not in BASES:
        raise ValueError(f"basis must be one of {sorted(BASES)}, got {basis!r}")
    n = _check_n(n)
    code = BASES[basis]
    if kbar is not None:
        kbar = _check_float("kbar", kbar, ">= 0", lambda v: v >= 0.0)
    if beta_L is not None and code != LOADED:
        raise ValueError(f"beta_L is only used by the 'loaded' basis, not by {basis!r}")
    if code == BUCKLING:
        return code, np.zeros(1)
    if code == CANTILEVER:
        return code, np.ascontiguousarray(cantilever_beta_L(n), dtype=np.float64)
    if kbar is None:
        raise ValueError("kbar is required for the 'loaded' basis (finite, >= 0)")
    if beta_L is None:
        bl = loaded_beta_L(kbar, n)
    else:
        try:
            bl = np.asarray(beta_L, dtype=np.float64).reshape(-1)
        except (TypeError, ValueError):
            raise ValueError(f"beta_L must be a sequence of {n} real numbers, got {beta_L!r}") from None
        if bl.shape != (n,):
            raise ValueError(f"beta_L must hold n = {n} values, got {bl.size}")
        if not np.all(np.isfinite(bl)) or np.any(bl <= 0.0) or np.any(bl > BETA_L_MAX):
            raise ValueError(f"beta_L values must be finite and in (0, {BETA_L_MAX:g}], got {bl!r}")
        for w in bl:
            s1, s2 = _s1_s2(kbar, float(w))
            t1 = s1 * math.sinh(s1)
            if abs(t1 + s2 * math.sin(s2)) <= 1e-12 * (t1 + s2):
                raise ValueError(
                    f"beta_L = {w!r} with kbar = {kbar!r}: the loaded mode ratio is undefined "
                    "(s1 sinh s1 + s2 sin s2 = 0); choose another beta_L"
                )
    bpar = np.empty(n + 1)
    bpar[0] = kbar
    bpar[1:] = bl
    return code, bpar


# --------------------------------------------------------------------------------------
# Numba evaluator
# --------------------------------------------------------------------------------------
@numba.njit(cache=True)
def _fill_buckling(L, n, eta, out):
    nd = out.shape[0]
    Linv = 1.0 / L
    for i in range(n):
        a = (2 * i + 1) * 0.5 * math.pi
        ha = 0.5 * a
        c1 = 2.0 * L
        c2 = 2.0 * a
        c3 = a * a * Linv
        c4 = -2.0 * a * a * a * Linv * Linv
        for k in range(eta.shape[0]):
            x = eta[k] / L
            sh = math.sin(ha * x)
            ch = math.cos(ha * x)
            out[0, k, i] = c1 * sh * sh  # L (1 - cos a x)
            if nd > 1:
                sc = sh * ch  # sin(a x) / 2
                out[1, k, i] = c2 * sc
                if nd > 2:
                    out[2, k, i] = c3 * (ch - sh) * (ch + sh)  # cos(a x) = ch^2 - sh^2
                    if nd > 3:
                        out[3, k, i] = c4 * sc


@numba.njit(cache=True)
def _fill_exp(i, s1, s2, L, eta, out):
    """Mode i of the cantilever/loaded family for s1 >= 1 (exponential form)."""
    nd = out.shape[0]
    Linv = 1.0 / L
    E = math.exp(-s1)
    ss2 = math.sin(s2)
    cs2 = math.cos(s2)
    # 1 - R = N1 / D1 with D1 = s1^2 sinh s1 + s1 s2 sin s2 (the denominator of R);
    # (1 - R) e^y = N1 e^(y - s1) * 2 / den with den = 2 D1 e^(-s1), all O(1):
    den = s1 * s1 * (1.0 - E * E) + 2.0 * s1 * s2 * ss2 * E
    N1 = -s1 * s1 * E + s1 * s2 * ss2 - s2 * s2 * cs2  # numerator of 1 - R
    A = 2.0 * N1 / den  # (1 - R) e^{s1}
    omr = A * E  # 1 - R
    B = 2.0 - omr  # 1 + R
    c = (1.0 - omr) * s1 / s2  # R s1 / s2
    s1_2 = s1 * s1
    s1_3 = s1_2 * s1
    s2_2 = s2 * s2
    s2_3 = s2_2 * s2
    f3 = Linv * Linv
    for k in range(eta.shape[0]):
        x = eta[k] / L
        ep = math.exp(s1 * (x - 1.0))  # e^{y - s1}, y = s1 x
        em = E / ep  # e^{-y}
        pa = A * ep
        pb = B * em
        hp = 0.5 * (pa + pb)  # cosh y - R sinh y (and its even y-derivatives)
        z = s2 * x
        cz = math.cos(z)
        sz = math.sin(z)
        t0 = c * sz - cz
        out[0, k, i] = L * (hp + t0)
        if nd > 1:
            hm = 0.5 * (pa - pb)  # odd y-derivatives
            t1 = sz + c * cz
            out[1, k, i] = s1 * hm + s2 * t1
            if nd > 2:
                out[2, k, i] = Linv * (s1_2 * hp - s2_2 * t0)
                if nd > 3:
                    out[3, k, i] = f3 * (s1_3 * hm - s2_3 * t1)


@numba.njit(cache=True)
def _fill_small(i, s1, s2, L, eta, out):
    """Mode i of the loaded family for 0 <= s1 < 1 (form regular as s1 -> 0)."""
    nd = out.shape[0]
    Linv = 1.0 / L
    ss2 = math.sin(s2)
    cs2 = math.cos(s2)
    Q = (s1 * s1 * math.cosh(s1) + s2 * s2 * cs2) / (s1 * math.sinh(s1) + s2 * ss2)  # R s1
    c = Q / s2
    s1_2 = s1 * s1
    s2_2 = s2 * s2
    s2_3 = s2_2 * s2
    f3 = Linv * Linv
    for k in range(eta.shape[0]):
        x = eta[k] / L
        u = s1 * x
        chu = math.cosh(u)
        shu = math.sinh(u)
        S = shu / s1 if s1 > 0.0 else x  # sinh(s1 x) / s1
        z = s2 * x
        cz = math.cos(z)
        sz = math.sin(z)
        t0 = c * sz - cz
        out[0, k, i] = L * (chu - Q * S + t0)
        if nd > 1:
            h1 = s1 * shu - Q * chu
            t1 = sz + c * cz
            out[1, k, i] = h1 + s2 * t1
            if nd > 2:
                out[2, k, i] = Linv * (s1 * (s1 * chu - Q * shu) - s2_2 * t0)
                if nd > 3:
                    out[3, k, i] = f3 * (s1_2 * h1 - s2_3 * t1)


@numba.njit(cache=True)
def eval_modes(code, bpar, L, n, eta, out):
    """Evaluate n shape functions and their derivatives at the nodes eta (in place).

    Parameters
    ----------
    code : int
        Basis code: BUCKLING (0), CANTILEVER (1) or LOADED (2).
    bpar : float64[::1]
        Basis parameters from :func:`basis_parameters` (buckling: unused; cantilever:
        ``[beta_1 L, ..., beta_n L]``; loaded: ``[kbar, beta_1 L, ..., beta_n L]``).
    L : float
        Beam length [m], > 0.
    n : int
        Number of modes.
    eta : float64[::1]
        (N,) radial positions from the clamp [m], normally in [0, L].
    out : float64[:, :, ::1]
        (nd, N, n) output with 1 <= nd <= 4: ``out[d, k, i]`` is the d-th eta-derivative
        of phi_{i+1} at eta[k], units m^(1-d) (m, 1, 1/m, 1/m^2). Only the first nd
        orders are computed.

    Notes
    -----
    Allocation-free. Cost per (node, mode): buckling one sin and one cos; cantilever
    and loaded with s1 >= 1 one exp, one sin, one cos and one division; loaded with
    s1 < 1 cosh, sinh, sin and cos.
    """
    nd = out.shape[0]
    if nd < 1 or nd > 4:
        raise ValueError("eval_modes: out.shape[0] (number of derivative orders) must be in 1..4")
    if out.shape[1] != eta.shape[0]:
        raise ValueError("eval_modes: out.shape[1] must equal len(eta)")
    if out.shape[2] != n:
        raise ValueError("eval_modes: out.shape[2] must equal n")
    if not L > 0.0:
        raise ValueError("eval_modes: L must be > 0")
    if code == BUCKLING:
        _fill_buckling(L, n, eta, out)
    elif code == CANTILEVER:
        if bpar.shape[0] < n:
            raise ValueError("eval_modes: cantilever bpar must hold n values beta_i L")
        for i in range(n):
            b = bpar[i]
            _fill_exp(i, b, b, L, eta, out)
    elif code == LOADED:
        if bpar.shape[0] < n + 1:
            raise ValueError("eval_modes: loaded bpar must hold kbar and n values beta_i L")
        kbar = bpar[0]
        for i in range(n):
            w = bpar[i + 1]
            if kbar == 0.0:
                s1 = w
                s2 = w
            else:
                h = 0.5 * kbar * kbar
                s1 = w * w / math.sqrt(h + math.hypot(h, w * w))
                s2 = math.hypot(kbar, s1)
            if s1 >= 1.0:
                _fill_exp(i, s1, s2, L, eta, out)
            else:
                _fill_small(i, s1, s2, L, eta, out)
    else:
        raise ValueError("eval_modes: unknown basis code (allowed: 0 buckling, 1 cantilever, 2 loaded)")


# --------------------------------------------------------------------------------------
# Convenience wrapper
# --------------------------------------------------------------------------------------
def mode_shapes(basis, n, L, eta, derivatives=3, kbar=None, beta_L=None):
    """Shape functions and their eta-derivatives at the points eta.

    Parameters
    ----------
    basis : str
        ``"buckling"``, ``"cantilever"`` or ``"loaded"``.
    n : int
        Number of modes, 1 <= n <= 20.
    L : float
        Beam length [m], finite and > 0.
    eta : float or array_like
        Radial positions from the clamp [m] (scalar or 1-D), normally in [0, L].
    derivatives : int
        Highest derivative order, 0..3 (default 3).
    kbar, beta_L
        See :func:`basis_parameters` (loaded basis).

    Returns
    -------
    numpy.ndarray
        (derivatives + 1, len(eta), n): ``[d, k, i]`` is ``d^d phi_{i+1} / d eta^d`` at
        eta[k], units m^(1-d).
    """
    code, bpar = basis_parameters(basis, n, kbar=kbar, beta_L=beta_L)
    L = _check_float("L", L, "> 0 [m]", lambda v: v > 0.0)
    if isinstance(derivatives, bool) or not isinstance(derivatives, numbers.Integral) \
            or not 0 <= derivatives <= 3:
        raise ValueError(f"derivatives must be an int in [0, 3], got {derivatives!r}")
    try:
        e = np.asarray(eta, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(f"eta must be a real scalar or 1-D array [m], got {eta!r}") from None
    e = np.ascontiguousarray(np.atleast_1d(e))
    if e.ndim != 1:
        raise ValueError(f"eta must be a scalar or 1-D array, got shape {e.shape}")
    if not np.all(np.isfinite(e)):
        raise ValueError("eta must be finite")
    out = np.empty((int(derivatives) + 1, e.shape[0], int(n)))
    eval_modes(code, bpar, L, int(n), e, out)
    return out
