"""The ``rotpend`` command line.

Subcommands (``rotpend COMMAND --help`` for each)::

    rotpend paper [--out DIR]             reproduce every result of the paper (figures, report)
    rotpend equilibria --theta DEG        equilibria at a hub angle (AMM and exact elastica)
    rotpend critical                      critical hub angle theta_0 (the saddle node)
    rotpend scurve                        the S-curve zeta_A vs theta, with the folds
    rotpend simulate                      time simulation (hub locked, prescribed or driven)
    rotpend linearize --theta DEG         linearisation at the equilibria of a hub angle
    rotpend calibrate --theta0 DEG        fit the strip thickness (or EI) to a critical angle
    rotpend sweep QUANTITY --grid K=V..   a quantity over a parameter grid (local or Dask)
    rotpend config [--dump]               the resolved configuration / the default TOML file

Angles on the command line are degrees; everything else is SI. Parameters default to the
paper preset (:mod:`rotpend.presets`), may come from a TOML file (``--config FILE``, see
``rotpend config --dump``) and from flags (``--M``, ``--L``, ``--R``, ``--EI`` or
``--thickness``/``--width``/``--E``/``--density``, ``--rho``, ``--c-q``, ...), flags
winning. Every command prints a readable table; ``--json`` prints JSON for scripts
instead (angles in keys ending ``_deg``, other numbers SI).

Errors are one line on stderr, ``rotpend: error: <what is wrong and what is allowed>``,
with exit status 2 for usage errors (bad flags, values, files, configurations) and 1 for
failures while computing; ``--debug`` also prints the traceback. ``main(argv)`` runs
in-process and returns the exit status.
"""
from __future__ import annotations

import argparse
import json
import math
import sys
import traceback
import warnings
from pathlib import Path

import numpy as np

from . import config as cfg

__all__ = ["main", "UsageError", "build_parser"]

PROG = "rotpend"


class UsageError(Exception):
    """Bad command-line usage or input (exit status 2)."""


class Failure(Exception):
    """A computation failed (exit status 1)."""


class _as_usage:
    """Context manager: a ValueError raised inside is the caller's input being rejected
    by the API (an argument check), so it becomes a UsageError (exit status 2).

    Elsewhere a ValueError raised while computing is a failure (exit status 1).
    """

    def __enter__(self):
        return self

    def __exit__(self, tp, exc, tb):
        if tp is not None and issubclass(tp, ValueError) and not issubclass(tp, UsageError):
            raise UsageError(str(exc)) from exc
        return False


class _Parser(argparse.ArgumentParser):
    """ArgumentParser whose errors become UsageError (one line, no usage dump)."""

    def error(self, message):
        raise UsageError(f"{message} (see '{self.prog} --help')")


# ----------------------------------------------------------------------------- arg types
def _finite(text):
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a number, got {text!r}") from None
    if not math.isfinite(v):
        raise argparse.ArgumentTypeError(f"must be a finite number, got {text!r}")
    return v


def _positive(text):
    v = _finite(text)
    if not v > 0:
        raise argparse.ArgumentTypeError(f"must be > 0, got {text!r}")
    return v


def _angle(text):
    v = _finite(text)
    if abs(v) > 180:
        raise argparse.ArgumentTypeError(f"must be a hub angle in [-180, 180] deg, got {text!r}")
    return v


def _int_range(lo, hi):
    def f(text):
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"must be an integer, got {text!r}") from None
        if not lo <= v <= hi:
            raise argparse.ArgumentTypeError(f"must be an integer in [{lo}, {hi}], got {v}")
        return v
    return f


def _vector(text):
    """A number or a comma-separated list of numbers."""
    parts = [s for s in text.split(",")]
    try:
        return [_finite(s.strip()) for s in parts]
    except argparse.ArgumentTypeError:
        raise argparse.ArgumentTypeError(
            f"must be a finite number or a comma-separated list of them, got {text!r}") from None


def _modes(text):
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be an integer, got {text!r}") from None
    if v not in cfg.STATIC_MODES:
        raise argparse.ArgumentTypeError(
            f"must be one of {', '.join(map(str, cfg.STATIC_MODES))} (modes with generated "
            f"kernels), got {v}")
    return v


# ----------------------------------------------------------------------------- parser
PARAM_FLAGS = [
    # flag, dest (config key), help
    ("--M", "M", "tip mass [kg] (paper: 0.04)"),
    ("--load-ratio", "load_ratio", "tip mass as M / M_cr instead of --M"),
    ("--L", "L", "beam length [m] (paper: 0.315)"),
    ("--R", "R", "hub radius [m] (paper: 0.03)"),
    ("--g", "g", "gravitational acceleration [m/s^2] (9.81)"),
    ("--EI", "EI", "bending stiffness [N m^2] (instead of the strip's E b t^3 / 12)"),
    ("--rho", "rho", "beam mass per length [kg/m] (instead of density b t)"),
    ("--thickness", "thickness", "strip thickness t [m] (preset: calibrated 0.464 mm)"),
    ("--width", "width", "strip width b [m] (preset: 12.7 mm, assumed)"),
    ("--E", "E", "Young's modulus [Pa] (paper: 130e9)"),
    ("--density", "density", "material density [kg/m^3] (paper: 8400)"),
    ("--J", "J", "hub inertia [kg m^2] (assumed 0)"),
    ("--c-q", "c_q", "modal damping in the q row [N m s] (paper: 0.000134)"),
    ("--c-theta", "c_theta", "hub damping [N m s/rad] (assumed 0)"),
]


def _common(dynamic=False, plot=True):
    p = _Parser(add_help=False, allow_abbrev=False)
    g = p.add_argument_group("output")
    g.add_argument("--json", action="store_true", help="print JSON instead of a table")
    g.add_argument("--quiet", "-q", action="store_true", help="no progress bars or notes")
    g.add_argument("--debug", action="store_true", help="show tracebacks on errors")
    if plot:
        g.add_argument("--plot", metavar="FILE", help="write a figure (PNG) to FILE")
    g = p.add_argument_group("parameters (SI units; default: the paper preset)")
    g.add_argument("--config", metavar="FILE",
                   help="TOML configuration file (see 'rotpend config --dump')")
    for flag, dest, help_ in PARAM_FLAGS:
        g.add_argument(flag, dest=f"p_{dest}", type=_finite, metavar="X", help=help_)
    g = p.add_argument_group("model")
    g.add_argument("--basis", choices=cfg.BASIS_NAMES, help="assumed-mode basis (buckling)")
    g.add_argument("--modes", type=_modes, metavar="N",
                   help="number of modes: " + ", ".join(map(str, cfg.STATIC_MODES))
                   + (f" (dynamics: {', '.join(map(str, cfg.DYNAMIC_MODES))})" if dynamic else "")
                   + " (1)")
    g.add_argument("--nodes", type=_int_range(1, 512), metavar="N",
                   help=f"Gauss-Legendre nodes, 1..512 ({cfg.DEFAULT_NODES})")
    g.add_argument("--beam-gravity", action=argparse.BooleanOptionalAction, default=None,
                   help="include the beam's own weight (off, as in the paper's appendix)")
    g.add_argument("--kbar", type=_finite, metavar="X", help='"loaded" basis: L sqrt(P/EI)')
    g.add_argument("--beta-L", dest="beta_L", type=_vector, metavar="B1,B2,..",
                   help='"loaded" basis: beta_i L, one per mode')
    return p


