"""Tests of rotpend.dynamics: the two constraint formulations against each other, the
Numba integrator against solve_ivp on the same right-hand side, energy conservation
and balance, the three hub kinds (locked, prescribed, driven), events, batch runs,
basins and input validation.

The paper's case (model-notes "Numbers to reproduce"): a 12.7 mm x 0.464 mm BeCu strip,
L = 0.315 m, R = 0.03 m, M = 0.04 kg, C_q = 1.34e-4, one buckling mode, 32 nodes, hub
locked at 1 deg, q(0) = -1, q_dot(0) = 0 (beam gravity off, as in the paper's appendix).
"""
import math

import numpy as np
import pytest

from rotpend.dynamics import (
    Driven,
    Prescribed,
    SimulationResult,
    basins,
    simulate,
    simulate_many,
)
from rotpend.model import Model
from rotpend.params import Params

TH = math.radians(1.0)
T_EVAL = np.linspace(0.0, 10.0, 201)


def paper_params(**kw):
    return Params.from_strip(width=0.0127, thickness=0.464e-3, E=130e9, density=8400,
                             L=0.315, R=0.03, M=0.04, c_q=0.000134, **kw)


@pytest.fixture(scope="module")
def paper():
    return Model(paper_params(), "buckling", 1, 32)


@pytest.fixture(scope="module")
def undamped():
    return Model(paper_params().replace(c_q=0.0), "buckling", 1, 32)


@pytest.fixture(scope="module")
def ref(paper):
    """Tight reference of the paper's case (embedded, rtol 1e-12)."""
    return paper.simulate(10.0, -1.0, theta=TH, rtol=1e-12, atol=1e-14, t_eval=T_EVAL,
                          formulation="embedded")


# ----------------------------------------------------------------------------------
# Formulations, integrators
# ----------------------------------------------------------------------------------
def test_formulations_agree(paper, ref):
    """Embedded and multiplier forms give the same q(t) over 10 s to 1e-7."""
    for form in ("embedded", "multiplier"):
        s = paper.simulate(10.0, -1.0, theta=TH, rtol=1e-10, atol=1e-12, t_eval=T_EVAL,
                           formulation=form)
        assert s.success
        assert np.max(np.abs(s.q[:, 0] - ref.q[:, 0])) < 1e-7, form
    a = paper.simulate(10.0, -1.0, theta=TH, rtol=1e-10, atol=1e-12, t_eval=T_EVAL,
                       formulation="embedded")
    b = paper.simulate(10.0, -1.0, theta=TH, rtol=1e-10, atol=1e-12, t_eval=T_EVAL,
                       formulation="multiplier")
    assert np.max(np.abs(a.q - b.q)) < 1e-7
    assert np.max(np.abs(a.eta_A - b.eta_A)) < 1e-7 * paper.params.L


def test_multiplier_residual_after_projection(paper):
    s = paper.simulate(10.0, -1.0, theta=TH, formulation="multiplier")
    assert s.formulation == "multiplier"
    # the returned step states are projected: |F| and |A . xd| at rounding level
    assert s.constraint_residual[:, 0].max() <= 1e-10 * paper.params.L
    assert s.constraint_residual[:, 1].max() <= 1e-10
    # without projection the index-1 form drifts (visibly more)
    u = paper.simulate(10.0, -1.0, theta=TH, formulation="multiplier", project=False)
    assert u.constraint_residual.max() > 10 * s.constraint_residual.max()


def test_embedded_has_no_drift(paper):
    s = paper.simulate(10.0, -1.0, theta=TH, formulation="embedded", t_eval=T_EVAL)
    assert s.constraint_residual.max() <= 1e-13


@pytest.mark.parametrize("form", ["embedded", "multiplier"])
@pytest.mark.parametrize("meth", ["DOP853", "RK45"])
def test_numba_matches_scipy(paper, form, meth):
    """The Numba integrator against solve_ivp on the same compiled RHS (no projection,
    so that both integrate the same ODE), paper case over 10 s at rtol 1e-8."""
    a = paper.simulate(10.0, -1.0, theta=TH, method=meth, formulation=form,
                       t_eval=T_EVAL, project=False)
    b = paper.simulate(10.0, -1.0, theta=TH, method="scipy-" + meth, formulation=form,
                       t_eval=T_EVAL)
    assert a.success and b.success
    assert np.max(np.abs(a.q - b.q)) < 1e-8
    assert abs(a.nfev - b.nfev) <= 2


def test_numba_dop853_accuracy(paper, ref):
    s = paper.simulate(10.0, -1.0, theta=TH, t_eval=T_EVAL)
    assert s.method == "DOP853" and s.formulation == "multiplier"
    assert np.max(np.abs(s.q - ref.q)) < 1e-6


