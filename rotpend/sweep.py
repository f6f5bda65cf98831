"""Parameter sweeps: map a quantity over a grid, locally on all cores or on a Dask cluster.

>>> from rotpend.sweep import sweep
>>> res = sweep("n_equilibria", {"theta": [0.0, 0.05]}, processes=1)
>>> res.values.tolist()
[3.0, 1.0]

The module itself is callable (``rotpend.sweep(func, grid)`` is ``rotpend.sweep.sweep``).

A *quantity* is either the name of a built-in one (:data:`QUANTITIES`) or a picklable
callable ``func(model, point) -> float``: ``model`` is the :class:`rotpend.Model` built for
the grid point (base parameters with the point's parameter entries applied) and ``point``
the dict of the point's grid values plus defaults of the non-parameter entries
(``theta`` [rad], ``q0``, ``qdot0``, ``t_end`` [s]).

A *grid* is a dict of lists; the sweep runs over their Cartesian product, the last key
varying fastest. Grid keys:

* parameters: ``M, L, R, EI, rho, g, J, c_q, c_theta`` (:class:`rotpend.Params` fields,
  SI), ``thickness, width, E, density`` (the strip: EI and rho recomputed; needs base
  parameters given as a strip, as the paper preset is), ``load_ratio`` (M = r M_cr, applied
  last);
* ``theta`` (hub angle [rad]), ``q0``, ``qdot0`` (initial modal amplitude and rate),
  ``t_end`` [s] (simulation length).

Execution: ``client`` (a ``dask.distributed.Client``) or ``scheduler`` (its address,
``tcp://host:port``) runs the points on that cluster with ``client.map``/``client.gather``;
otherwise a local ``concurrent.futures.ProcessPoolExecutor`` with ``processes`` workers
(default: all cores), or in this process for ``processes=1``. Every path runs the same
per-point function, so the values agree exactly.
"""
from __future__ import annotations

import csv
import io
import itertools
import json
import math
import os
import sys
import types
import warnings
from dataclasses import dataclass, field

import numpy as np

from .params import Params

__all__ = ["sweep", "SweepResult", "QUANTITIES", "GRID_KEYS", "point_params", "progress_bar",
           "spinner", "locked_outcome", "classify_settling",
           "theta0", "n_equilibria", "zeta_A_stable", "settle_time", "settled_well",
           "DEFAULTS"]

PARAM_GRID_KEYS = ("M", "L", "R", "EI", "rho", "g", "J", "c_q", "c_theta")
STRIP_GRID_KEYS = ("thickness", "width", "E", "density")
OTHER_GRID_KEYS = ("theta", "q0", "qdot0", "t_end")
GRID_KEYS = PARAM_GRID_KEYS + STRIP_GRID_KEYS + ("load_ratio",) + OTHER_GRID_KEYS
#: Units of the grid keys (theta in rad in the API).
AXIS_UNITS = {"M": "kg", "L": "m", "R": "m", "EI": "N m^2", "rho": "kg/m", "g": "m/s^2",
              "J": "kg m^2", "c_q": "N m s", "c_theta": "N m s/rad", "thickness": "m",
              "width": "m", "E": "Pa", "density": "kg/m^3", "load_ratio": "-", "theta": "rad",
              "q0": "-", "qdot0": "1/s", "t_end": "s"}

#: Defaults of the non-parameter point entries: the paper's dynamic case (hub locked at
#: 1 deg, q(0) = -1, qdot(0) = 0) and a simulation long enough to settle.
DEFAULTS = {"theta": math.radians(1.0), "q0": -1.0, "qdot0": 0.0, "t_end": 60.0}


# ----------------------------------------------------------------------------- progress
def progress_bar(total, desc, enabled=None):
    """A tqdm progress bar on stderr, or a silent stand-in.

    Parameters
    ----------
    total : int or None
        Number of steps.
    desc : str
        Label.
    enabled : bool or None
        None: only when stderr is a terminal (TTY); False: never; True: always.
    """
    if enabled is None:
        enabled = bool(getattr(sys.stderr, "isatty", lambda: False)())
    if enabled:
        try:
            from tqdm import tqdm
            return tqdm(total=total, desc=desc, file=sys.stderr, leave=False, dynamic_ncols=True)
        except ImportError:  # pragma: no cover - tqdm is an optional dependency
            pass
    return _NoBar()