def build_parser():
    """The argparse parser of the ``rotpend`` command."""
    top = _Parser(prog=PROG, allow_abbrev=False,
                  description="Post-buckled ultra-flexible inverted pendulum with a tip mass "
                              "on a rotating hub: equilibria, folds, dynamics, sweeps, and the "
                              "reproduction of the paper. Angles in degrees, SI otherwise.",
                  epilog="Run 'rotpend COMMAND --help' for the options of a command.")
    from . import __version__
    top.add_argument("--version", action="version", version=f"rotpend {__version__}")
    sub = top.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)

    def add(name, help_, dynamic=False, plot=True, **kw):
        return sub.add_parser(name, help=help_, description=help_, allow_abbrev=False,
                              parents=[_common(dynamic, plot)], **kw)

    p = add("paper", "reproduce every result of the paper into a folder: figures 2-7, "
                     "report.md and report.json", plot=False)
    p.add_argument("--out", default="paper-out", metavar="DIR",
                   help="output folder (default: paper-out)")
    p.add_argument("--timings", action="store_true", help="print the time of each step")

    p = add("equilibria", "all equilibria at a hub angle (one-mode AMM and exact elastica)")
    p.add_argument("--theta", type=_angle, required=True, metavar="DEG", help="hub angle [deg]")
    p.add_argument("--no-elastica", action="store_true", help="skip the exact elastica")

    p = add("critical", "critical hub angle theta_0: the saddle node beyond which one "
                        "equilibrium remains (needs M > M_cr)")
    p.add_argument("--method", choices=("continuation", "direct"), default="continuation",
                   help="fold solver (continuation)")
    p.add_argument("--no-elastica", action="store_true", help="skip the exact elastica")

    p = add("scurve", "the S-curve of equilibria zeta_A vs hub angle, with stability and folds")
    p.add_argument("--theta-min", type=_angle, default=-5.0, metavar="DEG",
                   help="smallest hub angle kept [deg] (-5)")
    p.add_argument("--theta-max", type=_angle, default=5.0, metavar="DEG",
                   help="largest hub angle kept [deg] (5)")
    p.add_argument("--npts", type=_int_range(3, 10**6), default=2001, metavar="N",
                   help="branch points before clipping to the window (2001)")
    p.add_argument("--rows", type=_int_range(2, 10**6), default=25, metavar="N",
                   help="rows of the printed table (25; --json gives all points)")
    p.add_argument("--csv", metavar="FILE", help="write all branch points as CSV")
    p.add_argument("--no-elastica", action="store_true", help="skip the exact elastica")

    p = add("simulate", "time simulation from an initial modal state (default: the paper's "
                        "dynamic case, hub locked at 1 deg, q(0) = -1)", dynamic=True)
    p.add_argument("--theta", type=_angle, default=1.0, metavar="DEG",
                   help="hub angle [deg] (locked hub; initial angle otherwise) (1)")
    p.add_argument("--q0", type=_vector, default=[-1.0], metavar="Q",
                   help="initial modal amplitude(s), comma-separated per mode (-1)")
    p.add_argument("--qdot0", type=_vector, default=[0.0], metavar="QD",
                   help="initial modal rate(s) [1/s] (0)")
    p.add_argument("--t-end", type=_positive, default=150.0, metavar="S",
                   help="simulated time [s] (150)")
    p.add_argument("--hub", choices=("locked", "prescribed", "driven"), default="locked",
                   help="hub: locked at --theta, a prescribed motion starting at --theta, or "
                        "torque-driven from --theta (locked)")
    p.add_argument("--profile", choices=("constant", "sine", "ramp", "step"), default=None,
                   help="prescribed hub: theta(t) (constant)")
    p.add_argument("--amplitude", type=_angle, default=None, metavar="DEG",
                   help="--profile sine: amplitude [deg]")
    p.add_argument("--frequency", type=_finite, default=None, metavar="HZ",
                   help="--profile sine: frequency [Hz], >= 0")
    p.add_argument("--rate", type=_finite, default=None, metavar="DEG_S",
                   help="--profile ramp: hub rate [deg/s]")
    p.add_argument("--theta1", type=_angle, default=None, metavar="DEG",
                   help="--profile step: final hub angle [deg] (smooth septic step)")
    p.add_argument("--t0", type=_finite, default=None, metavar="S",
                   help="--profile step: start of the step [s] (0)")
    p.add_argument("--duration", type=_positive, default=None, metavar="S",
                   help="--profile step: duration of the step [s] (1)")
    p.add_argument("--torque", type=_finite, default=None, metavar="NM",
                   help="driven hub: constant torque [N m] (0), or tau0 of the PD law")
    p.add_argument("--kp", type=_finite, default=None, metavar="NM_RAD",
                   help="driven hub: PD gain [N m/rad] >= 0 (holds --theta)")
    p.add_argument("--kd", type=_finite, default=None, metavar="NMS_RAD",
                   help="driven hub: PD damping gain [N m s/rad] >= 0")
    p.add_argument("--rtol", type=_positive, default=1e-8, metavar="X", help="relative tolerance")
    p.add_argument("--atol", type=_positive, default=1e-10, metavar="X", help="absolute tolerance")
    p.add_argument("--method", default=None, choices=("DOP853", "RK45", "scipy-DOP853",
                                                      "scipy-RK45", "scipy-Radau",
                                                      "scipy-BDF"),
                   help="integrator (DOP853)")
    p.add_argument("--formulation", default=None, choices=("embedded", "multiplier"),
                   help="constraint treatment (embedded)")
    p.add_argument("--max-steps", type=_int_range(1, 10**9), default=1_000_000, metavar="N",
                   help="step limit of the integrator (1000000)")
    p.add_argument("--samples", type=_int_range(2, 10**6), default=1501, metavar="N",
                   help="time samples of the JSON/CSV series (1501)")
    p.add_argument("--csv", metavar="FILE", help="write the sampled time series as CSV")

    p = add("linearize", "state-space linearisation at the equilibria of a hub angle: "
                         "eigenvalues, natural frequencies, damping ratios", dynamic=True)
    p.add_argument("--theta", type=_angle, required=True, metavar="DEG", help="hub angle [deg]")
    p.add_argument("--hub", choices=("driven", "prescribed", "locked"), default="driven",
                   help="hub model: driven (torque input), prescribed (hub angle and "
                        "acceleration inputs) or locked (driven)")

    p = add("calibrate", "fit the strip thickness (or EI) so that the model's critical hub "
                         "angle equals a target", plot=False)
    p.add_argument("--theta0", type=_angle, required=True, metavar="DEG",
                   help="target critical hub angle [deg], in (0, 68.75]")
    p.add_argument("--free", choices=("thickness", "EI"), default="thickness",
                   help="the fitted parameter (thickness, with the strip width kept)")
    p.add_argument("--save", metavar="FILE", help="write a config file with the result")

    from .sweep import QUANTITIES
    p = add("sweep", "a quantity over a parameter grid, on all local cores or a Dask cluster",
            dynamic=True,
            epilog="Grid keys: M, L, R, EI, rho, g, J, c_q, c_theta, thickness, width, E, "
                   "density, load_ratio (SI) and theta [deg], q0, qdot0, t_end [s]. "
                   "Example: rotpend sweep theta0 --grid load_ratio=1.05:2:20 "
                   "--grid R=0.02,0.03")
    p.add_argument("quantity", choices=list(QUANTITIES),
                   help="; ".join(f"{k}: {v[2]}" for k, v in QUANTITIES.items()))
    p.add_argument("--grid", action="append", required=True, metavar="KEY=VALUES",
                   help="grid axis: KEY=v1,v2,.. or KEY=start:stop:num (repeat for 2-D)")
    p.add_argument("--theta", type=_angle, default=None, metavar="DEG",
                   help="hub angle for the points when not on the grid [deg] (1)")
    p.add_argument("--q0", type=_finite, default=None, metavar="Q",
                   help="initial q of simulation quantities (-1)")
    p.add_argument("--qdot0", type=_finite, default=None, metavar="QD",
                   help="initial dq/dt [1/s] (0)")
    p.add_argument("--t-end", type=_positive, default=None, metavar="S",
                   help="simulated time [s] (60)")
    p.add_argument("--processes", type=_int_range(1, 4096), default=None, metavar="N",
                   help="local worker processes (all cores)")
    p.add_argument("--scheduler", metavar="ADDR",
                   help="Dask scheduler address, e.g. tcp://127.0.0.1:8786")
    p.add_argument("--scheduler-timeout", type=_positive, default=10.0, metavar="S",
                   help="seconds to wait for the scheduler connection (10)")
    p.add_argument("--csv", metavar="FILE", help="write the result table as CSV")

    p = add("config", "print the resolved configuration, or the full default config file",
            plot=False)
    p.add_argument("--dump", action="store_true",
                   help="write the default configuration (TOML, every key documented)")
    p.add_argument("--out", metavar="FILE", help="with --dump: write to FILE instead of stdout")
    return top