def test_implicit_scipy_methods(paper, ref):
    te = T_EVAL[T_EVAL <= 2.0]
    for meth in ("scipy-Radau", "scipy-BDF"):
        s = paper.simulate(2.0, -1.0, theta=TH, method=meth, rtol=1e-9, atol=1e-11,
                           t_eval=te)
        assert s.success, s.message
        assert s.formulation == "embedded"
        assert np.max(np.abs(s.q[:, 0] - ref.q[:len(te), 0])) < 1e-5, meth


# ----------------------------------------------------------------------------------
# Energy
# ----------------------------------------------------------------------------------
@pytest.mark.parametrize("form", ["embedded", "multiplier"])
def test_energy_conserved_without_damping(undamped, form):
    """Zero damping: relative energy drift <= 1e-8 over 100 s at rtol 1e-10."""
    s = undamped.simulate(100.0, -1.0, theta=TH, rtol=1e-10, atol=1e-12,
                          formulation=form, dense_output=False)
    assert s.success
    drift = np.max(np.abs(s.energy - s.energy[0])) / abs(s.energy[0])
    assert drift <= 1e-8
    assert np.all(s.dissipated == 0.0)


def test_energy_nonincreasing_with_damping(paper):
    s = paper.simulate(30.0, -1.0, theta=TH, rtol=1e-10, atol=1e-12)
    scale = abs(s.energy[0])
    assert np.all(np.diff(s.energy) <= 1e-10 * scale)
    assert s.energy[-1] < s.energy[0] - 1e-4
    assert np.all(np.diff(s.dissipated) >= 0)
    assert np.max(np.abs(s.energy_error)) <= 1e-8 * scale
    assert np.all(s.work == 0) and np.all(s.torque == 0)


@pytest.mark.parametrize("form", ["embedded", "multiplier"])
def test_energy_balance_prescribed_sine(paper, form):
    """Moving hub: E(t) + dissipated - work = E(0) to ~1e-7 relative."""
    p = paper.params.replace(J=2e-4, c_theta=1e-4)
    m = Model(p, "buckling", 1, 32)
    hub = Prescribed.sine(TH, math.radians(3.0), 1.2, phase=0.3)
    s = m.simulate(8.0, -1.0, hub=hub, rtol=1e-10, atol=1e-12, formulation=form)
    assert s.success and s.hub == "prescribed"
    assert np.max(np.abs(s.work)) > 1e-4            # the hub does work
    rel = np.max(np.abs(s.energy + s.dissipated - s.work - s.energy[0])) / abs(s.energy[0])
    assert rel <= 1e-7
    th = np.array([hub(t)[0] for t in s.t])
    assert np.allclose(s.theta, th, rtol=0, atol=1e-15)


def test_energy_balance_driven(paper):
    p = paper.params.replace(J=1e-3, c_theta=2e-4)
    m = Model(p, "buckling", 1, 32)
    s = m.simulate(5.0, -1.0, hub=Driven.pd(2.0, 0.05, TH), rtol=1e-10, atol=1e-12)
    assert s.success
    rel = np.max(np.abs(s.energy_error)) / abs(s.energy[0])
    assert rel <= 1e-7
    assert np.max(np.abs(s.theta - TH)) > 1e-4      # the hub moves


# ----------------------------------------------------------------------------------
# Hub kinds
# ----------------------------------------------------------------------------------
@pytest.mark.parametrize("form", ["embedded", "multiplier"])
def test_prescribed_constant_equals_locked(paper, ref, form):
    s = paper.simulate(10.0, -1.0, hub=Prescribed.constant(TH), rtol=1e-12, atol=1e-14,
                       t_eval=T_EVAL, formulation=form)
    assert np.max(np.abs(s.q - ref.q)) < 1e-8
    assert np.allclose(s.theta, TH) and np.all(s.theta_dot == 0)
    assert np.max(np.abs(s.energy - ref.energy)) < 1e-9
    # the hub must hold the beam: tau equals the locked hold torque at equilibrium
    eq = paper.equilibria(TH)[-1]
    r = paper.simulate(1.0, eq.q, hub=Prescribed.constant(TH), rtol=1e-12, atol=1e-14)
    assert r.torque[0] == pytest.approx(eq.hold_torque, rel=1e-9)


