"""Tests of rotpend.modes: boundary conditions, derivatives, mpmath references, limits."""
import math

import mpmath as mp
import numba
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rotpend.modes import (
    BASES,
    BUCKLING,
    CANTILEVER,
    LOADED,
    basis_parameters,
    cantilever_beta_L,
    eval_modes,
    loaded_beta_L,
    mode_shapes,
)

DPS = 50


# ------------------------------------------------------------------------------------
# mpmath references: the textbook / paper formulas as printed (corrected ratio), at 50 digits
# ------------------------------------------------------------------------------------
def _mp_loaded_shape(kbar, w):
    """d-th x-derivative of the dimensionless loaded shape, f(d, x), kbar = 0 is the cantilever."""
    k = mp.mpf(kbar)
    w = mp.mpf(w)
    root = mp.sqrt(k**4 / 4 + w**4)
    s1 = mp.sqrt(-k**2 / 2 + root)
    s2 = mp.sqrt(k**2 / 2 + root)
    R = (s1**2 * mp.cosh(s1) + s2**2 * mp.cos(s2)) / (s1**2 * mp.sinh(s1) + s1 * s2 * mp.sin(s2))
    hyp = [mp.cosh, mp.sinh]
    cos_d = [lambda z: mp.cos(z), lambda z: -mp.sin(z), lambda z: -mp.cos(z), lambda z: mp.sin(z)]
    sin_d = [lambda z: mp.sin(z), lambda z: mp.cos(z), lambda z: -mp.sin(z), lambda z: -mp.cos(z)]

    def f(d, x):
        x = mp.mpf(x)
        y, z = s1 * x, s2 * x
        return (s1**d * hyp[d % 2](y) - s2**d * cos_d[d](z)
                - R * (s1**d * hyp[(d + 1) % 2](y) - (s1 / s2) * s2**d * sin_d[d](z)))

    return f


def _mp_buckling_shape(i):
    a = (2 * i - 1) * mp.pi / 2
    cos_d = [lambda z: mp.cos(z), lambda z: -mp.sin(z), lambda z: -mp.cos(z), lambda z: mp.sin(z)]

    def f(d, x):
        x = mp.mpf(x)
        return (1 if d == 0 else 0) - a**d * cos_d[d](a * x)

    return f


def _mp_phi(f, L, d, eta):
    """d-th eta-derivative of phi = L f(eta / L)."""
    L = mp.mpf(L)
    return L ** (1 - d) * f(d, mp.mpf(eta) / L)


def _check_against(ref, got, tol):
    """got[d, k] vs ref[d, k], relative to max_k |ref[d, k]| for each d."""
    for d in range(ref.shape[0]):
        scale = np.max(np.abs(ref[d]))
        err = np.max(np.abs(got[d] - ref[d])) / scale
        assert err < tol, f"derivative order {d}: relative error {err:.3g} >= {tol:g}"


def _eta_points(L, m=50):
    # both ends plus interior points clustered near the ends (Chebyshev-Lobatto)
    return L * 0.5 * (1.0 - np.cos(np.pi * np.arange(m) / (m - 1)))


# ------------------------------------------------------------------------------------
# roots
# ------------------------------------------------------------------------------------
def test_cantilever_roots_known_values():
    b = cantilever_beta_L(4)
    assert b.dtype == np.float64 and b.shape == (4,)
    np.testing.assert_allclose(b, [1.8751040687, 4.6940911330, 7.8547574382, 10.9955407349],
                               rtol=0, atol=1e-10)


def test_cantilever_roots_vs_mpmath():
    b = cantilever_beta_L(20)
    with mp.workdps(DPS):
        for i, bi in enumerate(b, start=1):
            ref = mp.findroot(lambda x: mp.cos(x) + mp.sech(x), mp.mpf(bi))
            assert (i - 1) * math.pi < bi < i * math.pi
            assert abs(bi - float(ref)) <= 1e-14 * max(1.0, float(ref)), (i, bi, ref)
            # correctly rounded up to one or two ulp
            assert abs(bi - float(ref)) <= 2 * np.spacing(bi)


