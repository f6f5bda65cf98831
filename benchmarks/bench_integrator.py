"""Benchmark: rotpend.integrate.solve (Numba time loop) vs scipy.integrate.solve_ivp.

Both integrate the same @njit right-hand side (a forced, damped Duffing oscillator over
100 s at rtol = 1e-8, atol = 1e-10); SciPy calls it through a thin Python wrapper, as
any SciPy user of a compiled RHS would.  Times are medians of several warm runs (the
first, compiling/loading call is timed separately and reported as well).

Run:  PYTHONPATH=. .venv/bin/python benchmarks/bench_integrator.py
"""
from __future__ import annotations

import math
import os
import platform
import statistics
import sys
import time

import numpy as np
from numba import njit
from scipy.integrate import solve_ivp

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

from rotpend.integrate import core_dispatcher, dummy_kernel, solve  # noqa: E402
from rotpend.nbtypes import RHS_SIG  # noqa: E402

T_SPAN = (0.0, 100.0)
Y0 = np.array([1.0, 0.0])
CTX = np.array([0.3, -1.0, 1.0, 0.5, 1.2])  # delta, alpha, beta, gamma, omega
RTOL, ATOL = 1e-8, 1e-10


@njit(RHS_SIG, cache=True)
def duffing(kernel_a, kernel_b, t, y, ctx, dydt):
    """x'' + delta x' + alpha x + beta x^3 = gamma cos(omega t)."""
    dydt[0] = y[1]
    dydt[1] = (-ctx[0] * y[1] - ctx[1] * y[0] - ctx[2] * y[0] ** 3
               + ctx[3] * math.cos(ctx[4] * t))


def scipy_rhs(t, y):
    out = np.empty(2)
    duffing(dummy_kernel, dummy_kernel, t, y, CTX, out)
    return out


def median_time(fn, repeats):
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def cpu_name():
    try:
        with open("/proc/cpuinfo") as fh:
            for line in fh:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def main():
    print(f"platform : {platform.platform()}")
    print(f"python   : {platform.python_version()}  cpu: {cpu_name()}  "
          f"cpu count: {os.cpu_count()}")
    t0 = time.perf_counter()
    core = core_dispatcher()
    solve(duffing, (0.0, 1.0), Y0, ctx=CTX)
    first = time.perf_counter() - t0
    hits = sum(core.stats.cache_hits.values())
    print(f"first call (core {'loaded from cache' if hits else 'compiled'}): "
          f"{first:.2f} s")
    print()
    header = (f"{'method':<7} {'dense':<5} {'steps':>6} {'nfev':>7} {'numba [ms]':>11} "
              f"{'scipy [ms]':>11} {'speed-up':>9} {'max |dy|':>9}")
    print(header)
    print("-" * len(header))
    for method in ("RK45", "DOP853"):
        for dense in (False, True):
            def run_nb():
                return solve(duffing, T_SPAN, Y0, ctx=CTX, method=method, rtol=RTOL,
                             atol=ATOL, dense_output=dense)

            def run_sp():
                return solve_ivp(scipy_rhs, T_SPAN, Y0, method=method, rtol=RTOL,
                                 atol=ATOL, dense_output=dense)

            r = run_nb()
            s = run_sp()
            same = r.t.shape == s.t.shape
            dy = np.max(np.abs(r.y - s.y)) if same else float("nan")
            t_nb = median_time(run_nb, 21)
            t_sp = median_time(run_sp, 5)
            print(f"{method:<7} {str(dense):<5} {r.nsteps:>6} {r.nfev:>7} "
                  f"{1e3 * t_nb:>11.3f} {1e3 * t_sp:>11.1f} {t_sp / t_nb:>8.0f}x "
                  f"{dy:>9.1e}")
    print()
    print("numba = rotpend.integrate.solve, scipy = scipy.integrate.solve_ivp on the "
          "same @njit RHS;\nmax |dy| = largest difference of the step values "
          "(same steps).")


if __name__ == "__main__":
    main()
