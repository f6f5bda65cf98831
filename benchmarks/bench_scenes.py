""""Model only what a scene requires": what the per-scene modules buy.

For modes 1, 2, 4 (beam gravity off) and every hub kind (static, locked, prescribed,
driven):

* size of each generated module (bytes, lines), number of kernels, outputs per kernel
  and Gauss-Legendre accumulators (distinct integrals) per kernel;
* kernel time inside njit (like bench_kernels.py: a tight loop of ``rotpend.core.call``,
  i.e. nodes mapped to [0, eta_A] and mode shapes evaluated, then the kernel; 16 nodes)
  of the minimal scene's kernel vs the full (driven) model's kernel for the same job:
  - locked hub: locked "dynamics" vs driven "dynamics" (theta_dot = 0);
  - statics: static "constraint" + "statics" vs driven "dynamics" (what a 3-coordinate
    model evaluates; it has G and A but no Hessians, which it would have to
    difference, so the comparison flatters the full model);
  - prescribed hub: prescribed "dynamics" vs driven "dynamics";
* Numba compile time of each module's kernels: a subprocess with a fresh
  NUMBA_CACHE_DIR loads the module file on its own (without importing rotpend, so no
  runtime code is compiled) and compiles every kernel for the kernel signature; a second
  subprocess with the same cache directory measures the cached load;
* identity of the overlapping results: locked D, h, G, F, A, Adot_xd equal the
  (q, eta_A) block of the driven ones at theta_dot = 0; static G and G_theta equal the
  driven G; static U equals the driven energy kernel's U; prescribed rows equal the
  driven rows (max differences printed).

Run:  .venv/bin/python benchmarks/bench_scenes.py [--compile-runs K]
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from numba import float64, int64, njit

from rotpend import paper_params
from rotpend.core import call, call_same_nodes, make_ctx, set_nodes
from rotpend.modes import basis_parameters
from rotpend.nbtypes import A1, KernelType
from rotpend.scenes import evaluate_kernel, load_scene

MODES = (1, 2, 4)
HUBS = ("static", "locked", "prescribed", "driven")
NODES = 16
KREPEATS = 31  # short interleaved loops: a busy machine preempts few of them
COMPILE_RUNS = 2
GEN = Path(__file__).resolve().parent.parent / "generated"
J_HUB = 1e-3
THETA = 0.017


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
            f"Python {platform.python_version()}, numba {numba.__version__}")


@njit(float64(KernelType, A1, A1, A1, A1, int64), cache=True)
def _loop_call(kern, ctx, x, xd, out, reps):
    s = 0.0
    for r in range(reps):
        x[0] += 1e-12
        call(kern, ctx, x, xd, out)
        s += out[0]
    return s


@njit(float64(KernelType, KernelType, A1, A1, A1, A1, int64), cache=True)
def _loop_call2(k1, k2, ctx, x, xd, out, reps):
    s = 0.0
    for r in range(reps):
        x[0] += 1e-12
        call(k1, ctx, x, xd, out)
        s += out[0]
        call(k2, ctx, x, xd, out)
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


@njit(float64(KernelType, KernelType, A1, A1, A1, A1, int64, int64), cache=True)
def _loop_kernel_only2(k1, k2, ctx, x, xd, out, reps, n):
    s = 0.0
    set_nodes(ctx, x[n])
    for r in range(reps):
        x[0] += 1e-12
        call_same_nodes(k1, ctx, x, xd, out)
        s += out[0]
        call_same_nodes(k2, ctx, x, xd, out)
        s += out[0]
    return s


def state(n, hub):
    """(x, xd) in the layout of the scene's coordinates (theta_dot = 0 for driven)."""
    q = [0.4 / (i + 1) ** 2 for i in range(n)]
    qd = [0.3 / (i + 1) for i in range(n)]
    x = q + [0.27]
    xd = qd + [-0.05]
    if hub in ("prescribed", "driven"):
        x.append(THETA)
        xd.append(0.0)
    if hub == "static":
        xd = [0.0] * len(xd)
    return np.array(x), np.array(xd)


def par_vec(p):
    return np.array([p.M, p.EI, p.rho, p.g, p.R, J_HUB, p.L, THETA])