class spinner:
    """Context manager: an elapsed-time indicator on stderr while a long call runs.

    For computations that cannot report their progress (one simulation): a tqdm
    display refreshed from a background thread (the Numba integrator releases the
    GIL), shown only after ``delay`` seconds, only on a TTY (``enabled=None``).
    """

    def __init__(self, desc, enabled=None, delay=1.0):
        if enabled is None:
            enabled = bool(getattr(sys.stderr, "isatty", lambda: False)())
        self.enabled = enabled
        self.desc = desc
        self.delay = delay
        self._bar = None
        self._stop = None

    def __enter__(self):
        if not self.enabled:
            return self
        try:
            from tqdm import tqdm
        except ImportError:  # pragma: no cover
            return self
        import threading
        self._bar = tqdm(total=None, desc=self.desc, file=sys.stderr, leave=False,
                         delay=self.delay, bar_format="{desc}: {elapsed} elapsed")
        self._stop = threading.Event()

        def tick():
            while not self._stop.wait(0.25):
                self._bar.refresh()

        self._thread = threading.Thread(target=tick, daemon=True)
        self._thread.start()
        return self

    def __exit__(self, *exc):
        if self._bar is not None:
            self._stop.set()
            self._thread.join()
            self._bar.close()
        return False


class _NoBar:
    def update(self, n=1):
        pass

    def set_postfix_str(self, s, refresh=True):
        pass

    def close(self):
        pass

    def __enter__(self):
        return self

    def __exit__(self, *a):
        return False


# ----------------------------------------------------------------------------- quantities
def theta0(model, point):
    """Critical hub angle theta_0 [rad] (``model.critical_angle()``); needs M > M_cr."""
    return float(model.critical_angle())


def n_equilibria(model, point):
    """Number of AMM equilibria at the hub angle ``point["theta"]``."""
    return float(len(model.equilibria(point["theta"])))


def zeta_A_stable(model, point):
    """zeta_A [m] of the stable equilibrium bent with the tilt at ``point["theta"]``.

    For theta >= 0 the stable equilibrium of largest zeta_A (the one that survives the
    fold), for theta < 0 the one of smallest zeta_A.
    """
    th = point["theta"]
    st = [e for e in model.equilibria(th) if e.stable]
    if not st:
        raise ValueError("no stable equilibrium")
    e = max(st, key=lambda e: e.zeta_A) if th >= 0 else min(st, key=lambda e: e.zeta_A)
    return float(e.zeta_A)


def settle_time(model, point):
    """Time [s] at which the locked-hub simulation from (q0, qdot0) at theta is trapped
    in one well (its energy drops below the saddle barrier; ``SimulationResult.t_settle``).
    NaN when it is not trapped by t_end or there are not two wells."""
    oc = locked_outcome(model, point["theta"], point["q0"], point["qdot0"], point["t_end"],
                        stop_on_settle=_two_wells(model, point["theta"]))
    return float(oc["t_trapped"])


def settled_well(model, point):
    """The well the locked-hub simulation is trapped in: -1 / +1 (the side of the unstable
    equilibrium, ``SimulationResult.settled_well``); 0 when not trapped by t_end or when
    there is only one well."""
    oc = locked_outcome(model, point["theta"], point["q0"], point["qdot0"], point["t_end"],
                        stop_on_settle=_two_wells(model, point["theta"]))
    return float(oc["well"])


def _two_wells(model, theta):
    return sum(e.stable for e in model.equilibria(theta)) >= 2