# ----------------------------------------------------------------------------- config
def _flag_layer(args):
    par = {}
    for _flag, dest, _ in PARAM_FLAGS:
        v = getattr(args, f"p_{dest}", None)
        if v is not None:
            par[dest] = cfg._check_number("flags", dest, v)
    model = {}
    for k in ("basis", "modes", "nodes", "beam_gravity", "kbar", "beta_L"):
        v = getattr(args, k, None)
        if v is not None:
            model[k] = cfg._check_model("flags", k, v)
    cfg.check_layer(par, "flags")
    return {"params": par, "model": model}


def _resolve(args, dynamic=False):
    layers = []
    if getattr(args, "config", None):
        layers.append((args.config, cfg.load_config(args.config)))
    layers.append(("flags", _flag_layer(args)))
    res = cfg.resolve(layers)
    if dynamic and res.model["modes"] not in cfg.DYNAMIC_MODES:
        raise UsageError(f"--modes {res.model['modes']}: dynamics have kernels for modes "
                         f"{', '.join(map(str, cfg.DYNAMIC_MODES))} only")
    return res


def _model(res):
    from .model import Model
    with _as_usage():
        return Model(res.params, **res.model)


def _require_buckled(res, what):
    p = res.params
    if not res.model["beam_gravity"] and not p.load_ratio > 1.0:
        raise UsageError(
            f"{what} needs a buckled beam, M / M_cr > 1; got M / M_cr = {p.load_ratio:.4g} "
            f"(M = {p.M:.4g} kg, M_cr = {p.M_cr:.4g} kg): increase --M or --load-ratio, or "
            "reduce the stiffness (--thickness, --EI)")


# ----------------------------------------------------------------------------- output
def _clean(o):
    if isinstance(o, dict):
        return {str(k): _clean(v) for k, v in o.items()}
    if isinstance(o, (list, tuple)):
        return [_clean(v) for v in o]
    if isinstance(o, np.ndarray):
        return _clean(o.tolist())
    if isinstance(o, (bool, np.bool_)):
        return bool(o)
    if isinstance(o, (int, np.integer)):
        return int(o)
    if isinstance(o, (float, np.floating)):
        return float(o) if math.isfinite(float(o)) else None
    if isinstance(o, complex):
        return {"re": o.real, "im": o.imag}
    return o


def _print_json(obj, out):
    out.write(json.dumps(_clean(obj), indent=1, allow_nan=False) + "\n")


def _table(headers, rows, out):
    cells = [[str(h) for h in headers]] + [[_cell(v) for v in r] for r in rows]
    numeric = [all(isinstance(r[i], (int, float, np.integer, np.floating)) and
                   not isinstance(r[i], bool) or r[i] is None for r in rows)
               for i in range(len(headers))]
    w = [max(len(r[i]) for r in cells) for i in range(len(headers))]
    for k, r in enumerate(cells):
        out.write("  ".join(c.rjust(w[i]) if (k and numeric[i]) else c.ljust(w[i])
                            for i, c in enumerate(r)).rstrip() + "\n")
        if k == 0:
            out.write("  ".join("-" * x for x in w) + "\n")


def _cell(v):
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, (float, np.floating)):
        if not math.isfinite(v):
            return "-"
        return f"{v:.6g}"
    if v is None:
        return "-"
    return str(v)


def _header(res, out):
    p, m = res.params, res.model
    out.write(f"model: {m['basis']} basis, {m['modes']} mode(s), {m['nodes']} nodes, beam gravity "
              f"{'on' if m['beam_gravity'] else 'off'};  M = {p.M:.4g} kg, L = {p.L:.4g} m, "
              f"R = {p.R:.4g} m, EI = {p.EI:.4g} N m^2, rho = {p.rho:.4g} kg/m, "
              f"M/M_cr = {p.load_ratio:.4g}\n")


def _meta(res):
    return {"params": res.params.as_dict(), "strip": res.strip, "model": res.model}


def _eq_json(e):
    return {"q": [float(x) for x in np.atleast_1d(e.q)], "eta_A": e.eta_A, "zeta_A": e.zeta_A,
            "stable": e.stable, "energy": e.energy, "hold_torque": e.hold_torque,
            "hessian_eigenvalues": list(np.atleast_1d(e.hessian_eigenvalues)),
            "residual": e.residual}


def _el_json(e):
    return {"psi_tip_deg": math.degrees(e.psi_tip), "tip_angle_deg": math.degrees(e.tip_angle),
            "eta_A": e.eta_A, "zeta_A": e.zeta_A, "stable": e.stable,
            "folds_back": e.folds_back, "energy": e.energy}


# ----------------------------------------------------------------------------- commands
def cmd_paper(args, out):
    from .paper import reproduce
    res = _resolve(args)
    _require_buckled(res, "rotpend paper")
    log = (lambda s: sys.stderr.write(f"rotpend paper: {s}\n")) if args.timings else None
    try:
        Path(args.out).mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise UsageError(f"cannot create the output folder {args.out!r}: {e.strerror or e}") \
            from None
    rep = reproduce(args.out, res.params, res.model, progress=False if args.quiet else None,
                    log=log)
    if args.json:
        _print_json({"command": "paper", "out": str(args.out), "report": rep}, out)
        return 0
    out.write(f"rotpend paper: wrote {len(rep['figures'])} figures, report.md and report.json "
              f"to {args.out}/ in {rep['runtime_s']:.1f} s\n\n")
    rows = [(r["quantity"], r["unit"], "not given" if r["paper"] is None else r["paper"],
             r["rotpend"]) for r in rep["comparison"]]
    _table(["quantity", "unit", "paper", "rotpend"], rows, out)
    return 0