def test_loaded_roots_kbar0_are_cantilever_roots():
    np.testing.assert_allclose(loaded_beta_L(0.0, 20), cantilever_beta_L(20), rtol=1e-15, atol=0)


@pytest.mark.parametrize("kbar", [0.2, 1.0, 1.5, 1.57])
def test_loaded_roots_satisfy_tip_condition(kbar):
    # independent check of the frequency equation: phi'''(1) + kbar^2 phi'(1) = 0 for the
    # mpmath shape (phi''(1) = 0 holds by construction of the ratio)
    w = loaded_beta_L(kbar, 6)
    assert np.all(np.diff(w) > 0) and w[0] > 0
    with mp.workdps(DPS):
        for wi in w:
            f = _mp_loaded_shape(kbar, wi)
            scale = abs(f(3, 1)) + kbar**2 * abs(f(1, 1)) + max(abs(f(3, x)) for x in (0, 0.5))
            res = f(3, 1) + kbar**2 * f(1, 1)
            assert abs(f(2, 1)) < mp.mpf(10) ** (-40)
            # a root error of delta changes the residual by O(scale * delta)
            assert abs(res) / scale < 1e-13, (wi, float(res), float(scale))


def test_loaded_roots_continuous_and_decreasing_in_kbar():
    ks = np.linspace(0.0, 1.55, 32)
    W = np.array([loaded_beta_L(k, 5) for k in ks])
    assert np.all(np.diff(W, axis=0) < 0)  # compression lowers every frequency
    # no root skipped or renumbered (the first one drops steeply only close to pi/2)
    assert np.all(np.abs(np.diff(W[:, 1:], axis=0)) < 0.05)
    assert np.all(np.abs(np.diff(W[:-4, 0])) < 0.08)
    assert np.all(W[-1] > np.r_[0.0, cantilever_beta_L(4)])  # still above the previous mode


def test_loaded_first_root_vanishes_at_critical_load():
    eps = [1e-2, 1e-4, 1e-6, 1e-8]
    w1 = np.array([loaded_beta_L(math.pi / 2 - e, 1)[0] for e in eps])
    assert np.all(np.diff(w1) < 0) and w1[-1] < 0.05
    # w1^4 ~ cos(kbar) k^4 / (1.5 k - 2) close to pi/2
    k = math.pi / 2
    pred = (np.array(eps) * k**4 / (1.5 * k - 2.0)) ** 0.25
    np.testing.assert_allclose(w1[1:], pred[1:], rtol=1e-2)


# ------------------------------------------------------------------------------------
# boundary conditions
# ------------------------------------------------------------------------------------
BC_CASES = [
    ("buckling", 8, None, None),
    ("cantilever", 10, None, None),
    ("loaded", 8, 0.0, None),
    ("loaded", 8, 0.7, None),
    ("loaded", 8, 1.3, None),
    ("loaded", 4, 1.5707, None),
    ("loaded", 1, math.pi / 2, [1e-9]),  # the s1 -> 0 limit, explicit beta L
]


@pytest.mark.parametrize("basis,n,kbar,beta_L", BC_CASES)
def test_boundary_conditions(basis, n, kbar, beta_L):
    L = 1.3
    eta = np.linspace(0.0, L, 201)
    B = mode_shapes(basis, n, L, eta, kbar=kbar, beta_L=beta_L)
    scale = np.max(np.abs(B), axis=1)  # (4, n): max over eta for each order and mode
    tol = 1e-12
    assert np.all(np.abs(B[0, 0]) <= tol * scale[0])
    assert np.all(np.abs(B[1, 0]) <= tol * scale[1])
    assert np.all(np.abs(B[2, -1]) <= tol * scale[2])
    if basis == "cantilever":
        assert np.all(np.abs(B[3, -1]) <= tol * scale[3])
    if basis == "loaded" and beta_L is None:
        k2 = (kbar / L) ** 2
        res = B[3, -1] + k2 * B[1, -1]
        assert np.all(np.abs(res) <= 1e-11 * (scale[3] + k2 * scale[1]))


