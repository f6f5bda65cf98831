"""Tests of rotpend.integrate: agreement with scipy.integrate.solve_ivp, events,
dense output, convergence order, robustness (stiffness, NaN, step limits), post hook.

All right-hand sides are @njit(RHS_SIG, cache=True) functions that ignore the kernels;
SciPy integrates the very same compiled function through a thin Python wrapper.
"""
import math
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numba import njit
from scipy.integrate import solve_ivp

from rotpend.integrate import (
    DenseSolution,
    _mv,
    core_dispatcher,
    dummy_event,
    dummy_kernel,
    dummy_post,
    solve,
)
from rotpend.nbtypes import EVENT_SIG, POST_SIG, RHS_SIG

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
METHODS = ["RK45", "DOP853"]


# ----------------------------------------------------------------------------------
# Test problems
# ----------------------------------------------------------------------------------
@njit(RHS_SIG, cache=True)
def duffing(kernel_a, kernel_b, t, y, ctx, dydt):
    """x'' + delta x' + alpha x + beta x^3 = gamma cos(omega t); ctx = (d, a, b, g, w)."""
    dydt[0] = y[1]
    dydt[1] = (-ctx[0] * y[1] - ctx[1] * y[0] - ctx[2] * y[0] ** 3
               + ctx[3] * math.cos(ctx[4] * t))


DUFFING_CTX = np.array([0.3, -1.0, 1.0, 0.5, 1.2])


@njit(RHS_SIG, cache=True)
def vdp(kernel_a, kernel_b, t, y, ctx, dydt):
    """Van der Pol, mu = ctx[0]."""
    dydt[0] = y[1]
    dydt[1] = ctx[0] * (1.0 - y[0] ** 2) * y[1] - y[0]


@njit(RHS_SIG, cache=True)
def kepler(kernel_a, kernel_b, t, y, ctx, dydt):
    r3 = (y[0] ** 2 + y[1] ** 2) ** 1.5
    dydt[0] = y[2]
    dydt[1] = y[3]
    dydt[2] = -y[0] / r3
    dydt[3] = -y[1] / r3


@njit(RHS_SIG, cache=True)
def decay(kernel_a, kernel_b, t, y, ctx, dydt):
    dydt[0] = -ctx[0] * y[0]


@njit(RHS_SIG, cache=True)
def oscillator(kernel_a, kernel_b, t, y, ctx, dydt):
    dydt[0] = y[1]
    dydt[1] = -y[0]


@njit(RHS_SIG, cache=True)
def linear2(kernel_a, kernel_b, t, y, ctx, dydt):
    """y' = M y with M = ctx.reshape(2, 2)."""
    dydt[0] = ctx[0] * y[0] + ctx[1] * y[1]
    dydt[1] = ctx[2] * y[0] + ctx[3] * y[1]


@njit(RHS_SIG, cache=True)
def stiff_cos(kernel_a, kernel_b, t, y, ctx, dydt):
    dydt[0] = -1e6 * (y[0] - math.cos(t))


@njit(RHS_SIG, cache=True)
def nan_after_one(kernel_a, kernel_b, t, y, ctx, dydt):
    dydt[0] = -y[0]
    if t > 1.0:
        dydt[0] = np.nan


@njit(RHS_SIG, cache=True)
def rotation(kernel_a, kernel_b, t, y, ctx, dydt):
    dydt[0] = -ctx[0] * y[1]
    dydt[1] = ctx[0] * y[0]


@njit(POST_SIG, cache=True)
def to_unit_circle(kernel_a, kernel_b, t, y, ctx):
    r = math.sqrt(y[0] * y[0] + y[1] * y[1])
    y[0] /= r
    y[1] /= r


@njit(EVENT_SIG, cache=True)
def osc_events(kernel_a, kernel_b, t, y, ctx, g):
    g[0] = y[0]  # position zero crossings: t = k*pi for x = sin t
    g[1] = y[1]  # velocity zero crossings


@njit(EVENT_SIG, cache=True)
def kepler_events(kernel_a, kernel_b, t, y, ctx, g):
    g[0] = y[1]           # crossings of the x axis
    g[1] = y[0] - 0.25    # a vertical line


