"""Wall-clock cost of the statics API (warm, cold compile, cached load).

Warm timings (median of REPEATS >= 7 calls after one warm-up call) of

* ``Model.critical_angle()`` (continuation, 17 points per half-branch),
* ``Model.equilibria(1 deg)``,
* ``Model.scurve(npts=2000)``,
* ``Model.critical_angle_vs_load(ratios)`` over 100 load ratios in [1.01, 1.39] (below
  the ratio where the exact elastica folds back past 90 deg),

for the paper's parameters, buckling basis, modes 1 and 2, nodes 16 and 64. Also:

* kernel calls per operation (counted by wrapping the generated kernels in counting
  kernels that bump a slot of the context's velocity scratch, which static kernels
  ignore), and the share of S-curve grid points whose branch solve fails;
* the fixed cost of one Python -> Numba crossing of the statics core (two kernels
  passed as first-class functions), of ``Model(...)`` and ``load_scene``;
* first-compile time: ``import rotpend`` + first calls in a subprocess with a fresh
  ``NUMBA_CACHE_DIR`` (nothing cached), and cached-load time: the same in a second
  subprocess with the same cache directory (median of COLD_RUNS pairs).

Targets: theta_0 <= 1 ms; 2000-point S-curve <= 0.3 s; theta_0 vs 100 ratios <= 0.5 s.

Run:  .venv/bin/python benchmarks/bench_statics.py [--cold-runs K]
"""
from __future__ import annotations

import argparse
import json
import math
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
import warnings

import numpy as np
from numba import float64, njit
from numba.core.types import WrapperAddressProtocol

from rotpend import Model, paper_params
from rotpend import statics_core as sc
from rotpend.core import views
from rotpend.nbtypes import A1, KERNEL_SIG, KernelType
from rotpend.scenes import load_scene

REPEATS = 7
COLD_RUNS = 2
RATIOS = np.linspace(1.01, 1.39, 100)
THETA_EQ = math.radians(1.0)
TARGETS = {"critical_angle": 1e-3, "scurve(2000)": 0.3, "theta0 vs 100 loads": 0.5}


def machine():
    cpu = "unknown CPU"
    try:
        for ln in open("/proc/cpuinfo"):
            if ln.startswith("model name"):
                cpu = ln.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    import numba
    return (f"{cpu}, {os.cpu_count()} cores, {platform.system()} {platform.machine()}, "
            f"Python {platform.python_version()}, numba {numba.__version__}, numpy {np.__version__}")


def median_time(f, repeats=REPEATS, warm=1):
    for _ in range(warm):
        f()
    ts = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        f()
        ts.append(time.perf_counter() - t0)
    return statistics.median(ts)


def median_time_per_call(f, inner, repeats=REPEATS):
    f()
    ts = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        for _ in range(inner):
            f()
        ts.append((time.perf_counter() - t0) / inner)
    return statistics.median(ts)


# ------------------------------------------------------------------ counting kernels
_COUNTERS = {}


def counting_kernels(modes):
    """(statics, constraint) wrappers of the static scene's kernels that count their
    calls in xd[0] and xd[1] (static kernels never read xd)."""
    if modes in _COUNTERS:
        return _COUNTERS[modes]
    mod = load_scene("static", modes, False)
    ks_, kc_ = mod.statics, mod.constraint

    @njit(KERNEL_SIG)
    def cs(x, xd, par, eta, wts, B, tip, out):
        xd[0] += 1.0
        ks_(x, xd, par, eta, wts, B, tip, out)

    @njit(KERNEL_SIG)
    def cc(x, xd, par, eta, wts, B, tip, out):
        xd[1] += 1.0
        kc_(x, xd, par, eta, wts, B, tip, out)

    _COUNTERS[modes] = (cs, cc)
    return cs, cc


def count_calls(m, f):
    """(statics calls, constraint calls) made by f() on model m."""
    cs, cc = counting_kernels(m.modes)
    ks, kc = m._ks, m._kc
    m._ks, m._kc = cs, cc
    try:
        xd = views(m._ctx)[10]
        xd[:] = 0.0
        f()
        return int(xd[0]), int(xd[1])
    finally:
        m._ks, m._kc = ks, kc


# ------------------------------------------------------------------ crossing overhead
@njit(float64(KernelType, KernelType, A1), cache=True)
def _trivial_two_kernels(a, b, c):
    return c[0]


@njit(float64(A1), cache=True)
def _trivial_array(c):
    return c[0]


class _CachedAddress(WrapperAddressProtocol):
    """A kernel as a Numba 'wrapper address protocol' object with its address looked up
    once (what a runtime could pass instead of the dispatcher)."""

    def __init__(self, disp):
        from numba.experimental.function_type import _get_wrapper_address
        self._addr = _get_wrapper_address(disp, KERNEL_SIG)

    def __wrapper_address__(self):
        return self._addr

    def signature(self):
        return KERNEL_SIG


