"""Dynamics: error vs cost of the numerical knobs on the paper's transient.

The case (docs/dynamics.md, "The paper's case", with the preset's calibrated strip):
``paper_model(nodes=N, modes=n)``, hub locked at 1 deg, q(0) = (-1, 0, ..., 0),
q_dot(0) = 0, t in [0, 10] s. Error = max over the 1001 points of
``linspace(0, 10, 1001)`` (``t_eval``, i.e. the dense output) of |q_1(t) - q_1,ref(t)|,
against the reference of the *same* number of modes n: N = 128, rtol = 1e-12,
atol = 1e-14, DOP853, multiplier formulation.

Knobs (atol = ATOL_RATIO * rtol everywhere except in the atol table, as the library's
default pair rtol 1e-8 / atol 1e-10 and the reference's 1e-12 / 1e-14):

* Gauss-Legendre nodes N in NODES at rtol 1e-10,
* rtol in RTOLS at N = 16,
* both formulations ("multiplier", "embedded") and both Numba methods (DOP853, RK45)
  (for n >= 2 the rtol sweep has RK45 only with the multiplier form and rtol >= 1e-10,
  and the N sweep DOP853 multiplier only),
* modes n in MODES (each against its own reference), plus the model error of the
  truncation: how q_1(t) of n modes differs from one mode (and from 4 modes), reference
  settings for both;
* a short atol table (n = 1, N = 16, rtol 1e-8, DOP853, multiplier).

Cost of each setting: warm wall time of one ``Model.simulate`` call (with the events,
the derived outputs and ``t_eval`` = the 1001-point grid) and the CPU time of this
process for it (time.process_time; on a shared machine the CPU time is the measure of
the code's own cost), each the median of REPEATS samples or more; the samples are taken
in REPEATS rounds over all settings (settings under CHEAP_CPU run CHEAP_PER_ROUND times
per round), after a warm-up run per setting that also gives the error, so that a burst
of load does not hit all samples of one setting. Also: the number of accepted steps and
of right-hand-side evaluations (nfev).

A setting whose run the default stiffness test stops ("problem appears stiff", status
-2; it happens for n >= 2 at loose tolerances) is measured with stiffness_check=False and
marked S; runs are capped at MAX_STEPS steps (a capped run counts as failed).

Outcome: every setting is also run over T_OUTCOME = 30 s with ``stop_on_settle=True``:
the well it is trapped in (-1 / +1; 0 = not trapped by 30 s), the settle time and the
number of crossings of the unstable equilibrium. A slice of initial conditions
q_1(0) = -1 + d (``simulate_many``) shows how far the paper's initial condition is from
the nearest basin boundary.

The three accuracy levels proposed for ``Model(accuracy=...)`` are LEVELS below; the
script reports their measured cost, error and outcome for every n and checks which
measured settings would be cheaper at the same error (the Pareto front).

Outputs: markdown tables on stdout; docs/img/dyn_pareto.png (error vs CPU time),
docs/img/dyn_nodes.png (error vs N), docs/img/dyn_rtol.png (error and nfev vs rtol),
docs/img/dyn_modes.png (q_1(t) for n = 1..4 and the truncation differences).

Run:  .venv/bin/python benchmarks/bench_accuracy_dynamics.py [--repeat 5] [--no-plots]
(about 3 minutes on the shared 2-CPU machine of docs/accuracy-dynamics.md).
"""
from __future__ import annotations

import argparse
import math
import os
import platform
import statistics
import sys
import time
import warnings
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from rotpend import dynamics as dy
from rotpend import paper_model

NODES = (2, 4, 6, 8, 12, 16, 24, 32, 64, 128)
RTOLS = (1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12)
METHODS = ("DOP853", "RK45")
FORMS = ("multiplier", "embedded")
MODES = (1, 2, 3, 4)
NODES_RTOL = 1e-10       # rtol of the N sweep
RTOL_NODES = 16          # N of the rtol sweep
ATOL_RATIO = 1e-2        # atol = ATOL_RATIO * rtol
ATOLS = (1e-6, 1e-8, 1e-10, 1e-12, 1e-14)   # atol table at rtol 1e-8
THETA = math.radians(1.0)
T_END = 10.0
T_OUTCOME = 30.0
GRID = np.linspace(0.0, T_END, 1001)
REF = {"nodes": 128, "rtol": 1e-12, "atol": 1e-14, "method": "DOP853",
       "formulation": "multiplier"}
REPEATS = 5
CHEAP_PER_ROUND = 3      # settings cheaper than CHEAP_CPU run up to 3 times per round
CHEAP_CPU = 0.03         # s
FIXED_ROUNDS = 25        # rounds of the fixed-cost table
MAX_STEPS = 25_000       # step cap of the sweep runs (the costliest success: 17e3)
#: extra settings for n = 1..4 (DOP853, multiplier) from which the levels were chosen
CANDIDATES = ((8, 1e-5), (8, 1e-6), (12, 1e-5), (12, 1e-6), (12, 1e-7), (16, 1e-7),
              (24, 1e-10), (24, 1e-11), (32, 1e-10), (32, 1e-11))
IC_SLICE = np.linspace(-0.25, 0.25, 501)   # q_1(0) = -1 + d for the basin slice
IMG = Path(__file__).resolve().parent.parent / "docs" / "img"

#: proposed accuracy levels (chosen from the measurements; see docs/accuracy-dynamics.md)
LEVELS = {
    "fast": {"nodes": 12, "rtol": 1e-6, "method": "DOP853", "formulation": "multiplier"},
    "default": {"nodes": 16, "rtol": 1e-8, "method": "DOP853", "formulation": "multiplier"},
    "fine": {"nodes": 32, "rtol": 1e-11, "method": "DOP853", "formulation": "multiplier"},
}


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


# ----------------------------------------------------------------------------------
# runs
# ----------------------------------------------------------------------------------
_MODELS = {}