# ------------------------------------------------------------------------------------
# mpmath agreement
# ------------------------------------------------------------------------------------
def test_cantilever_vs_mpmath_modes_1_to_10():
    L = 1.7
    eta = _eta_points(L)
    n = 10
    B = mode_shapes("cantilever", n, L, eta)
    b = cantilever_beta_L(n)
    with mp.workdps(DPS):
        for i in range(n):
            # exact mpmath root, so this also covers the accuracy of the float root
            bi = mp.findroot(lambda x: mp.cos(x) + mp.sech(x), mp.mpf(b[i]))
            f = _mp_loaded_shape(0, bi)
            ref = np.array([[float(_mp_phi(f, L, d, e)) for e in eta] for d in range(4)])
            _check_against(ref, B[:, :, i], 1e-12)


def test_buckling_vs_mpmath():
    L = 0.6
    eta = _eta_points(L)
    n = 10
    B = mode_shapes("buckling", n, L, eta)
    with mp.workdps(DPS):
        for i in range(n):
            f = _mp_buckling_shape(i + 1)
            ref = np.array([[float(_mp_phi(f, L, d, e)) for e in eta] for d in range(4)])
            _check_against(ref, B[:, :, i], 1e-13)
    # relative accuracy near the clamp too (1 - cos written as 2 sin^2)
    e = np.array([1e-9 * L])
    assert abs(mode_shapes("buckling", 1, L, e, 0)[0, 0, 0] / (L * (math.pi / 2 * 1e-9) ** 2 / 2) - 1) < 1e-14


@pytest.mark.parametrize("kbar", [0.4, 1.2, 1.5707])
def test_loaded_vs_mpmath(kbar):
    L = 2.5
    eta = _eta_points(L, 30)
    n = 8
    B = mode_shapes("loaded", n, L, eta, kbar=kbar)
    _, bpar = basis_parameters("loaded", n, kbar=kbar)
    with mp.workdps(DPS):
        for i in range(n):
            f = _mp_loaded_shape(kbar, bpar[i + 1])
            ref = np.array([[float(_mp_phi(f, L, d, e)) for e in eta] for d in range(4)])
            _check_against(ref, B[:, :, i], 1e-12)


def test_loaded_explicit_beta_vs_mpmath_both_branches():
    # beta L values across the s1 = 1 switch between the two evaluation forms
    L = 1.0
    eta = _eta_points(L, 30)
    kbar = 2.0  # explicit beta L: any kbar >= 0 is allowed
    wl = [0.3, 0.9, 1.3, 1.6, 2.5, 30.0]
    B = mode_shapes("loaded", len(wl), L, eta, kbar=kbar, beta_L=wl)
    with mp.workdps(DPS):
        for i, w in enumerate(wl):
            f = _mp_loaded_shape(kbar, w)
            ref = np.array([[float(_mp_phi(f, L, d, e)) for e in eta] for d in range(4)])
            _check_against(ref, B[:, :, i], 1e-12)


# ------------------------------------------------------------------------------------
# derivatives
# ------------------------------------------------------------------------------------
def test_mpmath_reference_derivatives_by_mp_diff():
    # the analytic mpmath derivatives used above agree with mpmath numerical differentiation
    with mp.workdps(30):
        for f in (_mp_loaded_shape(0, 4.6940911329741746), _mp_loaded_shape(1.1, 3.2),
                  _mp_loaded_shape(1.5, 0.05), _mp_buckling_shape(3)):
            for x in (mp.mpf("0.3"), mp.mpf("0.85")):
                for d in (1, 2, 3):
                    num = mp.diff(lambda t: f(0, t), x, d)
                    assert abs(num - f(d, x)) < mp.mpf(10) ** (-20) * (1 + abs(num))