def cmd_equilibria(args, out):
    from . import elastica as el
    res = _resolve(args)
    m = _model(res)
    th = math.radians(args.theta)
    eqs = m.equilibria(th)
    els = [] if args.no_elastica else el.equilibria(res.params, th,
                                                     beam_gravity=res.model["beam_gravity"])
    if args.plot:
        _plot_shapes(m, res, th, eqs, els, args.plot)
    if args.json:
        _print_json({"command": "equilibria", "theta_deg": args.theta, **_meta(res),
                     "amm": [_eq_json(e) for e in eqs],
                     "elastica": None if args.no_elastica else [_el_json(e) for e in els],
                     "plot": args.plot}, out)
        return 0
    _header(res, out)
    out.write(f"equilibria at hub angle theta = {args.theta:g} deg\n\n")
    rows = [("AMM", i + 1, ", ".join(f"{x:.5g}" for x in np.atleast_1d(e.q)),
             e.zeta_A * 1e3, e.eta_A * 1e3, e.stable, e.energy * 1e3, e.hold_torque * 1e3)
            for i, e in enumerate(eqs)]
    rows += [("elastica", i + 1, f"psi_tip {math.degrees(e.psi_tip):.4g} deg",
              e.zeta_A * 1e3, e.eta_A * 1e3, e.stable, e.energy * 1e3, None)
             for i, e in enumerate(els)]
    _table(["model", "#", "q", "zeta_A [mm]", "eta_A [mm]", "stable", "energy [mJ]",
            "hold torque [mN m]"], rows, out)
    if any(getattr(e, "folds_back", False) for e in els):
        out.write("\nnote: an elastica equilibrium folds back (tip tangent beyond 90 deg from "
                  "e_n); the one-mode AMM cannot represent it\n")
    if args.plot:
        out.write(f"\nfigure: {args.plot}\n")
    return 0


def _plot_shapes(m, res, th, eqs, els, path):
    from . import elastica as el
    from . import plots
    panel = {"theta": th, "amm": [(*plots.amm_shape(m, e), e.stable) for e in eqs]}
    if els and not res.model["beam_gravity"]:
        panel["elastica"] = [(*el.shape(res.params, e, npts=201), e.stable) for e in els]
    plots.plot_shapes([panel], res.params.R, res.params.L, path,
                      suptitle=f"Equilibrium shapes at hub angle {math.degrees(th):g} deg")


def cmd_critical(args, out):
    from . import elastica as el
    res = _resolve(args)
    _require_buckled(res, "the critical angle")
    m = _model(res)
    with _as_usage():  # e.g. no fold (unbuckled) with the beam's weight on
        th0 = m.critical_angle(method=args.method)
    th_el = None
    if not args.no_elastica:
        with _as_usage():
            th_el = el.critical_angle(res.params, beam_gravity=res.model["beam_gravity"])
    # the fold's position on the branch (the S-curve through it)
    sc = m.scurve(-math.pi / 2, math.pi / 2, npts=2001)
    pos = [f for f in sc.folds if f.theta > 0]
    fold = max(pos, key=lambda f: f.theta) if pos else None
    if args.plot:
        from . import plots
        esc = None if (args.no_elastica or res.model["beam_gravity"]) else el.scurve(res.params,
                                                                                     4001)
        lim = max(4.0, 1.6 * math.degrees(th_el if th_el else th0))
        plots.plot_scurve(sc, esc, args.plot, theta_lim_deg=(-lim, lim), mark_deg=(),
                          title=f"S-curve and critical hub angle theta_0 = "
                                f"{math.degrees(th0):.4g} deg")
    fold_j = None if fold is None else {"theta_deg": math.degrees(fold.theta),
                                        "q": list(np.atleast_1d(fold.q)),
                                        "eta_A": fold.eta_A, "zeta_A": fold.zeta_A}
    if args.json:
        _print_json({"command": "critical", **_meta(res), "method": args.method,
                     "theta0_deg": math.degrees(th0), "theta0_rad": th0,
                     "elastica_theta0_deg": None if th_el is None else math.degrees(th_el),
                     "load_ratio": res.params.load_ratio, "fold": fold_j, "plot": args.plot},
                    out)
        return 0
    _header(res, out)
    rows = [("AMM", args.method, math.degrees(th0),
             fold.zeta_A * 1e3 if fold else None, fold.eta_A * 1e3 if fold else None)]
    if th_el is not None:
        rows.append(("exact elastica", "closed form" if not res.model["beam_gravity"]
                     else "shooting", math.degrees(th_el), None, None))
    _table(["model", "method", "theta_0 [deg]", "fold zeta_A [mm]", "fold eta_A [mm]"], rows,
           out)
    if args.plot:
        out.write(f"\nfigure: {args.plot}\n")
    return 0


def cmd_scurve(args, out):
    from . import elastica as el
    res = _resolve(args)
    if not args.theta_min < args.theta_max:
        raise UsageError(f"--theta-min ({args.theta_min:g}) must be smaller than --theta-max "
                         f"({args.theta_max:g})")
    m = _model(res)
    lo, hi = math.radians(args.theta_min), math.radians(args.theta_max)
    sc = m.scurve(lo, hi, npts=args.npts)
    esc = None
    if not args.no_elastica and not res.model["beam_gravity"]:
        esc = el.scurve(res.params, npts=max(args.npts, 2001))
        keep = (esc["theta"] >= lo) & (esc["theta"] <= hi)
    if args.plot:
        from . import plots
        plots.plot_scurve(sc, esc, args.plot, theta_lim_deg=(args.theta_min, args.theta_max),
                          mark_deg=())
    if args.csv:
        _write(args.csv, _scurve_csv(sc))
    amm_j = {"theta_deg": np.degrees(sc.theta), "q": sc.q, "eta_A": sc.eta_A,
             "zeta_A": sc.zeta_A, "stable": sc.stable, "energy": sc.energy,
             "hold_torque": sc.hold_torque,
             "folds": [{"theta_deg": math.degrees(f.theta), "q": list(np.atleast_1d(f.q)),
                        "eta_A": f.eta_A, "zeta_A": f.zeta_A} for f in sc.folds]}
    el_j = None
    if esc is not None:
        el_j = {"theta_deg": np.degrees(esc["theta"][keep]),
                "psi_tip_deg": np.degrees(esc["psi_tip"][keep]),
                "eta_A": esc["eta_A"][keep], "zeta_A": esc["zeta_A"][keep],
                "stable": esc["stable"][keep],
                "folds": [{"theta_deg": math.degrees(t), "zeta_A": z,
                           "psi_tip_deg": math.degrees(ps)}
                          for t, z, ps in esc["folds"] if lo <= t <= hi]}
    if args.json:
        _print_json({"command": "scurve", **_meta(res), "theta_min_deg": args.theta_min,
                     "theta_max_deg": args.theta_max, "amm": amm_j, "elastica": el_j,
                     "plot": args.plot, "csv": args.csv}, out)
        return 0
    _header(res, out)
    out.write(f"S-curve for theta in [{args.theta_min:g}, {args.theta_max:g}] deg: "
              f"{len(sc.theta)} AMM branch points\n\nsaddle nodes (folds):\n")
    rows = [("AMM", math.degrees(f.theta), f.zeta_A * 1e3, f.eta_A * 1e3) for f in sc.folds]
    if el_j:
        rows += [("elastica", f["theta_deg"], f["zeta_A"] * 1e3, None) for f in el_j["folds"]]
    _table(["model", "theta [deg]", "zeta_A [mm]", "eta_A [mm]"], rows, out)
    n = len(sc.theta)
    idx = np.unique(np.linspace(0, n - 1, min(args.rows, n)).round().astype(int)) if n else []
    out.write(f"\nAMM branch, in order along the branch ({len(idx)} of {n} points; --json or "
              "--csv for all):\n")
    _table(["theta [deg]", "q1", "zeta_A [mm]", "eta_A [mm]", "stable"],
           [(math.degrees(sc.theta[i]), sc.q[i, 0], sc.zeta_A[i] * 1e3, sc.eta_A[i] * 1e3,
             bool(sc.stable[i])) for i in idx], out)
    for what, f in (("figure", args.plot), ("csv", args.csv)):
        if f:
            out.write(f"\n{what}: {f}\n")
    return 0


