"""Statics: error vs cost of the discretisation (Gauss-Legendre nodes N, modes n).

For ``Model(paper_params(), basis, modes=n, nodes=N)`` with N in NODES and n in MODES
(the modes with a generated static scene), buckling basis and, for comparison, the
cantilever basis:

* theta_0 = ``Model.critical_angle()`` and the equilibria at 1 deg (zeta_A of each);
* their error against (a) the same (basis, n) at N = 256 (quadrature error) and (b) the
  exact elastica, ``rotpend.elastica.critical_angle(p)`` / ``elastica.equilibria(p, 1 deg)``
  (model + quadrature error);
* the condition number of the reduced Hessian ``Model.reduced(q, theta)["H"]`` at the
  equilibria (N = 256), raw and after symmetric diagonal scaling (which removes the
  (2i - 1)^4 growth of the modal stiffnesses and leaves the near-linear dependence of
  the modes, which live on [0, L], on the occupied interval [0, eta_A]);
* wall time: ``critical_angle()`` and ``equilibria(1 deg)`` (medians of REPEATS warm
  calls), and one ``reduced`` evaluation inside Numba (constraint solve + statics kernel).

The equilibria used for the errors are computed by Newton (``statics_core.newton_eq``)
started from the elastica's shapes projected onto the basis, so that they do not depend
on ``Model.equilibria``'s scan; ``Model.equilibria`` itself is run too and the number of
equilibria it finds is reported (it misses some for n >= 3, see docs/accuracy-speed.md).
Its timing is taken with the q_1 scan range cut to |q_1| <= Q_CUT (model._qmax), without
which it finds nothing for n >= 4 (the scan starts at q_1 = -q_max, where the slow-curve
Newton diverges, and the diverged iterate warm-starts every later point).

Outputs: tables on stdout, docs/img/accuracy_theta0.png, docs/img/accuracy_zeta.png,
docs/img/accuracy_modes.png.

Run:  .venv/bin/python benchmarks/bench_accuracy.py [--no-plots]
"""
from __future__ import annotations

import argparse
import math
import os
import platform
import statistics
import time
import warnings
from pathlib import Path

import numpy as np

from rotpend import Model, elastica, paper_params
from rotpend import statics_core as sc
from rotpend.modes import mode_shapes

NODES = (2, 4, 6, 8, 12, 16, 24, 32, 64, 128)
REF_NODES = 256
MODES = (1, 2, 3, 4, 6, 8)
BASES = ("buckling", "cantilever")
THETA = math.radians(1.0)
REPEATS = 7
Q_CUT = 1.5
EQ_SLOW = 0.5  # s: a failing Model.equilibria call is timed once, not repeated
IMG = Path(__file__).resolve().parent.parent / "docs" / "img"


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


def median_time(f, repeats=REPEATS):
    ts = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        f()
        ts.append(time.perf_counter() - t0)
    return statistics.median(ts)


def elastica_reference(p):
    th0 = elastica.critical_angle(p)
    eqs = elastica.equilibria(p, THETA)
    shapes = [elastica.shape(p, e, npts=401, frame="local") for e in eqs]
    return th0, eqs, shapes


def projected_guesses(basis, n, L, shapes):
    """Least-squares fit of each elastica shape zeta(eta) by sum q_i phi_i(eta)."""
    out = []
    for eta, zeta in shapes:
        Phi = mode_shapes(basis, n, L, eta, derivatives=0)[0]
        q, *_ = np.linalg.lstsq(Phi, zeta, rcond=None)
        out.append(np.ascontiguousarray(q))
    return out


def newton_equilibria(m, guesses):
    """Equilibria at THETA by full Newton from each guess (None where it fails)."""
    eqs = []
    res = np.empty(m._nres)
    for g in guesses:
        q = g.copy()
        it = sc.newton_eq(m._ks, m._kc, m._ctx, q, THETA, res, 50)
        eqs.append(m._make_eq(q, THETA) if it >= 0 else None)
    return eqs


def reduced_cost(m):
    """Seconds per `reduced` evaluation inside Numba (constraint solve + kernel)."""
    n = m.modes
    Q = np.zeros((400, n))
    Q[:, 0] = np.linspace(-0.6, 0.6, 400)
    R = np.empty((400, m._nres))
    sc.reduced_many(m._ks, m._kc, m._ctx, Q, THETA, R)
    return median_time(lambda: sc.reduced_many(m._ks, m._kc, m._ctx, Q, THETA, R)) / 400