@pytest.mark.parametrize("basis,kbar", [("buckling", None), ("cantilever", None),
                                        ("loaded", 0.9), ("loaded", 1.5707)])
def test_derivatives_vs_finite_differences(basis, kbar):
    # 8th-order central differences of order d reproduce order d + 1
    L = 0.8
    n = 5
    h = 1e-3 * L
    eta = np.linspace(0.1, 0.9, 17) * L
    c = np.array([1 / 280, -4 / 105, 1 / 5, -4 / 5, 0.0, 4 / 5, -1 / 5, 4 / 105, -1 / 280])
    shifts = np.arange(-4, 5) * h
    B = mode_shapes(basis, n, L, eta, kbar=kbar)
    S = np.stack([mode_shapes(basis, n, L, eta + s, kbar=kbar) for s in shifts])
    fd = np.tensordot(c, S, axes=(0, 0)) / h  # (4, N, n)
    for d in range(3):
        scale = np.max(np.abs(B[d + 1]), axis=0)
        err = np.max(np.abs(fd[d] - B[d + 1]), axis=0) / scale
        assert np.all(err < 1e-9), (d, err)


def test_partial_derivative_orders_match_full():
    eta = np.linspace(0.0, 1.0, 7)
    for basis, kbar in (("buckling", None), ("cantilever", None), ("loaded", 1.0)):
        full = mode_shapes(basis, 3, 1.0, eta, 3, kbar=kbar)
        for d in range(3):
            np.testing.assert_array_equal(mode_shapes(basis, 3, 1.0, eta, d, kbar=kbar), full[: d + 1])


# ------------------------------------------------------------------------------------
# limits and relations between bases
# ------------------------------------------------------------------------------------
def test_loaded_kbar0_equals_cantilever():
    L = 1.1
    eta = np.linspace(0.0, L, 101)
    n = 12
    C = mode_shapes("cantilever", n, L, eta)
    P = mode_shapes("loaded", n, L, eta, kbar=0.0)
    P2 = mode_shapes("loaded", n, L, eta, kbar=0.0, beta_L=cantilever_beta_L(n))
    for d in range(4):
        scale = np.max(np.abs(C[d]), axis=0)
        assert np.all(np.max(np.abs(P[d] - C[d]), axis=0) <= 1e-12 * scale)
        assert np.all(np.max(np.abs(P2[d] - C[d]), axis=0) <= 1e-12 * scale)


def test_loaded_approaches_buckling_mode_1():
    L = 1.0
    eta = np.linspace(0.0, L, 41)
    ref = mode_shapes("buckling", 1, L, eta)[:, :, 0]
    errs = []
    for e in (1e-2, 1e-4, 1e-6, 1e-8):
        P = mode_shapes("loaded", 1, L, eta, kbar=math.pi / 2 - e)[:, :, 0]
        errs.append(max(np.max(np.abs(P[d] - ref[d])) / np.max(np.abs(ref[d])) for d in range(4)))
    errs = np.array(errs)
    assert np.all(np.diff(errs) < 0) and errs[-1] < 1e-6, errs
    # the limit itself: kbar = pi/2 and beta L -> 0 (explicit), down to beta L = 1e-200
    for w in (1e-6, 1e-100, 1e-200):
        P = mode_shapes("loaded", 1, L, eta, kbar=math.pi / 2, beta_L=[w])[:, :, 0]
        _check_against(ref, P, 1e-11)


