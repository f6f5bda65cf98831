"""Tests of rotpend.elastica: the exact elastica of the tip-loaded column on a tilted hub."""
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from scipy import special as sp
from scipy.integrate import quad

from rotpend import elastica as el
from rotpend.params import Params

# the paper preset (EI of a 12.7 mm x 0.464 mm BeCu strip, rho = 8400 * 0.0127 * 0.000464)
PAPER = Params(L=0.315, R=0.03, M=0.04, EI=0.01375, rho=0.0495, g=9.81)


def at_ratio(r, base=PAPER):
    """The paper preset with the tip mass set to r * M_cr."""
    return base.replace(M=r * base.M_cr)


def lamL(p):
    return p.L * math.sqrt(p.M * p.g / p.EI)


# ---------------------------------------------------------------- theta = 0 / Euler checks

def test_paper_load_ratio():
    assert PAPER.load_ratio == pytest.approx(1.147, abs=2e-3)


def test_theta_zero_three_equilibria():
    eqs = el.equilibria(PAPER, 0.0)
    assert len(eqs) == 3
    lo, mid, hi = eqs
    assert mid.psi_tip == 0.0 and not mid.stable
    assert mid.eta_A == pytest.approx(PAPER.L, abs=1e-15) and mid.zeta_A == 0.0
    # straight column: lowest eigenvalue is P_cr - P exactly
    assert mid.lowest_eigenvalue == pytest.approx(PAPER.P_cr - PAPER.M * PAPER.g, rel=1e-9)
    assert lo.stable and hi.stable
    assert lo.psi_tip == pytest.approx(-hi.psi_tip, abs=1e-14)
    assert math.degrees(hi.psi_tip) == pytest.approx(59.27, abs=0.05)
    # L sqrt(P/EI) = K(k), k = sin(psi_L/2)
    assert sp.ellipk(math.sin(hi.psi_tip / 2) ** 2) == pytest.approx(lamL(PAPER), rel=1e-13)
    assert lo.energy == pytest.approx(hi.energy, rel=1e-13)
    assert hi.energy < mid.energy
    assert lo.zeta_A < 0 < hi.zeta_A


def test_tip_tangent_90_deg():
    # psi_L = 90 deg <=> K(m = 1/2) = lambda L, P / P_cr = (2 K(1/2) / pi)^2 = 1.393
    r = (2 * sp.ellipk(0.5) / math.pi) ** 2
    assert sp.ellipk(0.5) == pytest.approx(1.8541, abs=1e-4)
    assert r == pytest.approx(1.393, abs=1e-3)
    eqs = el.equilibria(at_ratio(r), 0.0)
    assert len(eqs) == 3
    assert eqs[-1].psi_tip == pytest.approx(math.pi / 2, abs=1e-12)
    assert not eqs[-1].folds_back  # exactly at the limit, |tip_angle| > pi/2 is False


def test_two_pcr_folds_back():
    eqs = el.equilibria(at_ratio(2.0), 0.0)
    assert len(eqs) == 3
    hi = eqs[-1]
    assert math.degrees(hi.psi_tip) == pytest.approx(125, abs=1.5)
    assert hi.folds_back and eqs[0].folds_back and not eqs[1].folds_back
    assert hi.stable and hi.eta_A < 0.5 * PAPER.L


def test_below_pcr_one_equilibrium():
    p = at_ratio(0.6)
    with pytest.raises(ValueError, match=r"M / M_cr"):
        el.critical_angle(p)
    for th in (-1.0, -0.1, 0.0, 0.02, 0.5, 2.0, 3.1):
        eqs = el.equilibria(p, th)
        assert len(eqs) == 1 and eqs[0].stable
        if th == 0.0:
            assert eqs[0].psi_tip == 0.0
            assert eqs[0].lowest_eigenvalue == pytest.approx(p.P_cr - p.M * p.g, rel=1e-9)
        else:
            # the load bends the beam further from the vertical than the hub
            assert abs(eqs[0].psi_tip) > abs(th) and np.sign(eqs[0].psi_tip) == np.sign(th)


