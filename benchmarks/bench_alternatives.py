"""Generated Numba kernels vs what a user without this project would do.

The "alternative" takes the very same SymPy expressions that the generator prints
(``derive.equations.derive(Scene(...))``), replaces the abstract mode shapes by the
buckling basis phi_i = L (1 - cos(a_i eta / L)), a_i = (2i - 1) pi / 2 (the actual
function, so the tip values phi_i(eta_A), phi_i'(eta_A), ... come out of SymPy's
``Subs(...).doit()``), and evaluates

* every integral over [0, eta_A] with ``scipy.integrate.quad`` (default tolerances),
  one quad call per distinct integral, its integrand ``sympy.lambdify``-ed;
* the outer expressions (integrals replaced by symbols) with one ``sympy.lambdify``
  (numpy backend, ``cse=True``).

Values are compared with the generated kernels first (at 64 Gauss-Legendre nodes, where the
quadrature has converged; they must agree to ~1e-8 relative; the 16-node difference,
which adds the 16-node quadrature error, is printed too), then one evaluation of all
outputs is timed:

* Numba: a tight njit loop calling ``rotpend.core.call`` (mapping the 16 nodes to
  [0, eta_A] and evaluating the mode shapes there, then the kernel), median per call;
* lambdify + quad, one call from Python (what a user's solver loop would pay).

Two further rows show cheaper alternatives a careful user might find: the same
integrands lambdified with the ``math`` backend (scalar calls are faster than numpy's),
and a vectorised numpy evaluation of the integrands on the same 16 Gauss-Legendre nodes
(no quad at all).

Run:  .venv/bin/python benchmarks/bench_alternatives.py
"""
from __future__ import annotations

import os
import platform
import statistics
import sys
import time
from pathlib import Path

import numpy as np
from numba import float64, int64, njit

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))  # derive/ is not installed (generator only)

from rotpend import paper_params  # noqa: E402
from rotpend.core import call, call_same_nodes, make_ctx, set_nodes  # noqa: E402
from rotpend.modes import basis_parameters  # noqa: E402
from rotpend.nbtypes import A1, KernelType  # noqa: E402
from rotpend.scenes import evaluate_kernel, load_scene  # noqa: E402

NODES = 16
CHECK_NODES = 64
REPEATS = 7
J_HUB = 1e-3  # any positive hub inertia (the paper gives none)


# ------------------------------------------------------------------ Numba timing loops
@njit(float64(KernelType, A1, A1, A1, A1, int64), cache=True)
def _loop_call(kern, ctx, x, xd, out, reps):
    s = 0.0
    for r in range(reps):
        x[0] += 1e-12
        call(kern, ctx, x, xd, out)
        s += out[0]
    return s


@njit(float64(KernelType, A1, A1, A1, A1, int64, int64), cache=True)
def _loop_kernel_only(kern, ctx, x, xd, out, reps, n):
    s = 0.0
    set_nodes(ctx, x[n])
    for r in range(reps):
        x[0] += 1e-12
        call_same_nodes(kern, ctx, x, xd, out)
        s += out[0]
    return s


def time_numba(fn, args, reps, repeats=REPEATS):
    """Median seconds per call of a njit loop ``fn(*args, reps)``."""
    kern, ctx, x, xd, out = args[:5]
    extra = args[5:]
    fn(kern, ctx, x.copy(), xd, out, 10, *extra)  # warm (compile / cache load)
    ts = []
    for _ in range(repeats):
        xx = x.copy()
        t0 = time.perf_counter()
        fn(kern, ctx, xx, xd, out, reps, *extra)
        ts.append((time.perf_counter() - t0) / reps)
    return statistics.median(ts)


def time_python(f, reps, repeats=REPEATS):
    """Median seconds per call of a Python callable."""
    f()
    ts = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        for _ in range(reps):
            f()
        ts.append((time.perf_counter() - t0) / reps)
    return statistics.median(ts)