def model(n, N):
    key = (n, N)
    if key not in _MODELS:
        with warnings.catch_warnings():
            # N = 2: "fewer than 4 nodes ... equilibria can be qualitatively wrong"
            # (AccuracyWarning); measured here on purpose
            warnings.simplefilter("ignore")
            m = paper_model(nodes=N, modes=n)
        _MODELS[key] = m
    return _MODELS[key]


def q0_of(n, d=0.0):
    q0 = np.zeros(n)
    q0[0] = -1.0 + d
    return q0


def sim(n, N, rtol, atol, method, formulation, t_end=T_END, **kw):
    kw.setdefault("max_steps", MAX_STEPS)
    return model(n, N).simulate(t_end, q0_of(n), 0.0, theta=THETA, rtol=rtol, atol=atol,
                                method=method, formulation=formulation, **kw)


def is_stiff_abort(s):
    return s.status < 0 and "stiff" in s.message


class Runner:
    """Measures each setting once (memoised on (n, N, rtol, atol, method, form))."""

    def __init__(self, repeat):
        self.repeat = repeat
        self.refs = {}
        self.rows = {}

    def ref(self, n):
        if n not in self.refs:
            t0 = time.perf_counter()
            r = sim(n, REF["nodes"], REF["rtol"], REF["atol"], REF["method"],
                    REF["formulation"], t_eval=GRID, max_steps=1_000_000)
            if is_stiff_abort(r):
                r = sim(n, REF["nodes"], REF["rtol"], REF["atol"], REF["method"],
                        REF["formulation"], t_eval=GRID, max_steps=1_000_000,
                        stiffness_check=False)
            if not r.success:
                raise RuntimeError(f"reference n = {n} failed: {r.message}")
            o = sim(n, REF["nodes"], REF["rtol"], REF["atol"], REF["method"],
                    REF["formulation"], t_end=T_OUTCOME, stop_on_settle=True,
                    max_steps=1_000_000, stiffness_check=False)
            self.refs[n] = {"q": r.q, "t": time.perf_counter() - t0, "nfev": r.nfev,
                            "well": o.settled_well, "t_settle": o.t_settle,
                            "nsw": len(o.switches), "sim": r}
        return self.refs[n]

    def run(self, n, N, rtol, method="DOP853", formulation="multiplier", atol=None):
        atol = ATOL_RATIO * rtol if atol is None else atol
        key = (n, N, rtol, atol, method, formulation)
        if key in self.rows:
            return self.rows[key]
        ref = self.ref(n)
        kw = {"t_eval": GRID}
        c0 = time.process_time()
        s = sim(n, N, rtol, atol, method, formulation, **kw)      # warm-up + accuracy
        stiff = is_stiff_abort(s)
        if stiff:
            # the default stiffness test stops the run ("problem appears stiff"): measured
            # with the test off (the column marks it)
            kw["stiffness_check"] = False
            c0 = time.process_time()
            s = sim(n, N, rtol, atol, method, formulation, **kw)
        c_warm = time.process_time() - c0
        if s.success:
            err = float(np.max(np.abs(s.q[:, 0] - ref["q"][:, 0])))
        else:
            err = math.inf
        walls, cpus = [], []
        if not s.success:
            # a failed setting is timed once, here
            c0 = time.process_time()
            t0 = time.perf_counter()
            sim(n, N, rtol, atol, method, formulation, **kw)
            walls.append(time.perf_counter() - t0)
            cpus.append(time.process_time() - c0)
        # timed later, in rounds over all settings (time_all); cheap settings several
        # times per round (the warm-up may include compilation: errs towards fewer)
        per_round = max(1, min(CHEAP_PER_ROUND, int(CHEAP_CPU / max(c_warm, 1e-4))))
        ev = dy._fixed_hub_events(model(n, N), THETA) is not None
        if ev:
            o = sim(n, N, rtol, atol, method, formulation, t_end=T_OUTCOME,
                    stop_on_settle=True, stiffness_check=False)
            well = int(o.settled_well)
        else:
            # Model.equilibria finds no unstable equilibrium (too few nodes): no events;
            # the side of the reference's unstable equilibrium at 30 s instead
            o = sim(n, N, rtol, atol, method, formulation, t_end=T_OUTCOME,
                    stiffness_check=False)
            q1u = ref["sim"].unstable_equilibrium.q[0]
            well = 1 if o.q[-1, 0] > q1u else -1
        row = {"n": n, "N": N, "rtol": rtol, "atol": atol, "method": method,
               "form": formulation, "err": err, "wall": math.nan, "cpu": math.nan,
               "walls": walls, "cpus": cpus, "kw": kw, "per_round": per_round,
               "steps": int(s.nsteps) if s.nsteps is not None else -1,
               "nfev": int(s.nfev), "ok": bool(s.success), "stiff": stiff,
               "msg": s.message if not s.success else "",
               "well": well, "t_settle": o.t_settle,
               "nsw": len(o.switches) if ev else -1,
               "events": ev, "same": (well == ref["well"])}
        self.rows[key] = row
        return row

    def time_all(self):
        """Warm timings of every setting: ``repeat`` rounds, each running every setting
        once (cheap ones ``per_round`` times), so that the samples of each setting are
        spread over the whole run and a burst of load on the shared machine does not
        hit all samples of one setting; then the medians."""
        todo = [r for r in self.rows.values() if r["ok"] and not r["walls"]]
        for _ in range(self.repeat):
            for r in todo:
                for _ in range(r["per_round"]):
                    c0 = time.process_time()
                    t0 = time.perf_counter()
                    sim(r["n"], r["N"], r["rtol"], r["atol"], r["method"], r["form"],
                        **r["kw"])
                    r["walls"].append(time.perf_counter() - t0)
                    r["cpus"].append(time.process_time() - c0)
        for r in self.rows.values():
            r["wall"] = statistics.median(r["walls"])
            r["cpu"] = statistics.median(r["cpus"])