def locked_outcome(model, theta, q0, qdot0, t_end, settle_tol=0.02, **sim_kw):
    """Simulate with the hub locked at ``theta`` and say where the motion ends.

    Parameters
    ----------
    model : rotpend.Model
    theta : float
        Hub angle [rad].
    q0, qdot0 : float or sequence
        Initial modal amplitude(s) and rate(s).
    t_end : float
        Simulation length [s].
    settle_tol : float
        Band of the settling time: |q - q_eq| <= settle_tol max(|q_eq|, 0.1).
    **sim_kw
        Passed to ``model.simulate``.

    Returns
    -------
    dict
        ``result`` (the SimulationResult), ``equilibria`` (all at theta),
        ``t_trapped`` [s] (energy below the saddle barrier, NaN if never),
        ``well`` (-1 / +1, 0 if not trapped), ``final`` (the stable Equilibrium the
        motion ends at, or None), ``t_settle`` [s] (after it, q stays within the band
        around ``final``; NaN if it does not by t_end), ``switches`` (times [s] at
        which q_1 crossed the unstable equilibrium).
    """
    res = model.simulate(t_end, q0, qdot0, theta=theta, **sim_kw)
    eqs = model.equilibria(theta)
    return classify_settling(res, eqs, settle_tol)


def classify_settling(res, eqs, settle_tol=0.02):
    """Trapping time, well and settling time of a fixed-hub simulation result
    (see :func:`locked_outcome`)."""
    t_tr = getattr(res, "t_settle", None)
    well = int(getattr(res, "settled_well", 0) or 0)
    final = getattr(res, "settled_equilibrium", None)
    stable = [e for e in eqs if e.stable]
    if final is None and len(stable) == 1:
        final = stable[0]
    q_end = np.asarray(res.q)[-1]
    if final is None and stable:
        near = min(stable, key=lambda e: float(np.linalg.norm(np.asarray(e.q) - q_end)))
        if np.linalg.norm(np.asarray(near.q) - q_end) <= settle_tol * max(
                float(np.linalg.norm(near.q)), 0.1):
            final = near
    t_settle = _settle_from_series(res, final, settle_tol)
    sw = np.asarray(getattr(res, "switches", np.zeros(0)), dtype=float).reshape(-1)
    return {"result": res, "equilibria": eqs,
            "t_trapped": math.nan if t_tr is None else float(t_tr), "well": well,
            "final": final, "t_settle": t_settle, "switches": sw}


def _settle_from_series(res, final, tol):
    """First output time after which |q - q_eq| stays within tol max(|q_eq|, 0.1)."""
    if final is None:
        return math.nan
    t = np.asarray(res.t)
    q = np.asarray(res.q).reshape(len(t), -1)
    d = np.linalg.norm(q - np.asarray(final.q), axis=1)
    lim = tol * max(float(np.linalg.norm(final.q)), 0.1)
    out = np.nonzero(d > lim)[0]
    if len(out) == 0:
        return float(t[0])
    k = out[-1]
    if k == len(t) - 1:
        return math.nan
    return float(t[k + 1])


#: Built-in quantities: name -> (function, unit, description).
QUANTITIES = {
    "theta0": (theta0, "rad", "critical hub angle theta_0 (saddle node)"),
    "n_equilibria": (n_equilibria, "-", "number of equilibria at theta"),
    "zeta_A_stable": (zeta_A_stable, "m", "zeta_A of the stable equilibrium bent with the tilt"),
    "settle_time": (settle_time, "s",
                    "time the locked-hub simulation is trapped in one well"),
    "settled_well": (settled_well, "-",
                     "well the locked-hub simulation is trapped in (-1/+1, 0: not trapped)"),
}


# ----------------------------------------------------------------------------- grid
def _check_grid(grid):
    if not isinstance(grid, dict) or not grid:
        raise ValueError("grid must be a non-empty dict of lists, e.g. {'M': [0.04, 0.05]}")
    out = {}
    for k, vals in grid.items():
        if k not in GRID_KEYS:
            raise ValueError(f"unknown grid key {k!r}; allowed: {', '.join(GRID_KEYS)}")
        if isinstance(vals, (str, bytes)) or not hasattr(vals, "__iter__"):
            raise ValueError(f"grid[{k!r}] must be a list of numbers, got {vals!r}")
        vs = []
        for v in vals:
            if isinstance(v, bool) or not isinstance(v, (int, float, np.integer, np.floating)):
                raise ValueError(f"grid[{k!r}] must hold real numbers, got {v!r}")
            v = float(v)
            if not math.isfinite(v):
                raise ValueError(f"grid[{k!r}] values must be finite, got {v}")
            vs.append(v)
        if not vs:
            raise ValueError(f"grid[{k!r}] is empty")
        if k == "theta" and any(abs(v) > math.pi for v in vs):
            raise ValueError("grid['theta'] values must lie in [-pi, pi] rad")
        out[k] = vs
    if "M" in out and "load_ratio" in out:
        raise ValueError("grid keys M and load_ratio conflict: give one of them")
    if "EI" in out and any(k in out for k in ("thickness", "width", "E")):
        raise ValueError("grid key EI conflicts with the strip keys thickness/width/E")
    if "rho" in out and any(k in out for k in ("thickness", "width", "density")):
        raise ValueError("grid key rho conflicts with the strip keys thickness/width/density")
    return out