def _scurve_csv(sc):
    n = sc.q.shape[1]
    lines = ["theta_deg," + ",".join(f"q{i + 1}" for i in range(n))
             + ",eta_A_m,zeta_A_m,stable,energy_J,hold_torque_Nm"]
    for k in range(len(sc.theta)):
        lines.append(",".join([repr(math.degrees(sc.theta[k]))]
                              + [repr(float(x)) for x in sc.q[k]]
                              + [repr(float(sc.eta_A[k])), repr(float(sc.zeta_A[k])),
                                 str(bool(sc.stable[k])), repr(float(sc.energy[k])),
                                 repr(float(sc.hold_torque[k]))]))
    return "\n".join(lines) + "\n"


def _write(path, text):
    try:
        Path(path).write_text(text)
    except OSError as e:
        raise Failure(f"cannot write {str(path)!r}: {e.strerror or e}") from None


def _modal(vec, n, name):
    if len(vec) == 1:
        return float(vec[0]) if n == 1 else [float(vec[0])] + [0.0] * (n - 1)
    if len(vec) != n:
        raise UsageError(f"{name} needs 1 or {n} values (one per mode), got {len(vec)}")
    return [float(v) for v in vec]


_HUB_OPTS = {"prescribed": ("profile", "amplitude", "frequency", "rate", "theta1", "t0",
                            "duration"),
             "driven": ("torque", "kp", "kd")}
_PROFILE_OPTS = {"constant": (), "sine": ("amplitude", "frequency"), "ramp": ("rate",),
                 "step": ("theta1", "t0", "duration")}


def _hub(args):
    """The hub of `simulate`: None (locked), a dynamics.Prescribed or a dynamics.Driven."""
    given = {k for opts in _HUB_OPTS.values() for k in opts if getattr(args, k) is not None}
    allowed = set(_HUB_OPTS.get(args.hub, ()))
    bad = sorted(given - allowed)
    if bad:
        owner = {k: h for h, opts in _HUB_OPTS.items() for k in opts}
        raise UsageError(f"--{bad[0]} is an option of --hub {owner[bad[0]]}, not of "
                         f"--hub {args.hub}")
    from . import dynamics as dyn
    th = math.radians(args.theta)
    if args.hub == "locked":
        return None
    if args.hub == "prescribed":
        prof = args.profile or "constant"
        extra = sorted(k for k in given - {"profile"} if k not in _PROFILE_OPTS[prof])
        if extra:
            raise UsageError(f"--{extra[0]} does not apply to --profile {prof} (its options: "
                             + (", ".join("--" + k for k in _PROFILE_OPTS[prof]) or "none") + ")")
        if prof == "constant":
            return dyn.Prescribed.constant(th)
        if prof == "sine":
            if args.frequency is not None and args.frequency < 0:
                raise UsageError(f"--frequency must be >= 0 Hz, got {args.frequency:g}")
            return dyn.Prescribed.sine(th, math.radians(args.amplitude or 0.0),
                                       args.frequency or 0.0)
        if prof == "ramp":
            return dyn.Prescribed.ramp(th, math.radians(args.rate or 0.0))
        return dyn.Prescribed.smooth_step(th, math.radians(args.theta1 if args.theta1 is not None
                                                           else args.theta),
                                          args.t0 or 0.0, args.duration or 1.0)
    if args.kp is not None or args.kd is not None:
        for k in ("kp", "kd"):
            v = getattr(args, k)
            if v is not None and v < 0:
                raise UsageError(f"--{k} must be >= 0, got {v:g}")
        return dyn.Driven.pd(args.kp or 0.0, args.kd or 0.0, th, args.torque or 0.0)
    return dyn.Driven.constant(args.torque or 0.0)


