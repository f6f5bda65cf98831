"""Cost of one generated-kernel evaluation called from inside Numba (issue 2 target:
one full D, h, G, A evaluation of the one-mode model at 16 nodes <= 1 us).

Each figure is the median over repeats of a tight njit loop of `reps` calls; a call
includes mapping the nodes to [0, eta_A] and evaluating the mode shapes there (what
every right-hand side evaluation pays), unless marked "kernel only".

Run:  .venv/bin/python benchmarks/bench_kernels.py
"""
from __future__ import annotations

import os
import platform
import statistics
import time

import numpy as np
from numba import float64, int64, njit

from rotpend import paper_model
from rotpend.core import call, call_same_nodes, make_ctx, set_nodes
from rotpend.modes import basis_parameters
from rotpend.nbtypes import A1, KernelType
from rotpend.scenes import load_scene


@njit(float64(KernelType, A1, A1, A1, A1, int64), cache=True)
def loop_call(kern, ctx, x, xd, out, reps):
    s = 0.0
    for r in range(reps):
        x[0] += 1e-12
        call(kern, ctx, x, xd, out)
        s += out[0]
    return s


@njit(float64(KernelType, A1, A1, A1, A1, int64), cache=True)
def loop_kernel_only(kern, ctx, x, xd, out, reps):
    s = 0.0
    set_nodes(ctx, x[x.shape[0] - 2] if x.shape[0] > 2 else x[1])
    for r in range(reps):
        x[0] += 1e-12
        call_same_nodes(kern, ctx, x, xd, out)
        s += out[0]
    return s


def bench(fn, kern, ctx, x, xd, out, reps=200_000, repeats=7):
    fn(kern, ctx, x.copy(), xd, out, 10)
    ts = []
    for _ in range(repeats):
        xx = x.copy()
        t0 = time.perf_counter()
        fn(kern, ctx, xx, xd, out, reps)
        ts.append((time.perf_counter() - t0) / reps)
    return statistics.median(ts)


def main():
    p = paper_model().params
    par = np.array([p.M, p.EI, p.rho, p.g, p.R, 1e-3, p.L, 0.017])
    rows = []
    for hub in ("locked", "prescribed", "driven"):
        for n in (1, 2, 4):
            for nodes in (8, 16, 32):
                mod = load_scene(hub, n, False)
                code, bpar = basis_parameters("buckling", n)
                nx = len(mod.COORDINATES)
                nout = max(len(v) for v in mod.OUTPUTS.values())
                ctx = make_ctx(par, code, bpar, n, nodes, nx, nout)
                x = np.zeros(nx); x[0] = 0.5; x[n] = 0.27
                if nx > n + 1:
                    x[n + 1] = 0.017
                xd = np.full(nx, 0.1)
                out = np.empty(nout)
                t_full = bench(loop_call, mod.dynamics, ctx, x, xd, out)
                t_k = bench(loop_kernel_only, mod.dynamics, ctx, x, xd, out)
                rows.append((hub, n, nodes, t_full * 1e6, t_k * 1e6))
    print(f"machine: {platform.machine()} {platform.processor() or ''} cores={os.cpu_count()} "
          f"python {platform.python_version()}")
    print(f"{'scene':12s} {'modes':>5s} {'nodes':>5s} {'dynamics call [us]':>20s} {'kernel only [us]':>18s}")
    for hub, n, nodes, a, b in rows:
        print(f"{hub:12s} {n:5d} {nodes:5d} {a:20.3f} {b:18.3f}")
    return rows


if __name__ == "__main__":
    main()