def cond_pair(H):
    d = 1.0 / np.sqrt(np.abs(np.diag(H)))
    return float(np.linalg.cond(H)), float(np.linalg.cond(H * np.outer(d, d)))


def run_case(p, basis, n, N, guesses, ref=None, shipped=False):
    m = Model(p, basis, modes=n, nodes=N)
    r = dict(basis=basis, n=n, N=N)
    try:
        r["theta0"] = m.critical_angle()
        r["t_crit"] = median_time(m.critical_angle)
    except (ValueError, RuntimeError) as e:  # no fold found (coarse rules)
        r["theta0"] = math.nan
        r["t_crit"] = math.nan
        r["crit_error"] = str(e).split(":")[0]
    eqs = newton_equilibria(m, guesses)
    r["zeta"] = [e.zeta_A if e is not None else math.nan for e in eqs]
    r["stable"] = [e.stable if e is not None else None for e in eqs]
    r["H"] = [m.reduced(e.q, THETA)["H"] if e is not None else None for e in eqs]
    r["t_red"] = reduced_cost(m)
    # the runtime's own equilibria: as shipped (count only, at N = 16) ...
    r["found_shipped"] = -1
    if shipped:
        r["found_shipped"] = len(m.equilibria(THETA))
    # ... and with the q_1 range cut (timed), skipped where it is known to fail slowly
    # (cantilever n >= 3) or the rule is too coarse to have a fold near the reference
    r["found_cut"] = -1
    r["t_eq"] = math.nan
    r["eq_agree"] = math.nan
    usable = ref is None or (math.isfinite(r["theta0"]) and rel(r["theta0"], ref["theta0"]) < 0.1)
    if usable and (basis == "buckling" or n <= 2):
        m._qmax = Q_CUT
        t0 = time.perf_counter()
        cut = m.equilibria(THETA)
        t1 = time.perf_counter() - t0
        r["found_cut"] = len(cut)
        r["t_eq"] = t1 if t1 > EQ_SLOW else median_time(lambda: m.equilibria(THETA))
        # agreement of the runtime's equilibria (cut range) with the Newton ones
        if len(cut) == len(eqs) and all(e is not None for e in eqs):
            r["eq_agree"] = max(abs(a.zeta_A - b.zeta_A) for a, b in zip(cut, eqs))
    return r


def rel(a, b):
    return abs(a - b) / abs(b)


def zeta_err(z, zref):
    """Max relative zeta_A error over the equilibria; NaN unless all were found and are
    distinct (Newton from different guesses may land on the same equilibrium)."""
    if len(z) != len(zref) or any(not math.isfinite(v) for v in z):
        return math.nan
    if min(abs(a - b) for i, a in enumerate(z) for b in z[i + 1:]) < 1e-6:
        return math.nan
    return max(rel(a, b) for a, b in zip(z, zref))


def reliable(r, ekey):
    """A total error that is not a lucky cancellation of quadrature and model error:
    the quadrature error is at most a tenth of it."""
    qkey = ekey.replace("_el", "_quad")
    return math.isfinite(r[ekey]) and math.isfinite(r[qkey]) and r[qkey] <= 0.1 * r[ekey]


def pareto(points, gain=0.8):
    """Indices of the non-dominated (time, error) points (both minimised); a slower
    point joins the front only if it cuts the best error so far by the factor ``gain``
    (converged rules differ in the last digits only, which is no improvement)."""
    idx = [i for i, (t, e) in enumerate(points) if math.isfinite(t) and math.isfinite(e)]
    idx.sort(key=lambda i: (points[i][0], points[i][1]))
    front, best = [], math.inf
    for i in idx:
        if points[i][1] < gain * best:
            front.append(i)
            best = points[i][1]
    return front


def collect(p, el):
    th_el, eqs_el, shapes = el
    zeta_el = [e.zeta_A for e in eqs_el]
    rows, refs = [], {}
    for basis in BASES:
        for n in MODES:
            guesses = projected_guesses(basis, n, p.L, shapes)
            ref = run_case(p, basis, n, REF_NODES, guesses)
            refs[(basis, n)] = ref
            for N in NODES:
                r = run_case(p, basis, n, N, guesses, ref=ref, shipped=(N == 16))
                r["e_th_quad"] = rel(r["theta0"], ref["theta0"])
                r["e_th_el"] = rel(r["theta0"], th_el)
                r["e_z_quad"] = zeta_err(r["zeta"], ref["zeta"])
                r["e_z_el"] = zeta_err(r["zeta"], zeta_el)
                rows.append(r)
            ref["e_th_el"] = rel(ref["theta0"], th_el)
            ref["e_z_el"] = zeta_err(ref["zeta"], zeta_el)
    return rows, refs


