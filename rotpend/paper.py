"""Reproduce every result of the paper: figures, report.md and report.json.

:func:`reproduce` computes, with the public API only, the paper's results for a
parameter set (default: the paper preset, :mod:`rotpend.presets`) and writes into a
folder:

======================  =============================================================
``fig2_shapes.png``     equilibrium shapes at hub angles 0, 1, 2, 3 deg (AMM + elastica)
``fig3_scurve.png``     S-curve zeta_A vs theta, stable/unstable branches, saddle nodes
``fig4_theta0_load.png`` critical hub angle theta_0 vs M / M_cr (AMM and elastica)
``fig5_equilibrium.png`` A1 G2 - A2 G1 vs q at several hub angles, potential wells V(q)
``fig6_dynamics.png``   hub locked at 1 deg, q(0) = -1: q(t) and the phase plot
``fig7_experiment.png`` stable equilibria (zeta_A, eta_A) at the experimental hub angles
``report.md``           every number beside the paper's, and the model's assumptions
``report.json``         the same, machine readable
======================  =============================================================

Numbers are SI in the API; the report gives angles in degrees (keys ``*_deg``) and
lengths in metres (keys without suffix) or millimetres where the key says ``_mm``.
"""
from __future__ import annotations

import json
import math
import time
import warnings
from pathlib import Path

import numpy as np

from . import elastica as el
from . import plots
from .params import ModelAssumptionWarning
from .presets import (EXPERIMENT_ANGLES_DEG, PAPER_THETA0_DEG, PAPER_THETA0_EXP_DEG,
                      paper_params)

try:
    from .model import ELASTICA_FOLD_BACK_RATIO as _FOLD_BACK
except ImportError:  # pragma: no cover - older model module
    _FOLD_BACK = (2 * 1.8540746773013719 / math.pi) ** 2

__all__ = ["reproduce", "FIGURES", "SHAPE_ANGLES_DEG", "DYNAMIC_CASE", "LOAD_RATIOS"]

FIGURES = {
    "fig2": "fig2_shapes.png",
    "fig3": "fig3_scurve.png",
    "fig4": "fig4_theta0_load.png",
    "fig5": "fig5_equilibrium.png",
    "fig6": "fig6_dynamics.png",
    "fig7": "fig7_experiment.png",
}
SHAPE_ANGLES_DEG = (0.0, 1.0, 2.0, 3.0)
#: The paper's dynamic case: hub locked at 1 deg, q(0) = -1, qdot(0) = 0; t_end [s] long
#: enough for the weak modal damping (C_q = 1.34e-4) to settle the motion.
DYNAMIC_CASE = {"theta_deg": 1.0, "q0": -1.0, "qdot0": 0.0, "t_end": 150.0}
#: Load ratios M / M_cr of Fig. 4.
LOAD_RATIOS = np.r_[np.linspace(1.002, 1.05, 6), np.linspace(1.06, 3.0, 50)]

ASSUMPTIONS = [
    "strip width b = 12.7 mm (not given in the paper; a common BeCu strip width)",
    "strip thickness t calibrated so that the one-mode critical hub angle equals the paper's "
    "theta_0,sim = 2.03 deg (the paper gives no cross-section)",
    "assumed-mode basis: the clamped-free buckling mode 1 - cos(pi eta / (2L)), one mode (the "
    "paper does not say which axial load / beta defines its mode shape; above the first "
    "critical load the straight beam has no real first frequency)",
    "beam gravity OFF, as in the paper's appendix: the beam weighs about 0.39 M, and its "
    "weight changes the buckled tip deflection by 20-30 % (see 'Beam gravity' below)",
    "hub inertia J = 0 and hub damping c_theta = 0 (not given in the paper); C_q = 0.000134 "
    "taken as SI in the q row",
    "rho in the energies is mass per unit length: rho = 8400 kg/m^3 * b * t",
    "the exact elastica neglects the beam's weight too (tip dead load P = M g)",
]


def _deg(x):
    return float(np.degrees(x))


def _eq_dict(e):
    return {"q": [float(v) for v in np.atleast_1d(e.q)], "eta_A": float(e.eta_A),
            "zeta_A": float(e.zeta_A), "stable": bool(e.stable), "energy": float(e.energy),
            "hold_torque": float(e.hold_torque)}


def _el_dict(e):
    return {"psi_tip_deg": _deg(e.psi_tip), "tip_angle_deg": _deg(e.tip_angle),
            "eta_A": float(e.eta_A), "zeta_A": float(e.zeta_A), "stable": bool(e.stable),
            "folds_back": bool(e.folds_back), "energy": float(e.energy)}


