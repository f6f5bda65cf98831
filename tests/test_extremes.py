"""Numerical stability of the statics at the extremes: a correct answer (checked against
an independent computation) or a clear error/warning; never NaN, a hang or a Numba
traceback. (Dynamics extremes: tests/test_extremes_dynamics.py.)"""
import math
import warnings

import numpy as np
import pytest

from rotpend import Model, ModelAssumptionWarning, elastica, paper_model
from rotpend.model import ELASTICA_FOLD_BACK_RATIO

BASE = paper_model().params
DEG = math.pi / 180


def _model(ratio, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ModelAssumptionWarning)
        return Model(BASE.replace(M=ratio * BASE.M_cr), nodes=kw.pop("nodes", 16), **kw)


@pytest.mark.parametrize("eps", [1e-9, 1e-6, 1e-3])
def test_just_above_critical_load(eps):
    m = _model(1 + eps)
    eqs = m.equilibria(0.0)
    assert [e.stable for e in eqs] == [True, False, True]
    # the root's conditioning: dV/dq ~ eps q - c q^3 has slope ~ eps q^2 there, so a
    # rounding-level residual moves q by ~ 1e-16 / eps relative
    assert eqs[0].q[0] == pytest.approx(-eqs[2].q[0], rel=max(1e-9, 1e-15 / eps))
    if eps >= 1e-6:  # below, the elastica's root (theta(psi_L) ~ eps psi_L) is ill-conditioned
        ela = max(e.zeta_A for e in elastica.equilibria(m.params, 0.0))
        assert eqs[2].zeta_A == pytest.approx(ela, rel=10 * eps + 1e-5)  # pitchfork amplitude
    else:  # pitchfork: amplitude ~ sqrt(eps), continued from the 1e-6 case
        q6 = _model(1 + 1e-6).equilibria(0.0)[2].q[0]
        assert eqs[2].q[0] == pytest.approx(q6 * math.sqrt(eps / 1e-6), rel=1e-3)
    th0 = m.critical_angle()
    # elastica near the bifurcation: theta_0 = (pi sqrt(6) / 9) eps^(3/2) (1 - 9 eps / 16)
    pred = math.pi * math.sqrt(6) / 9 * eps**1.5 * (1 - 9 * eps / 16)
    # the one-mode AMM's theta_0 differs from the elastica's by ~2.8 eps (relative)
    assert th0 == pytest.approx(pred, rel=4 * eps + 1e-5, abs=2e-15)
    assert np.isfinite(th0) and th0 > 0


def test_unbuckled():
    m = _model(0.5)
    eqs = m.equilibria(0.0)
    assert len(eqs) == 1 and eqs[0].stable and eqs[0].q[0] == 0.0
    with pytest.raises(ValueError, match="M / M_cr"):
        m.critical_angle()
    e1 = m.equilibria(5 * DEG)
    assert len(e1) == 1 and e1[0].stable and e1[0].zeta_A > 0


def test_heavy_loads_warn():
    with warnings.catch_warnings():
        warnings.simplefilter("error", ModelAssumptionWarning)
        BASE.replace(M=8.9 * BASE.M_cr)  # inside the one-mode range: no Params warning
    for r in (9.1, 20.0):
        with pytest.warns(ModelAssumptionWarning, match="9"):
            BASE.replace(M=r * BASE.M_cr)
    with pytest.warns(ModelAssumptionWarning, match="folds back"):
        Model(BASE.replace(M=2.0 * BASE.M_cr))
    # the elastica itself reports the fold-back
    assert any(e.folds_back for e in elastica.equilibria(BASE.replace(M=2.0 * BASE.M_cr), 0.0))
    assert not any(e.folds_back for e in elastica.equilibria(BASE.replace(M=1.3 * BASE.M_cr), 0.0))
    assert ELASTICA_FOLD_BACK_RATIO == pytest.approx(1.3932, abs=1e-4)
    m = _model(20.0)
    for e in m.equilibria(0.0):
        assert np.isfinite(e.zeta_A) and e.residual < 1e-10


def test_at_and_around_the_fold():
    m = paper_model()
    th0 = m.critical_angle()
    assert len(m.equilibria(th0 - 1e-12)) == 3
    at = m.equilibria(th0)
    assert len(at) in (2, 3)  # the double root, counted once (or split by rounding)
    assert len(m.equilibria(th0 + 1e-12)) == 1
    for e in at:
        assert e.residual < 1e-10


@pytest.mark.parametrize("deg", [90.0, -90.0, 180.0, -180.0])
def test_large_hub_angles(deg):
    m = paper_model()
    eqs = m.equilibria(deg * DEG)
    assert len(eqs) == 1 and eqs[0].stable
    if abs(deg) == 180.0:  # hanging pendulum: straight
        assert abs(eqs[0].q[0]) < 1e-12 and eqs[0].eta_A == pytest.approx(m.params.L, rel=1e-14)
    else:
        assert np.sign(eqs[0].zeta_A) == np.sign(deg)
    # the elastica agrees on the count
    assert len([e for e in elastica.equilibria(m.params, deg * DEG)]) >= 1


@pytest.mark.parametrize("q", [0.0, 1e-12, -1e-12, 5.0, 50.0, 1e3, 1e5])
def test_q_extremes_finite(q):
    m = paper_model()
    d = m.reduced([q], 0.01)
    assert all(np.isfinite(v).all() for v in (d["eta_A"], d["V"], d["dV"], d["H"]))
    assert 0 < d["eta_A"] <= m.params.L
    if abs(q) <= 1e-12:
        assert d["eta_A"] == pytest.approx(m.params.L, rel=1e-14)
    if abs(q) >= 1e3:
        assert d["eta_A"] < 0.05 * m.params.L  # eta_A -> 0 as |q| grows


@pytest.mark.parametrize("nodes", [1, 2])
def test_very_few_nodes_warn(nodes):
    from rotpend.model import AccuracyWarning
    with pytest.warns(AccuracyWarning, match="nodes"):
        m = paper_model(nodes=nodes)
    eqs = m.equilibria(0.0)  # qualitatively wrong, but finite and without a traceback
    assert all(np.isfinite(e.zeta_A) and e.residual < 1e-10 for e in eqs)


def test_four_nodes_already_close():
    assert math.degrees(paper_model(nodes=4).critical_angle()) == pytest.approx(2.03, abs=3e-3)


def test_bad_inputs():
    m = paper_model()
    for bad in (float("nan"), float("inf"), 4.0, -3.2):
        with pytest.raises(ValueError, match="theta"):
            m.equilibria(bad)
    with pytest.raises(ValueError, match="q"):
        m.reduced([float("nan")], 0.0)
    with pytest.raises(ValueError, match="q must have 1"):
        m.reduced([0.1, 0.2], 0.0)
    with pytest.raises(ValueError, match="nodes"):
        paper_model(nodes=0)