def test_cantilever_orthogonality():
    L = 1.9
    n = 10
    x, wq = np.polynomial.legendre.leggauss(200)
    eta = 0.5 * L * (x + 1.0)
    wq = 0.5 * L * wq
    phi = mode_shapes("cantilever", n, L, eta, 0)[0]
    G = phi.T @ (wq[:, None] * phi)
    d = np.sqrt(np.diag(G))
    off = G / np.outer(d, d) - np.eye(n)
    assert np.max(np.abs(off)) < 1e-10
    # textbook: int_0^L phi_i^2 = L^3 (phi carries a factor L; mean square of the shape is 1)
    np.testing.assert_allclose(np.diag(G), L**3, rtol=1e-12)


@settings(max_examples=60, deadline=None)
@given(
    L=st.floats(0.01, 10.0),
    xs=st.lists(st.floats(0.0, 1.0), min_size=1, max_size=8),
    basis=st.sampled_from([("buckling", None), ("cantilever", None), ("loaded", 0.8)]),
)
def test_length_scaling(L, xs, basis):
    name, kbar = basis
    x = np.array(xs)
    eta = np.minimum(x * L, L)
    x = eta / L
    A = mode_shapes(name, 4, L, eta, kbar=kbar)
    U = mode_shapes(name, 4, 1.0, x, kbar=kbar)
    scale = np.max(np.abs(mode_shapes(name, 4, 1.0, np.linspace(0, 1, 33), kbar=kbar)), axis=1)
    for d in range(4):
        # phi^(d)(eta; L) = L^(1-d) phi^(d)(eta/L; 1)
        assert np.all(np.abs(A[d] - L ** (1 - d) * U[d]) <= 1e-13 * L ** (1 - d) * scale[d])


# ------------------------------------------------------------------------------------
# eval_modes interface
# ------------------------------------------------------------------------------------
@numba.njit(cache=False)
def _call_from_njit(code, bpar, L, n, eta, out, reps):
    for _ in range(reps):
        eval_modes(code, bpar, L, n, eta, out)


def test_eval_modes_from_njit_and_codes():
    assert BASES == {"buckling": BUCKLING, "cantilever": CANTILEVER, "loaded": LOADED}
    assert (BUCKLING, CANTILEVER, LOADED) == (0, 1, 2)
    L, n = 0.9, 3
    eta = np.linspace(0.0, L, 16)
    for basis in BASES:
        code, bpar = basis_parameters(basis, n, kbar=1.0)
        assert code == BASES[basis]
        assert bpar.dtype == np.float64 and bpar.flags.c_contiguous
        out = np.empty((2, 16, n))
        _call_from_njit(code, bpar, L, n, eta, out, 3)
        np.testing.assert_array_equal(out, mode_shapes(basis, n, L, eta, 1, kbar=1.0))


def test_basis_parameters_layout():
    code, bpar = basis_parameters("buckling", 4)
    assert code == BUCKLING and bpar.shape == (1,)
    code, bpar = basis_parameters("cantilever", 4)
    np.testing.assert_array_equal(bpar, cantilever_beta_L(4))
    code, bpar = basis_parameters("loaded", 3, kbar=0.5)
    assert bpar[0] == 0.5
    np.testing.assert_array_equal(bpar[1:], loaded_beta_L(0.5, 3))
    code, bpar = basis_parameters("loaded", 2, kbar=3.0, beta_L=(1.5, 4.0))
    np.testing.assert_array_equal(bpar, [3.0, 1.5, 4.0])


def test_eval_modes_shape_checks():
    eta = np.linspace(0.0, 1.0, 5)
    code, bpar = basis_parameters("cantilever", 2)
    with pytest.raises(ValueError):
        eval_modes(code, bpar, 1.0, 2, eta, np.empty((5, 5, 2)))
    with pytest.raises(ValueError):
        eval_modes(code, bpar, 1.0, 2, eta, np.empty((4, 4, 2)))
    with pytest.raises(ValueError):
        eval_modes(code, bpar, 1.0, 3, eta, np.empty((4, 5, 3)))  # bpar too short
    with pytest.raises(ValueError):
        eval_modes(7, bpar, 1.0, 2, eta, np.empty((4, 5, 2)))
    with pytest.raises(ValueError):
        eval_modes(code, bpar, 0.0, 2, eta, np.empty((4, 5, 2)))