def overheads():
    p = paper_params()
    m = Model(p, "buckling", modes=1, nodes=16)
    c = np.zeros(2)
    wk = (_CachedAddress(m._ks), _CachedAddress(m._kc))
    Q = np.array([[0.3]])
    R = np.empty((1, m._nres))
    Q1000 = np.full((1000, 1), 0.3)
    R1000 = np.empty((1000, m._nres))
    rows = [
        ("njit call, one array argument", median_time_per_call(lambda: _trivial_array(c), 2000)),
        ("njit call, two kernels as dispatchers", median_time_per_call(
            lambda: _trivial_two_kernels(m._ks, m._kc, c), 2000)),
        ("njit call, two kernels as cached-address objects", median_time_per_call(
            lambda: _trivial_two_kernels(wk[0], wk[1], c), 2000)),
        ("reduced_many, 1 point (dispatchers)", median_time_per_call(
            lambda: sc.reduced_many(m._ks, m._kc, m._ctx, Q, 0.01, R), 1000)),
        ("reduced_many, 1 point (cached-address objects)", median_time_per_call(
            lambda: sc.reduced_many(wk[0], wk[1], m._ctx, Q, 0.01, R), 1000)),
        ("reduced_many, 1000 points, per point (dispatchers)", median_time_per_call(
            lambda: sc.reduced_many(m._ks, m._kc, m._ctx, Q1000, 0.01, R1000), 20) / 1000),
        ("reduced_many, 1000 points, per point (cached-address objects)", median_time_per_call(
            lambda: sc.reduced_many(wk[0], wk[1], m._ctx, Q1000, 0.01, R1000), 20) / 1000),
        ("Model.reduced(q, theta)", median_time_per_call(lambda: m.reduced(np.array([0.3]), 0.01), 1000)),
        ("load_scene('static', 1)", median_time_per_call(lambda: load_scene("static", 1, False), 500)),
        ("Model(params, modes=1, nodes=16)", median_time_per_call(
            lambda: Model(p, "buckling", modes=1, nodes=16), 300)),
    ]
    return rows


# ------------------------------------------------------------------ warm timings
def warm_table():
    p = paper_params()
    rows = []
    for modes in (1, 2):
        for nodes in (16, 64):
            m = Model(p, "buckling", modes=modes, nodes=nodes)
            th0 = m.critical_angle()
            t_crit = median_time(m.critical_angle)
            t_eq = median_time(lambda: m.equilibria(THETA_EQ))
            t_sc = median_time(lambda: m.scurve(npts=2000))
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                t_load = median_time(lambda: m.critical_angle_vs_load(RATIOS))
            s = m.scurve(npts=2000)
            ncrit = count_calls(m, m.critical_angle)
            neq = count_calls(m, lambda: m.equilibria(THETA_EQ))
            nsc = count_calls(m, lambda: m.scurve(npts=2000))
            # grid points without an equilibrium at any theta (branch solve fails, 40
            # Newton iterations each); scurve's default theta range keeps every good point
            failed = 2000 - 1 - len(s.theta)  # the two halves share q_1 = 0
            # what-if: the same work with q_max cut where the branch ends (the largest
            # |q_1| with a solution), i.e. without the failing solves
            q_end = float(np.max(np.abs(s.q[:, 0])))
            F = np.empty((8, 3 + modes))
            t_ff = median_time(lambda: sc.find_folds(m._ks, m._kc, m._ctx, modes, 17, m._q1_range(),
                                                     -1, F))
            t_ff_cut = median_time(lambda: sc.find_folds(m._ks, m._kc, m._ctx, modes, 17, q_end,
                                                         -1, F))
            t_sc_cut = median_time(lambda: m.scurve(npts=2000, q_max=q_end))
            rows.append(dict(modes=modes, nodes=nodes, theta0_deg=math.degrees(th0),
                             crit=t_crit, eq=t_eq, scurve=t_sc, load=t_load,
                             ncrit=ncrit, neq=neq, nsc=nsc, failed=failed, q_max=m._q1_range(),
                             q_end=q_end, ff=t_ff, ff_cut=t_ff_cut, sc_cut=t_sc_cut))
    return rows


# ------------------------------------------------------------------ cold / cached
_CHILD = r"""
import json, math, time, warnings
t0 = time.perf_counter()
import rotpend
from rotpend import paper_model
t1 = time.perf_counter()
m = paper_model()
t2 = time.perf_counter()
m.critical_angle()
t3 = time.perf_counter()
m.equilibria(math.radians(1.0))
t4 = time.perf_counter()
m.scurve(npts=2000)
t5 = time.perf_counter()
m2 = paper_model(modes=2)
m2.critical_angle()
t6 = time.perf_counter()
print(json.dumps({"import rotpend": t1 - t0, "paper_model()": t2 - t1,
                  "first critical_angle": t3 - t2, "first equilibria": t4 - t3,
                  "first scurve(2000)": t5 - t4, "modes=2: Model + first critical_angle": t6 - t5,
                  "total": t6 - t0}))
"""