def scipy_fun(rhs, ctx=None):
    ctx = np.zeros(0) if ctx is None else np.asarray(ctx, dtype=float)

    def fun(t, y):
        out = np.empty(y.shape[0])
        rhs(dummy_kernel, dummy_kernel, t, np.ascontiguousarray(y, dtype=float), ctx, out)
        return out

    return fun


def scipy_events(ev, m, direction, terminal, ctx=None):
    ctx = np.zeros(0) if ctx is None else np.asarray(ctx, dtype=float)
    funcs = []
    for j in range(m):
        def e(t, y, j=j):
            g = np.empty(m)
            yc = np.ascontiguousarray(y, dtype=float)
            ev(dummy_kernel, dummy_kernel, t, yc, ctx, g)
            return g[j]
        e.direction = direction[j]
        e.terminal = terminal[j]
        funcs.append(e)
    return funcs


KEPLER_E = 0.5
KEPLER_Y0 = np.array([1 - KEPLER_E, 0.0, 0.0, math.sqrt((1 + KEPLER_E) / (1 - KEPLER_E))])

def _blas_bitwise_identical():
    """Does the core's matrix-vector product round exactly like NumPy's?

    The error estimate cancels almost completely, so bit-identical stage sums are what
    makes the step sequence reproduce SciPy's to 1e-12 (numba's np.dot and NumPy both
    call OpenBLAS; they agree bit for bit on the machines we use).  If some
    installation pairs BLAS builds that round differently, the step sequences drift
    apart at the 1e-8 level and the comparisons below fall back to loose tolerances.
    """
    rng = np.random.default_rng(123)
    for n in (1, 2, 3, 4, 7, 12):
        for s in range(1, 17):
            K = rng.standard_normal((16, n))
            a = rng.standard_normal(16)
            out = np.empty(n)
            _mv(K, s, a, out)
            if not np.array_equal(out, np.dot(K[:s].T, a[:s])):
                return False
    return True


BITWISE = _blas_bitwise_identical()
LOOSE = 1e-5


def close(actual, desired, rtol=1e-12, scale=1.0):
    """assert_allclose, rtol and atol = rtol*scale (loose if BLAS rounding differs)."""
    tol = rtol if BITWISE else LOOSE
    np.testing.assert_allclose(actual, desired, rtol=tol, atol=tol * scale)


def same_steps(r, s, scale=1.0):
    """Same accepted steps, states and nfev as SciPy's result `s`."""
    if not BITWISE:
        assert abs(r.t.size - s.t.size) <= 2 + 0.02 * s.t.size
        close(r.y[:, -1], s.y[:, -1], scale=scale)
        return
    assert r.t.shape == s.t.shape
    np.testing.assert_allclose(r.t, s.t, rtol=1e-12, atol=1e-12 * max(1.0, abs(s.t[-1])))
    np.testing.assert_allclose(r.y, s.y, rtol=1e-12, atol=1e-12 * scale)
    assert r.nfev == s.nfev


def test_blas_rounding_matches_numpy():
    if not BITWISE:
        pytest.skip("numba's BLAS rounds differently from NumPy's here: step-for-step "
                    "comparisons with SciPy run with loose tolerances")


PROBLEMS = {
    "duffing": (duffing, (0.0, 30.0), np.array([1.0, 0.0]), DUFFING_CTX),
    "vdp": (vdp, (0.0, 20.0), np.array([2.0, 0.0]), np.array([1.0])),
    "kepler": (kepler, (0.0, 4 * math.pi), KEPLER_Y0, None),
    "decay": (decay, (0.0, 5.0), np.array([1.5]), np.array([0.7])),
}