def test_no_load_straight():
    p = PAPER.replace(M=0.0)
    (e,) = el.equilibria(p, 0.3)
    assert e.psi_tip == 0.3 and e.eta_A == pytest.approx(p.L) and abs(e.zeta_A) < 1e-15
    assert e.lowest_eigenvalue == pytest.approx(p.P_cr, rel=1e-9)


def test_hanging():
    for th in (math.pi, -math.pi):
        (e,) = el.equilibria(PAPER, th)
        assert e.psi_tip == th and e.stable
        x, y = el.shape(PAPER, e)
        assert x[-1] == pytest.approx(0.0, abs=1e-12)
        assert y[-1] == pytest.approx(-PAPER.R - PAPER.L, abs=1e-12)
    (e,) = el.equilibria(PAPER, 3.0)
    assert e.stable and 3.0 < e.psi_tip < math.pi


@pytest.mark.parametrize("r", [1.147645, 8.0])
def test_near_hanging(r):
    # |psi_L| within 1e-4 of pi: the near-hanging expansion replaces ellipj (m -> 1)
    p = at_ratio(r)
    lamL_ = lamL(p)
    for d in (3e-3, 1.0001e-4, 0.9999e-4, 1e-6, 1e-9, 1e-13):
        for sgn in (1, -1):
            psi = sgn * (math.pi - d)
            sol = el._shoot_ivp(p, psi)
            th = el.theta_of_tip(p, psi)
            assert th == pytest.approx(sol.y[0, -1], abs=1e-12)
            X, Y, _, _ = el._tip_local(p, psi, th)
            assert X == pytest.approx(sol.y[2, -1], abs=1e-13)
            assert Y == pytest.approx(sol.y[3, -1], abs=1e-13)
            # linearisation about the hanging beam
            if d <= 1e-6:
                assert (th - sgn * math.pi) == pytest.approx(-sgn * d * math.cosh(lamL_), rel=1e-6)
    for th in (math.pi - 1e-9, -math.pi + 1e-12, math.pi - 1e-3):
        (e,) = el.equilibria(p, th)
        s = el.shoot(p, th, e.psi_tip - math.copysign(1e-6, e.psi_tip))
        assert s.psi_tip == pytest.approx(e.psi_tip, abs=1e-12)
        assert s.eta_A == pytest.approx(e.eta_A, abs=1e-12)
        assert s.zeta_A == pytest.approx(e.zeta_A, abs=1e-12)
        assert s.lowest_eigenvalue == pytest.approx(e.lowest_eigenvalue, abs=1e-9)
        assert e.stable


# ---------------------------------------------------------------- closed form vs numerics

@pytest.mark.parametrize("r", [1.147645, 1.5, 3.0, 8.0])
def test_equilibria_vs_shooting(r):
    p = at_ratio(r) if r != 1.147645 else PAPER
    th0 = el.critical_angle(p)
    for th in (0.0, 0.3 * th0, 0.97 * th0, -0.5 * th0, 0.5 * (th0 + math.pi), 1.2):
        for e in el.equilibria(p, th):
            s = el.shoot(p, th, e.psi_tip + 1e-3)
            assert s.psi_tip == pytest.approx(e.psi_tip, abs=1e-9)
            assert s.eta_A == pytest.approx(e.eta_A, abs=1e-9)
            assert s.zeta_A == pytest.approx(e.zeta_A, abs=1e-9)
            assert s.energy == pytest.approx(e.energy, abs=1e-9)
            assert s.lowest_eigenvalue == pytest.approx(e.lowest_eigenvalue, abs=1e-7)
            assert s.stable == e.stable