def fmt_e(v):
    return "      -" if not math.isfinite(v) else f"{v:8.1e}"


def print_tables(rows, refs, el):
    th_el, eqs_el, _ = el
    print(f"elastica: theta_0 = {math.degrees(th_el):.10f} deg; equilibria at 1 deg: zeta_A = "
          + ", ".join(f"{e.zeta_A:.7f}" for e in eqs_el) + " m ("
          + ", ".join("stable" if e.stable else "unstable" for e in eqs_el) + ")")
    print()
    for basis in BASES:
        print(f"--- {basis} basis: relative errors and warm wall times "
              f"(quad = vs N={REF_NODES}, el = vs elastica; zeta: max over the 3 equilibria)")
        print(f"{'n':>2s} {'N':>4s} {'theta_0 [deg]':>14s} {'quad':>8s} {'el':>8s} "
              f"{'zeta quad':>9s} {'zeta el':>8s} {'t_crit [ms]':>11s} {'t_eq [ms]':>10s} "
              f"{'t_red [us]':>10s} {'found':>7s}")
        for r in rows:
            if r["basis"] != basis:
                continue
            th = math.degrees(r["theta0"]) if math.isfinite(r["theta0"]) else math.nan
            found = "/".join("-" if v < 0 else str(v) for v in (r["found_shipped"], r["found_cut"]))
            print(f"{r['n']:2d} {r['N']:4d} {th:14.9f} {fmt_e(r['e_th_quad'])} {fmt_e(r['e_th_el'])} "
                  f"{fmt_e(r['e_z_quad']):>9s} {fmt_e(r['e_z_el'])} {r['t_crit']*1e3:11.3f} "
                  f"{r['t_eq']*1e3:10.2f} {r['t_red']*1e6:10.2f} {found:>7s}")
        print("  (found = equilibria returned by Model.equilibria(1 deg): as shipped (run at N = 16"
              f" only) / with the q_1 scan range cut to {Q_CUT} (t_eq); 3 exist; - = not run)")
        print()
    print(f"--- n-mode convergence at N = {REF_NODES} (theta_0 vs the elastica's "
          f"{math.degrees(th_el):.6f} deg; zeta_A of the three equilibria at 1 deg)")
    print(f"{'basis':>10s} {'n':>2s} {'theta_0 [deg]':>14s} {'- elastica':>11s} {'rel err':>8s} "
          f"{'|d theta_0| vs prev n':>21s} {'zeta rel err':>12s} {'cond(H)':>20s} {'cond(scaled H)':>20s}")
    for basis in BASES:
        prev = None
        for n in MODES:
            r = refs[(basis, n)]
            th = math.degrees(r["theta0"])
            d = abs(th - prev) if prev is not None else math.nan
            prev = th
            conds = [cond_pair(H) for H in r["H"] if H is not None]
            c1 = "/".join(f"{c[0]:.0e}" for c in conds) or "-"
            c2 = "/".join(f"{c[1]:.0e}" for c in conds) or "-"
            print(f"{basis:>10s} {n:2d} {th:14.9f} {th - math.degrees(th_el):+11.2e} "
                  f"{r['e_th_el']:8.1e} {d:21.2e} {fmt_e(r['e_z_el']):>12s} {c1:>20s} {c2:>20s}")
    print("  (cond per equilibrium, ordered by zeta_A: stable / unstable / stable)")
    print()
    # nodes needed per n: smallest N with quadrature error <= 1e-6 and <= 1e-10
    print("--- smallest N with quadrature error (theta_0 and zeta_A) below a tolerance")
    print(f"{'basis':>10s} {'n':>2s} {'<=1e-4':>7s} {'<=1e-6':>7s} {'<=1e-10':>8s}")
    for basis in BASES:
        for n in MODES:
            rs = [r for r in rows if r["basis"] == basis and r["n"] == n]
            out = []
            for tol in (1e-4, 1e-6, 1e-10):
                ok = [r["N"] for r in rs if r["e_th_quad"] <= tol and r["e_z_quad"] <= tol]
                # the smallest N from which on every finer rule is within tol
                good = None
                for r in sorted(rs, key=lambda r: r["N"], reverse=True):
                    if r["N"] in ok:
                        good = r["N"]
                    else:
                        break
                out.append("-" if good is None else str(good))
            print(f"{basis:>10s} {n:2d} {out[0]:>7s} {out[1]:>7s} {out[2]:>8s}")
    print()
    for key, tkey, label in (("e_th_el", "t_crit", "theta_0 error vs elastica over critical_angle time"),
                             ("e_z_el", "t_eq", "zeta_A error vs elastica over equilibria time")):
        for basis in BASES:
            rs = [r for r in rows if r["basis"] == basis and reliable(r, key) and
                  (key != "e_z_el" or r["found_cut"] == 3)]
            front = pareto([(r[tkey], r[key]) for r in rs])
            print(f"Pareto front (quadrature-converged points), {label}, {basis}: " + ", ".join(
                f"n{rs[i]['n']}/N{rs[i]['N']} ({rs[i][tkey]*1e3:.2f} ms, {rs[i][key]:.1e})" for i in front))
    print()
    print("agreement of Model.equilibria (cut range) with the Newton equilibria, max |d zeta_A| [m]: "
          + f"{np.nanmax([r['eq_agree'] for r in rows]):.1e}")