# ----------------------------------------------------------------------------------
# Agreement with SciPy
# ----------------------------------------------------------------------------------
@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("name", sorted(PROBLEMS))
def test_step_for_step_agreement_with_scipy(name, method):
    rhs, t_span, y0, ctx = PROBLEMS[name]
    rtol, atol = 1e-8, 1e-10
    r = solve(rhs, t_span, y0, ctx=ctx, method=method, rtol=rtol, atol=atol)
    s = solve_ivp(scipy_fun(rhs, ctx), t_span, y0, method=method, rtol=rtol, atol=atol,
                  dense_output=True)
    assert r.status == 0 and r.success and s.status == 0
    scale = np.max(np.abs(s.y))
    same_steps(r, s, scale)
    assert r.nsteps == len(r.t) - 1
    assert r.njev == 0 and r.nlu == 0
    # dense output at many points, vectorised and scalar
    tt = np.linspace(t_span[0], t_span[1], 2001)
    close(r.sol(tt), s.sol(tt), scale=scale)
    for tq in (t_span[0], 0.37 * t_span[1], r.t[3], t_span[1]):
        close(r.sol(tq), s.sol(tq), scale=scale)
    assert r.sol(0.5 * t_span[1]).shape == y0.shape
    # unsorted input is fine
    perm = np.random.default_rng(0).permutation(tt)
    close(r.sol(perm), s.sol(perm), scale=scale)


@pytest.mark.parametrize("method", METHODS)
def test_first_step_and_max_step_like_scipy(method):
    rhs, t_span, y0, ctx = PROBLEMS["vdp"]
    kw = dict(method=method, rtol=1e-7, atol=1e-9, first_step=1e-3, max_step=0.05)
    r = solve(rhs, t_span, y0, ctx=ctx, **kw)
    s = solve_ivp(scipy_fun(rhs, ctx), t_span, y0, dense_output=True, **kw)
    same_steps(r, s)
    assert np.max(np.diff(r.t)) <= 0.05 + 1e-12
    assert r.t[1] - r.t[0] == pytest.approx(1e-3)


@pytest.mark.parametrize("method", METHODS)
def test_per_component_atol_like_scipy(method):
    rhs, t_span, y0, _ = PROBLEMS["kepler"]
    atol = np.array([1e-9, 1e-10, 1e-8, 1e-11])
    r = solve(rhs, t_span, y0, method=method, rtol=1e-7, atol=atol, dense_output=False)
    s = solve_ivp(scipy_fun(rhs), t_span, y0, method=method, rtol=1e-7, atol=atol)
    assert r.sol is None
    same_steps(r, s)


@pytest.mark.parametrize("dense", [False, True])
@pytest.mark.parametrize("method", METHODS)
def test_t_eval_like_scipy(method, dense):
    rhs, t_span, y0, ctx = PROBLEMS["duffing"]
    t_eval = np.concatenate([[0.0], np.sort(np.random.default_rng(1).uniform(0, 30, 300)),
                             [30.0]])
    r = solve(rhs, t_span, y0, ctx=ctx, method=method, t_eval=t_eval, dense_output=dense)
    s = solve_ivp(scipy_fun(rhs, ctx), t_span, y0, method=method, rtol=1e-8, atol=1e-10,
                  t_eval=t_eval, dense_output=dense)
    np.testing.assert_array_equal(r.t, s.t)
    close(r.y, s.y)
    if BITWISE:
        assert r.nfev == s.nfev  # DOP853 spends dense-output evaluations only if needed
    if dense:
        tt = np.linspace(0, 30, 777)
        close(r.sol(tt), s.sol(tt))
    else:
        assert r.sol is None


@settings(max_examples=15, deadline=None)
@given(a=st.floats(-2, 0.5), b=st.floats(-3, 3), c=st.floats(-3, 3),
       d=st.floats(-2, 0.5), y0=st.tuples(st.floats(-2, 2), st.floats(-2, 2)),
       method=st.sampled_from(METHODS))
def test_random_linear_systems_match_scipy(a, b, c, d, y0, method):
    ctx = np.array([a, b, c, d])
    y0 = np.array(y0)
    r = solve(linear2, (0.0, 3.0), y0, ctx=ctx, method=method, rtol=1e-6, atol=1e-9,
              dense_output=False)
    s = solve_ivp(scipy_fun(linear2, ctx), (0.0, 3.0), y0, method=method, rtol=1e-6,
                  atol=1e-9)
    same_steps(r, s, max(1, np.abs(s.y).max()))