@pytest.mark.parametrize("psi", [0.3, -0.9, 1.4, 2.2, -2.8])
@pytest.mark.parametrize("r", [0.5, 1.147645, 2.5, 6.0])
def test_closed_form_vs_quadrature(psi, r):
    p = at_ratio(r)
    th = el.theta_of_tip(p, psi)
    e = el.equilibria(p, th)
    (e,) = [q for q in e if abs(q.psi_tip - psi) < 1e-9]
    f = lambda s: el.psi_of_s(p, psi, s)  # noqa: E731
    eta = quad(lambda s: math.cos(f(s) - th), 0, p.L, epsabs=1e-14, epsrel=1e-13, limit=200)[0]
    zeta = quad(lambda s: math.sin(f(s) - th), 0, p.L, epsabs=1e-14, epsrel=1e-13, limit=200)[0]
    assert e.eta_A == pytest.approx(eta, abs=1e-10)
    assert e.zeta_A == pytest.approx(zeta, abs=1e-10)
    # psi(s) satisfies the clamp and free-tip conditions
    assert f(0.0) == pytest.approx(th, abs=1e-12)
    assert f(p.L) == pytest.approx(psi, abs=1e-12)
    # energy = EI/2 int psi'^2 + P y_A with psi' = 2 lambda k cn(u) (independent of the
    # first-integral shortcut used in the module)
    lam = math.sqrt(p.M * p.g / p.EI)
    k = math.sin(psi / 2)
    u0 = float(el._u0(psi, p.load_ratio))
    dpsi = lambda s: 2 * lam * k * sp.ellipj(u0 + lam * s, k * k)[1]  # noqa: E731
    bend = quad(lambda s: dpsi(s) ** 2, 0, p.L, epsabs=1e-14, epsrel=1e-13, limit=200)[0]
    ycos = quad(lambda s: math.cos(f(s)), 0, p.L, epsabs=1e-14, epsrel=1e-13, limit=200)[0]
    energy = 0.5 * p.EI * bend + p.M * p.g * (p.R * math.cos(th) + ycos)
    assert e.energy == pytest.approx(energy, abs=1e-12)


def test_shape_inextensible_and_frames():
    for r, th in ((1.147645, 0.02), (2.0, 0.0), (5.0, -0.4)):
        p = at_ratio(r)
        for e in el.equilibria(p, th):
            x, y = el.shape(p, e, npts=20001)
            seg = np.hypot(np.diff(x), np.diff(y))
            h = p.L / 20000
            assert np.all(seg <= h + 1e-13)  # chords never longer than the arc
            assert seg.sum() == pytest.approx(p.L, rel=1e-8)
            # clamp at the hub rim, tangent along e_n
            assert x[0] == pytest.approx(p.R * math.sin(th), abs=1e-15)
            assert y[0] == pytest.approx(p.R * math.cos(th), abs=1e-15)
            eta, zeta = el.shape(p, e, npts=20001, frame="local")
            assert eta[-1] == pytest.approx(e.eta_A, abs=1e-13)
            assert zeta[-1] == pytest.approx(e.zeta_A, abs=1e-13)
            X = (p.R + eta) * math.sin(th) + zeta * math.cos(th)
            Y = (p.R + eta) * math.cos(th) - zeta * math.sin(th)
            np.testing.assert_allclose(X, x, atol=1e-14)
            np.testing.assert_allclose(Y, y, atol=1e-14)
            # shape from psi_tip alone gives the same points
            x2, y2 = el.shape(p, e.psi_tip, npts=20001)
            np.testing.assert_allclose(x2, x, atol=1e-12)
            np.testing.assert_allclose(y2, y, atol=1e-12)


# ---------------------------------------------------------------- folds and asymptotics

def test_fold_asymptotics():
    # theta_0 = C eps^{3/2} (1 - 9 eps / 16 + O(eps^2)), C = pi sqrt(6) / 9 = 0.85503...
    C = math.pi * math.sqrt(6) / 9
    assert el.ASYMPTOTIC_C == pytest.approx(C, rel=1e-15)
    assert C == pytest.approx(0.855, abs=1e-3)  # the project's issue's number is right
    eps = np.array([1e-2, 3e-3, 1e-3, 3e-4, 1e-4])
    ratios = np.array([el.critical_angle(at_ratio(1 + e)) / e**1.5 for e in eps])
    # the leading behaviour, fitted
    A = np.vstack([np.ones_like(eps), eps]).T
    (c0, c1), *_ = np.linalg.lstsq(A, ratios, rcond=None)
    assert c0 == pytest.approx(C, rel=1e-5)
    assert c1 / c0 == pytest.approx(-9 / 16, abs=0.05)
    # and each point against the two-term expansion (remainder O(eps^2))
    np.testing.assert_array_less(np.abs(ratios / (C * (1 - 9 * eps / 16)) - 1), eps**2)
    # the fold sits at psi_L ~ -sqrt(8 eps / 3) and the bent pair at +-sqrt(8 eps)
    e = 1e-4
    folds = el._folds(at_ratio(1 + e))
    assert folds[0][0] == pytest.approx(-math.sqrt(8 * e / 3), rel=1e-3)
    hi = el.equilibria(at_ratio(1 + e), 0.0)[-1]
    assert hi.psi_tip == pytest.approx(math.sqrt(8 * e), rel=1e-3)


