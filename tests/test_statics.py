"""Statics: equilibria, stability, folds, continuation, calibration (paper preset)."""
import math
import warnings

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from rotpend import Model, ModelAssumptionWarning, Params, calibrate, paper_model
from rotpend.presets import PAPER_THICKNESS

DEG = math.pi / 180


@pytest.fixture(scope="module")
def m():
    return paper_model()


def test_paper_preset_calibration(m):
    p = m.params
    assert p.strip["thickness"] == pytest.approx(0.464e-3, rel=1e-3)
    assert p.EI == pytest.approx(0.01375, rel=1e-3)
    assert p.load_ratio == pytest.approx(1.147, rel=1e-3)
    assert math.degrees(m.critical_angle()) == pytest.approx(2.03, abs=1e-6)


def test_calibrate_reproduces_stored_thickness():
    p = calibrate(2.03 * DEG)
    assert p.strip["thickness"] == pytest.approx(PAPER_THICKNESS, rel=1e-10)
    pe = calibrate(2.36 * DEG)  # the experimental critical angle
    assert Model(pe, nodes=64).critical_angle() == pytest.approx(2.36 * DEG, abs=1e-10)
    pei = calibrate(2.36 * DEG, free="EI")
    assert pei.EI == pytest.approx(pe.EI, rel=1e-6) and pei.rho == paper_model().params.rho


def test_theta_zero_symmetric(m):
    eqs = m.equilibria(0.0)
    assert len(eqs) == 3
    lo, mid, hi = eqs
    assert mid.q[0] == 0.0 and not mid.stable
    assert lo.stable and hi.stable
    assert lo.q[0] == pytest.approx(-hi.q[0], rel=1e-12)
    assert lo.zeta_A == pytest.approx(-hi.zeta_A, rel=1e-12)
    assert mid.eta_A == pytest.approx(m.params.L, rel=1e-15)


@pytest.mark.parametrize("deg,count", [(0, 3), (1, 3), (2, 3), (3, 1), (-1, 3), (-3, 1)])
def test_counts(m, deg, count):
    eqs = m.equilibria(deg * DEG)
    assert len(eqs) == count
    assert sum(e.stable for e in eqs) == (2 if count == 3 else 1)


def test_counts_around_fold(m):
    th0 = m.critical_angle()
    below = m.equilibria(th0 - 1e-6)
    above = m.equilibria(th0 + 1e-6)
    assert len(below) == 3 and len(above) == 1
    assert [e.stable for e in below] == [True, False, True]
    # the two close roots near the fold: q differs by ~ sqrt(1e-6)
    assert abs(below[0].q[0] - below[1].q[0]) < 0.05


def test_residuals(m):
    for deg in (-3, -2, -1, 0, 0.5, 1, 2, 3):
        for e in m.equilibria(deg * DEG):
            assert e.residual <= 1e-10
            d = m.reduced(e.q, deg * DEG)
            assert d["eta_A"] == pytest.approx(e.eta_A, rel=1e-14)


def test_equilibria_agree_with_dense_scan_and_continuation(m):
    th = 1.0 * DEG
    q = np.linspace(-1.5, 1.5, 30001)
    f = m.equilibrium_function(q, th)
    idx = np.nonzero(np.sign(f[:-1]) != np.sign(f[1:]))[0]
    scan_roots = q[idx] - f[idx] * (q[idx + 1] - q[idx]) / (f[idx + 1] - f[idx])
    eqs = m.equilibria(th)
    assert len(scan_roots) == len(eqs)
    for r, e in zip(sorted(scan_roots), sorted(e.q[0] for e in eqs)):
        assert r == pytest.approx(e, abs=1e-7)
    s = m.scurve(-0.1, 0.1, npts=2001)
    # where the branch crosses theta = 1 deg
    k = np.nonzero(np.sign(s.theta[:-1] - th) != np.sign(s.theta[1:] - th))[0]
    cont = [s.q[i, 0] + (th - s.theta[i]) * (s.q[i + 1, 0] - s.q[i, 0]) / (s.theta[i + 1] - s.theta[i]) for i in k]
    assert len(cont) == 3
    for c, e in zip(sorted(cont), sorted(e.q[0] for e in eqs)):
        assert c == pytest.approx(e, abs=2e-3)  # linear interpolation between branch points


def test_fold_two_ways(m):
    a = m.critical_angle("continuation")
    b = m.critical_angle("direct")
    assert a == pytest.approx(b, abs=1e-9)
    s = m.scurve(-0.1, 0.1, npts=401)
    assert len(s.folds) == 2
    assert s.folds[0].theta == pytest.approx(-s.folds[1].theta, abs=1e-12) or \
        s.folds[1].theta == pytest.approx(-s.folds[0].theta, abs=1e-12)
    # stability changes exactly at folds: unstable middle branch between the folds
    assert s.stable.sum() > 0 and (~s.stable).sum() > 0