# ----------------------------------------------------------------------------------
# Events
# ----------------------------------------------------------------------------------
T0_OSC = 0.5
Y0_OSC = np.array([math.sin(T0_OSC), math.cos(T0_OSC)])  # x(t) = sin t


@pytest.mark.parametrize("method", METHODS)
def test_events_at_exact_times_and_like_scipy(method):
    direction = [0, 0]
    terminal = [0, 0]
    r = solve(oscillator, (T0_OSC, 20.0), Y0_OSC, method=method, rtol=1e-10, atol=1e-12,
              events=osc_events, direction=direction, terminal=terminal)
    assert r.status == 0
    k = np.arange(1, 7)
    np.testing.assert_allclose(r.t_events[0], k * np.pi, rtol=0, atol=1e-9)
    np.testing.assert_allclose(r.t_events[1], (k - 0.5) * np.pi, rtol=0, atol=1e-9)
    assert r.y_events[0].shape == (6, 2)
    np.testing.assert_allclose(r.y_events[0][:, 0], 0, atol=1e-12)
    np.testing.assert_allclose(np.abs(r.y_events[0][:, 1]), 1, atol=1e-9)
    s = solve_ivp(scipy_fun(oscillator), (T0_OSC, 20.0), Y0_OSC, method=method,
                  rtol=1e-10, atol=1e-12, dense_output=True,
                  events=scipy_events(osc_events, 2, direction, terminal))
    for j in range(2):
        close(r.t_events[j], s.t_events[j], rtol=1e-13)
        close(r.y_events[j], s.y_events[j])
    same_steps(r, s)


@pytest.mark.parametrize("method", METHODS)
def test_event_direction_filtering(method):
    # x = sin t: rising zero crossings at even multiples of pi, falling at odd ones.
    r = solve(oscillator, (T0_OSC, 20.0), Y0_OSC, method=method, rtol=1e-10,
              atol=1e-12, events=osc_events, direction=[1, -1])
    np.testing.assert_allclose(r.t_events[0], [2 * np.pi, 4 * np.pi, 6 * np.pi],
                               atol=1e-9)
    # velocity cos t falls through zero at pi/2 + 2k pi
    np.testing.assert_allclose(r.t_events[1], np.array([0.5, 2.5, 4.5]) * np.pi,
                               atol=1e-9)
    s = solve_ivp(scipy_fun(oscillator), (T0_OSC, 20.0), Y0_OSC, method=method,
                  rtol=1e-10, atol=1e-12,
                  events=scipy_events(osc_events, 2, [1, -1], [0, 0]))
    for j in range(2):
        close(r.t_events[j], s.t_events[j], rtol=1e-13)


@pytest.mark.parametrize("dense", [True, False])
@pytest.mark.parametrize("method", METHODS)
def test_terminal_event_like_scipy(method, dense):
    # stop at the 2nd zero of the velocity; count position zeros meanwhile
    direction, terminal = [0, 0], [0, 2]
    r = solve(oscillator, (T0_OSC, 20.0), Y0_OSC, method=method, rtol=1e-10, atol=1e-12,
              events=osc_events, direction=direction, terminal=terminal,
              dense_output=dense)
    s = solve_ivp(scipy_fun(oscillator), (T0_OSC, 20.0), Y0_OSC, method=method,
                  rtol=1e-10, atol=1e-12, dense_output=dense,
                  events=scipy_events(osc_events, 2, direction, terminal))
    assert r.status == 1 and s.status == 1 and r.success
    assert r.message == s.message
    assert r.t[-1] == pytest.approx(1.5 * np.pi, abs=1e-9)
    same_steps(r, s)
    for j in range(2):
        close(r.t_events[j], s.t_events[j], rtol=1e-13)
    assert len(r.t_events[1]) == 2 and len(r.t_events[0]) == 1
    if dense:
        tt = np.linspace(T0_OSC, r.t[-1], 300)
        close(r.sol(tt), s.sol(tt))