def test_paper_critical_angle_and_counts():
    p = PAPER
    th0 = el.critical_angle(p)
    assert math.degrees(th0) == pytest.approx(2.5671, abs=1e-4)
    for f in (0.01, 0.3, 0.7, 0.99, 0.999999):
        assert len(el.equilibria(p, f * th0)) == 3
        assert len(el.equilibria(p, -f * th0)) == 3
    for f in (1.000001, 1.1, 3.0, 10.0):
        (e,) = el.equilibria(p, f * th0)
        assert e.stable and e.psi_tip > 0
    # at the fold: two equilibria, one of them double (zero eigenvalue)
    eqs = el.equilibria(p, th0)
    assert len(eqs) == 2
    double = [e for e in eqs if e.psi_tip < 0]
    assert len(double) == 1 and abs(double[0].lowest_eigenvalue) < 1e-9
    assert el.theta_of_tip(p, double[0].psi_tip) == pytest.approx(th0, abs=1e-15)
    # a close pair just below the fold is resolved
    eqs = el.equilibria(p, th0 - 1e-10)
    assert len(eqs) == 3
    a, b = sorted(e.psi_tip for e in eqs if e.psi_tip < 0)
    assert 0 < b - a < 1e-4
    # stability pattern: outer two stable, middle unstable (sorted by zeta_A)
    lo, mid, hi = el.equilibria(p, 0.5 * th0)
    assert lo.stable and not mid.stable and hi.stable
    assert mid.energy > max(lo.energy, hi.energy)


def test_scurve_odd_and_stability_flips_at_folds():
    for r in (1.147645, 2.0, 6.0):
        p = at_ratio(r)
        c = el.scurve(p, npts=2001)
        psi, th = c["psi_tip"], c["theta"]
        np.testing.assert_allclose(el.theta_of_tip(p, -psi), -th, rtol=0, atol=1e-15)
        np.testing.assert_allclose(c["zeta_A"][::-1], -c["zeta_A"], atol=1e-14)
        np.testing.assert_allclose(c["eta_A"][::-1], c["eta_A"], atol=1e-14)
        folds = c["folds"]
        assert len(folds) == 2
        (t1, z1, x1), (t2, z2, x2) = folds
        assert t1 == pytest.approx(el.critical_angle(p), abs=1e-15) and x1 < 0
        assert t2 == -t1 and x2 == -x1 and z2 == pytest.approx(-z1, abs=1e-15)
        # stability changes exactly where d theta / d psi_L changes sign (the folds)
        stab = c["stable"]
        flips = psi[:-1][stab[:-1] != stab[1:]]
        dth = np.diff(th)
        dflips = psi[1:-1][dth[:-1] * dth[1:] < 0]
        assert len(flips) == 2 and len(dflips) == 2
        h = psi[1] - psi[0]
        for f, x in zip(sorted(flips), sorted([x1, x2])):
            assert abs(f - x) <= 1.01 * h
        # stable exactly on the branch pieces where theta increases with psi_L
        mid = 0.5 * (psi[1:] + psi[:-1])
        inc = dth > 0
        sm = stab[1:] & stab[:-1]
        um = ~stab[1:] & ~stab[:-1]
        assert np.all(inc[sm]) and not np.any(inc[um])
        # the eigenvalue vanishes at the folds
        for _, _, x in folds:
            assert abs(el._lowest_eig(p, x)) < 1e-9
        del mid