def plot(rows):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    IMG.mkdir(parents=True, exist_ok=True)
    colors = {n: c for n, c in zip(MODES, plt.cm.viridis(np.linspace(0, 0.9, len(MODES))))}
    floor = 1e-16
    files = []
    for name, (qk, ek), tkey, title, tlabel in (
            ("accuracy_theta0.png", ("e_th_quad", "e_th_el"), "t_crit", "critical angle theta_0",
             "Model.critical_angle() wall time [ms]"),
            ("accuracy_zeta.png", ("e_z_quad", "e_z_el"), "t_eq", "tip deflection zeta_A at 1 deg",
             "Model.equilibria(1 deg) wall time [ms] (q_1 range cut)")):
        fig, axes = plt.subplots(1, 2, figsize=(13, 5.4))
        # left: quadrature error against the number of nodes, one line per (basis, n)
        ax = axes[0]
        for basis, mk, ls in (("buckling", "o", "-"), ("cantilever", "^", "--")):
            for n in MODES:
                rs = sorted([r for r in rows if r["basis"] == basis and r["n"] == n
                             and math.isfinite(r[qk])], key=lambda r: r["N"])
                if rs:
                    ax.plot([r["N"] for r in rs], [max(r[qk], floor) for r in rs], ls=ls,
                            marker=mk, ms=4, color=colors[n],
                            mfc=colors[n] if basis == "buckling" else "none",
                            label=f"{basis}, n={n}")
        ax.set_xscale("log", base=2)
        ax.set_xticks(list(NODES), [str(N) for N in NODES])
        ax.set_xlabel("Gauss-Legendre nodes N")
        ax.set_title(f"{title}: quadrature error (vs N = {REF_NODES})", fontsize=10)
        ax.legend(fontsize=7, ncol=2, loc="upper right")
        # right: error vs the elastica, Pareto fronts over the quadrature-converged points
        ax = axes[1]
        for basis, mk, ls in (("buckling", "o", "-"), ("cantilever", "^", "--")):
            rs = [r for r in rows if r["basis"] == basis and math.isfinite(r[ek])
                  and math.isfinite(r[tkey]) and (tkey != "t_eq" or r["found_cut"] == 3)]
            for n in MODES:
                for good in (True, False):
                    pts = [(r[tkey] * 1e3, max(r[ek], floor)) for r in rs
                           if r["n"] == n and reliable(r, ek) == good]
                    if pts:
                        ax.scatter(*zip(*pts), marker=mk, s=30 if good else 14,
                                   facecolors=colors[n] if basis == "buckling" else "none",
                                   edgecolors=colors[n], alpha=1.0 if good else 0.35,
                                   label=f"{basis}, n={n}" if good else None)
            rr = [r for r in rs if reliable(r, ek)]
            front = pareto([(r[tkey], r[ek]) for r in rr])
            fx = [rr[i][tkey] * 1e3 for i in front]
            fy = [max(rr[i][ek], floor) for i in front]
            ax.step(fx, fy, where="post", color="k" if basis == "buckling" else "0.5",
                    ls=ls, lw=1.2, label=f"Pareto front ({basis})")
            for i in front:
                ax.annotate(f"{rr[i]['n']}/{rr[i]['N']}", (rr[i][tkey] * 1e3, max(rr[i][ek], floor)),
                            textcoords="offset points", xytext=(4, 4) if basis == "buckling" else (4, -10),
                            fontsize=7, color="k" if basis == "buckling" else "0.4")
        ax.set_title(f"{title}: error vs the exact elastica", fontsize=10)
        ax.legend(fontsize=7, ncol=2, loc="upper right")
        axes[1].set_xscale("log")
        axes[1].set_xlabel(tlabel)
        for ax in axes:
            ax.set_yscale("log")
            ax.set_ylabel("relative error" + (" (max over the 3 equilibria)" if tkey == "t_eq" else ""))
            ax.grid(True, which="major", alpha=0.3)
        fig.text(0.01, 0.01, "filled: buckling basis, hollow: cantilever; right: labels n/N "
                 "(modes/nodes), faded points have a quadrature error > 0.1 x their total error "
                 "(lucky cancellation, excluded from the fronts); errors < 1e-16 drawn at 1e-16",
                 fontsize=7.5)
        fig.tight_layout(rect=(0, 0.03, 1, 1))
        fig.savefig(IMG / name, dpi=110)
        plt.close(fig)
        files.append(IMG / name)
    return files


