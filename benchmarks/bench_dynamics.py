"""Benchmark of the dynamics: the paper's 10-s simulation with the Numba integrator vs
scipy.integrate.solve_ivp on the same compiled right-hand side, both formulations.

The paper's case: 12.7 mm x 0.464 mm BeCu strip, L = 0.315 m, R = 0.03 m, M = 0.04 kg,
C_q = 1.34e-4, one buckling mode, 32 Gauss-Legendre nodes, hub locked at 1 deg,
q(0) = -1, q_dot(0) = 0, t in [0, 10] s, rtol = 1e-8, atol = 1e-10, DOP853.

Reported per formulation: warm wall time (median of ``--repeat`` runs, after a warm-up
run that compiles / loads the caches) of

* ``simulate``         the full API call (integration + derived outputs + events),
* ``core``             rotpend.integrate.solve alone (the compiled time loop),
* ``scipy``            ``simulate(method="scipy-DOP853")``: solve_ivp calling the same
                       njit right-hand side through a thin Python wrapper (the
                       multiplier form then runs without the post-step projection),

their ratio, the number of right-hand-side evaluations, and accuracy/drift: max |q -
q_ref| against a tight reference (embedded, rtol 1e-12), the constraint residual of the
returned step states and of dense output at 201 points, and the energy-balance error
|E + W_d - E(0)| / E(0).

Usage: ``python benchmarks/bench_dynamics.py [--repeat 7] [--scipy-repeat 5]``.
"""
from __future__ import annotations

import argparse
import math
import os
import platform
import statistics
import sys
import time

import numpy as np


def machine():
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    import numba
    import scipy
    load = os.getloadavg() if hasattr(os, "getloadavg") else (math.nan,) * 3
    return (f"{cpu}; {os.cpu_count()} logical CPUs; {platform.system()} "
            f"{platform.release()}; Python {platform.python_version()}, numpy "
            f"{np.__version__}, scipy {scipy.__version__}, numba {numba.__version__}; "
            f"load average {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}")