def _jsonable(o):
    if isinstance(o, dict):
        return {str(k): _jsonable(v) for k, v in o.items()}
    if isinstance(o, (list, tuple)):
        return [_jsonable(v) for v in o]
    if isinstance(o, np.ndarray):
        return _jsonable(o.tolist())
    if isinstance(o, (np.floating, float)):
        return None if not math.isfinite(float(o)) else float(o)
    if isinstance(o, (np.integer,)):
        return int(o)
    if isinstance(o, np.bool_):
        return bool(o)
    return o


class _Steps:
    """Progress over the reproduction steps (tqdm on a TTY, see rotpend.sweep)."""

    def __init__(self, names, progress, log):
        from .sweep import progress_bar
        self.names = list(names)
        self.bar = progress_bar(len(names), "rotpend paper", progress)
        self.bar.set_postfix_str(self.names[0])
        self.log = log
        self.t = time.perf_counter()
        self.times = {}

    def done(self, name):
        now = time.perf_counter()
        self.times[name] = now - self.t
        self.t = now
        k = self.names.index(name)
        if k + 1 < len(self.names):
            self.bar.set_postfix_str(self.names[k + 1], refresh=False)
        self.bar.update(1)
        if self.log:
            self.log(f"{name}: {self.times[name]:.1f} s")

    def close(self):
        self.bar.close()