_BASELINE = r"""
import json, time
t0 = time.perf_counter()
import numpy, numba, scipy.optimize, scipy.special, scipy.integrate
print(json.dumps({"import numpy, numba, scipy (baseline)": time.perf_counter() - t0}))
"""


def _run(code, cache_dir):
    env = dict(os.environ, NUMBA_CACHE_DIR=cache_dir)
    t0 = time.perf_counter()
    r = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                       check=True)
    wall = time.perf_counter() - t0
    d = json.loads(r.stdout.strip().splitlines()[-1])
    d["process wall time"] = wall
    return d


def cold_cached(runs=COLD_RUNS):
    cold, cached, base = [], [], []
    for _ in range(runs):
        with tempfile.TemporaryDirectory(prefix="rotpend-nbcache-") as tmp:
            cold.append(_run(_CHILD, tmp))
            cached.append(_run(_CHILD, tmp))
            base.append(_run(_BASELINE, tmp))
    keys = list(cold[0])
    med = lambda rs, k: statistics.median(r[k] for r in rs)  # noqa: E731
    rows = [(k, med(cold, k), med(cached, k)) for k in keys]
    bk = "import numpy, numba, scipy (baseline)"
    rows.append((bk, med(base, bk), med(base, bk)))
    return rows


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--cold-runs", type=int, default=COLD_RUNS,
                    help="cold/cached subprocess pairs (default %(default)s; 0 skips)")
    args = ap.parse_args(argv)
    print(f"machine: {machine()}; load average at start {os.getloadavg()[0]:.2f}")
    print(f"paper_params(), buckling basis; warm medians of {REPEATS} calls; "
          f"load ratios {RATIOS[0]:.2f}..{RATIOS[-1]:.2f} (100)")
    rows = warm_table()
    print()
    print("warm timings")
    print(f"{'modes':>5s} {'nodes':>5s} {'theta_0 [deg]':>14s} {'critical_angle':>15s} "
          f"{'equilibria(1deg)':>17s} {'scurve(2000)':>13s} {'theta0 vs 100 loads':>20s}")
    for r in rows:
        print(f"{r['modes']:5d} {r['nodes']:5d} {r['theta0_deg']:14.10f} {r['crit']*1e3:12.3f} ms "
              f"{r['eq']*1e3:14.3f} ms {r['scurve']*1e3:10.1f} ms {r['load']*1e3:17.1f} ms")
    print("targets: critical_angle <= 1 ms, scurve(2000) <= 300 ms, theta0 vs 100 loads <= 500 ms")
    for r in rows:
        ok = [("critical_angle", r["crit"]), ("scurve(2000)", r["scurve"]),
              ("theta0 vs 100 loads", r["load"])]
        print(f"  modes={r['modes']} nodes={r['nodes']}: " + ", ".join(
            f"{k} {'met' if v <= TARGETS[k] else 'NOT met'}" for k, v in ok))
    print()
    print("kernel calls per operation (statics kernel, constraint kernel)")
    print(f"{'modes':>5s} {'nodes':>5s} {'critical_angle':>16s} {'equilibria':>14s} {'scurve(2000)':>16s} "
          f"{'scurve grid points without solution':>36s}")
    for r in rows:
        print(f"{r['modes']:5d} {r['nodes']:5d} {str(r['ncrit']):>16s} {str(r['neq']):>14s} "
              f"{str(r['nsc']):>16s} {r['failed']:29d} / 1999")
    print()
    print("what-if: q_1 range cut at the end of the branch (no failing solves)")
    print(f"{'modes':>5s} {'nodes':>5s} {'q_max (80 deg)':>14s} {'branch end':>10s} "
          f"{'find_folds':>11s} {'find_folds cut':>14s} {'scurve(2000)':>13s} {'scurve cut':>11s}")
    for r in rows:
        print(f"{r['modes']:5d} {r['nodes']:5d} {r['q_max']:14.3f} {r['q_end']:10.3f} "
              f"{r['ff']*1e3:8.3f} ms {r['ff_cut']*1e3:11.3f} ms {r['scurve']*1e3:10.1f} ms "
              f"{r['sc_cut']*1e3:8.1f} ms")
    print()
    print("fixed costs (modes=1, nodes=16) [us per call]")
    for name, t in overheads():
        print(f"  {name:62s} {t*1e6:10.2f}")
    if args.cold_runs > 0:
        print()
        print(f"first compile (fresh NUMBA_CACHE_DIR) vs cached load (same dir, new process) [s], "
              f"median of {args.cold_runs}")
        print(f"  {'step':45s} {'cold':>9s} {'cached':>9s}")
        for k, c, w in cold_cached(args.cold_runs):
            print(f"  {k:45s} {c:9.3f} {w:9.3f}")
    print(f"load average at end {os.getloadavg()[0]:.2f}")
    return rows


if __name__ == "__main__":
    main()