def point_params(base: Params, point: dict) -> Params:
    """The parameters of one grid point: ``base`` with the point's parameter entries.

    Strip keys rebuild EI and rho from the strip (``base.strip`` must exist);
    ``load_ratio`` sets M = load_ratio * M_cr last.
    """
    direct = {k: point[k] for k in PARAM_GRID_KEYS if k in point}
    strip_upd = {k: point[k] for k in STRIP_GRID_KEYS if k in point}
    p = base
    if strip_upd:
        if not base.strip:
            raise ValueError(f"grid keys {sorted(strip_upd)} need base parameters given as a "
                             "strip (Params.from_strip)")
        s = dict(base.strip)
        s.update(strip_upd)
        fields = {k: getattr(base, k) for k in ("L", "R", "M", "g", "J", "c_q", "c_theta")}
        fields.update({k: v for k, v in direct.items() if k in fields})
        p = Params.from_strip(width=s["width"], thickness=s["thickness"], E=s["E"],
                              density=s["density"], **fields)
        direct = {k: v for k, v in direct.items() if k not in fields}
    if direct:
        p = p.replace(**direct)
    if "load_ratio" in point:
        p = p.replace(M=point["load_ratio"] * p.M_cr)
    return p


def _run_task(task):
    """Evaluate one grid point (runs in a worker). Returns (value, error message or None)."""
    func, base, model_kw, point = task
    full = dict(DEFAULTS)
    full.update(point)
    try:
        from .model import Model
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            p = point_params(base, point)
            m = Model(p, **model_kw)
            f = QUANTITIES[func][0] if isinstance(func, str) else func
            v = float(f(m, full))
        return v, None
    except Exception as e:  # noqa: BLE001 - one failing point must not end the sweep
        msg = str(e).splitlines()[0] if str(e) else type(e).__name__
        return math.nan, f"{type(e).__name__}: {msg}"