# ------------------------------------------------------------------ the SymPy path
class LambdifyQuad:
    """One kernel's outputs through lambdify (+ quad), from the SymPy expressions."""

    def __init__(self, scene, kernel, backend="numpy"):
        import sympy as sp

        from derive.energies import PARAMS
        from derive.equations import derive

        t0 = time.perf_counter()
        d = derive(scene)
        self.t_derive = time.perf_counter() - t0
        t0 = time.perf_counter()
        S = d["symbols"]
        self.n = S.n
        L = S.par["L"]
        t = sp.Dummy("t", real=True)
        shapes = {}
        for i, f in enumerate(S.phi):
            a = sp.Rational(2 * i + 1, 2) * sp.pi
            shapes[f] = sp.Lambda(t, L * (1 - sp.cos(a * t / L)))
        labels = [lab for lab, _ in d["kernels"][kernel]]
        exprs = []
        for _, e in d["kernels"][kernel]:
            for f, lam in shapes.items():
                e = e.replace(f, lam)
            # Derivative(phi(eta), eta) and Subs(Derivative(..), eta, eA): evaluate them
            # (bottom-up), never touching the Integral objects themselves
            e = e.replace(lambda a: isinstance(a, (sp.Derivative, sp.Subs)), lambda a: a.doit())
            exprs.append(e)
        integrals = sorted(set().union(*[e.atoms(sp.Integral) for e in exprs]),
                           key=sp.default_sort_key)
        isyms = [sp.Symbol(f"_I{k}") for k in range(len(integrals))]
        exprs = [e.xreplace(dict(zip(integrals, isyms))) for e in exprs]
        x, xd = d["x"], d["xd"]
        pars = [(j, S.par[nm]) for j, nm in enumerate(PARAMS) if S.par[nm] not in x]
        self.par_idx = [j for j, _ in pars]
        argsyms = list(x) + list(xd) + [s for _, s in pars]
        mod = "math" if backend == "math" else "numpy"
        self.integrands = []
        for I in integrals:
            (var, lo, hi), = I.limits
            assert lo == 0 and hi == S.eA
            self.integrands.append(sp.lambdify([var] + argsyms, I.function, mod, cse=True))
        self.vec_integrands = [sp.lambdify([I.limits[0][0]] + argsyms, I.function, "numpy",
                                           cse=True) for I in integrals]
        self.outer = sp.lambdify(argsyms + isyms, exprs, "numpy", cse=True)
        self.labels = labels
        self.nint = len(integrals)
        self.t_lambdify = time.perf_counter() - t0

    def args(self, x, xd, par):
        return [float(v) for v in x] + [float(v) for v in xd] + [float(par[j]) for j in self.par_idx]

    def __call__(self, x, xd, par):
        from scipy.integrate import quad

        a = self.args(x, xd, par)
        eA = a[self.n]
        ta = tuple(a)
        I = [quad(f, 0.0, eA, args=ta)[0] for f in self.integrands]
        return np.array(self.outer(*a, *I), dtype=float)

    def gauss(self, x, xd, par, xi, wi):
        """Vectorised alternative: integrands on Gauss-Legendre nodes (numpy arrays)."""
        a = self.args(x, xd, par)
        eA = a[self.n]
        eta = 0.5 * eA * (1.0 + xi)
        w = 0.5 * eA * wi
        I = [float(np.dot(w, np.broadcast_to(f(eta, *a), eta.shape))) for f in self.vec_integrands]
        return np.array(self.outer(*a, *I), dtype=float)


def rel_errors(a, b):
    """Per-output relative difference; outputs that vanish are compared to the
    largest output magnitude of the kernel instead."""
    scale = np.maximum(np.abs(b), 1e-12 * np.max(np.abs(b)))
    return np.abs(a - b) / scale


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
    import scipy
    import sympy
    return (f"{cpu}, {os.cpu_count()} cores, {platform.system()} {platform.machine()}, "
            f"Python {platform.python_version()}, numba {numba.__version__}, "
            f"numpy {np.__version__}, scipy {scipy.__version__}, sympy {sympy.__version__}")