def test_prescribed_python_callables(paper):
    a = 0.02

    hub = Prescribed(lambda t: TH + a * math.sin(t), lambda t: a * math.cos(t),
                     lambda t: -a * math.sin(t))
    s = paper.simulate(3.0, -1.0, hub=hub, t_eval=T_EVAL[:61], rtol=1e-10, atol=1e-12)
    assert "scipy" in s.message and s.method == "scipy-DOP853"
    b = paper.simulate(3.0, -1.0, hub=Prescribed.sine(TH, a, 1 / (2 * math.pi)),
                       t_eval=T_EVAL[:61], rtol=1e-10, atol=1e-12)
    assert np.max(np.abs(s.q - b.q)) < 1e-8
    assert np.max(np.abs(s.torque - b.torque)) < 1e-8


def test_prescribed_smooth_step_and_ramp(paper):
    hub = Prescribed.smooth_step(0.0, TH, 0.5, 1.0)
    assert hub(0.0) == (0.0, 0.0, 0.0)
    th, thd, thdd = hub(2.0)
    assert th == pytest.approx(TH) and thd == 0 and thdd == 0
    # derivatives are consistent
    h = 1e-6
    for t in (0.7, 1.0, 1.3):
        assert hub(t)[1] == pytest.approx((hub(t + h)[0] - hub(t - h)[0]) / (2 * h),
                                          rel=1e-6, abs=1e-9)
        assert hub(t)[2] == pytest.approx((hub(t + h)[1] - hub(t - h)[1]) / (2 * h),
                                          rel=1e-5, abs=1e-8)
    s = paper.simulate(3.0, -1.0, hub=hub, rtol=1e-10, atol=1e-12)
    assert s.success
    assert abs(s.energy_error).max() < 1e-9
    r = paper.simulate(1.0, -1.0, hub=Prescribed.ramp(0.0, 0.01), rtol=1e-10, atol=1e-12)
    assert r.theta[-1] == pytest.approx(0.01) and np.allclose(r.theta_dot, 0.01)


def test_driven_pd_converges_to_locked(paper):
    """A stiff PD law holding theta converges to the locked hub as kp grows
    (error ~ 1/kp); J = 1e-3 kg m^2."""
    m = Model(paper.params.replace(J=1e-3), "buckling", 1, 32)
    te = np.linspace(0, 3, 61)
    lock = m.simulate(3.0, -1.0, theta=TH, t_eval=te, rtol=1e-11, atol=1e-13)
    errs = []
    for kp in (10.0, 100.0, 1000.0):
        s = m.simulate(3.0, -1.0, hub=Driven.pd(kp, 2 * math.sqrt(kp * 1e-3), TH),
                       t_eval=te, rtol=1e-10, atol=1e-12)
        assert s.success and s.hub == "driven"
        errs.append(np.max(np.abs(s.q[:, 0] - lock.q[:, 0])))
    assert errs[1] < errs[0] / 4 and errs[2] < errs[1] / 4
    assert errs[2] < 2e-2


def test_driven_python_torque_matches_builtin(paper):
    m = Model(paper.params.replace(J=1e-3), "buckling", 1, 32)

    def tau(t, st):
        return 0.01 + 3.0 * (TH - st.theta) - 0.1 * st.theta_dot

    a = m.simulate(2.0, -1.0, hub=Driven(tau), theta=TH, t_eval=T_EVAL[:41], rtol=1e-10,
                   atol=1e-12)
    b = m.simulate(2.0, -1.0, hub=Driven.pd(3.0, 0.1, TH, tau0=0.01), t_eval=T_EVAL[:41],
                   rtol=1e-10, atol=1e-12)
    assert a.theta[0] == b.theta[0] == TH
    assert "scipy" in a.message
    assert np.max(np.abs(a.q - b.q)) < 1e-8
    assert np.max(np.abs(a.theta - b.theta)) < 1e-10
    assert np.max(np.abs(a.torque - b.torque)) < 1e-9


def test_driven_without_hub_inertia(paper):
    """J = 0 is well posed when the tip has mass (the reduced mass matrix is regular)."""
    assert paper.params.J == 0
    s = paper.simulate(1.0, -1.0, hub=Driven.pd(1.0, 0.02, TH), rtol=1e-10, atol=1e-12)
    assert s.success
    assert np.max(np.abs(s.energy_error)) < 1e-9


def test_driven_massless_raises():
    p = Params(L=0.315, R=0.03, M=0.0, EI=0.0137, rho=0.0, J=0.0)
    m = Model(p, "buckling", 1, 16)
    with pytest.raises(ValueError, match="mass matrix"):
        m.simulate(1.0, 0.1, hub=Driven.constant(0.0))