# ----------------------------------------------------------------------------- result
@dataclass
class SweepResult:
    """Values of a quantity over a grid.

    Attributes
    ----------
    quantity : str
        Name of the quantity (a built-in name or the callable's ``__name__``).
    unit : str
        Unit of the values (built-ins; "" for callables).
    axes : dict
        Grid key -> list of values (SI, theta in rad), in sweep order.
    points : list of dict
        The grid points, row-major (last key fastest).
    values : ndarray
        One float per point (NaN where the quantity is undefined or failed).
    errors : list of str or None
        Why a point's value is NaN (None where it succeeded).
    """

    quantity: str
    unit: str
    axes: dict
    points: list
    values: np.ndarray
    errors: list = field(default_factory=list)

    @property
    def shape(self):
        """Grid shape (one entry per key)."""
        return tuple(len(v) for v in self.axes.values())

    def array(self):
        """The values reshaped to the grid shape."""
        return np.asarray(self.values, dtype=float).reshape(self.shape)

    def rows(self):
        """One dict per point: grid values, ``value``, ``error``."""
        return [dict(p, value=float(v), error=e)
                for p, v, e in zip(self.points, self.values, self.errors)]

    def to_csv(self, path=None):
        """CSV text (header: grid keys, quantity, error); written to ``path`` if given."""
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        keys = list(self.axes)
        w.writerow(keys + [self.quantity, "error"])
        for p, v, e in zip(self.points, self.values, self.errors):
            w.writerow([repr(p[k]) for k in keys] + [repr(float(v)), e or ""])
        text = buf.getvalue()
        if path is not None:
            with open(path, "w", encoding="utf-8") as f:
                f.write(text)
        return text

    def to_dict(self):
        """JSON-ready dict (NaN as null)."""
        def num(v):
            return None if not math.isfinite(v) else float(v)
        return {"quantity": self.quantity, "unit": self.unit,
                "axes": {k: list(v) for k, v in self.axes.items()},
                "shape": list(self.shape),
                "values": [num(v) for v in self.values],
                "errors": list(self.errors)}

    def plot(self, path, title=None):
        """Draw the result: a heat map for a 2-D grid, a line for a 1-D one.

        Hub angles (the ``theta`` axis, and values in rad) are drawn in degrees. Axes
        with a single value are ignored.

        Raises
        ------
        ValueError
            If more than two axes hold more than one value.
        """
        from . import plots
        keys = list(self.axes)
        multi = [k for k in keys if len(self.axes[k]) > 1]
        if len(multi) > 2:
            raise ValueError(f"a plot shows 1-D or 2-D sweeps; this grid has {len(multi)} axes "
                             "with more than one value")
        ax = {k: (np.degrees(v).tolist() if k == "theta" else list(v))
              for k, v in self.axes.items()}
        label = {k: ("theta [deg]" if k == "theta" else f"{k} [{AXIS_UNITS.get(k, '-')}]")
                 for k in keys}
        vals = np.asarray(self.values, dtype=float)
        unit = self.unit
        if unit == "rad":
            vals, unit = np.degrees(vals), "deg"
        zl = f"{self.quantity} [{unit or '-'}]"
        if len(multi) == 2:
            ky, kx = multi
            # row-major grid order: single-valued axes do not change the layout
            Z = vals.reshape(len(self.axes[ky]), len(self.axes[kx]))
            return plots.plot_heatmap(ax[kx], ax[ky], Z, path, label[kx], label[ky], zl,
                                      title=title,
                                      discrete=self.quantity in ("n_equilibria", "settled_well"))
        k = multi[0] if multi else keys[0]
        return plots.plot_sweep_1d(ax[k], vals, path, label[k], zl, title=title)

    def to_json(self, path=None, indent=1):
        text = json.dumps(self.to_dict(), indent=indent)
        if path is not None:
            with open(path, "w", encoding="utf-8") as f:
                f.write(text + "\n")
        return text


