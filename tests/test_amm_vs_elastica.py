"""The assumed-modes model against the exact elastica (model-notes item 5)."""
import math

import numpy as np
import pytest

from rotpend import elastica, paper_model

DEG = math.pi / 180


def test_amm_is_stiffer_than_elastica():
    m = paper_model()
    for deg in (0.0, 1.0, -1.0):
        amm = [e for e in m.equilibria(deg * DEG) if e.stable]
        ela = [e for e in elastica.equilibria(m.params, deg * DEG) if e.stable]
        assert len(amm) == len(ela) == 2
        for a, e in zip(sorted(amm, key=lambda e: e.zeta_A), sorted(ela, key=lambda e: e.zeta_A)):
            assert np.sign(a.zeta_A) == np.sign(e.zeta_A)
            assert abs(a.zeta_A) < abs(e.zeta_A)
            assert a.eta_A > e.eta_A
    # and so its critical angle is smaller (the paper: experiment 2.36 > model 2.03)
    assert m.critical_angle() < elastica.critical_angle(m.params)


def test_amm_and_elastica_agree_as_load_tends_to_critical():
    base = paper_model().params
    errs = []
    for r in (1.3, 1.1, 1.03, 1.01, 1.003, 1.001):
        p = base.replace(M=r * base.M_cr)
        from rotpend import Model
        m = Model(p, nodes=32)
        a = max(e.zeta_A for e in m.equilibria(0.0))
        e = max(e.zeta_A for e in elastica.equilibria(p, 0.0))
        errs.append(abs(a - e) / e)
    assert all(b < a for a, b in zip(errs, errs[1:])), errs
    assert errs[-1] < 0.01  # the relative error shrinks like ~7 (M/M_cr - 1)


def test_two_modes_closer_to_elastica_than_one():
    p = paper_model().params
    e = max(x.zeta_A for x in elastica.equilibria(p, 0.0))
    z1 = max(x.zeta_A for x in paper_model(modes=1).equilibria(0.0))
    z2 = max(x.zeta_A for x in paper_model(modes=2, nodes=32).equilibria(0.0))
    assert abs(z2 - e) < abs(z1 - e)


def test_elastica_near_bifurcation_leading_behaviour():
    base = paper_model().params
    for eps in (1e-3, 1e-4):
        th0 = elastica.critical_angle(base.replace(M=(1 + eps) * base.M_cr))
        assert th0 / eps**1.5 == pytest.approx(0.855, rel=2e-3)