def test_terminal_event_with_t_eval_and_kepler():
    direction, terminal = [-1, 0], [1, 0]
    t_eval = np.linspace(0, 4 * np.pi, 50)
    kw = dict(method="DOP853", rtol=1e-9, atol=1e-12, t_eval=t_eval)
    r = solve(kepler, (0.0, 4 * np.pi), KEPLER_Y0, events=kepler_events,
              direction=direction, terminal=terminal, **kw)
    s = solve_ivp(scipy_fun(kepler), (0.0, 4 * np.pi), KEPLER_Y0,
                  events=scipy_events(kepler_events, 2, direction, terminal), **kw)
    assert r.status == s.status == 1
    # period 2 pi (a = 1): first downward crossing of the x axis at apoapsis, t = pi
    assert r.t_events[0][0] == pytest.approx(np.pi, abs=1e-8)
    np.testing.assert_array_equal(r.t, s.t)
    close(r.y, s.y)
    for j in range(2):
        close(r.t_events[j], s.t_events[j], rtol=1e-13)
        close(r.y_events[j], s.y_events[j], rtol=1e-11)


def test_events_scalar_direction_and_n_events():
    r = solve(oscillator, (T0_OSC, 10.0), Y0_OSC, events=osc_events, n_events=2,
              direction=1, terminal=False)
    assert len(r.t_events) == 2
    np.testing.assert_allclose(r.t_events[0], [2 * np.pi], atol=1e-8)


def test_no_events_gives_none_and_dummy_event_with_zero_components():
    r = solve(oscillator, (0.0, 1.0), [0.0, 1.0])
    assert r.t_events is None and r.y_events is None
    r = solve(oscillator, (0.0, 1.0), [0.0, 1.0], events=dummy_event, n_events=0)
    assert r.t_events == [] and r.status == 0


# ----------------------------------------------------------------------------------
# Accuracy / order
# ----------------------------------------------------------------------------------
def _osc_error(method, h, t_end=6.0):
    # fixed steps: huge atol makes every step acceptable, max_step pins h
    r = solve(oscillator, (0.0, t_end), [0.0, 1.0], method=method, rtol=0.5, atol=1e6,
              first_step=h, max_step=h, stiffness_check=False, dense_output=False)
    assert r.status == 0
    return abs(r.y[0, -1] - math.sin(t_end)) + abs(r.y[1, -1] - math.cos(t_end))


@pytest.mark.parametrize("method,order,h", [("RK45", 5, 0.1), ("DOP853", 8, 0.3)])
def test_convergence_order_fixed_step(method, order, h):
    e1 = _osc_error(method, h)
    e2 = _osc_error(method, h / 2)
    observed = math.log2(e1 / e2)
    assert abs(observed - order) < 0.6, (e1, e2, observed)


@pytest.mark.parametrize("method", METHODS)
def test_error_decreases_with_rtol(method):
    errs = []
    for rtol in (1e-5, 1e-8, 1e-11):
        r = solve(kepler, (0.0, 2 * np.pi), KEPLER_Y0, method=method, rtol=rtol,
                  atol=rtol * 1e-2, dense_output=False)
        errs.append(np.max(np.abs(r.y[:, -1] - KEPLER_Y0)))  # exactly periodic
    # three decades of rtol buy at least one decade of global error each
    assert errs[0] / errs[1] > 10 and errs[1] / errs[2] > 10, errs
    assert errs[2] < 1e-8


@pytest.mark.parametrize("method", METHODS)
def test_exact_solution_decay(method):
    r = solve(decay, (0.0, 5.0), [1.5], ctx=[0.7], method=method, rtol=1e-10,
              atol=1e-14)
    np.testing.assert_allclose(r.y[0], 1.5 * np.exp(-0.7 * r.t), rtol=1e-8)
    tt = np.linspace(0, 5, 101)
    np.testing.assert_allclose(r.sol(tt)[0], 1.5 * np.exp(-0.7 * tt), rtol=1e-8)


