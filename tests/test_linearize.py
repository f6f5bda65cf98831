"""Tests of rotpend.linearize: the analytic linearisation (reduced mass matrix, reduced
Hessian) against central finite differences of the nonlinear right-hand side, and the
eigenfrequency against the frequency of a small-amplitude simulation."""
import math

import numpy as np
import pytest
from scipy.optimize import brentq

from rotpend.linearize import Linearization, linearize
from rotpend.model import Model
from rotpend.params import Params

TH = math.radians(1.0)


def paper_params(**kw):
    return Params.from_strip(width=0.0127, thickness=0.464e-3, E=130e9, density=8400,
                             L=0.315, R=0.03, M=0.04, c_q=0.000134, **kw)


@pytest.fixture(scope="module")
def paper():
    return Model(paper_params(J=1e-3, c_theta=1e-4), "buckling", 1, 32)


@pytest.mark.parametrize("modes, bg", [(1, False), (2, True)])
@pytest.mark.parametrize("hub", ["driven", "prescribed"])
def test_analytic_matches_finite_differences(modes, bg, hub):
    m = Model(paper_params(J=1e-3, c_theta=1e-4), "buckling", modes, 24, beam_gravity=bg)
    for eq in m.equilibria(TH):
        a = linearize(m, eq, hub=hub)
        f = linearize(m, eq, hub=hub, method="fd")
        assert a.A.shape == f.A.shape and a.B.shape == f.B.shape
        assert np.max(np.abs(a.A - f.A)) <= 1e-6 * np.max(np.abs(a.A))
        assert np.max(np.abs(a.B - f.B)) <= 1e-6 * np.max(np.abs(a.B))
        assert np.allclose(np.sort_complex(a.eigenvalues), np.sort_complex(f.eigenvalues),
                           rtol=1e-6, atol=1e-8)
        # stability of the statics carries over to the prescribed hub
        if hub == "prescribed":
            assert a.stable == eq.stable


def test_state_space_layout(paper):
    eq = paper.equilibria(TH)[-1]
    d = paper.linearize(eq, hub="driven")
    assert isinstance(d, Linearization)
    assert d.state_names == ("q1", "theta", "q1_dot", "theta_dot")
    assert d.input_names == ("tau",)
    assert d.A.shape == (4, 4) and d.B.shape == (4, 1)
    assert np.array_equal(d.C, np.eye(4)) and np.array_equal(d.D, np.zeros((4, 1)))
    assert d.hold_torque == pytest.approx(eq.hold_torque)
    assert np.allclose(d.mass, d.mass.T) and np.all(np.linalg.eigvalsh(d.mass) > 0)
    assert np.allclose(d.stiffness, d.stiffness.T)
    assert d.natural_frequencies.shape == (4,) and np.all(np.diff(d.natural_frequencies) >= 0)
    p = paper.linearize(eq, hub="prescribed")
    assert p.state_names == ("q1", "q1_dot") and p.input_names == ("theta_ddot", "theta")
    assert p.B.shape == (2, 2)
    lk = paper.linearize(eq, hub="locked")
    assert lk.B.shape == (2, 0) and np.array_equal(lk.A, p.A)
    # damping ratio and frequency of the (lightly damped) beam mode
    lam = p.eigenvalues[0]
    assert p.damping_ratios[0] == pytest.approx(-lam.real / abs(lam))
    assert 0 < p.damping_ratios[0] < 0.05


def test_stiffness_is_reduced_hessian(paper):
    eq = paper.equilibria(TH)[0]
    d = paper.linearize(eq, hub="driven")
    red = paper.reduced(eq.q, TH)
    assert d.stiffness[0, 0] == pytest.approx(red["H"][0, 0], rel=1e-12)
    assert d.stiffness[0, 1] == pytest.approx(red["dV_dtheta"][0], rel=1e-12)
    # V_theta_theta by central differences of the hold torque G_theta(q, theta) along
    # the branch q fixed (eta_A does not depend on theta)
    h = 1e-5
    gp = paper.reduced(eq.q, TH + h)["hold_torque"]
    gm = paper.reduced(eq.q, TH - h)["hold_torque"]
    assert d.stiffness[1, 1] == pytest.approx((gp - gm) / (2 * h), rel=1e-7)


@pytest.mark.parametrize("which", [0, 2])
def test_small_amplitude_frequency(which):
    """The frequency of a small oscillation about a stable well equals the
    eigenfrequency of the (locked/prescribed hub) linearisation to 0.1 %."""
    m = Model(paper_params(), "buckling", 1, 32)
    eq = m.equilibria(TH)[which]
    assert eq.stable
    lin = m.linearize(eq, hub="locked")
    f_lin = lin.damped_frequencies[0]
    s = m.simulate(12.0, eq.q + 1e-4, theta=TH, rtol=1e-11, atol=1e-14)
    tt = np.linspace(0.0, s.t[-1], 12001)
    d = s.sol(tt)[0] - eq.q[0]
    idx = np.nonzero(np.sign(d[:-1]) != np.sign(d[1:]))[0]
    roots = [brentq(lambda t: s.sol(t)[0] - eq.q[0], tt[i], tt[i + 1], xtol=1e-13)
             for i in idx]
    assert len(roots) >= 8
    f_sim = (len(roots) - 1) / 2 / (roots[-1] - roots[0])
    assert f_sim == pytest.approx(f_lin, rel=1e-3)


def test_bad_inputs(paper):
    eq = paper.equilibria(TH)[0]
    with pytest.raises(ValueError, match="hub"):
        linearize(paper, eq, hub="free")
    with pytest.raises(ValueError, match="method"):
        linearize(paper, eq, method="exact")
    with pytest.raises(ValueError, match="equilibrium"):
        linearize(paper, (eq.q, TH))
    with pytest.raises(ValueError, match="step"):
        linearize(paper, eq, method="fd", step=0.5)
    from dataclasses import replace
    with pytest.raises(ValueError, match="not an equilibrium"):
        linearize(paper, replace(eq, q=eq.q + 0.1))