def test_sturm_count_cross_check():
    # Jacobi field v = d psi / d psi_L, v(L) = 1, v'(L) = 0: the equilibrium is stable
    # iff v has no zero in [0, L) (Sturm). Independent of the spectral eigen solver.
    for r in (1.147645, 3.0, 8.0):
        p = at_ratio(r)
        for psi in np.linspace(-3.0, 3.0, 25):
            sol = el._shoot_ivp(p, float(psi), t_eval=np.linspace(0, p.L, 2001))
            v = sol.y[5]
            no_zero = np.all(v > 0)
            mu = el._lowest_eig(p, float(psi))
            if abs(mu) > 1e-6:
                assert no_zero == (mu > 0), (r, psi, mu)


def test_stable_equilibria_are_local_minima():
    p = PAPER
    Ng = 200
    xg, wg = np.polynomial.legendre.leggauss(Ng)
    s = 0.5 * p.L * (xg + 1)
    w = 0.5 * p.L * wg
    P = p.M * p.g
    lam = math.sqrt(P / p.EI)

    def energy(psi, dpsi, th):
        return 0.5 * p.EI * np.sum(w * dpsi**2) + P * (p.R * math.cos(th) + np.sum(w * np.cos(psi)))

    rng = np.random.default_rng(0)
    for th in (0.0, 0.01, 0.03):
        for e in el.equilibria(p, th):
            k = math.sin(e.psi_tip / 2)
            u = float(el._u0(e.psi_tip, p.load_ratio)) + lam * s
            sn, cn, dn, _ = sp.ellipj(u, k * k)
            psi = 2 * np.arcsin(k * sn)
            dpsi = 2 * lam * k * cn
            E0 = energy(psi, dpsi, th)
            assert E0 == pytest.approx(e.energy, abs=1e-12)
            # admissible perturbations: u_i = sin((i - 1/2) pi s / L), u(0) = 0
            n = np.arange(1, 7)[:, None]
            ang = (n - 0.5) * math.pi * s / p.L
            U = np.sin(ang)
            dU = (n - 0.5) * math.pi / p.L * np.cos(ang)
            d = 1e-3
            # first variation vanishes (equilibrium)
            # (|dE/dc| ~ P L ~ 0.1 J for a non-equilibrium shape; O(d^2) truncation ~ 1e-9)
            for i in range(len(U)):
                Ep = energy(psi + 1e-4 * U[i], dpsi + 1e-4 * dU[i], th)
                Em = energy(psi - 1e-4 * U[i], dpsi - 1e-4 * dU[i], th)
                assert abs(Ep - Em) / 2e-4 < 1e-8
            # second variation in this subspace (central differences of the energy)
            Q = np.empty((len(U), len(U)))
            for i in range(len(U)):
                for j in range(len(U)):
                    Q[i, j] = sum(
                        a * b * energy(psi + d * (a * U[i] + b * U[j]), dpsi + d * (a * dU[i] + b * dU[j]), th)
                        for a in (1, -1) for b in (1, -1)) / (4 * d * d)
            # the modes are orthogonal, int u_i u_j = L/2 delta_ij: Rayleigh-Ritz bound
            ritz = np.linalg.eigvalsh(0.5 * (Q + Q.T))[0] / (0.5 * p.L)
            assert ritz >= e.lowest_eigenvalue - 1e-5
            assert ritz == pytest.approx(e.lowest_eigenvalue, abs=0.02 * abs(e.lowest_eigenvalue) + 1e-4)
            assert (ritz > 0) == e.stable
            # random finite perturbations: raise the energy of a stable equilibrium
            for _ in range(20):
                c = rng.normal(size=len(U))
                c /= np.linalg.norm(c)
                Ep = energy(psi + 1e-2 * (c @ U), dpsi + 1e-2 * (c @ dU), th)
                if e.stable:
                    assert Ep > E0


# ---------------------------------------------------------------- input checks