def plot_modes(refs, el):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    th_el = math.degrees(el[0])
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.4))
    for basis, mk in (("buckling", "o-"), ("cantilever", "^--")):
        ns = list(MODES)
        th = [math.degrees(refs[(basis, n)]["theta0"]) for n in ns]
        axes[0].plot(ns, th, mk, label=basis)
        axes[1].semilogy(ns, [refs[(basis, n)]["e_th_el"] for n in ns], mk,
                         label=f"{basis}: theta_0")
        axes[1].semilogy(ns, [refs[(basis, n)]["e_z_el"] for n in ns], mk, alpha=0.5,
                         label=f"{basis}: zeta_A (max of 3)")
        c, cs = [], []
        for n in ns:
            Hs = [H for H in refs[(basis, n)]["H"] if H is not None]
            c.append(max(cond_pair(H)[0] for H in Hs) if Hs else math.nan)
            cs.append(max(cond_pair(H)[1] for H in Hs) if Hs else math.nan)
        axes[2].semilogy(ns, c, mk, label=f"{basis}: cond(H)")
        axes[2].semilogy(ns, cs, mk, alpha=0.5, label=f"{basis}: cond(D^-1/2 H D^-1/2)")
    axes[0].axhline(th_el, color="k", lw=1, ls=":", label=f"elastica {th_el:.4f} deg")
    axes[0].set_ylabel(f"theta_0 [deg] (N = {REF_NODES})")
    axes[0].set_title("critical angle vs number of modes", fontsize=10)
    axes[1].set_ylabel("relative error vs the elastica")
    axes[1].set_title(f"model error (N = {REF_NODES})", fontsize=10)
    axes[2].set_ylabel("condition number (max over the 3 equilibria)")
    axes[2].set_title("reduced Hessian at the equilibria at 1 deg", fontsize=10)
    for ax in axes:
        ax.set_xlabel("modes n")
        ax.set_xticks(list(MODES))
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    fig.tight_layout()
    out = IMG / "accuracy_modes.png"
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--no-plots", action="store_true")
    args = ap.parse_args(argv)
    warnings.simplefilter("ignore")  # ModelAssumptionWarning etc.; errors are reported
    p = paper_params()
    print(f"machine: {machine()}; load average at start {os.getloadavg()[0]:.2f}")
    print(f"paper_params() (M/M_cr = {p.load_ratio:.4f}); theta = 1 deg; medians of {REPEATS} warm calls")
    el = elastica_reference(p)
    # warm-up: compile/load every static scene used (kept out of the timings)
    for basis in BASES:
        for n in MODES:
            Model(p, basis, modes=n, nodes=8).reduced(np.zeros(n), 0.0)
    t0 = time.perf_counter()
    rows, refs = collect(p, el)
    print(f"(measured in {time.perf_counter() - t0:.0f} s; load average at end {os.getloadavg()[0]:.2f})")
    print()
    print_tables(rows, refs, el)
    if not args.no_plots:
        files = plot(rows) + [plot_modes(refs, el)]
        print("wrote " + ", ".join(str(f) for f in files))
    return rows, refs


if __name__ == "__main__":
    main()