# ----------------------------------------------------------------------------------
# Robustness
# ----------------------------------------------------------------------------------
@pytest.mark.parametrize("method", METHODS)
def test_stiffness_detected(method):
    r = solve(stiff_cos, (0.0, 1.0), [1.0], method=method, rtol=1e-6, atol=1e-8)
    assert r.status == -2 and not r.success
    assert "problem appears stiff at t = " in r.message
    assert "use method='Radau' or 'BDF'" in r.message
    assert r.nsteps < 2000
    assert r.t[-1] < 1.0
    # switched off: the method crawls at its stability limit until max_steps
    r = solve(stiff_cos, (0.0, 1.0), [1.0], method=method, rtol=1e-6, atol=1e-8,
              stiffness_check=False, max_steps=3000)
    assert r.status == -1 and "max_steps=3000" in r.message
    assert r.nsteps == 3000


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("name", sorted(PROBLEMS))
def test_stiffness_not_detected_on_nonstiff(name, method):
    rhs, t_span, y0, ctx = PROBLEMS[name]
    for rtol in (1e-4, 1e-10):
        r = solve(rhs, (t_span[0], 5 * t_span[1]), y0, ctx=ctx, method=method, rtol=rtol,
                  atol=rtol * 1e-2, dense_output=False)
        assert r.status == 0, r.message


def test_max_steps_exhausted():
    r = solve(vdp, (0.0, 20.0), [2.0, 0.0], ctx=[1.0], max_steps=10)
    assert r.status == -1 and not r.success
    assert r.nsteps == 10 and len(r.t) == 11
    assert "Maximum number of steps" in r.message and "max_steps=10" in r.message
    assert f"t = {r.t[-1]:.17g}" in r.message


@pytest.mark.parametrize("method", METHODS)
def test_nan_rhs_reports_time(method):
    r = solve(nan_after_one, (0.0, 3.0), [1.0], method=method)
    assert r.status == -3 and not r.success
    assert "right-hand side became NaN/inf at t = " in r.message
    t_bad = float(r.message.split("at t = ")[1].split()[0])
    assert 1.0 < t_bad < 1.0 + 1e-6
    assert r.t[-1] <= 1.0 and r.t[-1] > 1.0 - 1e-6


def test_zero_atol_on_zero_component_does_not_hang():
    # scale = atol + rtol*|y| = 0 makes the error norm 0/0: the step size becomes NaN
    r = solve(oscillator, (0.0, 1.0), [0.0, 1.0], atol=0.0)
    assert r.status == -1 and "NaN" in r.message
    r = solve(oscillator, (0.0, 1.0), [0.0, 1.0], atol=[1e-12, 0.0])
    assert r.status == 0


def test_nan_at_start():
    r = solve(nan_after_one, (2.0, 3.0), [1.0])
    assert r.status == -3 and "t = 2" in r.message and r.sol is None
    assert r.nfev == 1 and len(r.t) == 1


@pytest.mark.parametrize(
    "kwargs,match",
    [
        (dict(t_span=(1.0, 0.0)), "t_span.*forward"),
        (dict(t_span=(0.0, 0.0)), "t_span"),
        (dict(t_span=(0.0, np.inf)), "t_span.*finite"),
        (dict(y0=[np.nan, 0.0]), "y0.*finite"),
        (dict(y0=[[1.0, 0.0]]), "y0"),
        (dict(rtol=1e-17), r"rtol.*\[100\*eps, 1\)"),
        (dict(rtol=1.0), r"rtol.*\[100\*eps, 1\)"),
        (dict(atol=-1e-3), "atol.*>= 0"),
        (dict(atol=[1e-3, 1e-3, 1e-3]), "atol.*shape"),
        (dict(first_step=0.0), "first_step"),
        (dict(first_step=2.0), "first_step"),
        (dict(max_step=0.0), "max_step.*> 0"),
        (dict(max_step=np.nan), "max_step"),
        (dict(method="LSODA"), "method"),
        (dict(t_eval=[0.5, 2.0]), "t_eval.*t_span"),
        (dict(t_eval=[0.5, 0.2]), "t_eval.*increasing"),
        (dict(max_steps=0), "max_steps"),
        (dict(events=osc_events, direction=[2, 0]), "direction"),
        (dict(events=osc_events, direction=[1, 0, 0], terminal=[0, 0]), "terminal"),
        (dict(events=osc_events), "n_events"),
        (dict(events=osc_events, direction=[0, 0], terminal=[-1, 0]), "terminal"),
    ],
)
def test_bad_arguments(kwargs, match):
    args = dict(t_span=(0.0, 1.0), y0=[0.0, 1.0])
    args.update(kwargs)
    t_span = args.pop("t_span")
    y0 = args.pop("y0")
    with pytest.raises(ValueError, match=match):
        solve(oscillator, t_span, y0, **args)