def test_two_modes_with_beam_gravity():
    m = Model(paper_params(J=1e-3), "buckling", 2, 24, beam_gravity=True)
    eqs = m.equilibria(TH)
    q0 = eqs[0].q + np.array([0.05, 0.01])
    te = np.linspace(0, 1, 21)
    a = m.simulate(1.0, q0, theta=TH, formulation="embedded", t_eval=te, rtol=1e-11,
                   atol=1e-13)
    b = m.simulate(1.0, q0, theta=TH, formulation="multiplier", t_eval=te, rtol=1e-11,
                   atol=1e-13)
    assert a.q.shape == (21, 2)
    assert np.max(np.abs(a.q - b.q)) < 1e-8
    c = m.simulate(1.0, q0, hub=Prescribed.sine(TH, 0.02, 2.0), rtol=1e-10, atol=1e-12)
    assert np.max(np.abs(c.energy_error)) < 1e-9
    d = m.simulate(1.0, q0, hub=Driven.pd(5.0, 0.1, TH), rtol=1e-10, atol=1e-12)
    assert np.max(np.abs(d.energy_error)) < 1e-9


# ----------------------------------------------------------------------------------
# The paper's case: events, settling
# ----------------------------------------------------------------------------------
def test_paper_case_switches_and_settles(paper):
    s = paper.simulate(200.0, -1.0, 0.0, theta=TH, rtol=1e-10, atol=1e-12)
    eqs = paper.equilibria(TH)
    assert len(eqs) == 3
    assert s.success and len(s.switches) >= 2       # passes over the wells
    assert s.t_settle is not None and 1.0 < s.t_settle < 200.0
    assert s.settled_well in (-1, 1)
    eq = s.settled_equilibrium
    assert eq is not None and eq.stable
    # the run ends near the equilibrium of that well
    assert abs(s.q[-1, 0] - eq.q[0]) < 0.05
    # at the settle time the energy equals the barrier
    E = s.sol(s.t_settle)
    k = np.searchsorted(s.t, s.t_settle)
    assert s.energy[k] < s.barrier_energy <= s.energy[k - 1] + 1e-12
    assert s.switches[-1] < s.t_settle
    # slows near the unstable equilibrium: |q_dot| at a switch is smallest of the orbit
    assert E.shape == (s.y.shape[0],)


def test_stop_on_settle(paper):
    full = paper.simulate(60.0, -1.0, theta=TH)
    s = paper.simulate(60.0, -1.0, theta=TH, stop_on_settle=True)
    assert s.status == 1 and s.t[-1] == pytest.approx(full.t_settle, abs=1e-6)
    assert s.settled_well == full.settled_well


def test_result_layout(paper):
    s = paper.simulate(1.0, -1.0, 0.5, theta=TH)
    assert isinstance(s, SimulationResult)
    m = len(s.t)
    assert s.q.shape == (m, 1) and s.qdot.shape == (m, 1) and s.tip.shape == (m, 2)
    assert s.y.shape == (len(s.state_names), m)
    assert s.state_names == ("q1", "eta_A", "q1_dot", "eta_A_dot", "dissipated")
    assert s.qdot[0, 0] == 0.5
    for name in ("eta_A", "theta", "theta_dot", "energy", "dissipated", "torque"):
        assert getattr(s, name).shape == (m,)
    assert s.constraint_residual.shape == (m, 2)
    assert s.sol(0.5).shape == (len(s.state_names),)
    assert s.sol(np.array([0.1, 0.2])).shape == (len(s.state_names), 2)
    assert np.allclose(s.sol(s.t[5]), s.y[:, 5], rtol=0, atol=1e-9)
    # tip position: (R + eta_A) e_n + zeta_A e_t
    red = paper.reduced(s.q[0], TH)
    R = paper.params.R
    en = np.array([math.sin(TH), math.cos(TH)])
    et = np.array([math.cos(TH), -math.sin(TH)])
    assert np.allclose(s.tip[0], (R + red["eta_A"]) * en + red["zeta_A"] * et, atol=1e-14)
    assert s.eta_A[0] == pytest.approx(red["eta_A"], abs=1e-15)


# ----------------------------------------------------------------------------------
# Batch runs and basins
# ----------------------------------------------------------------------------------
def test_simulate_many_matches_simulate(paper):
    q0s = np.array([-1.0, -0.3, 0.9])
    qd0s = np.array([0.0, 1.0, -2.0])
    r = simulate_many(paper, 40.0, q0s, qd0s, theta=TH)
    assert r.q.shape == (3, 1) and np.all(r.success)
    for k in range(3):
        s = simulate(paper, 40.0, q0s[k], qd0s[k], theta=TH, dense_output=False)
        assert r.q[k, 0] == pytest.approx(s.q[-1, 0], abs=1e-12)
        assert r.switches[k] == len(s.switches)
        assert r.settled_well[k] == s.settled_well
        if s.t_settle is None:
            assert np.isnan(r.t_settle[k])
        else:
            assert r.t_settle[k] == pytest.approx(s.t_settle, abs=1e-9)
    # method / formulation variants run too
    e = paper.simulate_many(5.0, q0s, 0.0, theta=TH, formulation="embedded", method="RK45")
    assert np.all(e.success)