def test_scurve_stability_matches_equilibria(m):
    s = m.scurve(-0.06, 0.06, npts=801)
    for k in range(0, len(s.theta), 50):
        d = m.reduced(s.q[k], s.theta[k])
        assert abs(d["dV"]).max() <= 1e-12 * m.params.M * m.params.g * m.params.L
        assert d["stable"] == s.stable[k]


def test_unbuckled_single_equilibrium():
    p = paper_model().params.replace(M=0.5 * paper_model().params.M_cr)
    mm = Model(p)
    for deg in (0, 1, 5):
        eqs = mm.equilibria(deg * DEG)
        assert len(eqs) == 1 and eqs[0].stable
    with pytest.raises(ValueError, match="M / M_cr"):
        mm.critical_angle()


def test_theta0_grows_with_load(m):
    r = np.array([1.05, m.params.load_ratio, 1.5, 2.0])
    th = m.critical_angle_vs_load(r)
    assert np.all(np.diff(th) > 0)
    assert th[1] == pytest.approx(2.03 * DEG, abs=1e-9)


def test_two_modes():
    m2 = paper_model(modes=2, nodes=32)
    eqs = m2.equilibria(0.0)
    assert len(eqs) == 3 and [e.stable for e in eqs] == [True, False, True]
    for e in eqs:
        assert e.q.shape == (2,) and e.residual < 1e-10
    th0 = m2.critical_angle()
    assert th0 == pytest.approx(m2.critical_angle("direct"), abs=1e-9)
    # more freedom -> softer: larger critical angle than one mode (calibrated to 2.03)
    assert th0 > 2.03 * DEG


def test_params_validation():
    good = dict(L=0.3, R=0.03, M=0.04, EI=0.01, rho=0.05)
    for k, v in [("L", 0.0), ("L", -1.0), ("EI", 0.0), ("rho", -1.0), ("M", -0.1),
                 ("R", -0.01), ("L", float("nan")), ("EI", float("inf")), ("g", -9.81)]:
        with pytest.raises(ValueError, match=k):
            Params(**{**good, k: v})
    with pytest.warns(ModelAssumptionWarning):
        Params(**{**good, "M": 10 * Params(**good).M_cr})
    with pytest.raises(ValueError, match="theta"):
        paper_model().equilibria(4.0)
    with pytest.raises(ValueError, match="modes"):
        Model(Params(**good), modes=5)
    with pytest.raises(ValueError, match="basis"):
        Model(Params(**good), basis="nope")


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(ratio=st.floats(1.02, 6.0), frac=st.floats(-0.95, 0.95), R=st.floats(0.0, 0.1),
       L=st.floats(0.1, 1.0))
def test_hypothesis_equilibria_satisfy_conditions(ratio, frac, R, L):
    EI = 0.01
    Mcr = math.pi**2 * EI / (4 * L**2 * 9.81)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ModelAssumptionWarning)
        p = Params(L=L, R=R, M=ratio * Mcr, EI=EI, rho=0.05)
    m = Model(p, nodes=24)
    th0 = m.critical_angle()
    th = frac * th0
    eqs = m.equilibria(th)
    assert len(eqs) == 3
    for e in eqs:
        assert e.residual <= 1e-10
        d = m.reduced(e.q, th)
        assert d["eta_A"] == pytest.approx(e.eta_A, rel=1e-13)
        assert 0 < e.eta_A <= L


def test_accuracy_knob():
    from rotpend.model import ACCURACY
    for level, cfg in ACCURACY.items():
        m = paper_model(accuracy=level)
        assert m.nodes == cfg["nodes"] and m.rtol == cfg["rtol"] and m.accuracy == level
        # every level keeps theta_0 within what docs/accuracy-speed.md promises (1e-6 deg)
        assert math.degrees(m.critical_angle()) == pytest.approx(2.03, abs=1e-6)
    assert paper_model(accuracy="fast", nodes=64).nodes == 64  # explicit nodes win
    with pytest.raises(ValueError, match="accuracy"):
        paper_model(accuracy="best")


@pytest.mark.parametrize("modes,nodes", [(3, 16), (4, 16)])
def test_more_modes_equilibria(modes, nodes):
    """Regression: the slow-curve scan once diverged from q_1 = -q_max for n >= 4."""
    m = paper_model(modes=modes, nodes=nodes)
    for deg in (0.0, 1.0):
        eqs = m.equilibria(deg * DEG)
        assert [e.stable for e in eqs] == [True, False, True]
        assert all(e.residual < 1e-10 for e in eqs)