def pareto(rows, key="cpu"):
    """Rows not dominated in (cost, error): sorted by cost, each with a smaller error
    than every cheaper one."""
    out = []
    best = math.inf
    for r in sorted(rows, key=lambda r: (r[key], r["err"])):
        if r["err"] < best:
            out.append(r)
            best = r["err"]
    return out


# ----------------------------------------------------------------------------------
# printing
# ----------------------------------------------------------------------------------
def fmt_ts(t):
    return "-" if t is None else f"{t:.3f}"


def well_str(w):
    return {-1: "-1", 1: "+1", 0: "none"}[w]


HEAD = ("| n | N | rtol | method | form | error | wall ms | CPU ms | steps | nfev | well "
        "| t_settle s | switches |")
SEP = "|--:|--:|--:|:--|:--|--:|--:|--:|--:|--:|:-:|--:|--:|"


def line(r, front=()):
    mark = (" S" if r.get("stiff") else "") + (" *" if any(r is f for f in front) else "")
    if not r["ok"]:
        mark += " (" + ("max_steps" if "steps" in r["msg"] else r["msg"][:30]) + ")"
    w = well_str(r["well"]) + ("" if r.get("events", True) else "?")
    nsw = r["nsw"] if r["nsw"] >= 0 else "-"
    return (f"| {r['n']} | {r['N']} | {r['rtol']:.0e} | {r['method']} | "
            f"{r['form'][:4]} | {r['err']:.2e}{mark} | {r['wall'] * 1e3:.2f} | "
            f"{r['cpu'] * 1e3:.2f} | {r['steps']} | {r['nfev']} | {w} | "
            f"{fmt_ts(r['t_settle'])} | {nsw} |")


def table(title, rows, front=()):
    print()
    print(f"### {title}")
    print()
    print(HEAD)
    print(SEP)
    for r in rows:
        print(line(r, front))


# ----------------------------------------------------------------------------------
# plots
# ----------------------------------------------------------------------------------
COLORS = {("DOP853", "multiplier"): "C0", ("DOP853", "embedded"): "C1",
          ("RK45", "multiplier"): "C2", ("RK45", "embedded"): "C3"}
LEVEL_STYLE = {"fast": ("v", "C4"), "default": ("D", "k"), "fine": ("^", "C5")}