def kernel_time(p, n, jobs, reps=20_000, repeats=KREPEATS):
    """jobs: list of (hub, [kernel names]) -> {(hub, names): (call, kernel only)} in seconds
    per evaluation of all of them ("call": nodes mapped and mode shapes evaluated before
    each kernel, as the runtime does; "kernel only": the same nodes reused). The jobs are
    timed in interleaved rounds (one loop of each per round), so that a change of machine
    load affects all of them alike; medians over the rounds."""
    code, bpar = basis_parameters("buckling", n)
    par = par_vec(p)
    runners = {}
    for hub, names in jobs:
        mod = load_scene(hub, n, False)
        x, xd = state(n, hub)
        nout = max(len(mod.OUTPUTS[k]) for k in names)
        ctx = make_ctx(par, code, bpar, n, NODES, len(x), nout)
        o = np.empty(nout)
        ks = [mod.KERNELS[k] for k in names]

        def make(ks=ks, ctx=ctx, x=x, xd=xd, o=o):
            if len(ks) == 1:
                return (lambda r: _loop_call(ks[0], ctx, x.copy(), xd, o, r),
                        lambda r: _loop_kernel_only(ks[0], ctx, x.copy(), xd, o, r, n))
            return (lambda r: _loop_call2(ks[0], ks[1], ctx, x.copy(), xd, o, r),
                    lambda r: _loop_kernel_only2(ks[0], ks[1], ctx, x.copy(), xd, o, r, n))
        fc, fk = make()
        fc(10)
        fk(10)
        runners[(hub, "+".join(names))] = (fc, fk)
    ts = {k: ([], []) for k in runners}
    for _ in range(repeats):
        for k, fs in runners.items():
            for j, f in enumerate(fs):
                t0 = time.perf_counter()
                f(reps)
                ts[k][j].append((time.perf_counter() - t0) / reps)
    return {k: (statistics.median(v[0]), statistics.median(v[1])) for k, v in ts.items()}


def module_stats(n, hub):
    mod = load_scene(hub, n, False)
    path = GEN / f"{mod.SCENE['name']}.py"
    src = path.read_text()
    # accumulators per kernel: "I<k> = 0.0" lines inside each def
    acc = {}
    for name in mod.KERNELS:
        m = re.search(rf"^def {name}\(.*?(?=^def |^KERNELS|\Z)", src, re.S | re.M)
        acc[name] = len(re.findall(r"^\s+I\d+ = 0\.0$", m.group(0), re.M)) if m else -1
    return dict(name=mod.SCENE["name"], bytes=path.stat().st_size, lines=src.count("\n"),
                kernels=len(mod.KERNELS),
                outputs={k: len(v) for k, v in mod.OUTPUTS.items()}, integrals=acc)


# ------------------------------------------------------------------ compile time
_CHILD = r"""
import importlib.util, json, sys, time
t0 = time.perf_counter()
from numba import types, void
A1 = types.float64[::1]; A2 = types.float64[:, ::1]; A3 = types.float64[:, :, ::1]
SIG = void(A1, A1, A1, A1, A1, A3, A2, A1)
from numba import njit
njit(lambda a: a + 1.0)(1.0)   # one-time compiler start-up, kept out of the kernel times
t1 = time.perf_counter()
# a top-level import from the generated/ folder (not rotpend.generated, whose parent
# package would compile the runtime); importable, so the cache can be loaded back
sys.path.insert(0, sys.argv[1])
mod = importlib.import_module(sys.argv[2])
t2 = time.perf_counter()
per = {}
for name, k in mod.KERNELS.items():
    a = time.perf_counter()
    k.compile(SIG)
    per[name] = time.perf_counter() - a
t3 = time.perf_counter()
print(json.dumps({"import numba + compiler start": t1 - t0, "exec module": t2 - t1, "kernels": per,
                  "all kernels": t3 - t2}))
"""


def _child(path, cache_dir):
    env = dict(os.environ, NUMBA_CACHE_DIR=cache_dir)
    r = subprocess.run([sys.executable, "-c", _CHILD, str(path.parent), path.stem], env=env,
                       capture_output=True,
                       text=True, check=True)
    return json.loads(r.stdout.strip().splitlines()[-1])


def compile_times(runs):
    res = {}
    for n in MODES:
        for hub in HUBS:
            path = GEN / f"{hub}_n{n}_nobg.py"
            cold, warm = [], []
            for _ in range(runs):
                with tempfile.TemporaryDirectory(prefix="rotpend-nbcache-") as tmp:
                    cold.append(_child(path, tmp))
                    warm.append(_child(path, tmp))
            res[(n, hub)] = dict(
                cold=statistics.median(c["all kernels"] for c in cold),
                cached=statistics.median(w["all kernels"] for w in warm),
                per={k: statistics.median(c["kernels"][k] for c in cold) for k in cold[0]["kernels"]})
    return res