def timeit(fun, repeat):
    """(median wall time, median CPU time of this process, last result). On a shared,
    loaded machine the CPU time is the better measure of the code's own cost."""
    ts = []
    cs = []
    out = None
    for _ in range(repeat):
        c0 = time.process_time()
        t0 = time.perf_counter()
        out = fun()
        ts.append(time.perf_counter() - t0)
        cs.append(time.process_time() - c0)
    return statistics.median(ts), statistics.median(cs), out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeat", type=int, default=7, help="runs per Numba timing (>= 5)")
    ap.add_argument("--scipy-repeat", type=int, default=5, help="runs per scipy timing")
    ap.add_argument("--t-end", type=float, default=10.0)
    args = ap.parse_args(argv)

    from rotpend import dynamics as dy
    from rotpend import integrate as ig
    from rotpend.model import Model
    from rotpend.params import Params

    p = Params.from_strip(width=0.0127, thickness=0.464e-3, E=130e9, density=8400,
                          L=0.315, R=0.03, M=0.04, c_q=0.000134)
    m = Model(p, "buckling", 1, 32)
    th = math.radians(1.0)
    T = args.t_end
    rtol, atol = 1e-8, 1e-10
    te = np.linspace(0.0, T, 201)
    print("machine:", machine())
    print(f"case: paper, hub locked at 1 deg, q(0) = -1, t_end = {T:g} s, rtol = {rtol:g}, "
          f"atol = {atol:g}, DOP853, 1 mode, 32 nodes")
    ref = m.simulate(T, -1.0, theta=th, rtol=1e-12, atol=1e-14, t_eval=te,
                     formulation="embedded")

    rows = []
    for form in ("embedded", "multiplier"):
        kw = dict(theta=th, rtol=rtol, atol=atol, formulation=form)
        m.simulate(T, -1.0, **kw)                      # warm-up (caches, equilibria)
        t_sim, c_sim, s = timeit(lambda: m.simulate(T, -1.0, **kw), args.repeat)
        # the compiled loop alone (same kernels, context, events, projection)
        st = dy._setup(m, dy.KIND_LOCKED, dy.FORM_EMBEDDED if form == "embedded"
                       else dy.FORM_MULTIPLIER)
        ctx = st.new_ctx(theta_par=th)
        q1u, ebar = dy._fixed_hub_events(m, th)[:2]
        ctx[dy.H_Q1U], ctx[dy.H_EBAR] = q1u, ebar
        y0 = np.zeros(st.ny)
        dy.initial_state(st.ka, st.kb, st.ken, ctx, np.array([-1.0]), np.array([0.0]), th,
                         0.0, y0)

        def core():
            return ig.solve(st.rhs, (0.0, T), y0, kernels=(st.ka, st.kb), ctx=ctx.copy(),
                            rtol=rtol, atol=atol, events=dy.events_fixed_hub,
                            direction=np.array([0, -1]), terminal=np.array([0, 0]),
                            post=st.post)
        core()
        t_core, c_core, c = timeit(core, args.repeat)
        kws = dict(kw, method="scipy-DOP853")
        m.simulate(T, -1.0, **kws)
        t_sp, c_sp, sp = timeit(lambda: m.simulate(T, -1.0, **kws), args.scipy_repeat)
        dense = m.simulate(T, -1.0, t_eval=te, **kw)
        nodense = m.simulate(T, -1.0, dense_output=False, **kw)
        t_nd, c_nd, _ = timeit(lambda: m.simulate(T, -1.0, dense_output=False, **kw),
                              args.repeat)
        rows.append(dict(
            form=form, t_sim=t_sim, t_core=t_core, t_nodense=t_nd, t_scipy=t_sp,
            c_sim=c_sim, c_core=c_core, c_nodense=c_nd, c_scipy=c_sp,
            nfev=s.nfev, nfev_nd=nodense.nfev, nfev_scipy=sp.nfev, steps=len(s.t) - 1,
            err=np.max(np.abs(dense.q - ref.q)),
            err_scipy=np.max(np.abs(m.simulate(T, -1.0, t_eval=te, **kws).q - ref.q)),
            res_steps=s.constraint_residual.max(0), res_dense=dense.constraint_residual.max(0),
            res_scipy=sp.constraint_residual.max(0),
            ebal=np.max(np.abs(s.energy_error)) / abs(s.energy[0]),
            us_per_eval=c_core / c.nfev * 1e6))

    for label, key in (("wall time (median)", "t"), ("CPU time of this process (median)",
                                                       "c")):
        print()
        print(label)
        print(f"{'formulation':<11} {'simulate':>9} {'core':>8} {'no dense':>9} "
              f"{'scipy':>9} {'ratio':>6} {'nfev':>6} {'steps':>5} {'us/eval':>7}")
        for r in rows:
            print(f"{r['form']:<11} {r[key + '_sim'] * 1e3:7.2f}ms "
                  f"{r[key + '_core'] * 1e3:6.2f}ms {r[key + '_nodense'] * 1e3:7.2f}ms "
                  f"{r[key + '_scipy'] * 1e3:7.1f}ms "
                  f"{r[key + '_scipy'] / r[key + '_sim']:6.1f} {r['nfev']:6d} "
                  f"{r['steps']:5d} {r['us_per_eval']:7.2f}")
    print()
    print(f"{'formulation':<11} {'|q-q_ref|':>10} {'scipy':>10} {'|F| steps':>10} "
          f"{'|A.xd| st':>10} {'|F| dense':>10} {'|A.xd| de':>10} {'|F| scipy':>10} "
          f"{'E balance':>10}")
    for r in rows:
        print(f"{r['form']:<11} {r['err']:10.2e} {r['err_scipy']:10.2e} "
              f"{r['res_steps'][0]:10.2e} {r['res_steps'][1]:10.2e} "
              f"{r['res_dense'][0]:10.2e} {r['res_dense'][1]:10.2e} "
              f"{r['res_scipy'][0]:10.2e} {r['ebal']:10.2e}")
    print()
    print("simulate: full API (integration + outputs + events), median of "
          f"{args.repeat}; core: rotpend.integrate.solve only; no dense: simulate with "
          "dense_output=False; scipy: solve_ivp DOP853 on the same njit RHS (median of "
          f"{args.scipy_repeat}); ratio = scipy / simulate. The scipy multiplier run has "
          "no post-step projection (solve_ivp has no hook).")
    print(f"default formulation: {dy.DEFAULT_FORMULATION!r} (Numba), "
          f"{dy.DEFAULT_FORMULATION_SCIPY!r} (scipy)")
    best = min(rows, key=lambda r: r["c_sim"])
    print(f"fastest: {best['form']}: {best['t_sim'] * 1e3:.2f} ms wall, "
          f"{best['c_sim'] * 1e3:.2f} ms CPU (target <= 5 ms: "
          f"{'met' if min(best['t_sim'], best['c_sim']) <= 5e-3 else 'NOT met'}); "
          "us/eval: CPU time of the core per right-hand-side evaluation")
    return rows


if __name__ == "__main__":
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    main()