def plots(R, levels, modes_diff):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    IMG.mkdir(parents=True, exist_ok=True)
    floor = 1e-13

    def ce(v):
        return max(v, floor)

    # ---- Pareto: error vs CPU time ----------------------------------------------
    from matplotlib.ticker import FuncFormatter, LogLocator

    def xaxis_ms(ax):
        ax.xaxis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
        ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
        ax.xaxis.set_minor_formatter(FuncFormatter(lambda v, _: ""))

    fig, axs = plt.subplots(1, 2, figsize=(14, 7.2))
    ax = axs[0]
    n1 = [r for r in R.rows.values() if r["n"] == 1 and r["atol"] == ATOL_RATIO * r["rtol"]]
    for (meth, form), c in COLORS.items():
        rs = sorted([r for r in n1 if r["method"] == meth and r["form"] == form
                     and r["N"] == RTOL_NODES], key=lambda r: -r["rtol"])
        ax.plot([r["cpu"] * 1e3 for r in rs], [ce(r["err"]) for r in rs], "o-", color=c,
                ms=5, label=f"{meth} {form}: N = {RTOL_NODES}, rtol 1e-4 .. 1e-12")
        rs = sorted([r for r in n1 if r["method"] == meth and r["form"] == form
                     and r["rtol"] == NODES_RTOL and r["N"] != RTOL_NODES],
                    key=lambda r: r["N"])
        ax.plot([r["cpu"] * 1e3 for r in rs], [ce(r["err"]) for r in rs], "s", color=c,
                ms=5, mfc="none", alpha=0.8,
                label=f"{meth} {form}: rtol {NODES_RTOL:.0e}, N = 2 .. 128")
    fr = pareto(n1)
    ax.step([r["cpu"] * 1e3 for r in fr], [ce(r["err"]) for r in fr], where="post",
            color="0.3", lw=3, alpha=0.3, label="Pareto front (all 1-mode settings)")
    offs = {"fast": (-58, -22), "default": (14, -4), "fine": (14, -4)}
    for name, r in levels[1].items():
        mk, c = LEVEL_STYLE[name]
        ax.plot(r["cpu"] * 1e3, ce(r["err"]), mk, color=c, ms=15, mfc="none", mew=2.4)
        ax.annotate(f"{name}: N {r['N']}, rtol {r['rtol']:.0e}", (r["cpu"] * 1e3,
                    ce(r["err"])), textcoords="offset points", xytext=offs[name],
                    fontsize=10, fontweight="bold", color=c,
                    bbox={"boxstyle": "round,pad=0.2", "fc": "white", "ec": c,
                          "alpha": 0.9})
    ax.set_title("1 mode: every measured setting (x: median CPU time of one call)")
    ax.set_ylabel("error: max |q_1 - q_1,ref| over 1001 points")
    ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.11), ncol=2,
              frameon=False)

    ax = axs[1]
    for n, c in zip(MODES, ("C0", "C1", "C2", "C3")):
        rs = [r for r in R.rows.values()
              if r["n"] == n and r["atol"] == ATOL_RATIO * r["rtol"]]
        rsw = sorted([r for r in rs if r["method"] == "DOP853" and r["form"] == "multiplier"
                      and r["N"] == RTOL_NODES], key=lambda r: -r["rtol"])
        ax.plot([r["cpu"] * 1e3 for r in rsw], [ce(r["err"]) for r in rsw], "o-", color=c,
                ms=4, lw=1.2,
                label=f"n = {n}: DOP853 mult., N = {RTOL_NODES}, rtol 1e-4 .. 1e-12")
        fr = pareto(rs)
        ax.step([r["cpu"] * 1e3 for r in fr], [ce(r["err"]) for r in fr], where="post",
                color=c, lw=1.4, ls="--", alpha=0.8,
                label=f"n = {n}: Pareto front of all its settings")
        for name, r in levels[n].items():
            mk, cc = LEVEL_STYLE[name]
            ax.plot(r["cpu"] * 1e3, ce(r["err"]), mk, color=c, ms=13, mfc="none", mew=2.2)
    for name, (mk, cc) in LEVEL_STYLE.items():
        ax.plot([], [], mk, color="0.2", ms=8, mfc="none", mew=1.8, label=f"level {name!r}")
    ax.set_title("n = 1 .. 4 modes, each against its own reference\n"
                 "(large markers: the levels; not stopped by the stiffness test)",
                 fontsize=10.5)
    ax.set_ylabel("error: max |q_1 - q_1,ref(n)| over 1001 points")
    ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.11), ncol=2,
              frameon=False)
    for ax in axs:
        ax.set_xscale("log")
        ax.set_yscale("log")
        xaxis_ms(ax)
        ax.set_xlabel("CPU time per simulate() call [ms] (10 s, t_eval = 1001 points)")
        ax.grid(True, which="major", alpha=0.4)
        ax.grid(True, which="minor", alpha=0.12)
    fig.suptitle(f"Dynamics, paper case (hub locked at 1 deg, q_1(0) = -1, 10 s): error vs "
                 f"cost; atol = {ATOL_RATIO:g} rtol; errors below {floor:g} drawn at "
                 f"{floor:g}", fontsize=11)
    fig.tight_layout()
    fig.savefig(IMG / "dyn_pareto.png", dpi=110)
    plt.close(fig)

    # ---- error vs N -------------------------------------------------------------
    fig, axs = plt.subplots(1, 2, figsize=(12, 4.8))
    ax = axs[0]
    for (meth, form), c in COLORS.items():
        rs = sorted([r for r in n1 if r["method"] == meth and r["form"] == form
                     and r["rtol"] == NODES_RTOL], key=lambda r: r["N"])
        ax.plot([r["N"] for r in rs], [ce(r["err"]) for r in rs], "o-", color=c, ms=5,
                label=f"{meth} {form}")
    ax.set_title(f"1 mode, rtol {NODES_RTOL:.0e}")
    ax = axs[1]
    for n, c in zip(MODES, ("C0", "C1", "C2", "C3")):
        rs = sorted([r for r in R.rows.values() if r["n"] == n and r["method"] == "DOP853"
                     and r["form"] == "multiplier" and r["rtol"] == NODES_RTOL],
                    key=lambda r: r["N"])
        ax.plot([r["N"] for r in rs], [ce(r["err"]) for r in rs], "o-", color=c, ms=5,
                label=f"n = {n}")
    ax.set_title(f"n modes, DOP853 multiplier, rtol {NODES_RTOL:.0e}")
    for ax in axs:
        ax.set_xscale("log", base=2)
        ax.set_yscale("log")
        ax.set_xticks(NODES)
        ax.set_xticklabels([str(v) for v in NODES])
        ax.set_xlabel("Gauss-Legendre nodes N")
        ax.set_ylabel("max |q_1 - q_1,ref|")
        ax.grid(True, which="major", alpha=0.4)
        ax.legend(fontsize=9)
    fig.suptitle("Error vs quadrature nodes (reference N = 128, rtol 1e-12)", fontsize=11)
    fig.tight_layout()
    fig.savefig(IMG / "dyn_nodes.png", dpi=110)
    plt.close(fig)

    # ---- error and nfev vs rtol -------------------------------------------------
    fig, axs = plt.subplots(1, 3, figsize=(16, 4.8))
    for (meth, form), c in COLORS.items():
        rs = sorted([r for r in n1 if r["method"] == meth and r["form"] == form
                     and r["N"] == RTOL_NODES], key=lambda r: -r["rtol"])
        axs[0].plot([r["rtol"] for r in rs], [ce(r["err"]) for r in rs], "o-", color=c,
                    ms=5, label=f"{meth} {form}")
        axs[1].plot([r["rtol"] for r in rs], [r["nfev"] for r in rs], "o-", color=c, ms=5,
                    label=f"{meth} {form}")
    rr = np.array(RTOLS)
    axs[0].plot(rr, rr, "k:", lw=1, label="error = rtol")
    axs[0].set_title(f"1 mode, N = {RTOL_NODES}: error")
    axs[1].set_title(f"1 mode, N = {RTOL_NODES}: right-hand-side evaluations")
    axs[1].set_ylabel("nfev")
    for n, c in zip(MODES, ("C0", "C1", "C2", "C3")):
        rs = sorted([r for r in R.rows.values() if r["n"] == n and r["method"] == "DOP853"
                     and r["form"] == "multiplier" and r["N"] == RTOL_NODES
                     and r["atol"] == ATOL_RATIO * r["rtol"]], key=lambda r: -r["rtol"])
        axs[2].plot([r["rtol"] for r in rs], [ce(r["err"]) for r in rs], "o-", color=c,
                    ms=5, label=f"n = {n}")
    axs[2].plot(rr, rr, "k:", lw=1, label="error = rtol")
    axs[2].set_title(f"n modes, DOP853 multiplier, N = {RTOL_NODES}: error\n"
                     f"(n >= 2: floor = quadrature error of N = {RTOL_NODES})", fontsize=10)
    for ax in axs:
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.invert_xaxis()
        ax.set_xlabel(f"rtol (atol = {ATOL_RATIO:g} rtol)")
        ax.grid(True, which="major", alpha=0.4)
        ax.legend(fontsize=8.5)
    axs[0].set_ylabel("max |q_1 - q_1,ref|")
    axs[2].set_ylabel("max |q_1 - q_1,ref(n)|")
    fig.suptitle("Error and cost vs rtol (reference N = 128, rtol 1e-12)", fontsize=11)
    fig.tight_layout()
    fig.savefig(IMG / "dyn_rtol.png", dpi=110)
    plt.close(fig)

    # ---- modes: q_1(t) and the truncation differences ----------------------------
    fig, axs = plt.subplots(2, 1, figsize=(11, 7), sharex=True)
    for n, c in zip(MODES, ("C0", "C1", "C2", "C3")):
        axs[0].plot(GRID, R.ref(n)["q"][:, 0], color=c, lw=1.3, label=f"n = {n}")
    u1 = R.ref(1)["sim"].unstable_equilibrium.q[0] if hasattr(
        R.ref(1)["sim"], "unstable_equilibrium") else None
    if u1 is not None:
        axs[0].axhline(u1, color="k", lw=0.8, ls=":", label="unstable equilibrium (q_1)")
    for n, ls in ((1, "--"), (MODES[-1], "-.")):
        for e in model(n, REF["nodes"]).equilibria(THETA):
            if e.stable:
                axs[0].axhline(e.q[0], color="C0" if n == 1 else "C3", lw=0.8, ls=ls,
                               alpha=0.6)
    axs[0].plot([], [], "k--", lw=0.8, alpha=0.6, label="stable wells, n = 1")
    axs[0].plot([], [], "k-.", lw=0.8, alpha=0.6, label=f"stable wells, n = {MODES[-1]}")
    axs[0].set_ylim(-1.8, 2.1)
    axs[0].set_ylabel("q_1(t), reference settings")
    axs[0].legend(fontsize=9, ncol=4, loc="upper left")
    axs[0].grid(True, alpha=0.4)
    for n, c in zip(MODES[1:], ("C1", "C2", "C3")):
        axs[1].semilogy(GRID, np.maximum(modes_diff[n], 1e-16), color=c, lw=1.1,
                        label=f"|q_1(n = {n}) - q_1(n = 1)|")
    for n, c in zip(MODES[1:-1], ("C1", "C2")):
        axs[1].semilogy(GRID, np.maximum(np.abs(R.ref(n)["q"][:, 0]
                                                - R.ref(MODES[-1])["q"][:, 0]), 1e-16),
                        color=c, lw=0.9, ls="--",
                        label=f"|q_1(n = {n}) - q_1(n = {MODES[-1]})|")
    axs[1].set_ylim(1e-6, 10)
    axs[1].set_xlabel("t [s]")
    axs[1].set_ylabel("model error of the truncation")
    axs[1].legend(fontsize=8.5, ncol=2, loc="lower right")
    axs[1].grid(True, alpha=0.4)
    fig.suptitle("q_1(t) of the paper case with n = 1..4 buckling modes (N = 128, "
                 "rtol 1e-12)", fontsize=11)
    fig.tight_layout()
    fig.savefig(IMG / "dyn_modes.png", dpi=110)
    plt.close(fig)