# ------------------------------------------------------------------ identities
def identities(p, n):
    """Max |difference| (and max relative) of the overlapping outputs at 16 nodes."""
    code, bpar = basis_parameters("buckling", n)
    par = par_vec(p)
    mc = n + 1

    def ev(hub, kern):
        mod = load_scene(hub, n, False)
        x, xd = state(n, hub)
        return evaluate_kernel(mod, kern, x, xd, par, code, bpar, NODES)

    drv = ev("driven", "dynamics")
    drv_e = ev("driven", "energy")
    loc = ev("locked", "dynamics")
    pre = ev("prescribed", "dynamics")
    pre_t = ev("prescribed", "torque")
    sta = ev("static", "statics")
    pairs = {"locked vs driven (q, eta_A block)": [], "static vs driven": [],
             "prescribed vs driven": []}
    for lab, v in loc.items():  # D[i,j], h[i], G[i], F, A[i], Adot_xd; i, j < mc
        pairs["locked vs driven (q, eta_A block)"].append((lab, v, drv[lab]))
    for i in range(mc):
        pairs["static vs driven"].append((f"G[{i}]", sta[f"G[{i}]"], drv[f"G[{i}]"]))
    pairs["static vs driven"].append(("G_theta", sta["G_theta"], drv[f"G[{mc}]"]))
    pairs["static vs driven"].append(("U", sta["U"], drv_e["U"]))
    for lab in ["F"] + [f"A[{i}]" for i in range(mc)]:
        pairs["static vs driven"].append((lab, sta[lab], drv[lab]))
    for lab, v in pre.items():
        pairs["prescribed vs driven"].append((lab, v, drv[lab]))
    for lab, v in pre_t.items():
        pairs["prescribed vs driven"].append((f"torque {lab}", v, drv[lab]))
    out = {}
    for k, lst in pairs.items():
        d = [abs(a - b) for _, a, b in lst]
        r = [abs(a - b) / max(abs(b), 1e-300) if b != 0 else abs(a) for _, a, b in lst]
        out[k] = (len(lst), max(d), max(r))
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--compile-runs", type=int, default=COMPILE_RUNS,
                    help="cold/cached subprocess pairs per module (default %(default)s; 0 skips)")
    args = ap.parse_args(argv)
    p = paper_params()
    print(f"machine: {machine()}; load average {os.getloadavg()[0]:.2f}")
    print(f"buckling basis, beam gravity off, {NODES} nodes; kernel times: medians of {KREPEATS} interleaved loops of 20000 calls")
    print()
    print("generated modules")
    print(f"{'module':20s} {'bytes':>7s} {'lines':>6s} {'kernels':>7s}  outputs (distinct integrals) per kernel")
    stats = {}
    for n in MODES:
        for hub in HUBS:
            s = module_stats(n, hub)
            stats[(n, hub)] = s
            per = ", ".join(f"{k} {v} ({s['integrals'][k]})" for k, v in s["outputs"].items())
            print(f"{s['name']:20s} {s['bytes']:7d} {s['lines']:6d} {s['kernels']:7d}  {per}")
    print()
    print("kernel time for the same job [us per evaluation]: call = with node/mode evaluation "
          "(as the runtime calls kernels), kernel = nodes reused")
    print(f"{'modes':>5s} {'job':10s} {'minimal scene kernel(s)':27s} {'call':>7s} {'kernel':>7s} "
          f"{'driven dynamics call':>20s} {'kernel':>7s} {'full/min call':>13s} {'full/min kernel':>15s}")
    for n in MODES:
        t = kernel_time(p, n, [("locked", ["dynamics"]), ("prescribed", ["dynamics"]),
                               ("static", ["constraint", "statics"]), ("static", ["statics"]),
                               ("static", ["constraint"]), ("driven", ["dynamics"])])
        fc, fk = t[("driven", "dynamics")]
        for job, key in (("locked", ("locked", "dynamics")), ("prescribed", ("prescribed", "dynamics")),
                         ("statics", ("static", "constraint+statics")), ("", ("static", "statics")),
                         ("", ("static", "constraint"))):
            c, k = t[key]
            print(f"{n:5d} {job:10s} {key[0] + ' ' + key[1]:27s} {c*1e6:7.3f} {k*1e6:7.3f} "
                  f"{fc*1e6:20.3f} {fk*1e6:7.3f} {fc / c:13.2f} {fk / k:15.2f}")
    print()
    print(f"identity of overlapping outputs at {NODES} nodes (count, max |diff|, max relative diff)")
    for n in MODES:
        for k, (cnt, d, r) in identities(p, n).items():
            print(f"  n={n} {k:36s} {cnt:4d} outputs  max|diff| {d:.1e}  max rel {r:.1e}")
    if args.compile_runs > 0:
        print()
        print(f"Numba compile time of all kernels of a module [s] (fresh NUMBA_CACHE_DIR; "
              f"cached = second process, same dir; median of {args.compile_runs})")
        ct = compile_times(args.compile_runs)
        print(f"{'module':20s} {'cold':>7s} {'cached':>7s}  per kernel (cold)")
        for n in MODES:
            for hub in HUBS:
                c = ct[(n, hub)]
                per = ", ".join(f"{k} {v:.2f}" for k, v in c["per"].items())
                print(f"{stats[(n, hub)]['name']:20s} {c['cold']:7.2f} {c['cached']:7.3f}  {per}")
    print(f"load average at end {os.getloadavg()[0]:.2f}")
    return stats


if __name__ == "__main__":
    main()