def cmd_simulate(args, out):
    from .sweep import classify_settling, spinner
    res = _resolve(args, dynamic=True)
    m = _model(res)
    n = m.modes
    q0 = _modal(args.q0, n, "--q0")
    qd0 = _modal(args.qdot0, n, "--qdot0")
    with _as_usage():
        hub = _hub(args)
    th = math.radians(args.theta)
    ts = np.linspace(0.0, args.t_end, args.samples)
    tp = np.linspace(0.0, args.t_end, 20001) if args.plot else np.zeros(0)
    te = np.union1d(ts, tp)
    kw = {"rtol": args.rtol, "atol": args.atol, "t_eval": te, "max_steps": args.max_steps}
    if hub is None or isinstance(hub, _driven_class()):
        kw["theta"] = th
    if hub is not None:
        kw["hub"] = hub
    if args.method:
        kw["method"] = args.method
    if args.formulation:
        kw["formulation"] = args.formulation
    with spinner(f"simulating {args.t_end:g} s", False if args.quiet else None):
        with _as_usage():  # the API checks its arguments first (ValueError)
            r = m.simulate(args.t_end, q0, qd0, **kw)
    if not getattr(r, "success", True):
        msg = _one_line(getattr(r, "message", ""))
        hint = " (try --method scipy-Radau)" if "stiff" in msg and not args.method else ""
        raise Failure(f"the simulation failed: {msg}{hint}")
    fixed = hub is None or getattr(hub, "kind", "") == "constant" and args.hub == "prescribed"
    eqs = m.equilibria(th) if fixed else []
    oc = classify_settling(r, eqs) if fixed else None
    t_arr = np.asarray(r.t)
    qa = np.asarray(r.q).reshape(len(t_arr), -1)
    qda = np.asarray(r.qdot).reshape(len(t_arr), -1)
    idx = np.searchsorted(t_arr, ts)
    samp = {"q": qa[idx], "qdot": qda[idx], "eta_A": np.asarray(r.eta_A)[idx],
            "theta_deg": np.degrees(np.asarray(r.theta)[idx]),
            "tip_x": np.asarray(r.tip)[idx, 0], "tip_y": np.asarray(r.tip)[idx, 1],
            "energy": np.asarray(r.energy)[idx], "torque": np.asarray(r.torque)[idx]}
    if args.plot:
        from . import plots
        plots.plot_dynamics(t_arr, qa[:, 0], qda[:, 0], args.plot,
                            eq_q=[float(e.q[0]) for e in eqs] if fixed else None,
                            eq_stable=[e.stable for e in eqs] if fixed else None,
                            t_settle=oc["t_settle"] if oc else None,
                            t_trapped=oc["t_trapped"] if oc else None,
                            switches=oc["switches"] if oc else None,
                            title=f"Simulation: hub {args.hub}"
                                  + (f" ({args.profile or 'constant'})"
                                     if args.hub == "prescribed" else "")
                                  + f", theta(0) = {args.theta:g} deg, q(0) = "
                                  f"{_vtext(q0)}, dq/dt(0) = {_vtext(qd0)}")
    if args.csv:
        cols = (["t"] + [f"q{i + 1}" for i in range(n)] + [f"qdot{i + 1}" for i in range(n)]
                + ["eta_A", "theta_deg", "tip_x", "tip_y", "energy", "torque"])
        lines = [",".join(cols)]
        for k in range(len(ts)):
            lines.append(",".join(repr(float(v)) for v in
                                  [ts[k], *samp["q"][k], *samp["qdot"][k]] +
                                  [samp[c][k] for c in ("eta_A", "theta_deg", "tip_x", "tip_y",
                                                        "energy", "torque")]))
        _write(args.csv, "\n".join(lines) + "\n")
    summary = {
        "t_end": float(t_arr[-1]), "steps": int(getattr(r, "nsteps", len(t_arr))),
        "success": bool(getattr(r, "success", True)),
        "q_end": qa[-1].tolist(), "qdot_end": qda[-1].tolist(),
        "eta_A_end": float(np.asarray(r.eta_A)[-1]),
        "theta_end_deg": math.degrees(float(np.asarray(r.theta)[-1])),
        "energy_start": float(np.asarray(r.energy)[0]),
        "energy_end": float(np.asarray(r.energy)[-1]),
        "dissipated": float(np.asarray(r.dissipated)[-1]),
        "max_energy_error": float(np.max(np.abs(np.asarray(r.energy_error)))),
        "max_constraint_residual": float(np.max(np.asarray(r.constraint_residual)[:, 0])),
    }
    if oc is not None:
        summary.update({"switches": int(len(oc["switches"])), "t_trapped": oc["t_trapped"],
                        "settled_well": oc["well"], "t_settle": oc["t_settle"],
                        "final_zeta_A": oc["final"].zeta_A if oc["final"] else None})
    if args.json:
        _print_json({"command": "simulate", **_meta(res), "theta_deg": args.theta,
                     "hub": args.hub, "hub_law": repr(hub) if hub is not None else "locked",
                     "q0": q0, "qdot0": qd0, "message": str(r.message), "summary": summary,
                     "final_equilibrium": _eq_json(oc["final"]) if oc and oc["final"] else None,
                     "switch_times": oc["switches"] if oc else None,
                     "series": {"t": ts, **samp}, "plot": args.plot, "csv": args.csv}, out)
        return 0
    _header(res, out)
    out.write(f"simulation: hub {args.hub}{' ' + repr(hub) if hub is not None else ''}, "
              f"theta(0) = {args.theta:g} deg, q(0) = {_vtext(q0)}, dq/dt(0) = {_vtext(qd0)}, "
              f"t_end = {args.t_end:g} s\n\n")
    labels = {"t_end": "t_end [s]", "steps": "integrator steps", "success": "success",
              "q_end": "q(t_end)", "qdot_end": "dq/dt(t_end) [1/s]",
              "eta_A_end": "eta_A(t_end) [m]", "theta_end_deg": "theta(t_end) [deg]",
              "energy_start": "energy T + U at t = 0 [J]", "energy_end": "energy at t_end [J]",
              "dissipated": "dissipated energy [J]",
              "max_energy_error": "max energy-balance error [J]",
              "max_constraint_residual": "max constraint residual |F| [m]",
              "switches": "crossings of the unstable equilibrium",
              "t_trapped": "trapped in one well from [s]",
              "settled_well": "well (-1 / +1; 0: not trapped)",
              "t_settle": "settled within 2 % from [s]",
              "final_zeta_A": "zeta_A of the final equilibrium [m]"}
    rows = [(labels.get(k, k), _vtext(v) if isinstance(v, list) else v)
            for k, v in summary.items()]
    _table(["quantity", "value"], rows, out)
    for what, f in (("figure", args.plot), ("csv", args.csv)):
        if f:
            out.write(f"\n{what}: {f}\n")
    return 0


def _driven_class():
    from .dynamics import Driven
    return Driven


def _vtext(v):
    v = np.atleast_1d(v)
    return ", ".join(f"{float(x):.6g}" for x in v)


def cmd_linearize(args, out):
    res = _resolve(args, dynamic=True)
    m = _model(res)
    th = math.radians(args.theta)
    eqs = m.equilibria(th)
    entries = []
    for i, e in enumerate(eqs):
        lin = m.linearize(e, hub=args.hub)
        ev = np.asarray(lin.eigenvalues, dtype=complex)
        entries.append({
            "index": i + 1, "equilibrium": _eq_json(e),
            "eigenvalues": [{"re": float(z.real), "im": float(z.imag)} for z in ev],
            "natural_frequencies_hz": np.asarray(lin.natural_frequencies, dtype=float),
            "damped_frequencies_hz": np.asarray(lin.damped_frequencies, dtype=float),
            "damping_ratios": np.asarray(lin.damping_ratios, dtype=float),
            "asymptotically_stable": bool(np.all(ev.real < 0)),
            "state_names": list(lin.state_names), "input_names": list(lin.input_names),
            "A": np.asarray(lin.A), "B": np.asarray(lin.B),
            "hold_torque": float(lin.hold_torque)})
    if args.plot:
        from . import plots
        plots.plot_eigenvalues([(f"equilibrium {x['index']} (zeta_A = "
                                 f"{x['equilibrium']['zeta_A'] * 1e3:.1f} mm)",
                                 [complex(z['re'], z['im']) for z in x["eigenvalues"]],
                                 x["equilibrium"]["stable"]) for x in entries], args.plot,
                               title=f"Eigenvalues of the linearisation at hub angle "
                                     f"{args.theta:g} deg ({args.hub} hub)")
    if args.json:
        _print_json({"command": "linearize", **_meta(res), "theta_deg": args.theta,
                     "hub": args.hub, "equilibria": entries, "plot": args.plot}, out)
        return 0
    _header(res, out)
    out.write(f"linearisation at hub angle {args.theta:g} deg ({args.hub} hub; states "
              f"{', '.join(entries[0]['state_names']) if entries else '-'})\n\n")
    rows = []
    for x in entries:
        for z, fn, fd, zt in zip(x["eigenvalues"], x["natural_frequencies_hz"],
                                 x["damped_frequencies_hz"], x["damping_ratios"]):
            rows.append((x["index"], x["equilibrium"]["zeta_A"] * 1e3,
                         x["equilibrium"]["stable"],
                         f"{z['re']:.6g} {'+' if z['im'] >= 0 else '-'} {abs(z['im']):.6g}j",
                         float(fn), float(fd), float(zt)))
    _table(["eq", "zeta_A [mm]", "statically stable", "eigenvalue [1/s]", "f_n [Hz]",
            "f_d [Hz]", "damping ratio"], rows, out)
    if args.hub == "driven":
        out.write("\nnote: the driven hub's torque is an input held at the hold torque; the "
                  "open-loop hub is free, so statically stable equilibria can have unstable "
                  "eigenvalues (the inverted pendulum falls over about the hub)\n")
    if args.plot:
        out.write(f"\nfigure: {args.plot}\n")
    return 0