# ----------------------------------------------------------------------------- sweep
def sweep(func, grid, client=None, scheduler=None, processes=None, *, base=None,
          model=None, fixed=None, progress=False, scheduler_timeout=10.0):
    """Evaluate a quantity on every point of a parameter grid.

    Parameters
    ----------
    func : str or callable
        A name of :data:`QUANTITIES` ("theta0", "n_equilibria", "zeta_A_stable",
        "settle_time", "settled_well") or a picklable ``func(model, point) -> float``
        (module-level, so that worker processes can import it).
    grid : dict of list
        Grid key -> values (see the module doc); Cartesian product, last key fastest.
    client : dask.distributed.Client, optional
        Run on this Dask cluster (``client.map`` / ``client.gather``).
    scheduler : str, optional
        Address of a Dask scheduler (``tcp://host:port``); a client is opened and closed.
    processes : int, optional
        Local worker processes (default: all cores); 1 runs in this process.
    base : Params, optional
        Parameters the grid modifies (default: the paper preset).
    model : dict, optional
        :class:`rotpend.Model` keyword arguments (default: the paper model's,
        :func:`rotpend.presets.paper_model`: buckling basis, one mode, beam gravity off).
    fixed : dict, optional
        Values of the non-parameter entries (theta [rad], q0, qdot0, t_end [s]) for every
        point, replacing :data:`DEFAULTS` (grid entries win over them).
    progress : bool or None
        tqdm bar on stderr: True, False, or None (only on a TTY).
    scheduler_timeout : float
        Seconds to wait for the scheduler connection.

    Returns
    -------
    SweepResult
        Values in grid order; points where ``func`` raised are NaN with the reason in
        ``errors`` (e.g. theta0 for M <= M_cr: unbuckled, no fold).
    """
    if isinstance(func, str):
        if func not in QUANTITIES:
            raise ValueError(f"unknown quantity {func!r}; built-in quantities: "
                             + ", ".join(QUANTITIES))
        qname, unit = func, QUANTITIES[func][1]
    elif callable(func):
        qname, unit = getattr(func, "__name__", "value"), ""
    else:
        raise ValueError(f"func must be a quantity name or a callable, got {func!r}")
    axes = _check_grid(grid)
    if base is None:
        from .presets import paper_params
        base = paper_params()
    if not isinstance(base, Params):
        raise ValueError(f"base must be a rotpend.Params, got {type(base).__name__}")
    from .config import PAPER_MODEL
    model_kw = dict(PAPER_MODEL)
    if model:
        model_kw.update(model)
    if "beta_L" in model_kw and model_kw["beta_L"] is not None:
        model_kw["beta_L"] = tuple(model_kw["beta_L"])
    if client is not None and scheduler is not None:
        raise ValueError("give either client or scheduler, not both")
    if processes is not None and (isinstance(processes, bool) or not isinstance(processes, int)
                                  or processes < 1):
        raise ValueError(f"processes must be an integer >= 1, got {processes!r}")
    keys = list(axes)
    points = [dict(zip(keys, combo)) for combo in itertools.product(*axes.values())]
    # check that every point's parameters can be built before starting workers
    for p in points:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            point_params(base, p)
    fx = {}
    for k, v in (fixed or {}).items():
        if k not in OTHER_GRID_KEYS:
            raise ValueError(f"fixed entries must be among {', '.join(OTHER_GRID_KEYS)}, got {k!r}")
        fx[k] = float(_check_grid({k: [v]})[k][0])
    tasks = [(func, base, model_kw, {**fx, **p}) for p in points]
    bar = progress_bar(len(tasks), f"sweep {qname}", progress)
    try:
        if client is not None or scheduler is not None:
            out = _run_dask(tasks, client, scheduler, bar, scheduler_timeout)
        else:
            out = _run_local(tasks, processes, bar)
    finally:
        bar.close()
    values = np.array([v for v, _ in out], dtype=float)
    errors = [e for _, e in out]
    return SweepResult(quantity=qname, unit=unit, axes=axes, points=points, values=values,
                       errors=errors)


def _run_local(tasks, processes, bar):
    n = processes or os.cpu_count() or 1
    n = min(n, len(tasks))
    if n <= 1:
        out = []
        for t in tasks:
            out.append(_run_task(t))
            bar.update(1)
        return out
    import multiprocessing as mp
    from concurrent.futures import ProcessPoolExecutor, as_completed

    out = [None] * len(tasks)
    # spawn: a fresh interpreter per worker (no fork of a process with Numba threads)
    with ProcessPoolExecutor(max_workers=n, mp_context=mp.get_context("spawn")) as ex:
        futs = {ex.submit(_run_task, t): i for i, t in enumerate(tasks)}
        for f in as_completed(futs):
            out[futs[f]] = f.result()
            bar.update(1)
    return out


def _run_dask(tasks, client, scheduler, bar, timeout):
    try:
        from dask.distributed import Client, as_completed
    except ImportError as e:  # pragma: no cover - optional dependency
        raise RuntimeError("Dask is not installed: pip install 'dask[distributed]'") from e
    own = client is None
    if own:
        try:
            client = Client(scheduler, timeout=timeout)
        except (OSError, TimeoutError) as e:
            raise RuntimeError(f"cannot connect to the Dask scheduler at {scheduler}: {e}") \
                from None
    try:
        futures = client.map(_run_task, tasks, pure=False)
        for _ in as_completed(futures):
            bar.update(1)
        return client.gather(futures)
    finally:
        if own:
            client.close()


class _CallableModule(types.ModuleType):
    """Lets ``rotpend.sweep(...)`` call :func:`sweep` while the module stays importable."""

    def __call__(self, *args, **kwargs):
        return sweep(*args, **kwargs)


sys.modules[__name__].__class__ = _CallableModule