def reproduce(out="paper-out", params=None, model=None, *, progress=None, log=None,
              dynamic_case=None):
    """Reproduce the paper's results into a folder.

    Parameters
    ----------
    out : path-like
        Output folder (created).
    params : Params, optional
        Parameters (default: :func:`rotpend.presets.paper_params`).
    model : dict, optional
        :class:`rotpend.Model` keyword arguments (default: the paper model,
        :func:`rotpend.presets.paper_model`: buckling basis, one mode, its nodes, beam
        gravity off).
    progress : bool or None
        tqdm progress bar on stderr (None: only on a TTY).
    log : callable, optional
        Called with one line per finished step (timings).
    dynamic_case : dict, optional
        Overrides of :data:`DYNAMIC_CASE` (theta_deg, q0, qdot0, t_end).

    Returns
    -------
    dict
        The report (also written as ``report.json``), with ``comparison`` (paper vs
        rotpend rows), ``results`` (all computed numbers), ``assumptions`` and ``figures``.

    Raises
    ------
    ValueError
        If the parameters are not buckled (M <= M_cr): the paper's results need a fold.
    """
    from .model import Model

    t_start = time.perf_counter()
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    p = paper_params() if params is None else params
    from .config import PAPER_MODEL
    mkw = dict(PAPER_MODEL)
    if model:
        mkw.update(model)
    if not p.load_ratio > 1.0:
        raise ValueError(f"the paper's results need a buckled beam, M / M_cr > 1; got "
                         f"M / M_cr = {p.load_ratio:.4g} (M = {p.M:g} kg, M_cr = {p.M_cr:.4g} kg)")
    case = dict(DYNAMIC_CASE)
    if dynamic_case:
        case.update(dynamic_case)
    m = Model(p, **mkw)
    steps = _Steps(["critical", "fig2", "fig3", "fig4", "fig5", "fig6", "fig7",
                    "beam gravity", "report"], progress, log)
    res = {}
    try:
        # ---------------------------------------------------------------- critical angles
        th0 = m.critical_angle()
        th0_direct = m.critical_angle(method="direct")
        bg = bool(mkw["beam_gravity"])
        th0_el = el.critical_angle(p, beam_gravity=bg)
        res["theta0_amm_deg"] = _deg(th0)
        res["theta0_amm_direct_deg"] = _deg(th0_direct)
        res["theta0_elastica_deg"] = _deg(th0_el)
        strip = p.strip or {}
        res["calibration"] = {
            "width": strip.get("width"), "thickness": strip.get("thickness"),
            "E": strip.get("E"), "density": strip.get("density"),
            "EI": p.EI, "rho": p.rho, "M": p.M, "M_cr": p.M_cr, "load_ratio": p.load_ratio,
            "beam_mass": p.beam_mass, "beam_mass_over_M": p.beam_mass / p.M if p.M else None,
        }
        # equilibrium counts
        counts = {}
        for label, th in (("0", 0.0), ("1", math.radians(1)), ("2", math.radians(2)),
                          ("3", math.radians(3))):
            counts[label] = {"theta_deg": _deg(th), "amm": len(m.equilibria(th)),
                             "elastica": len(el.equilibria(p, th, beam_gravity=bg))}
        # at the fold the merging pair is a double root: counted once (the survivor + it)
        d = math.radians(0.01)
        counts["fold"] = {
            "theta_deg": _deg(th0),
            "amm": 1 + len(m.equilibria(min(th0 * (1 + 1e-9) + 1e-12, math.pi))),
            "elastica": len(el.equilibria(p, th0_el, beam_gravity=bg)),
            "elastica_theta_deg": _deg(th0_el),
            "note": "at theta_0 the unstable and one stable equilibrium merge (double root, "
                    "counted once)",
        }
        counts["fold_minus"] = {"theta_deg": _deg(th0 - d), "amm": len(m.equilibria(th0 - d)),
                                "elastica": len(el.equilibria(p, th0_el - d,
                                                              beam_gravity=bg))}
        counts["fold_plus"] = {"theta_deg": _deg(th0 + d), "amm": len(m.equilibria(th0 + d)),
                               "elastica": len(el.equilibria(p, th0_el + d,
                                                             beam_gravity=bg))}
        res["equilibrium_counts"] = counts
        steps.done("critical")

        # ---------------------------------------------------------------- fig 2: shapes
        panels, eq_tables = [], {}
        for a in SHAPE_ANGLES_DEG:
            th = math.radians(a)
            ea = m.equilibria(th)
            ee = el.equilibria(p, th, beam_gravity=bg)
            panels.append({
                "theta": th,
                "amm": [(*plots.amm_shape(m, e), e.stable) for e in ea],
                # closed-form shapes exist for the tip load only
                "elastica": [] if bg else [(*el.shape(p, e, npts=201, frame="global"), e.stable)
                                           for e in ee],
            })
            eq_tables[f"{a:g}"] = {"theta_deg": a, "amm": [_eq_dict(e) for e in ea],
                                   "elastica": [_el_dict(e) for e in ee]}
        res["equilibria"] = eq_tables
        plots.plot_shapes(panels, p.R, p.L, out / FIGURES["fig2"],
                          suptitle="Fig. 2: equilibrium shapes at hub angles 0, 1, 2, 3 deg "
                                   "(hub grey, dotted: undeformed radial line)")
        steps.done("fig2")

        # ---------------------------------------------------------------- fig 3: S-curve
        sc = m.scurve(-math.pi / 2, math.pi / 2, npts=2001)
        esc = None if bg else el.scurve(p, npts=4001)
        res["scurve"] = {
            "amm_folds": [{"theta_deg": _deg(f.theta), "zeta_A": float(f.zeta_A),
                           "eta_A": float(f.eta_A), "q": [float(v) for v in f.q]}
                          for f in sc.folds],
            "elastica_folds": [] if esc is None else [
                {"theta_deg": _deg(t), "zeta_A": float(z), "psi_tip_deg": _deg(ps)}
                for t, z, ps in esc["folds"]],
        }
        lim = max(4.0, 1.6 * res["theta0_elastica_deg"])
        plots.plot_scurve(sc, esc, out / FIGURES["fig3"], theta_lim_deg=(-lim, lim),
                          title="Fig. 3: S-curve of the equilibria zeta_A vs hub angle "
                                "(saddle nodes at +-theta_0)")
        steps.done("fig3")

        # ---------------------------------------------------------------- fig 4: theta_0(M)
        ratios = LOAD_RATIOS if not bg else np.linspace(LOAD_RATIOS[0], LOAD_RATIOS[-1], 12)
        t_amm = np.full(len(ratios), np.nan)
        t_el = np.full(len(ratios), np.nan)
        with warnings.catch_warnings():
            # above the fold-back ratio the Model warns for every ratio; shaded in the figure
            warnings.simplefilter("ignore", ModelAssumptionWarning)
            for i, r in enumerate(ratios):
                pr = p.replace(M=float(r) * p.M_cr)
                try:
                    t_amm[i] = m.with_params(pr).critical_angle()
                except (ValueError, RuntimeError):
                    pass
                t_el[i] = el.critical_angle(pr, beam_gravity=bg)
        res["theta0_vs_load"] = {"load_ratio": ratios.tolist(), "fold_back_ratio": _FOLD_BACK,
                                 "amm_deg": np.degrees(t_amm).tolist(),
                                 "elastica_deg": np.degrees(t_el).tolist()}
        plots.plot_theta0_vs_load(ratios, t_amm, t_el, out / FIGURES["fig4"],
                                  preset=(p.load_ratio, th0), exp_deg=PAPER_THETA0_EXP_DEG,
                                  fold_back=_FOLD_BACK,
                                  title="Fig. 4: critical hub angle theta_0 vs M / M_cr "
                                        "(tip mass varied, beam fixed)")
        steps.done("fig4")

        # ---------------------------------------------------------------- fig 5
        qg = np.linspace(-1.0, 1.0, 801)
        qz = np.zeros((len(qg), m.modes)); qz[:, 0] = qg
        arg = qg if m.modes == 1 else qz
        curves, roots = [], []
        angles5 = [0.0, math.radians(1), math.radians(2), th0, math.radians(3)]
        for th in angles5:
            f = np.asarray(m.equilibrium_function(arg, th))
            f = f if f.ndim == 1 else f[:, 0]
            V = np.asarray(m.potential(arg, th))
            V0 = float(np.asarray(m.potential(qz[len(qg) // 2] if m.modes > 1 else 0.0, th))
                       .reshape(-1)[0])
            curves.append({"theta": th, "f": f, "V": V - V0,
                           "label": (f"theta = theta_0 = {_deg(th):.4g} deg (fold)"
                                     if th == th0 else None)})
            rr = [(float(e.q[0]), e.stable, 0.0, float(e.energy) - V0)
                  for e in _equilibria_near_fold(m, th) if -1 <= e.q[0] <= 1]
            if th == th0:  # the fold itself (a double root, neither well nor hill)
                for fo in sc.folds:
                    if fo.theta > 0:
                        qf = np.asarray(fo.q, dtype=float)
                        Vf = float(np.asarray(m.potential(qf if m.modes > 1 else qf[0], th))
                                   .reshape(-1)[0])
                        rr.append((float(qf[0]), False, 0.0, Vf - V0))
            roots.append(sorted(rr))
        plots.plot_equilibrium_function(
            qg, curves, out / FIGURES["fig5"], roots=roots,
            title="Fig. 5: equilibrium function and potential-energy wells of the one-mode AMM"
            if m.modes == 1 else f"Fig. 5: equilibrium function (first component) and potential "
                                 f"along q_1 (higher modes at 0) of the {m.modes}-mode AMM")
        res["equilibrium_function"] = {
            "theta_deg": [_deg(t) for t in angles5],
            "zeros_q": [[r[0] for r in rr] for rr in roots],
        }
        steps.done("fig5")

        # ---------------------------------------------------------------- fig 6: dynamics
        res["dynamics"] = _dynamics(m, case, out / FIGURES["fig6"], progress)
        steps.done("fig6")

        # ---------------------------------------------------------------- fig 7
        amm_pts, el_pts, rows = [], [], []
        for a in EXPERIMENT_ANGLES_DEG:
            th = math.radians(a)
            sa = [e for e in m.equilibria(th) if e.stable]
            se = [e for e in el.equilibria(p, th, beam_gravity=bg) if e.stable]
            amm_pts.append([(e.eta_A, e.zeta_A) for e in sa])
            el_pts.append([(e.eta_A, e.zeta_A) for e in se])
            rows.append({"theta_deg": float(a),
                         "amm_stable": [{"eta_A": float(e.eta_A), "zeta_A": float(e.zeta_A)}
                                        for e in sa],
                         "elastica_stable": [{"eta_A": float(e.eta_A),
                                              "zeta_A": float(e.zeta_A)} for e in se]})
        res["experiment_angles"] = rows
        plots.plot_experiment(EXPERIMENT_ANGLES_DEG, amm_pts, el_pts, out / FIGURES["fig7"],
                              amm_curve=sc, el_curve=esc,
                              title="Fig. 7: stable equilibria at the paper's experimental hub "
                                    "angles (model predictions; the measurements are not "
                                    "published as numbers)")
        steps.done("fig7")

        # ---------------------------------------------------------------- beam gravity
        res["beam_gravity"] = _beam_gravity(p, mkw)
        steps.done("beam gravity")

        report = _report(p, mkw, res, case)
        report["runtime_s"] = time.perf_counter() - t_start
        (out / "report.json").write_text(json.dumps(_jsonable(report), indent=1) + "\n")
        (out / "report.md").write_text(_markdown(report))
        steps.done("report")
    finally:
        steps.close()
    return _jsonable(report)


def _equilibria_near_fold(m, th):
    """``m.equilibria(th)``; exactly at a fold the root bracketing can fail (a double
    root): then the equilibria just beyond it (theta + 1e-9 rad) are returned."""
    try:
        return m.equilibria(th)
    except ValueError:
        return m.equilibria(th + math.copysign(1e-9, th))


def _dynamics(m, case, path, progress=None):
    """The paper's dynamic case (hub locked): simulate, classify, plot."""
    from .sweep import locked_outcome, spinner

    th = math.radians(case["theta_deg"])
    with spinner("simulating the dynamic case", progress):
        # dense samples (the accepted steps are too coarse for a smooth phase plot)
        n = m.modes  # q(0) = (q0, 0, ..): the first mode excited, as in the paper
        q0 = case["q0"] if n == 1 else [case["q0"]] + [0.0] * (n - 1)
        qd0 = case["qdot0"] if n == 1 else [case["qdot0"]] + [0.0] * (n - 1)
        oc = locked_outcome(m, th, q0, qd0, case["t_end"],
                            t_eval=np.linspace(0.0, case["t_end"], int(case.get("samples", 30001))))
    r = oc["result"]
    t = np.asarray(r.t)
    q = np.asarray(r.q).reshape(len(t), -1)[:, 0]
    qd = np.asarray(r.qdot).reshape(len(t), -1)[:, 0]
    eqs = oc["equilibria"]
    plots.plot_dynamics(t, q, qd, path, eq_q=[float(e.q[0]) for e in eqs],
                        eq_stable=[e.stable for e in eqs], t_settle=oc["t_settle"],
                        t_trapped=oc["t_trapped"], switches=oc["switches"],
                        title=f"Fig. 6: dynamics with the hub locked at theta = "
                              f"{case['theta_deg']:g} deg, q(0) = {case['q0']:g}, "
                              f"dq/dt(0) = {case['qdot0']:g}")
    fin = oc["final"]
    out = {
        "theta_deg": case["theta_deg"], "q0": case["q0"], "qdot0": case["qdot0"],
        "t_end": case["t_end"], "success": bool(getattr(r, "success", True)),
        "message": str(getattr(r, "message", "")),
        "t_trapped": oc["t_trapped"], "settled_well": oc["well"],
        "t_settle": oc["t_settle"], "settle_band": 0.02,
        "final_equilibrium": _eq_dict(fin) if fin is not None else None,
        "q_end": float(q[-1]), "qdot_end": float(qd[-1]),
        "switches": int(len(oc["switches"])),
        "switch_times": [float(x) for x in oc["switches"]],
        "steps": int(len(t)),
    }
    if hasattr(r, "energy") and len(np.atleast_1d(r.energy)):
        out["energy_start"] = float(np.asarray(r.energy)[0])
        out["energy_end"] = float(np.asarray(r.energy)[-1])
    if hasattr(r, "dissipated"):
        out["dissipated"] = float(np.asarray(r.dissipated)[-1])
    if hasattr(r, "energy_error"):
        out["max_energy_error"] = float(np.max(np.abs(np.asarray(r.energy_error))))
    if hasattr(r, "constraint_residual"):
        out["max_constraint_residual"] = float(np.max(np.asarray(r.constraint_residual)[:, 0]))
    return out


def _beam_gravity(p, mkw):
    """The size of the neglected beam weight: elastica and AMM at theta = 0 with it on."""
    out = {"beam_mass_over_M": p.beam_mass / p.M if p.M else None}
    e_off = [e for e in el.equilibria(p, 0.0) if e.stable and e.zeta_A > 0][0]
    try:
        e_on = [e for e in el.equilibria(p, 0.0, beam_gravity=True)
                if e.stable and e.zeta_A > 0][0]
        out["elastica_tip_angle_deg_off"] = abs(_deg(e_off.tip_angle))
        out["elastica_tip_angle_deg_on"] = abs(_deg(e_on.tip_angle))
        out["elastica_zeta_A_off"] = e_off.zeta_A
        out["elastica_zeta_A_on"] = e_on.zeta_A
        out["elastica_zeta_A_change_pct"] = 100 * (e_on.zeta_A / e_off.zeta_A - 1)
        out["elastica_tip_drop_off"] = p.L - e_off.eta_A
        out["elastica_tip_drop_on"] = p.L - e_on.eta_A
    except Exception as exc:  # noqa: BLE001 - reported, not fatal
        out["elastica_error"] = str(exc)
    return out


def _report(p, mkw, res, case):
    c = res["equilibrium_counts"]
    dyn = res["dynamics"]
    cal = res["calibration"]
    amm = ("one-mode AMM" if mkw["modes"] == 1 else f"{mkw['modes']}-mode AMM") + \
        (", beam gravity on" if mkw["beam_gravity"] else "")
    rows = [
        {"quantity": f"critical hub angle theta_0,sim ({amm})", "unit": "deg",
         "paper": PAPER_THETA0_DEG, "rotpend": res["theta0_amm_deg"],
         "note": "the preset's thickness is calibrated to this value"
                 + ("" if _is_paper_preset(p, mkw) else " (with the one-mode model)")},
        {"quantity": "critical hub angle theta_0,exp (experiment)", "unit": "deg",
         "paper": PAPER_THETA0_EXP_DEG, "rotpend": res["theta0_elastica_deg"],
         "note": "rotpend: the exact elastica (same EI), the model without the one-mode "
                 "stiffening; the paper explains theta_0,exp > theta_0,sim by that stiffening"},
        {"quantity": "theta_0 of the exact elastica"
                     + (" (with the beam's weight)" if mkw["beam_gravity"] else ""),
         "unit": "deg", "paper": None,
         "rotpend": res["theta0_elastica_deg"], "note": "not stated in the paper"},
        {"quantity": "number of equilibria at 0 deg (AMM / elastica)", "unit": "-",
         "paper": 3, "rotpend": f"{c['0']['amm']} / {c['0']['elastica']}", "note": ""},
        {"quantity": "number of equilibria at 1 deg (AMM / elastica)", "unit": "-",
         "paper": 3, "rotpend": f"{c['1']['amm']} / {c['1']['elastica']}", "note": ""},
        {"quantity": "number of equilibria at ~2 deg = at the fold theta_0 (AMM / elastica)",
         "unit": "-", "paper": 2,
         "rotpend": f"{c['fold']['amm']} / {c['fold']['elastica']}",
         "note": f"at theta_0 = {c['fold']['theta_deg']:.3f} deg (AMM), "
                 f"{c['fold']['elastica_theta_deg']:.3f} deg (elastica): one double root"},
        {"quantity": "number of equilibria at exactly 2.00 deg (AMM / elastica)", "unit": "-",
         "paper": None, "rotpend": f"{c['2']['amm']} / {c['2']['elastica']}",
         "note": "2.00 deg lies just below the fold"},
        {"quantity": "number of equilibria at 3 deg (AMM / elastica)", "unit": "-",
         "paper": 1, "rotpend": f"{c['3']['amm']} / {c['3']['elastica']}", "note": ""},
        {"quantity": "dynamic case (1 deg, q(0) = -1): trapped in one well at", "unit": "s",
         "paper": None, "rotpend": dyn["t_trapped"],
         "note": "energy below the saddle barrier from then on; paper: the mass passes over "
                 "the wells and 'settles into one stable equilibrium eventually'"},
        {"quantity": "dynamic case: settling time (2 % band)", "unit": "s",
         "paper": None, "rotpend": dyn["t_settle"],
         "note": f"abs(q - q_eq) <= 2 % of abs(q_eq) from then on (C_q = {p.c_q:g})"},
        {"quantity": "dynamic case: settled well", "unit": "-",
         "paper": "one stable well", "rotpend": _well_text(dyn),
         "note": f"{dyn['switches']} crossings of the unstable equilibrium before"},
        {"quantity": "strip thickness t (calibrated)", "unit": "mm", "paper": None,
         "rotpend": cal["thickness"] * 1e3 if cal["thickness"] else None,
         "note": f"width {cal['width'] * 1e3:.1f} mm assumed" if cal["width"] else ""},
        {"quantity": "bending stiffness EI", "unit": "N m^2", "paper": None,
         "rotpend": cal["EI"], "note": ""},
        {"quantity": "load ratio M / M_cr", "unit": "-", "paper": "> 1, < 9",
         "rotpend": cal["load_ratio"], "note": f"M_cr = {cal['M_cr'] * 1e3:.3f} g"},
        {"quantity": "beam mass / tip mass", "unit": "-", "paper": None,
         "rotpend": cal["beam_mass_over_M"], "note": "beam gravity is off in the model"},
    ]
    return {
        "title": "rotpend reproduction of Gandhi, Joshi, Natarajan, Anand: post-buckled "
                 "ultra-flexible inverted pendulum on a rotating hub",
        "params": p.as_dict(), "strip": p.strip, "model": mkw, "dynamic_case": case,
        "assumptions": _assumptions(p, mkw),
        "comparison": rows, "results": res, "figures": dict(FIGURES),
    }


def _assumptions(p, mkw):
    """The stated assumptions: the preset's list, adapted where the run departs from it."""
    if _is_paper_preset(p, mkw):
        return list(ASSUMPTIONS)
    out = ["this run departs from the paper preset (see 'Parameters' and the model line)"]
    st = p.strip or {}
    if st:
        out.append(f"strip width b = {st['width'] * 1e3:.4g} mm, thickness t = "
                   f"{st['thickness'] * 1e3:.4g} mm"
                   + (" (the preset's calibrated thickness)"
                      if st["thickness"] == paper_params().strip["thickness"] else ""))
    else:
        out.append(f"EI = {p.EI:.6g} N m^2 and rho = {p.rho:.6g} kg/m given directly")
    out.append(f"assumed-mode basis: {mkw['basis']}, {mkw['modes']} mode(s), {mkw['nodes']} "
               "Gauss-Legendre nodes")
    if mkw["beam_gravity"]:
        out.append("beam gravity ON (the paper's appendix leaves it out); the exact elastica "
                   "includes the beam's weight too (shooting), its closed-form shapes and "
                   "S-curve are not drawn")
    else:
        out.append(ASSUMPTIONS[3])
        out.append(ASSUMPTIONS[6])
    out.append(f"hub inertia J = {p.J:g} kg m^2, hub damping c_theta = {p.c_theta:g} N m s/rad, "
               f"C_q = {p.c_q:g} (SI in the q row)")
    out.append(ASSUMPTIONS[5])
    return out


def _is_paper_preset(p, mkw):
    from .config import PAPER_MODEL
    return p == paper_params() and mkw == PAPER_MODEL


def _well_text(dyn):
    w = dyn["settled_well"]
    fe = dyn["final_equilibrium"]
    if fe is None or not w:
        return "not trapped by t_end"
    return (f"{'+' if w > 0 else '-'}1: the stable equilibrium q = {fe['q'][0]:.4f}, "
            f"zeta_A = {fe['zeta_A'] * 1e3:.1f} mm")


def _fmt(v, unit=""):
    if v is None:
        return "not given"
    if isinstance(v, str):
        return v
    if isinstance(v, bool):
        return str(v)
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if not math.isfinite(v):
            return "n/a"
        if abs(v) >= 1e4 or (abs(v) < 1e-3 and v != 0):
            return f"{v:.4g}"
        return f"{v:.4g}" if unit in ("N m^2",) else f"{v:.4f}".rstrip("0").rstrip(".")
    return str(v)


def _markdown(rep):
    r = rep["results"]
    p = rep["params"]
    L = []
    L.append(f"# {rep['title']}\n")
    L.append("Generated by `rotpend paper`. Angles in degrees, SI units otherwise. "
             f"Run time {rep.get('runtime_s', float('nan')):.1f} s.\n")
    L.append("## Paper vs rotpend\n")
    L.append("| quantity | unit | paper | rotpend | note |")
    L.append("|---|---|---|---|---|")
    for row in rep["comparison"]:
        L.append(f"| {row['quantity']} | {row['unit']} | {_fmt(row['paper'])} | "
                 f"{_fmt(row['rotpend'], row['unit'])} | {row['note']} |")
    L.append("")
    L.append("## Assumptions of the model (stated because the paper does not fix them)\n")
    for a in rep["assumptions"]:
        L.append(f"* {a}")
    L.append("")
    L.append("## Parameters\n")
    L.append("| parameter | value |")
    L.append("|---|---|")
    units = {"L": "m", "R": "m", "M": "kg", "EI": "N m^2", "rho": "kg/m", "g": "m/s^2",
             "J": "kg m^2", "c_q": "N m s", "c_theta": "N m s/rad"}
    for k, v in p.items():
        L.append(f"| {k} [{units.get(k, '')}] | {v:.6g} |")
    if rep.get("strip"):
        s = rep["strip"]
        L.append(f"| strip width b [m] | {s['width']:.6g} |")
        L.append(f"| strip thickness t [m] | {s['thickness']:.6g} |")
        L.append(f"| Young's modulus E [Pa] | {s['E']:.6g} |")
        L.append(f"| density [kg/m^3] | {s['density']:.6g} |")
    cal = r["calibration"]
    L.append(f"| M_cr [kg] | {cal['M_cr']:.6g} |")
    L.append(f"| M / M_cr | {cal['load_ratio']:.6g} |")
    m = rep["model"]
    L.append(f"| model | basis {m['basis']}, {m['modes']} mode(s), {m['nodes']} nodes, "
             f"beam gravity {'on' if m['beam_gravity'] else 'off'} |")
    L.append("")
    L.append("## Critical hub angle\n")
    L.append(f"* AMM (continuation): theta_0 = {r['theta0_amm_deg']:.6f} deg; direct "
             f"extended-system solve: {r['theta0_amm_direct_deg']:.6f} deg")
    L.append(f"* exact elastica: theta_0 = {r['theta0_elastica_deg']:.6f} deg")
    L.append(f"* paper: theta_0,sim = {PAPER_THETA0_DEG} deg, theta_0,exp ~ "
             f"{PAPER_THETA0_EXP_DEG} deg\n")
    L.append("## Equilibria at the paper's hub angles (Fig. 2)\n")
    L.append("| theta [deg] | model | zeta_A [mm] | eta_A [mm] | stable |")
    L.append("|---|---|---|---|---|")
    for a, t in r["equilibria"].items():
        for e in t["amm"]:
            L.append(f"| {a} | AMM | {e['zeta_A'] * 1e3:.2f} | {e['eta_A'] * 1e3:.2f} | "
                     f"{'yes' if e['stable'] else 'no'} |")
        for e in t["elastica"]:
            L.append(f"| {a} | elastica | {e['zeta_A'] * 1e3:.2f} | {e['eta_A'] * 1e3:.2f} | "
                     f"{'yes' if e['stable'] else 'no'} |")
    L.append("")
    c = r["equilibrium_counts"]
    L.append("## Equilibrium counts (Fig. 3)\n")
    L.append("Near the fold the AMM is evaluated at its own theta_0 and the elastica at its own "
             "(they differ).\n")
    L.append("| hub angle | AMM | elastica |")
    L.append("|---|---|---|")
    for k in ("0", "1", "2", "fold_minus", "fold", "fold_plus", "3"):
        row = c[k]
        lab = {"fold": "theta_0 (fold)", "fold_minus": "theta_0 - 0.01 deg",
               "fold_plus": "theta_0 + 0.01 deg"}.get(k, f"{row['theta_deg']:g} deg")
        L.append(f"| {lab} | {row['amm']} | {row['elastica']} |")
    L.append("\nThe paper's \"two equilibria at about 2 deg\" is the fold itself "
             "(theta_0 = 2.03 deg), where the unstable equilibrium and one stable one merge; "
             "at exactly 2.00 deg the model still has three.\n")
    L.append("## Dynamic case (Fig. 6)\n")
    d = r["dynamics"]
    L.append(f"Hub locked at {d['theta_deg']:g} deg, q(0) = {d['q0']:g}, dq/dt(0) = "
             f"{d['qdot0']:g}, simulated for {d['t_end']:g} s.\n")
    L.append(f"* trapped in one well (energy below the saddle barrier) at t = "
             f"{_fmt(d['t_trapped'])} s, after {d['switches']} crossings of the unstable "
             f"equilibrium (at t = {', '.join(f'{x:.2f}' for x in d['switch_times'])} s)")
    L.append(f"* settled well: {_well_text(d)}")
    L.append(f"* settling time (|q - q_eq| <= 2 % of |q_eq| from then on): "
             f"{_fmt(d['t_settle'])} s")
    if "dissipated" in d:
        L.append(f"* energy {d['energy_start'] * 1e3:.4f} mJ -> {d['energy_end'] * 1e3:.4f} mJ, "
                 f"dissipated {d['dissipated'] * 1e3:.4f} mJ; max energy-balance error "
                 f"{d.get('max_energy_error', float('nan')):.2g} J, max constraint residual "
                 f"{d.get('max_constraint_residual', float('nan')):.2g} m")
    L.append("")
    L.append("## Experimental hub angles (Fig. 7): stable equilibria\n")
    L.append("| theta [deg] | AMM zeta_A [mm] | AMM eta_A [mm] | elastica zeta_A [mm] | "
             "elastica eta_A [mm] |")
    L.append("|---|---|---|---|---|")
    for row in r["experiment_angles"]:
        az = ", ".join(f"{e['zeta_A'] * 1e3:.1f}" for e in row["amm_stable"])
        ae = ", ".join(f"{e['eta_A'] * 1e3:.1f}" for e in row["amm_stable"])
        ez = ", ".join(f"{e['zeta_A'] * 1e3:.1f}" for e in row["elastica_stable"])
        ee = ", ".join(f"{e['eta_A'] * 1e3:.1f}" for e in row["elastica_stable"])
        L.append(f"| {row['theta_deg']:g} | {az} | {ae} | {ez} | {ee} |")
    L.append("\nThe paper's measured values are shown only in its (missing) figures; the "
             "table gives the model predictions at the same hub angles.\n")
    L.append("## Beam gravity (" + ("on" if rep["model"]["beam_gravity"] else "off")
             + " in the model)\n")
    bg = r["beam_gravity"]
    L.append(f"* the beam weighs {bg['beam_mass_over_M']:.3f} M")
    if "elastica_tip_angle_deg_on" in bg:
        L.append(f"* exact elastica at theta = 0: tip tangent {bg['elastica_tip_angle_deg_off']:.1f} "
                 f"deg without the beam's weight, {bg['elastica_tip_angle_deg_on']:.1f} deg with it; "
                 f"tip deflection zeta_A {bg['elastica_zeta_A_off'] * 1e3:.1f} mm -> "
                 f"{bg['elastica_zeta_A_on'] * 1e3:.1f} mm "
                 f"({bg['elastica_zeta_A_change_pct']:+.0f} %)")
    if not rep["model"]["beam_gravity"]:
        L.append("* so the results above, like the paper's appendix, leave out a 20-30 % effect "
                 "on the tip deflection; `--beam-gravity` turns it on.\n")
    else:
        L.append("* the results above include it (`--beam-gravity`).\n")
    L.append("## Figures\n")
    for k, f in rep["figures"].items():
        L.append(f"* {k}: `{f}`")
    L.append("")
    return "\n".join(L)