def cmd_calibrate(args, out):
    from .model import Model
    from .presets import calibrate
    res = _resolve(args)
    if not 0 < args.theta0 <= math.degrees(1.2):
        raise UsageError(f"--theta0 must be in (0, {math.degrees(1.2):.2f}] deg, got "
                         f"{args.theta0:g}")
    if args.free == "thickness" and res.strip is None:
        raise UsageError("--free thickness needs the beam given as a strip (width, thickness, "
                         "E, density), not --EI/--rho; use --free EI")
    th0 = math.radians(args.theta0)
    kw = dict(base=res.params, basis=res.model["basis"], modes=res.model["modes"],
              nodes=res.model["nodes"], beam_gravity=res.model["beam_gravity"])
    if args.free == "thickness":
        kw["width"] = res.strip["width"]
    with _as_usage():  # e.g. a target angle no load ratio in (1, 8.9) gives
        p = calibrate(th0, free=args.free, **kw)
    check = Model(p, **res.model).critical_angle()
    strip = p.strip or {}
    result = {"theta0_target_deg": args.theta0, "free": args.free,
              "thickness": strip.get("thickness"), "width": strip.get("width"),
              "EI": p.EI, "rho": p.rho, "M": p.M, "M_cr": p.M_cr, "load_ratio": p.load_ratio,
              "theta0_check_deg": math.degrees(check)}
    if args.save:
        lines = ["# rotpend configuration written by 'rotpend calibrate'",
                 f"# calibrated: theta_0 = {args.theta0:g} deg ({args.free} fitted)", "",
                 "[params]"]
        d = p.as_dict()
        keys = ["M", "L", "R", "g", "J", "c_q", "c_theta"]
        for k in keys:
            lines.append(f"{k} = {d[k]!r}")
        if p.strip:
            for k in ("width", "thickness", "E", "density"):
                lines.append(f"{k} = {float(p.strip[k])!r}")
        else:
            lines += [f"EI = {p.EI!r}", f"rho = {p.rho!r}"]
        lines += ["", "[model]"] + [f"{k} = {cfg._toml_value(v)}"
                                    for k, v in res.model.items() if not isinstance(v, list)]
        _write(args.save, "\n".join(lines) + "\n")
    if args.json:
        _print_json({"command": "calibrate", **_meta(res), "result": result,
                     "save": args.save}, out)
        return 0
    _header(res, out)
    out.write(f"calibration to theta_0 = {args.theta0:g} deg ({args.free} fitted)\n\n")
    rows = []
    if strip:
        rows += [("width [mm]", strip["width"] * 1e3), ("thickness [mm]", strip["thickness"] * 1e3)]
    rows += [("EI [N m^2]", p.EI), ("rho [kg/m]", p.rho), ("M_cr [kg]", p.M_cr),
             ("M / M_cr", p.load_ratio), ("theta_0 check [deg]", math.degrees(check))]
    _table(["quantity", "value"], rows, out)
    if args.save:
        out.write(f"\nconfig: {args.save}\n")
    return 0


def _parse_grid(specs):
    from .sweep import GRID_KEYS
    grid = {}
    for spec in specs:
        if "=" not in spec:
            raise UsageError(f"--grid {spec!r}: expected KEY=v1,v2,.. or KEY=start:stop:num")
        key, _, vals = spec.partition("=")
        key = key.strip()
        if key not in GRID_KEYS:
            raise UsageError(f"--grid {spec!r}: unknown key {key!r}; allowed: "
                             + ", ".join(GRID_KEYS))
        if key in grid:
            raise UsageError(f"--grid {key!r} is given twice")
        try:
            if ":" in vals:
                parts = vals.split(":")
                if len(parts) != 3:
                    raise ValueError
                a, b = _finite(parts[0]), _finite(parts[1])
                num = int(parts[2])
                if not 1 <= num <= 100000:
                    raise UsageError(f"--grid {spec!r}: num must be an integer in [1, 100000]")
                v = np.linspace(a, b, num).tolist()
            else:
                v = [_finite(s.strip()) for s in vals.split(",")]
        except (ValueError, argparse.ArgumentTypeError):
            raise UsageError(f"--grid {spec!r}: values must be finite numbers, v1,v2,.. or "
                             "start:stop:num") from None
        if key == "theta":
            if any(abs(x) > 180 for x in v):
                raise UsageError(f"--grid {spec!r}: hub angles must lie in [-180, 180] deg")
            v = [math.radians(x) for x in v]
        grid[key] = v
    return grid


def cmd_sweep(args, out):
    from .sweep import QUANTITIES, sweep
    dyn = args.quantity in ("settle_time", "settled_well")
    res = _resolve(args, dynamic=dyn)
    grid = _parse_grid(args.grid)
    if args.scheduler is not None and not _looks_like_address(args.scheduler):
        raise UsageError(f"--scheduler {args.scheduler!r}: expected an address like "
                         "tcp://host:port")
    if args.scheduler is not None and args.processes is not None:
        raise UsageError("--processes conflicts with --scheduler (the cluster's workers run "
                         "the points)")
    if args.plot and sum(len(v) > 1 for v in grid.values()) > 2:
        raise UsageError("--plot draws 1-D or 2-D sweeps; give at most two --grid axes with "
                         "more than one value")
    fixed = {}
    if args.theta is not None:
        fixed["theta"] = math.radians(args.theta)
    for k in ("q0", "qdot0", "t_end"):
        v = getattr(args, k)
        if v is not None:
            fixed[k] = v
    if args.quantity == "theta0" and "load_ratio" not in grid and "M" not in grid \
            and not any(k in grid for k in ("EI", "thickness", "width", "E", "L", "g")):
        _require_buckled(res, "theta0")
    try:
        with _as_usage():  # grid validation (per-point failures are recorded, not raised)
            r = sweep(args.quantity, grid, scheduler=args.scheduler,
                      processes=args.processes, base=res.params, model=res.model,
                      fixed=fixed, progress=False if args.quiet else None,
                      scheduler_timeout=args.scheduler_timeout)
    except RuntimeError as e:
        raise Failure(str(e)) from None
    unit = QUANTITIES[args.quantity][1]
    axes_cli = {k: ([math.degrees(v) for v in vals] if k == "theta" else vals)
                for k, vals in r.axes.items()}
    values = r.values.copy()
    if unit == "rad":
        values = np.degrees(values)
        unit = "deg"
    key_names = {k: ("theta_deg" if k == "theta" else k) for k in r.axes}
    if args.csv:
        lines = [",".join([key_names[k] for k in r.axes] + [f"{args.quantity}_{unit}"
                                                           if unit != "-" else args.quantity,
                                                           "error"])]
        for p, v, e in zip(r.points, values, r.errors):
            row = [repr(math.degrees(p[k]) if k == "theta" else p[k]) for k in r.axes]
            lines.append(",".join(row + ["" if not math.isfinite(v) else repr(float(v)),
                                         '"' + e.replace('"', "'") + '"' if e else ""]))
        _write(args.csv, "\n".join(lines) + "\n")
    if args.plot:
        r.plot(args.plot)
    nfail = sum(e is not None for e in r.errors)
    if args.json:
        _print_json({"command": "sweep", **_meta(res), "quantity": args.quantity, "unit": unit,
                     "axes": {key_names[k]: v for k, v in axes_cli.items()},
                     "shape": list(r.shape), "values": values, "errors": r.errors,
                     "points": [{key_names[k]: (math.degrees(p[k]) if k == "theta" else p[k])
                                 for k in p} for p in r.points],
                     "scheduler": args.scheduler, "plot": args.plot, "csv": args.csv}, out)
        return 0
    _header(res, out)
    out.write(f"sweep of {args.quantity} [{unit}] over {' x '.join(map(str, r.shape))} = "
              f"{len(r.points)} points ({'Dask ' + args.scheduler if args.scheduler else 'local'})"
              f"\n\n")
    rows = [[(math.degrees(p[k]) if k == "theta" else p[k]) for k in r.axes] + [v, e or ""]
            for p, v, e in zip(r.points, values, r.errors)]
    _table([key_names[k] for k in r.axes] + [f"{args.quantity} [{unit}]", "note"], rows, out)
    if nfail:
        out.write(f"\n{nfail} point(s) undefined (see note)\n")
    for what, f in (("figure", args.plot), ("csv", args.csv)):
        if f:
            out.write(f"\n{what}: {f}\n")
    return 0