# ------------------------------------------------------------------------------------
# bad inputs
# ------------------------------------------------------------------------------------
@pytest.mark.parametrize(
    "call,match",
    [
        (lambda: basis_parameters("clamped", 2), "basis"),
        (lambda: basis_parameters("clamped", 2), "buckling"),
        (lambda: basis_parameters(1, 2), "basis"),
        (lambda: basis_parameters("buckling", 0), "n"),
        (lambda: basis_parameters("buckling", 21), r"\[1, 20\]"),
        (lambda: basis_parameters("buckling", 2.0), "n must be an int"),
        (lambda: basis_parameters("buckling", True), "n must be an int"),
        (lambda: basis_parameters("loaded", 2), "kbar"),
        (lambda: basis_parameters("loaded", 2, kbar=-0.1), "kbar"),
        (lambda: basis_parameters("loaded", 2, kbar=float("nan")), "kbar"),
        (lambda: basis_parameters("loaded", 2, kbar=float("inf"), beta_L=[1, 2]), "kbar"),
        (lambda: basis_parameters("loaded", 2, kbar=2.0), "kbar"),  # must solve: needs < pi/2
        (lambda: basis_parameters("loaded", 2, kbar=0.5, beta_L=[1.0]), "beta_L"),
        (lambda: basis_parameters("loaded", 2, kbar=0.5, beta_L=[1.0, -2.0]), "beta_L"),
        (lambda: basis_parameters("loaded", 1, kbar=0.5, beta_L=[0.0]), "beta_L"),
        (lambda: basis_parameters("loaded", 1, kbar=0.5, beta_L=["a"]), "beta_L"),
        (lambda: basis_parameters("cantilever", 2, beta_L=[1.0, 2.0]), "beta_L"),
        (lambda: cantilever_beta_L(0), "n"),
        (lambda: loaded_beta_L(math.pi / 2, 2), "kbar"),
        (lambda: loaded_beta_L(-1.0, 2), r"pi/2"),
        (lambda: loaded_beta_L("x", 2), "kbar"),
        (lambda: loaded_beta_L(1.0, 25), "n"),
        (lambda: mode_shapes("buckling", 2, 0.0, [0.1]), "L"),
        (lambda: mode_shapes("buckling", 2, -1.0, [0.1]), "L"),
        (lambda: mode_shapes("buckling", 2, 1.0, [0.1], derivatives=4), "derivatives"),
        (lambda: mode_shapes("buckling", 2, 1.0, [[0.1]]), "eta"),
        (lambda: mode_shapes("buckling", 2, 1.0, [np.nan]), "eta"),
    ],
)
def test_bad_inputs(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_degenerate_loaded_ratio_rejected():
    # s1 sinh s1 + s2 sin s2 = 0 makes the ratio R infinite; find such a beta L for kbar = 4
    kbar = 4.0

    def g(w):
        h = kbar**2 / 2
        s1 = w * w / math.sqrt(h + math.hypot(h, w * w))
        s2 = math.hypot(kbar, s1)
        return s1 * math.sinh(s1) + s2 * math.sin(s2)

    from scipy.optimize import brentq
    w0 = brentq(g, 1.0, 3.0, xtol=1e-300, rtol=4 * np.finfo(float).eps)
    with pytest.raises(ValueError, match="beta_L"):
        basis_parameters("loaded", 1, kbar=kbar, beta_L=[w0])


def test_scalar_eta():
    out = mode_shapes("cantilever", 2, 1.0, 1.0)
    assert out.shape == (4, 1, 2)
    np.testing.assert_allclose(np.abs(out[0, 0]), 2.0, rtol=1e-14)  # |phi_i(L)| = 2 L