def test_bad_input():
    for bad in (float("nan"), float("inf"), 3.2, -4.0):
        with pytest.raises(ValueError, match="theta"):
            el.equilibria(PAPER, bad)
        with pytest.raises(ValueError, match="theta"):
            el.shoot(PAPER, bad, 0.1)
    with pytest.raises(ValueError, match="psi_tip"):
        el.theta_of_tip(PAPER, [0.1, 3.5])
    with pytest.raises(ValueError, match="psi_tip"):
        el.theta_of_tip(PAPER, float("nan"))
    with pytest.raises(ValueError, match=r"M / M_cr"):
        el.critical_angle(at_ratio(1.0))
    with pytest.raises(ValueError, match="frame"):
        el.shape(PAPER, 0.5, frame="polar")
    with pytest.raises(ValueError, match="theta"):
        el.shape(PAPER, 0.5, theta=0.5)
    with pytest.raises(ValueError, match="psi_max"):
        el.scurve(PAPER, psi_max=4.0)


def test_theta_of_tip_vectorised_and_edges():
    psi = np.linspace(-math.pi, math.pi, 11)
    th = el.theta_of_tip(PAPER, psi)
    assert th.shape == psi.shape and th[0] == -math.pi and th[-1] == math.pi
    assert isinstance(el.theta_of_tip(PAPER, 0.4), float)
    assert el.theta_of_tip(PAPER.replace(M=0.0), 0.4) == 0.4
    # depends on the parameters only through M / M_cr
    q = Params(L=1.0, R=0.0, M=2.0 * PAPER.load_ratio, EI=4 * 2.0 * 9.81 / math.pi**2, rho=0.0)
    q = q.replace(M=PAPER.load_ratio * q.M_cr)
    np.testing.assert_allclose(el.theta_of_tip(q, psi[1:-1]), th[1:-1], atol=1e-14)


# ---------------------------------------------------------------- property test

@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(r=st.floats(1.01, 5.0), f=st.floats(-0.999, 0.999))
def test_property_equilibria(r, f):
    p = at_ratio(r)
    th0 = el.critical_angle(p)
    th = f * th0
    eqs = el.equilibria(p, th)
    assert len(eqs) == 3
    # along the S-curve (psi_L order): stable, unstable (between the folds), stable;
    # the zeta_A order differs from it once the tips fold back
    assert [e.stable for e in sorted(eqs, key=lambda e: e.psi_tip)] == [True, False, True]
    assert all(a.zeta_A <= b.zeta_A for a, b in zip(eqs, eqs[1:]))
    for e in eqs:
        assert el.theta_of_tip(p, e.psi_tip) == pytest.approx(th, abs=1e-10)
        s = el.shoot(p, th, e.psi_tip)
        assert s.psi_tip == pytest.approx(e.psi_tip, abs=1e-9)
        assert s.eta_A == pytest.approx(e.eta_A, abs=1e-9)
        assert s.zeta_A == pytest.approx(e.zeta_A, abs=1e-9)
        assert e.tip_angle == e.psi_tip - e.theta
        assert e.folds_back == (abs(e.tip_angle) > math.pi / 2)


# ---------------------------------------------------------------- optional: self-weight

def test_beam_gravity():
    eqs = el.equilibria(PAPER, 0.0, beam_gravity=True)
    assert len(eqs) == 3
    assert math.degrees(eqs[-1].psi_tip) == pytest.approx(79.2, abs=0.1)  # vs 59.3 without
    assert eqs[-1].stable and not eqs[1].stable and eqs[1].psi_tip == 0.0
    # rho = 0 reproduces the closed form
    q = PAPER.replace(rho=0.0)
    for a, b in zip(el.equilibria(q, 0.01, beam_gravity=True), el.equilibria(q, 0.01)):
        assert a.psi_tip == pytest.approx(b.psi_tip, abs=1e-9)
        assert a.eta_A == pytest.approx(b.eta_A, abs=1e-9)
        assert a.zeta_A == pytest.approx(b.zeta_A, abs=1e-9)
        assert a.energy == pytest.approx(b.energy, abs=1e-9)
        assert a.stable == b.stable
    th0 = el.critical_angle(PAPER, beam_gravity=True)
    assert math.degrees(th0) == pytest.approx(6.26, abs=0.01)
    assert len(el.equilibria(PAPER, th0 - 1e-6, beam_gravity=True)) == 3
    assert len(el.equilibria(PAPER, th0 + 1e-6, beam_gravity=True)) == 1