def _looks_like_address(a):
    import re
    return bool(re.match(r"^(tcp|tls|inproc|ucx|ws|wss)://[^\s]+$", a)) or \
        bool(re.match(r"^[A-Za-z0-9_.\-\[\]:]+:\d+$", a))


_UNITS = {"M": "kg", "L": "m", "R": "m", "EI": "N m^2", "rho": "kg/m", "g": "m/s^2",
          "J": "kg m^2", "c_q": "N m s", "c_theta": "N m s/rad", "thickness": "m", "width": "m",
          "E": "Pa", "density": "kg/m^3", "load_ratio": "-", "q0": "-", "qdot0": "1/s",
          "t_end": "s"}


def cmd_config(args, out):
    if args.dump:
        text = cfg.default_config_text()
        if args.out:
            _write(args.out, text)
            if not args.json:
                out.write(f"wrote {args.out}\n")
        elif not args.json:
            out.write(text)
        if args.json:
            _print_json({"command": "config", "dump": text, "out": args.out}, out)
        return 0
    if args.out:
        raise UsageError("--out is used with --dump")
    res = _resolve(args)
    if args.json:
        _print_json({"command": "config", **_meta(res), "M_cr": res.params.M_cr,
                     "load_ratio": res.params.load_ratio, "sources": res.sources}, out)
        return 0
    _header(res, out)
    d = res.params.as_dict()
    rows = [(k, v, _UNITS.get(k, "-")) for k, v in d.items()]
    if res.strip:
        rows += [(k, v, _UNITS[k]) for k, v in res.strip.items()]
    rows += [("M_cr", res.params.M_cr, "kg"), ("load_ratio", res.params.load_ratio, "-")]
    rows += [(k, v, "") for k, v in res.model.items()]
    _table(["key", "value", "unit"], rows, out)
    return 0


COMMANDS = {"paper": cmd_paper, "equilibria": cmd_equilibria, "critical": cmd_critical,
            "scurve": cmd_scurve, "simulate": cmd_simulate, "linearize": cmd_linearize,
            "calibrate": cmd_calibrate, "sweep": cmd_sweep, "config": cmd_config}


# ----------------------------------------------------------------------------- main
def _one_line(msg):
    msg = " ".join(str(msg).split())
    return msg or "unknown error"


def main(argv=None, *, stdout=None, stderr=None):
    """Run the ``rotpend`` command.

    Parameters
    ----------
    argv : list of str, optional
        Arguments (default: ``sys.argv[1:]``).
    stdout, stderr : file-like, optional
        Streams for results and messages (default: the process's).

    Returns
    -------
    int
        Exit status: 0 success, 1 failure while computing, 2 usage error.
    """
    argv = list(sys.argv[1:] if argv is None else argv)
    out = stdout or sys.stdout
    err = stderr or sys.stderr
    debug = "--debug" in argv
    old_out, old_err = sys.stdout, sys.stderr
    sys.stdout, sys.stderr = out, err  # argparse's --help / --version write there
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            try:
                code = _run(argv, out)
            finally:
                _emit_warnings(caught, err)
        return code
    except SystemExit as e:  # --help, --version
        return int(e.code or 0) if not isinstance(e.code, str) else 2
    except KeyboardInterrupt:
        err.write("rotpend: interrupted\n")
        return 130
    except (UsageError, cfg.ConfigError) as e:
        if debug:
            traceback.print_exc(file=err)
        err.write(f"{PROG}: error: {_one_line(e)}\n")
        return 2
    except Failure as e:
        if debug:
            traceback.print_exc(file=err)
        err.write(f"{PROG}: error: {_one_line(e)}\n")
        return 1
    except Exception as e:  # noqa: BLE001 - a failure while computing
        if debug:
            traceback.print_exc(file=err)
        err.write(f"{PROG}: error: {type(e).__name__}: {_one_line(e)} (rerun with --debug for "
                  "the traceback)\n")
        return 1
    finally:
        sys.stdout, sys.stderr = old_out, old_err


def _emit_warnings(caught, err):
    seen = set()
    for w in caught:
        msg = _one_line(w.message)
        if msg in seen:
            continue
        seen.add(msg)
        err.write(f"{PROG}: warning: {msg}\n")


def _run(argv, out):
    parser = build_parser()
    if not argv:
        raise UsageError("a command is required: " + ", ".join(COMMANDS)
                         + " (see 'rotpend --help')")
    args = parser.parse_args(argv)
    if args.command is None:
        raise UsageError("a command is required: " + ", ".join(COMMANDS)
                         + " (see 'rotpend --help')")
    if getattr(args, "plot", None):
        _check_writable("--plot", args.plot, ".png")
    for opt in ("csv", "save"):
        if getattr(args, opt, None):
            _check_writable(f"--{opt}", getattr(args, opt))
    if args.command == "config" and args.out:
        _check_writable("--out", args.out)
    return COMMANDS[args.command](args, out)


def _check_writable(opt, path, ext=None):
    """Usage error unless ``path`` can be a new output file (folder exists, not a folder)."""
    p = Path(path)
    if ext is not None and p.suffix.lower() != ext:
        raise UsageError(f"{opt} {path!r}: the figure is written as PNG, the file name must "
                         f"end in {ext}")
    if p.is_dir():
        raise UsageError(f"{opt} {path!r} is a directory, a file name is expected")
    if str(p.parent) not in ("", ".") and not p.parent.is_dir():
        raise UsageError(f"{opt} {path!r}: the folder {str(p.parent)!r} does not exist")


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