def test_rhs_must_be_numba_function():
    with pytest.raises(TypeError, match="rhs"):
        solve(lambda t, y: -y, (0.0, 1.0), [1.0])


# ----------------------------------------------------------------------------------
# Post-step hook
# ----------------------------------------------------------------------------------
@pytest.mark.parametrize("method", METHODS)
def test_post_hook_keeps_unit_circle(method):
    ctx = np.array([2.0])
    kw = dict(ctx=ctx, method=method, rtol=1e-5, atol=1e-8)
    r = solve(rotation, (0.0, 50.0), [1.0, 0.0], post=to_unit_circle, **kw)
    assert r.status == 0
    radius = np.hypot(r.y[0], r.y[1])
    assert np.max(np.abs(radius - 1)) < 1e-14
    # still the right solution
    np.testing.assert_allclose(r.y[0], np.cos(2 * r.t), atol=1e-3)
    # without the hook the radius drifts well beyond rounding
    r0 = solve(rotation, (0.0, 50.0), [1.0, 0.0], **kw)
    assert np.max(np.abs(np.hypot(r0.y[0], r0.y[1]) - 1)) > 1e-10
    # the re-evaluated derivative after projection costs one evaluation per step
    assert r.nfev > r0.nfev
    # dummy_post leaves y alone: identical to no hook, FSAL kept
    r1 = solve(rotation, (0.0, 50.0), [1.0, 0.0], post=dummy_post, **kw)
    np.testing.assert_array_equal(r1.y, r0.y)
    assert r1.nfev == r0.nfev


# ----------------------------------------------------------------------------------
# Result object, dense solution, caching
# ----------------------------------------------------------------------------------
def test_result_fields():
    r = solve(vdp, (0.0, 2.0), [2.0, 0.0], ctx=[1.0])
    for key in ("t", "y", "sol", "t_events", "y_events", "status", "message", "success",
                "nfev", "njev", "nlu", "nsteps", "nrejected"):
        assert key in r
    assert r.y.shape == (2, r.t.shape[0])
    assert isinstance(r.sol, DenseSolution)
    assert r.sol.t_min == 0.0 and r.sol.t_max == 2.0
    assert r.sol(np.array([0.5, 1.0])).shape == (2, 2)
    np.testing.assert_allclose(r.sol(r.t), r.y, rtol=1e-13, atol=1e-13)


def test_core_is_cached_across_processes(tmp_path):
    # this process has compiled (or loaded) the core; a fresh process must load it
    solve(decay, (0.0, 1.0), [1.0], ctx=[1.0])
    assert sum(core_dispatcher().stats.cache_hits.values()) + \
        sum(core_dispatcher().stats.cache_misses.values()) >= 1
    script = tmp_path / "cached_run.py"
    script.write_text(textwrap.dedent("""
        import numpy as np
        from numba import njit
        from rotpend.nbtypes import RHS_SIG
        from rotpend.integrate import solve, core_dispatcher

        @njit(RHS_SIG)
        def f(ka, kb, t, y, ctx, dydt):
            dydt[0] = -y[0]

        r = solve(f, (0.0, 1.0), [1.0])
        assert r.status == 0
        print(sum(core_dispatcher().stats.cache_hits.values()),
              sum(core_dispatcher().stats.cache_misses.values()))
    """))
    env = dict(os.environ)
    env["PYTHONPATH"] = ROOT + os.pathsep + env.get("PYTHONPATH", "")
    out = subprocess.run([sys.executable, str(script)], capture_output=True, text=True,
                         env=env, timeout=300, check=True)
    hits, misses = map(int, out.stdout.split())
    assert hits >= 1 and misses == 0