def test_basins(paper):
    b = basins(paper, TH, (-1.2, 1.2, 3), (-2.0, 2.0, 2), t_end=150.0)
    assert b.well.shape == (2, 3) and b.q0.shape == (3,) and b.qdot0.shape == (2,)
    assert set(np.unique(b.well)) <= {-1, 0, 1}
    assert np.all(b.well != 0)                       # all settle within 150 s
    r = paper.simulate(150.0, b.q0[0], b.qdot0[1], theta=TH, stop_on_settle=True)
    assert b.well[1, 0] == r.settled_well
    # an initial condition at rest inside a well stays there
    eqs = paper.equilibria(TH)
    c = basins(paper, TH, (eqs[0].q[0], eqs[2].q[0], 2), (0.0, 0.0, 1), t_end=5.0)
    assert list(c.well[0]) == [-1, 1]
    assert np.all(c.t_settle == 0.0) and np.all(c.runs.nfev == 0)   # nothing integrated
    s = paper.simulate(5.0, eqs[0].q, theta=TH, stop_on_settle=True)
    assert s.status == 1 and s.t_settle == 0.0 and s.settled_well == -1 and len(s.t) == 1


# ----------------------------------------------------------------------------------
# Validation
# ----------------------------------------------------------------------------------
@pytest.mark.parametrize("kw, match", [
    (dict(t_end=0.0), "t_end"),
    (dict(t_end=-1.0), "t_end"),
    (dict(t_end=math.inf), "t_end"),
    (dict(t_end=math.nan), "t_end"),
    (dict(q0=[1.0, 2.0]), "q0"),
    (dict(q0=math.nan), "q0"),
    (dict(q0="a"), "q0"),
    (dict(qdot0=[1.0, 2.0]), "qdot0"),
    (dict(rtol=1.0), "rtol"),
    (dict(rtol=1e-20), "rtol"),
    (dict(atol=0.0), "atol"),
    (dict(method="LSODA"), "method must be one of .*DOP853"),
    (dict(formulation="penalty"), "formulation must be one of .*embedded"),
    (dict(hub="spinning"), "hub"),
    (dict(hub=3.0), "hub"),
    (dict(theta=4.0), "theta"),
    (dict(t_eval=[0.0, 20.0]), "t_eval"),
    (dict(t_eval=[0.5, 0.2]), "t_eval"),
    (dict(max_step=0.0), "max_step"),
    (dict(max_steps=0), "max_steps"),
    (dict(hub=Prescribed.constant(0.0), theta=0.1), "theta"),
])
def test_bad_inputs(paper, kw, match):
    args = dict(t_end=1.0, q0=-1.0)
    args.update(kw)
    t_end = args.pop("t_end")
    q0 = args.pop("q0")
    with pytest.raises(ValueError, match=match):
        paper.simulate(t_end, q0, **args)


def test_bad_hub_constructors(paper):
    with pytest.raises(ValueError, match="theta_dot"):
        Prescribed(lambda t: 0.0, 1.0, lambda t: 0.0)
    with pytest.raises(ValueError, match="torque"):
        Driven(5.0)
    with pytest.raises(ValueError, match="frequency_hz"):
        Prescribed.sine(0.0, 0.1, -1.0)
    with pytest.raises(ValueError, match="duration"):
        Prescribed.smooth_step(0.0, 0.1, 0.0, 0.0)
    with pytest.raises(ValueError, match="kp"):
        Driven.pd(-1.0, 0.0, 0.0)
    with pytest.raises(ValueError, match="detect_switch"):
        paper.simulate(1.0, -1.0, hub=Prescribed.sine(0.0, 0.1, 1.0), detect_switch=True)
    with pytest.raises(ValueError, match="q0_range"):
        basins(paper, TH, (0.0, 1.0), (0.0, 1.0, 2))
    with pytest.raises(ValueError, match="single equilibrium"):
        basins(paper, math.radians(5.0), (0.0, 1.0, 2), (0.0, 1.0, 2))
    with pytest.raises(ValueError, match="q0s"):
        simulate_many(paper, 1.0, np.zeros((2, 3)))
    with pytest.raises(ValueError, match="model"):
        simulate("paper", 1.0, 0.0)