# ----------------------------------------------------------------------------------
def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeat", type=int, default=REPEATS, help="timed runs per setting")
    ap.add_argument("--no-plots", action="store_true")
    args = ap.parse_args(argv)
    if args.repeat < 1:
        ap.error("--repeat must be >= 1")
    t_start = time.perf_counter()
    c_start = time.process_time()
    print("machine:", machine())
    print(f"case: paper_model(nodes=N, modes=n), hub locked at 1 deg, q(0) = (-1, 0, ..), "
          f"q_dot(0) = 0, t_end = {T_END:g} s, error = max |q_1 - q_1,ref| over "
          f"{GRID.size} points; reference N = {REF['nodes']}, rtol {REF['rtol']:g}, atol "
          f"{REF['atol']:g}, {REF['method']}, {REF['formulation']}; atol = "
          f"{ATOL_RATIO:g} rtol; times: medians of >= {args.repeat} warm runs taken in "
          f"{args.repeat} rounds over all settings ({CHEAP_PER_ROUND} per round when a run "
          f"takes < {CHEAP_CPU * 1e3:g} ms)")
    R = Runner(args.repeat)

    # ---- references ----------------------------------------------------------------
    print()
    print("### References (N = 128, rtol 1e-12, atol 1e-14, DOP853, multiplier)")
    print()
    print("| n | wall s (one run + 30-s outcome run) | nfev | well | t_settle s | switches "
          "| vs embedded ref | vs rtol 1e-13 | vs N = 64 |")
    print("|--:|--:|--:|:-:|--:|--:|--:|--:|--:|")
    for n in MODES:
        ref = R.ref(n)
        chk = ["-", "-", "-"]
        if n <= 3:
            e = sim(n, REF["nodes"], REF["rtol"], REF["atol"], "DOP853", "embedded",
                    t_eval=GRID)
            chk[0] = f"{np.max(np.abs(e.q[:, 0] - ref['q'][:, 0])):.1e}"
        if n == 1:
            e = sim(n, REF["nodes"], 1e-13, 1e-15, "DOP853", "multiplier", t_eval=GRID)
            chk[1] = f"{np.max(np.abs(e.q[:, 0] - ref['q'][:, 0])):.1e}"
            e = sim(n, 64, REF["rtol"], REF["atol"], "DOP853", "multiplier", t_eval=GRID)
            chk[2] = f"{np.max(np.abs(e.q[:, 0] - ref['q'][:, 0])):.1e}"
        print(f"| {n} | {ref['t']:.2f} | {ref['nfev']} | {well_str(ref['well'])} | "
              f"{fmt_ts(ref['t_settle'])} | {ref['nsw']} | {chk[0]} | {chk[1]} | {chk[2]} |")
    sys.stdout.flush()

    # ---- sweeps ----------------------------------------------------------------------
    for n in MODES:
        for meth in METHODS:
            for form in FORMS:
                for N in NODES:
                    if n == 1 or (meth, form) == ("DOP853", "multiplier"):
                        R.run(n, N, NODES_RTOL, meth, form)
                for rt in RTOLS:
                    # n >= 2: RK45 is far off the front at tight tolerances (and costly),
                    # RK45 embedded everywhere
                    if n == 1 or meth == "DOP853" or (form == "multiplier" and rt >= 1e-10):
                        R.run(n, RTOL_NODES, rt, meth, form)
        for N, rt in CANDIDATES:
            R.run(n, N, rt)
        for lv in LEVELS.values():
            R.run(n, lv["nodes"], lv["rtol"], lv["method"], lv["formulation"])
        print(f"[n = {n} done after {time.perf_counter() - t_start:.0f} s]",
              file=sys.stderr, flush=True)
    for at in ATOLS:
        R.run(1, RTOL_NODES, 1e-8, "DOP853", "multiplier", atol=at)
    t_acc = time.perf_counter()
    R.time_all()
    print(f"[timing rounds: {time.perf_counter() - t_acc:.0f} s]", file=sys.stderr,
          flush=True)

    std = [r for r in R.rows.values() if r["atol"] == ATOL_RATIO * r["rtol"]]
    fronts = {n: pareto([r for r in std if r["n"] == n]) for n in MODES}
    for n in MODES:
        rows = [r for r in std if r["n"] == n]
        nsw = sorted([r for r in rows if r["rtol"] == NODES_RTOL],
                     key=lambda r: (r["method"], r["form"] != "multiplier", r["N"]))
        table(f"n = {n}: nodes sweep, rtol {NODES_RTOL:.0e}", nsw, fronts[n])
        rsw = sorted([r for r in rows if r["N"] == RTOL_NODES],
                     key=lambda r: (r["method"], r["form"] != "multiplier", -r["rtol"]))
        table(f"n = {n}: rtol sweep, N = {RTOL_NODES}", rsw, fronts[n])
    print()
    print("(* = on the Pareto front of CPU time vs error over all settings of that n; "
          "S = the default stiffness test stops this run at t ~ 0.4..5 s ('problem appears "
          "stiff', status -2): measured with stiffness_check=False; "
          "well '?': Model.equilibria found no unstable equilibrium at this N, so no "
          "events: the side of the reference's unstable equilibrium at 30 s)")

    print()
    print(f"### atol at rtol 1e-8 (n = 1, N = {RTOL_NODES}, DOP853, multiplier)")
    print()
    print("| atol | error | wall ms | CPU ms | steps | nfev |")
    print("|--:|--:|--:|--:|--:|--:|")
    for r in sorted([r for r in R.rows.values() if r["n"] == 1 and r["rtol"] == 1e-8
                     and r["N"] == RTOL_NODES and r["method"] == "DOP853"
                     and r["form"] == "multiplier"], key=lambda r: -r["atol"]):
        print(f"| {r['atol']:.0e} | {r['err']:.2e} | {r['wall'] * 1e3:.2f} | "
              f"{r['cpu'] * 1e3:.2f} | {r['steps']} | {r['nfev']} |")

    # ---- level candidates ----------------------------------------------------------
    cand = set(CANDIDATES) | {(lv["nodes"], lv["rtol"]) for lv in LEVELS.values()}
    for n in MODES:
        table(f"n = {n}: candidate levels (DOP853, multiplier)",
              sorted([r for r in std if r["n"] == n and r["method"] == "DOP853"
                      and r["form"] == "multiplier" and (r["N"], r["rtol"]) in cand],
                     key=lambda r: (-r["err"], r["cpu"])), fronts[n])

    # ---- where the time goes (n = 1, default level) ------------------------------------
    lv = LEVELS["default"]
    print()
    print(f"### Fixed cost of one call (n = 1, N = {lv['nodes']}, rtol {lv['rtol']:.0e}, "
          f"{lv['method']}, {lv['formulation']})")
    print()
    print("| call | wall ms | CPU ms | returned points |")
    print("|:--|--:|--:|--:|")
    base = {"n": 1, "N": lv["nodes"], "rtol": lv["rtol"], "atol": ATOL_RATIO * lv["rtol"],
            "method": lv["method"], "formulation": lv["formulation"]}
    variants = (("t_eval = 1001-point grid (as in the tables)", {"t_eval": GRID}),
                ("step points only (no t_eval)", {}),
                ("step points, dense_output=False", {"dense_output": False}),
                ("t_eval grid, detect_switch=False",
                 {"t_eval": GRID, "detect_switch": False}))
    samples = {label: ([], []) for label, _ in variants}
    npts = {}
    for label, kw in variants:
        npts[label] = len(sim(**base, **kw).t)                 # warm-up
    for _ in range(FIXED_ROUNDS):   # interleaved, as the main timings
        for label, kw in variants:
            c0 = time.process_time()
            t0 = time.perf_counter()
            sim(**base, **kw)
            samples[label][0].append(time.perf_counter() - t0)
            samples[label][1].append(time.process_time() - c0)
    for label, _ in variants:
        w, c = samples[label]
        print(f"| {label} | {statistics.median(w) * 1e3:.2f} | "
              f"{statistics.median(c) * 1e3:.2f} | {npts[label]} |")
    print(f"(medians of {FIXED_ROUNDS} interleaved rounds)")

    # ---- the stiffness test on n = 4 -----------------------------------------------------
    print()
    print("### n = 4, N = 16, rtol 1e-6: the stiffness test, and the implicit methods "
          "(one run each)")
    print()
    print("| method | formulation | stiffness_check | status | t reached s | error | wall s "
          "| CPU s | nfev | njev | nlu |")
    print("|:--|:--|:--|--:|--:|--:|--:|--:|--:|--:|--:|")
    for meth, form, chk in (("DOP853", "multiplier", None), ("DOP853", "multiplier", False),
                            ("scipy-Radau", "embedded", None),
                            ("scipy-BDF", "embedded", None)):
        kw = {"t_eval": GRID}
        if chk is not None:
            kw["stiffness_check"] = chk
        c0 = time.process_time()
        t0 = time.perf_counter()
        o = sim(4, RTOL_NODES, 1e-6, 1e-8, meth, form, **kw)
        w, c = time.perf_counter() - t0, time.process_time() - c0
        err = (np.max(np.abs(o.q[:, 0] - R.ref(4)["q"][:, 0])) if o.success
               else math.nan)
        print(f"| {meth} | {form} | {'default (on)' if chk is None else chk} | {o.status} | "
              f"{o.t[-1]:.2f} | {err:.2e} | {w:.2f} | {c:.2f} | {o.nfev} | {o.njev} | "
              f"{o.nlu} |")

    # ---- compact tables (the ones in docs/accuracy-dynamics.md) ----------------------
    def cell(r, nfev=False):
        if r is None:
            return "-"
        e = "fail" if not r["ok"] else f"{r['err']:.1e}"
        e += " S" if r["stiff"] else ""
        return f"{e} / {r['cpu'] * 1e3:.1f}" + (f" / {r['nfev']}" if nfev else "")

    def get(n, N, rt, meth="DOP853", form="multiplier"):
        return R.rows.get((n, N, rt, ATOL_RATIO * rt, meth, form))

    combos = [(m, f) for m in METHODS for f in FORMS]
    print()
    print(f"### Compact: n = 1, rtol {NODES_RTOL:.0e}, error / CPU ms per call")
    print()
    print("| N | " + " | ".join(f"{m} {f}" for m, f in combos) + " |")
    print("|--:|" + "--:|" * len(combos))
    for N in NODES:
        print(f"| {N} | " + " | ".join(cell(get(1, N, NODES_RTOL, m, f)) for m, f in combos)
              + " |")
    print()
    print(f"### Compact: n = 1, N = {RTOL_NODES}, error / CPU ms per call / nfev")
    print()
    print("| rtol | " + " | ".join(f"{m} {f}" for m, f in combos) + " |")
    print("|--:|" + "--:|" * len(combos))
    for rt in RTOLS:
        print(f"| {rt:.0e} | " + " | ".join(cell(get(1, RTOL_NODES, rt, m, f), True)
                                           for m, f in combos) + " |")
    print()
    print(f"### Compact: n modes, DOP853 multiplier, rtol {NODES_RTOL:.0e}: error / CPU ms")
    print()
    print("| N | " + " | ".join(f"n = {n}" for n in MODES) + " |")
    print("|--:|" + "--:|" * len(MODES))
    for N in NODES:
        print(f"| {N} | " + " | ".join(cell(get(n, N, NODES_RTOL)) for n in MODES) + " |")
    print()
    print(f"### Compact: n modes, DOP853 multiplier, N = {RTOL_NODES}: error / CPU ms / nfev")
    print()
    print("| rtol | " + " | ".join(f"n = {n}" for n in MODES) + " |")
    print("|--:|" + "--:|" * len(MODES))
    for rt in RTOLS:
        print(f"| {rt:.0e} | " + " | ".join(cell(get(n, RTOL_NODES, rt), True) for n in MODES)
              + " |")
    print()
    print(f"### Compact: n modes, N = {RTOL_NODES}, rtol 1e-6 / 1e-8 / 1e-10: the other "
          "methods and formulations, error / CPU ms")
    print()
    print("| n | rtol | " + " | ".join(f"{m} {f}" for m, f in combos) + " |")
    print("|--:|--:|" + "--:|" * len(combos))
    for n in MODES[1:]:
        for rt in (1e-6, 1e-8, 1e-10):
            print(f"| {n} | {rt:.0e} | " + " | ".join(cell(get(n, RTOL_NODES, rt, m, f))
                                                      for m, f in combos) + " |")
    print()
    print("(fail: the run did not finish (max_steps or step size underflow); S: stopped by "
          "the default stiffness test, measured with stiffness_check=False; - : not run)")

    # ---- Pareto fronts ----------------------------------------------------------------
    for n in MODES:
        table(f"Pareto front, n = {n} (CPU time vs error)", fronts[n])

    # ---- levels --------------------------------------------------------------------------
    levels = {}
    print()
    print("### Accuracy levels")
    print()
    print("| level | n | N | rtol | atol | method | form | error | wall ms | CPU ms | steps "
          "| nfev | well (ref) | t_settle s (ref) | cheapest measured setting with error "
          "<= this |")
    print("|:--|--:|--:|--:|--:|:--|:--|--:|--:|--:|--:|--:|:-:|--:|:--|")
    for n in MODES:
        levels[n] = {}
        ref = R.ref(n)
        for name, lv in LEVELS.items():
            r = R.run(n, lv["nodes"], lv["rtol"], lv["method"], lv["formulation"])
            levels[n][name] = r
            cands = [c for c in std if c["n"] == n and c["err"] <= r["err"]]
            best = min(cands, key=lambda c: c["cpu"])
            alt = ("this" if best is r else
                   f"N {best['N']}, {best['rtol']:.0e}, {best['method']} {best['form'][:4]}: "
                   f"{best['cpu'] * 1e3:.2f} ms, {best['err']:.1e}")
            print(f"| {name} | {n} | {lv['nodes']} | {lv['rtol']:.0e} | {r['atol']:.0e} | "
                  f"{lv['method']} | {lv['formulation'][:4]} | {r['err']:.2e}"
                  f"{' S' if r['stiff'] else ''} | "
                  f"{r['wall'] * 1e3:.2f} | {r['cpu'] * 1e3:.2f} | {r['steps']} | "
                  f"{r['nfev']} | {well_str(r['well'])} ({well_str(ref['well'])}) | "
                  f"{fmt_ts(r['t_settle'])} ({fmt_ts(ref['t_settle'])}) | {alt} |")

    # ---- outcome -------------------------------------------------------------------------
    print()
    print(f"### Outcome over {T_OUTCOME:g} s (stop_on_settle) across all measured settings")
    print()
    print("| n | ref well | ref t_settle s | settings | same well | other well | not settled "
          "| t_settle range (same well) | settings with another outcome |")
    print("|--:|:-:|--:|--:|--:|--:|--:|:--|:--|")
    for n in MODES:
        ref = R.ref(n)
        rows = [r for r in R.rows.values() if r["n"] == n]
        same = [r for r in rows if r["same"]]
        other = [r for r in rows if not r["same"] and r["well"] != 0]
        none = [r for r in rows if r["well"] == 0]
        ts = [r["t_settle"] for r in same if r["t_settle"] is not None]
        diff = "; ".join(f"N {r['N']} {r['rtol']:.0e} {r['method']} {r['form'][:4]} -> "
                         f"{well_str(r['well'])}" for r in other + none) or "-"
        print(f"| {n} | {well_str(ref['well'])} | {fmt_ts(ref['t_settle'])} | {len(rows)} | "
              f"{len(same)} | {len(other)} | {len(none)} | "
              f"{min(ts):.3f} .. {max(ts):.3f} | {diff} |")

    # ---- initial-condition slice ---------------------------------------------------------
    print()
    print(f"### Basin slice: q_1(0) = -1 + d, d = {IC_SLICE[0]:+g} .. {IC_SLICE[-1]:+g} "
          f"(step {IC_SLICE[1] - IC_SLICE[0]:g}), q_dot(0) = 0, {T_OUTCOME:g} s "
          "(simulate_many, stop_on_settle)")
    print()
    print("| n | level | wells -1 / +1 / none | failed runs | well at d = 0 | nearest boundary "
          "to d = 0 | boundaries (d, midpoints) | max shift vs fine | wall s |")
    print("|--:|:--|:--|--:|:-:|--:|:--|--:|--:|")
    for n in (1, 2):
        bounds = {}
        out = []
        for name in ("fine", "default", "fast"):
            lv = LEVELS[name]
            m = model(n, lv["nodes"])
            Q0 = np.zeros((IC_SLICE.size, n))
            Q0[:, 0] = -1.0 + IC_SLICE
            t0 = time.perf_counter()
            mr = m.simulate_many(T_OUTCOME, Q0, 0.0, theta=THETA, rtol=lv["rtol"],
                                 atol=ATOL_RATIO * lv["rtol"], method=lv["method"],
                                 formulation=lv["formulation"], stop_on_settle=True,
                                 stiffness_check=False)
            dt = time.perf_counter() - t0
            w = np.asarray(mr.settled_well)
            nfail = int(np.sum(np.asarray(mr.status) < 0))
            ch = np.nonzero(np.diff(w) != 0)[0]
            bd = 0.5 * (IC_SLICE[ch] + IC_SLICE[ch + 1])
            bounds[name] = bd
            w0 = int(w[np.argmin(np.abs(IC_SLICE))])
            near = f"{bd[np.argmin(np.abs(bd))]:+.4f}" if bd.size else "none"
            if name == "fine":
                shift = "-"
            elif bd.size == bounds["fine"].size:
                shift = (f"{np.max(np.abs(bd - bounds['fine'])):.4f}" if bd.size else "0")
            else:
                shift = f"{bd.size} vs {bounds['fine'].size} boundaries"
            out.append(f"| {n} | {name} | {np.sum(w == -1)} / {np.sum(w == 1)} / "
                       f"{np.sum(w == 0)} | {nfail} | {well_str(w0)} | {near} | "
                       + (", ".join(f"{v:+.4f}" for v in bd) if bd.size else "-")
                       + f" | {shift} | {dt:.2f} |")
        for ln in out[::-1]:
            print(ln)

    # ---- truncation ----------------------------------------------------------------------
    print()
    print("### Model error of the truncation (reference settings; q_1 over 0..10 s)")
    print()
    print("| n | max abs(q_1(n) - q_1(1)) | max abs(q_1(n) - q_1(4)) | the same vs n = 1, "
          "t <= 1 s | q_1(10 s) | well (30 s) | t_settle s | switches | stable equilibria q_1 |")
    print("|--:|--:|--:|--:|--:|:-:|--:|--:|:--|")
    modes_diff = {}
    for n in MODES:
        ref = R.ref(n)
        d1 = np.abs(ref["q"][:, 0] - R.ref(1)["q"][:, 0])
        d4 = np.abs(ref["q"][:, 0] - R.ref(MODES[-1])["q"][:, 0])
        modes_diff[n] = d1
        eqs = model(n, REF["nodes"]).equilibria(THETA)
        st = ", ".join(f"{e.q[0]:+.4f}" for e in eqs if e.stable)
        print(f"| {n} | {d1.max():.3e} | {d4.max():.3e} | {d1[GRID <= 1.0].max():.3e} | "
              f"{ref['q'][-1, 0]:+.5f} | {well_str(ref['well'])} | {fmt_ts(ref['t_settle'])} "
              f"| {ref['nsw']} | {st} |")

    if not args.no_plots:
        plots(R, levels, modes_diff)
        print()
        print("plots: " + ", ".join(str(IMG / f) for f in (
            "dyn_pareto.png", "dyn_nodes.png", "dyn_rtol.png", "dyn_modes.png")))
    print()
    print(f"total: {time.perf_counter() - t_start:.0f} s wall, "
          f"{time.process_time() - c_start:.0f} s CPU; {len(R.rows)} settings; "
          f"machine at the end: {machine().split('; ')[-1]}")
    return R


if __name__ == "__main__":
    main()