def case(hub, n, kernel, p, theta=0.017):
    from derive.scenes import Scene

    mod = load_scene(hub, n, False)
    code, bpar = basis_parameters("buckling", n)
    par = np.array([p.M, p.EI, p.rho, p.g, p.R, J_HUB, p.L, theta])
    nx = len(mod.COORDINATES)
    x = np.zeros(nx)
    x[:n] = [0.4 / (i + 1) ** 2 for i in range(n)]
    x[n] = 0.27
    if nx > n + 1:
        x[n + 1] = theta
    xd = np.array([0.3, -0.2, 0.1, 0.05, 0.02, 0.01][:nx]) if nx <= 6 else np.full(nx, 0.1)
    if mod.SCENE["hub"] == "static":
        xd = np.zeros(nx)
    # Numba values: at CHECK_NODES (quadrature converged: the comparison is of the two
    # evaluation paths) and at the timed 16 nodes (adds 16-node quadrature error)
    ref = np.array(list(evaluate_kernel(mod, kernel, x, xd, par, code, bpar, CHECK_NODES).values()))
    ref16 = np.array(list(evaluate_kernel(mod, kernel, x, xd, par, code, bpar, NODES).values()))
    lq = LambdifyQuad(Scene(n, hub, False), kernel)
    lm = LambdifyQuad(Scene(n, hub, False), kernel, backend="math")
    vq = lq(x, xd, par)
    vm = lm(x, xd, par)
    xi, wi = np.polynomial.legendre.leggauss(NODES)
    vg = lq.gauss(x, xd, par, xi, wi)
    err_q = float(np.max(rel_errors(vq, ref)))
    err_m = float(np.max(rel_errors(vm, ref)))
    err_g = float(np.max(rel_errors(vg, ref16)))
    err_16 = float(np.max(rel_errors(vq, ref16)))
    if err_q > 1e-8 or err_m > 1e-8:
        raise AssertionError(f"{hub} n={n} {kernel}: lambdify+quad disagrees with the kernel "
                             f"(max rel {max(err_q, err_m):.2e})")
    # timings
    ctx = make_ctx(par, code, bpar, n, NODES, nx, len(ref))
    out = np.empty(len(ref))
    kern = mod.KERNELS[kernel]
    t_call = time_numba(_loop_call, (kern, ctx, x, xd, out), 200_000)
    t_konly = time_numba(_loop_kernel_only, (kern, ctx, x, xd, out, n), 200_000)
    t_quad = time_python(lambda: lq(x, xd, par), 50)
    t_math = time_python(lambda: lm(x, xd, par), 50)
    t_gauss = time_python(lambda: lq.gauss(x, xd, par, xi, wi), 500)
    return dict(scene=f"{hub}_n{n}", kernel=kernel, nout=len(ref), nint=lq.nint,
                err_q=err_q, err_m=err_m, err_g=err_g, err_16=err_16, t_call=t_call, t_konly=t_konly,
                t_quad=t_quad, t_math=t_math, t_gauss=t_gauss,
                t_derive=lq.t_derive, t_lambdify=lq.t_lambdify)


def main():
    p = paper_params()
    rows = [case("driven", 1, "dynamics", p), case("static", 1, "statics", p),
            case("driven", 2, "dynamics", p), case("static", 2, "statics", p)]
    print(f"machine: {machine()}; load average {os.getloadavg()[0]:.2f}")
    print(f"nodes = {NODES}; medians of {REPEATS} runs; buckling basis; paper_params(); "
          "q_i = 0.4/i^2, eta_A = 0.27 m, theta = 0.017 rad")
    print()
    print(f"value check: max relative difference over all outputs to the generated kernel at "
          f"{CHECK_NODES} nodes (np+quad, math+quad) and at {NODES} nodes (np+GL16 with the "
          f"kernel's own nodes; and np+quad vs the 16-node kernel = 16-node quadrature error)")
    print(f"{'scene':10s} {'kernel':9s} {'outputs':>7s} {'integrals':>9s} {'np+quad':>9s} "
          f"{'math+quad':>9s} {'np+GL16':>9s} {'quad vs k16':>11s}")
    for r in rows:
        print(f"{r['scene']:10s} {r['kernel']:9s} {r['nout']:7d} {r['nint']:9d} {r['err_q']:9.1e} "
              f"{r['err_m']:9.1e} {r['err_g']:9.1e} {r['err_16']:11.1e}")
    print()
    print("time of one evaluation of all outputs [us] (Numba: inside njit; others: per call from Python)")
    print(f"{'scene':10s} {'kernel':9s} {'numba call':>10s} {'kern only':>9s} {'np+quad':>10s} "
          f"{'math+quad':>10s} {'np+GL16':>9s} {'ratio quad/numba':>16s} {'ratio GL16/numba':>16s}")
    for r in rows:
        print(f"{r['scene']:10s} {r['kernel']:9s} {r['t_call']*1e6:10.3f} {r['t_konly']*1e6:9.3f} "
              f"{r['t_quad']*1e6:10.1f} {r['t_math']*1e6:10.1f} {r['t_gauss']*1e6:9.1f} "
              f"{r['t_quad']/r['t_call']:16.0f} {r['t_gauss']/r['t_call']:16.0f}")
    print()
    print("one-time cost of the SymPy path [s]: derive(Scene) and building the lambdified functions")
    for r in rows:
        print(f"{r['scene']:10s} {r['kernel']:9s} derive {r['t_derive']:6.2f}  lambdify {r['t_lambdify']:6.2f}")
    worst = min(r["t_quad"] / r["t_call"] for r in rows)
    print()
    print(f"smallest speed-up of the Numba kernel over lambdify + quad: {worst:.0f}x "
          f"(target >= 100x: {'met' if worst >= 100 else 'NOT met'})")
    return rows


if __name__ == "__main__":
    main()
