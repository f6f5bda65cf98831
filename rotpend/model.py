"""The user-facing model: parameters + basis + quadrature + generated kernels.

``Model`` binds a :class:`~rotpend.params.Params` to a mode basis, a number of modes
and Gauss-Legendre nodes, and offers the statics (equilibria, stability, folds, the
S-curve) on top of the Numba cores. Dynamics methods live in
:mod:`rotpend.dynamics` and are attached here as methods.
"""
from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field

import numpy as np

from . import statics_core as sc
from .core import HDR, P_M, make_ctx
from .modes import BASES, basis_parameters
from .params import ModelAssumptionWarning, Params, check_real
from .scenes import load_scene

__all__ = ["Model", "Equilibrium", "SCurve", "Fold", "ELASTICA_FOLD_BACK_RATIO", "AccuracyWarning"]

# At theta = 0 the exact elastica's tip tangent reaches 90 deg when
# L sqrt(P/EI) = K(m = 1/2), i.e. P / P_cr = (2 K(1/2) / pi)^2 = 1.39320...
ELASTICA_FOLD_BACK_RATIO = (2 * 1.8540746773013719 / math.pi) ** 2
MIN_RELIABLE_NODES = 4

# The accuracy knob (docs/accuracy-speed.md, docs/accuracy-dynamics.md): Gauss-Legendre
# nodes for every integral and the integrator tolerances, chosen from measured Pareto
# fronts. The number of modes is not part of it: it changes the model (and the paper
# preset is calibrated with one mode), so it stays an explicit choice.
ACCURACY = {
    "fast": {"nodes": 12, "rtol": 1e-6, "atol": 1e-8},
    "default": {"nodes": 16, "rtol": 1e-8, "atol": 1e-10},
    "fine": {"nodes": 32, "rtol": 1e-11, "atol": 1e-13},
}


class AccuracyWarning(UserWarning):
    """A discretisation too coarse to trust (too few quadrature nodes)."""


@dataclass(frozen=True)
class Equilibrium:
    """One static equilibrium at a hub angle.

    Attributes
    ----------
    theta : float
        Hub angle [rad].
    q : ndarray (n,)
        Modal amplitudes (dimensionless).
    eta_A, zeta_A : float
        Tip coordinates in the hub frame (radial from the clamp, tangential) [m].
    stable : bool
        Reduced Hessian positive definite (second variation on the constraint).
    energy : float
        Potential energy U [J].
    hold_torque : float
        Hub torque that holds the configuration, the theta row G_3 = dU/dtheta [N m].
    hessian_eigenvalues : ndarray (n,)
        Eigenvalues of the reduced Hessian d2V/dq2 [J].
    residual : float
        max |dV/dq| / (M g L) at the returned point (scaled residual).
    multiplier : float
        Static Lagrange multiplier lambda = G_eta / A_eta [N].
    """

    theta: float
    q: np.ndarray
    eta_A: float
    zeta_A: float
    stable: bool
    energy: float
    hold_torque: float
    hessian_eigenvalues: np.ndarray
    residual: float
    multiplier: float

    @property
    def kind(self) -> str:
        return "stable" if self.stable else "unstable"


@dataclass(frozen=True)
class Fold:
    """A saddle node of the branch: theta [rad], q (n,), eta_A, zeta_A [m]."""

    theta: float
    q: np.ndarray
    eta_A: float
    zeta_A: float


@dataclass
class SCurve:
    """The branch of equilibria (continuation result), arrays along the branch.

    Attributes
    ----------
    theta : ndarray (m,) [rad]; q : ndarray (m, n); eta_A, zeta_A : ndarray (m,) [m];
    stable : ndarray (m,) bool; energy : ndarray (m,) [J]; hold_torque : ndarray (m,) [N m];
    folds : list of Fold
    """

    theta: np.ndarray
    q: np.ndarray
    eta_A: np.ndarray
    zeta_A: np.ndarray
    stable: np.ndarray
    energy: np.ndarray
    hold_torque: np.ndarray
    folds: list = field(default_factory=list)


def _check_int(name, v, lo, hi):
    if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or not lo <= v <= hi:
        raise ValueError(f"{name} must be an integer in [{lo}, {hi}], got {v!r}")
    return int(v)


class Model:
    """A discretised model of the pendulum.

    Parameters
    ----------
    params : Params
        Physical parameters (SI).
    basis : {"buckling", "cantilever", "loaded"}
        Mode shapes (rotpend.modes). The paper preset uses "buckling".
    modes : int
        Number of assumed modes n (static scenes exist for 1, 2, 3, 4, 6, 8).
    nodes : int, optional
        Gauss-Legendre nodes for the integrals over [0, eta_A] (1..512); default from
        ``accuracy``.
    accuracy : {"fast", "default", "fine"}
        One knob for speed vs accuracy: picks ``nodes`` (unless given) and the default
        integrator tolerances ``rtol``/``atol`` of :meth:`simulate` (see ACCURACY and
        docs/accuracy-speed.md for what each level costs and guarantees).
    beam_gravity : bool
        Model the beam's own weight (the paper's appendix omits it; model-notes 3).
    kbar, beta_L : optional
        Parameters of the "loaded" basis.
    """

    def __init__(self, params: Params, basis="buckling", modes=1, nodes=None,
                 beam_gravity=False, kbar=None, beta_L=None, accuracy="default"):
        if not isinstance(params, Params):
            raise ValueError(f"params must be a rotpend.Params, got {type(params).__name__}")
        if basis not in BASES:
            raise ValueError(f"basis must be one of {sorted(BASES)}, got {basis!r}")
        self.params = params
        self.basis = basis
        if accuracy not in ACCURACY:
            raise ValueError(f"accuracy must be one of {list(ACCURACY)}, got {accuracy!r}")
        self.accuracy = accuracy
        self.rtol = ACCURACY[accuracy]["rtol"]
        self.atol = ACCURACY[accuracy]["atol"]
        self.modes = _check_int("modes", modes, 1, 20)
        self.nodes = _check_int("nodes", ACCURACY[accuracy]["nodes"] if nodes is None else nodes,
                                1, 512)
        self.beam_gravity = bool(beam_gravity)
        self._code, self._bpar = basis_parameters(basis, self.modes, kbar=kbar, beta_L=beta_L)
        self._static = load_scene("static", self.modes, self.beam_gravity)
        self._ks = self._static.statics
        self._kc = self._static.constraint
        self._nres = sc.res_size(self.modes)
        self._ctx = self._make_ctx(len(self._static.OUTPUTS["statics"]), self.modes + 1)
        self._qmax = None
        self._qtan = None
        min_nodes = max(MIN_RELIABLE_NODES, math.ceil(1.5 * self.modes + 4)) if self.modes > 1 \
            else MIN_RELIABLE_NODES
        if self.nodes < min_nodes:
            warnings.warn(
                f"nodes = {self.nodes}: with fewer than {min_nodes} Gauss-Legendre nodes for "
                f"{self.modes} mode(s) the integrals over the beam are not resolved and the "
                "equilibria can be inaccurate or qualitatively wrong (missing or spurious); "
                "use nodes >= 8 for one mode, more for more modes (docs/accuracy-speed.md)",
                AccuracyWarning, stacklevel=2)
        if params.load_ratio > ELASTICA_FOLD_BACK_RATIO and not self.beam_gravity:
            warnings.warn(
                f"M / M_cr = {params.load_ratio:.4g} > {ELASTICA_FOLD_BACK_RATIO:.4f}: the exact "
                "elastica's tip tangent passes 90 deg from the radial direction (the beam "
                "folds back), which the eta-parametrised model cannot represent; its "
                "equilibria there are not physical. Compare with rotpend.elastica.",
                ModelAssumptionWarning, stacklevel=2)

    # ------------------------------------------------------------------ plumbing
    def _par(self, theta=0.0):
        p = self.params
        return np.array([p.M, p.EI, p.rho, p.g, p.R, p.J, p.L, theta], dtype=np.float64)

    def _make_ctx(self, nout, nx):
        p = self.params
        return make_ctx(self._par(), self._code, self._bpar, self.modes, self.nodes, nx, nout,
                        c_q=p.c_q, c_theta=p.c_theta)

    def with_params(self, params: Params) -> "Model":
        """The same discretisation for other parameters."""
        return Model(params, self.basis, self.modes, self.nodes, self.beam_gravity,
                     accuracy=self.accuracy, **self._basis_kw())

    def __repr__(self):
        return (f"Model(basis={self.basis!r}, modes={self.modes}, nodes={self.nodes}, "
                f"beam_gravity={self.beam_gravity}, accuracy={self.accuracy!r}, "
                f"M/M_cr={self.params.load_ratio:.4g})")

    def _q(self, q):
        q = np.atleast_1d(np.asarray(q, dtype=np.float64))
        if q.shape != (self.modes,):
            raise ValueError(f"q must have {self.modes} entries (one per mode), got shape {q.shape}")
        if not np.all(np.isfinite(q)):
            raise ValueError(f"q must be finite, got {q}")
        return np.ascontiguousarray(q)

    @staticmethod
    def _theta(theta):
        return check_real("theta", theta, low=-math.pi, high=math.pi)

    def reduced(self, q, theta):
        """Reduced potential and derivatives at (q, theta): a dict with eta_A, zeta_A,
        V, dV (n,), dV_dtheta (n,), H (n, n), hold_torque, multiplier, stable."""
        q = self._q(q)
        theta = self._theta(theta)
        res = np.empty(self._nres)
        Q = q.reshape(1, -1).copy()
        R = res.reshape(1, -1)
        sc.reduced_many(self._ks, self._kc, self._ctx, Q, theta, R)
        return self._unpack(res)

    def _unpack(self, res):
        n = self.modes
        o = sc.R_DV
        return {
            "eta_A": res[sc.R_EA], "zeta_A": res[sc.R_ZA], "V": res[sc.R_V],
            "hold_torque": res[sc.R_HOLD], "multiplier": res[sc.R_LAM],
            "stable": bool(res[sc.R_STABLE]), "det": res[sc.R_DET], "w_A": res[sc.R_WA],
            "dV": res[o:o + n].copy(), "dV_dtheta": res[o + n:o + 2 * n].copy(),
            "H": res[o + 2 * n:o + 2 * n + n * n].reshape(n, n).copy(),
        }

    def _energy_scale(self):
        p = self.params
        s = p.M * p.g * p.L
        return s if s > 0 else 1.0

    MAX_TIP_TANGENT = math.radians(80.0)

    def _tangent_range(self):
        """|q_1| where the tip tangent (relative to e_n) of q = (q_1, 0, ..) reaches
        80 deg: the eta-parametrised beam cannot fold back past 90 deg (model-notes).
        Depends on the geometry and basis only, not on the loads."""
        if self._qtan is None:
            wmax = 1.0 / math.cos(self.MAX_TIP_TANGENT)
            self._qtan = sc.q1_range(self._ks, self._kc, self._ctx, self.modes, wmax)
        return self._qtan

    def _q1_range(self):
        """|q_1| range of the equilibrium scans: the extent of the branch of equilibria
        (every equilibrium at any hub angle lies on it) with a 5 % margin, at most the
        80 deg tangent range. Computed once per model."""
        if self._qmax is None:
            qt = self._tangent_range()
            ext = max(sc.branch_extent(self._ks, self._kc, self._ctx, self.modes, qt, s)
                      for s in (-1.0, 1.0))
            self._qmax = min(qt, 1.05 * ext)
        return self._qmax

    def _grid(self, qm, npts, tiny=True):
        """q_1 grid on [-qm, qm], denser near 0 (where the branch turns fastest), with
        extra points at qm * 10^-k (k = 2..9) so that the equilibria of loads barely
        above critical (amplitudes ~ sqrt(M/M_cr - 1)) are resolved."""
        u = np.linspace(-1.0, 1.0, npts)
        g = qm * np.sinh(3.0 * u) / math.sinh(3.0)
        if not tiny:
            return np.unique(np.r_[g, 0.0])
        t = qm * 10.0 ** -np.arange(2.0, 10.0)
        return np.unique(np.r_[g, t, -t, 0.0])

    # ------------------------------------------------------------------ statics API
    def potential(self, q, theta):
        """Reduced potential V(q) = U(q, eta_A(q), theta) on the constraint [J].

        ``q`` may be an array of shape (m,) for one mode, or (m, n), giving m values.
        """
        theta = self._theta(theta)
        return self._many(q, theta, sc.R_V)

    def equilibrium_function(self, q, theta):
        """The paper's equilibrium function A1 G2 - A2 G1 (= -A2 dV/dq) [J/m...]; for
        n modes, the vector A_i G_eta - A_eta G_i = -A_eta dV/dq_i (first component
        returned for one mode, shape like q)."""
        theta = self._theta(theta)
        Q, scalar = self._Qarr(q)
        R = self._reduced_rows(Q, theta)
        out = -R[:, sc.R_WA, None] * R[:, sc.R_DV:sc.R_DV + self.modes]
        return out[:, 0] if scalar else out

    def _Qarr(self, q):
        q = np.asarray(q, dtype=np.float64)
        n = self.modes
        if n == 1 and q.ndim <= 1:
            return np.ascontiguousarray(q.reshape(-1, 1)), True
        if q.ndim == 1 and q.shape == (n,):
            return np.ascontiguousarray(q.reshape(1, n)), False
        if q.ndim == 2 and q.shape[1] == n:
            return np.ascontiguousarray(q), False
        raise ValueError(f"q must have shape (m,) for one mode or (m, {n}), got {q.shape}")

    def _reduced_rows(self, Q, theta):
        if not np.all(np.isfinite(Q)):
            raise ValueError("q must be finite")
        R = np.empty((Q.shape[0], self._nres))
        sc.reduced_many(self._ks, self._kc, self._ctx, Q, theta, R)
        return R

    def _many(self, q, theta, col):
        Q, scalar = self._Qarr(q)
        R = self._reduced_rows(Q, theta)
        v = R[:, col]
        if np.ndim(q) == 0:
            return float(v[0])
        return v

    def _make_eq(self, q, theta):
        res = np.empty(self._nres)
        sc.reduced_many(self._ks, self._kc, self._ctx, q.reshape(1, -1).copy(), theta,
                        res.reshape(1, -1))
        d = self._unpack(res)
        return Equilibrium(
            theta=theta, q=q.copy(), eta_A=d["eta_A"], zeta_A=d["zeta_A"],
            stable=d["stable"], energy=d["V"], hold_torque=d["hold_torque"],
            hessian_eigenvalues=np.linalg.eigvalsh(d["H"]),
            residual=float(np.max(np.abs(d["dV"]))) / self._energy_scale(),
            multiplier=d["multiplier"])

    def _scan(self, grid, theta, guess=None):
        n = self.modes
        Q = np.zeros((len(grid), n))
        if guess is not None:
            Q[0, 1:] = guess[1:]
        Q[:, 0] = grid
        g = np.empty(len(grid)); dg = np.empty(len(grid))
        ok = np.empty(len(grid)); eA = np.empty(len(grid))
        sc.scan(self._ks, self._kc, self._ctx, Q, theta, g, dg, ok, eA)
        return Q, g, dg, ok

    def equilibria(self, theta, npts=401):
        """All equilibria at hub angle ``theta`` [rad], sorted by zeta_A.

        Method: the slow curve dV/dq_1 along q_1 (the other modes relaxed) is scanned on
        ``npts`` points; sign changes bracket roots, and every extremum of the curve is
        located too, so that a pair of close roots near a fold (invisible to the grid)
        is still found; each root is refined by Brent's method along the curve and
        polished by a full Newton solve (residual <= 1e-13 M g L).

        Returns
        -------
        list of Equilibrium
        """
        theta = self._theta(theta)
        qm = self._q1_range()
        grid = self._grid(qm, npts)
        npts = len(grid)
        # scan outwards from q_1 = 0 (where the other modes' guess 0 is good) both ways
        i0 = int(np.searchsorted(grid, 0.0))
        Ql, gl, dgl, okl = self._scan(grid[i0::-1], theta)
        Qr, gr, dgr, okr = self._scan(grid[i0:], theta)
        Q = np.vstack([Ql[::-1], Qr[1:]])
        g = np.r_[gl[::-1], gr[1:]]
        dg = np.r_[dgl[::-1], dgr[1:]]
        ok = np.r_[okl[::-1], okr[1:]]

        guess = [Q[0]]

        def gfun(q1):
            return self._scan(np.array([q1]), theta, guess[0])[1][0]

        def dgfun(q1):
            return self._scan(np.array([q1]), theta, guess[0])[2][0]

        from scipy.optimize import brentq

        roots = []
        brackets = []
        for k in range(npts - 1):
            if not (ok[k] and ok[k + 1]):
                continue
            a, b = grid[k], grid[k + 1]
            guess[0] = Q[k]
            if g[k] == 0.0:
                roots.append(a)
            if g[k] * g[k + 1] < 0:
                brackets.append((a, b))
            elif dg[k] * dg[k + 1] < 0:
                # an extremum of g inside: find it, look for a root pair (both ends on
                # the same side of zero, or one end exactly at a root)
                try:
                    e = brentq(dgfun, a, b, xtol=1e-15, rtol=8.9e-16, maxiter=200)
                except ValueError:  # the slope's sign change did not survive re-evaluation
                    continue
                ge = gfun(e)
                ref = g[k + 1] if g[k] == 0.0 else g[k]
                if ge == 0.0 or ge * ref < 0:
                    if g[k] != 0.0:
                        brackets.append((a, e))
                    brackets.append((e, b))
                elif abs(ge) <= 3e-13 * self._energy_scale():
                    # a double root to working precision (theta at a fold)
                    roots.append(e)
        if g[-1] == 0.0:
            roots.append(grid[-1])
        for a, b in brackets:
            guess[0] = Q[min(np.searchsorted(grid, a), len(grid) - 1)]
            try:
                roots.append((brentq(gfun, a, b, xtol=1e-15, rtol=8.9e-16, maxiter=200), guess[0]))
            except ValueError:
                # no sign change on re-evaluation: a (near) double root at a fold
                roots.append((0.5 * (a + b), guess[0]))
        eqs = []
        res = np.empty(self._nres)
        for r, gs in [(r, Q[max(np.searchsorted(grid, r) - 1, 0)]) if np.isscalar(r) else r
                      for r in roots]:
            Qr = self._scan(np.array([r]), theta, gs)[0][0].copy()
            sc.newton_eq(self._ks, self._kc, self._ctx, Qr, theta, res, 50)
            eq = self._make_eq(Qr, theta)
            if not any(np.allclose(eq.q, e.q, atol=1e-12, rtol=1e-9) for e in eqs):
                eqs.append(eq)
        eqs.sort(key=lambda e: e.zeta_A)
        stopped = not (okl[-1] and okr[-1])
        if len(eqs) % 2 == 0 and not any(abs(e.hessian_eigenvalues).min() < 1e-9 * self._energy_scale()
                                        for e in eqs):
            # away from a fold the count is odd (dV/dq_1 has opposite signs at the ends)
            warnings.warn(
                f"equilibria at theta = {theta:.6g} rad may be incomplete: found {len(eqs)} "
                f"(an even count away from a fold){'; the scan along q_1 stopped early' if stopped else ''}. "
                f"With modes={self.modes} the branch need not be monotone in q_1; "
                "compare with fewer modes or rotpend.elastica.", AccuracyWarning, stacklevel=2)
        return eqs

    def scurve(self, theta_min=-math.pi / 2, theta_max=math.pi / 2, npts=2001, q_max=None):
        """The branch of equilibria (zeta_A, eta_A vs theta), with stability and folds.

        The branch is followed with q_1 as the parameter over [-q_max, q_max] (default:
        where eta_A drops to 5 % of L), which passes the folds; points whose theta lies
        outside [theta_min, theta_max] are dropped.

        Returns
        -------
        SCurve
        """
        theta_min = self._theta(theta_min)
        theta_max = self._theta(theta_max)
        if not theta_min < theta_max:
            raise ValueError(f"theta_min must be < theta_max, got {theta_min} and {theta_max}")
        npts = _check_int("npts", npts, 3, 10**7)
        qm = self._q1_range() if q_max is None else check_real("q_max", q_max, low=0, low_open=True)
        grid = self._grid(qm, npts, tiny=False)
        # follow from q1 = 0 outwards in both directions (theta near 0 there)
        mid = int(np.searchsorted(grid, 0.0))
        parts = []
        for sl in (grid[mid::-1], grid[mid:]):
            Q = np.zeros((len(sl), self.modes)); Q[:, 0] = sl
            TH = np.zeros(len(sl)); RES = np.empty((len(sl), self._nres)); ok = np.empty(len(sl))
            sc.branch(self._ks, self._kc, self._ctx, Q, TH, RES, ok)
            parts.append((Q, TH, RES, ok))
        Q = np.vstack([parts[0][0][::-1], parts[1][0][1:]])
        TH = np.r_[parts[0][1][::-1], parts[1][1][1:]]
        RES = np.vstack([parts[0][2][::-1], parts[1][2][1:]])
        ok = np.r_[parts[0][3][::-1], parts[1][3][1:]].astype(bool)
        folds = self._folds_from_branch(Q, TH, RES, ok)
        keep = ok & (TH >= theta_min) & (TH <= theta_max)
        folds = [f for f in folds if theta_min <= f.theta <= theta_max]
        return SCurve(theta=TH[keep], q=Q[keep], eta_A=RES[keep, sc.R_EA],
                      zeta_A=RES[keep, sc.R_ZA], stable=RES[keep, sc.R_STABLE].astype(bool),
                      energy=RES[keep, sc.R_V], hold_torque=RES[keep, sc.R_HOLD], folds=folds)

    def _folds_from_branch(self, Q, TH, RES, ok):
        folds = []
        det = RES[:, sc.R_DET]
        res = np.empty(self._nres)
        for k in range(len(TH) - 1):
            if ok[k] and ok[k + 1] and det[k] * det[k + 1] < 0:
                q = Q[k].copy()
                th = sc.fold_on_branch(self._ks, self._kc, self._ctx, Q[k, 0], Q[k + 1, 0],
                                       q, TH[k], res)
                folds.append(Fold(theta=th, q=q.copy(), eta_A=res[sc.R_EA], zeta_A=res[sc.R_ZA]))
        return folds

    def folds(self, npts=41, side=0):
        """All folds (saddle nodes) of the first-mode branch, by continuation.

        The branch is followed from q_1 = 0 outwards on ``npts`` points per side (``side``
        0: both halves; -1 / +1: the half with q_1 < 0 / > 0); each sign change of
        det(d2V/dq2) is refined on the branch (Illinois method).
        """
        return self._folds(self._ctx, npts, side)

    def _folds(self, ctx, npts, side):
        n = self.modes
        F = np.empty((8, 3 + n))
        # the branch is followed until it ends, so the (load independent) tangent range
        # is enough here
        k = sc.find_folds(self._ks, self._kc, ctx, n, npts, self._tangent_range(), side, F)
        return sorted((Fold(theta=F[i, 0], q=F[i, 3:].copy(), eta_A=F[i, 1], zeta_A=F[i, 2])
                       for i in range(k)), key=lambda f: f.theta)

    def critical_angle(self, method="continuation", npts=17):
        """The critical hub angle theta_0 > 0 [rad]: the fold (saddle node) beyond which
        only one equilibrium remains.

        Parameters
        ----------
        method : {"continuation", "direct"}
            "continuation": det of the reduced Hessian changes sign along the branch,
            refined there (Illinois); "direct": Newton on the extended system
            dV/dq = 0, det(d2V/dq2) = 0 started from the coarse continuation estimate.

        Raises
        ------
        ValueError
            When the branch has no fold (M <= M_cr: unbuckled, a single equilibrium).
        """
        if method not in ("continuation", "direct"):
            raise ValueError(f"method must be 'continuation' or 'direct', got {method!r}")
        return self._critical_angle(self._ctx, method, npts, self.params.load_ratio)

    def _critical_angle(self, ctx, method, npts, ratio):
        # by the symmetry (q, theta) -> (-q, -theta) one half of the branch carries the
        # fold at +theta_0; look there first
        fl = [f for f in self._folds(ctx, npts, -1) if f.theta > 0] or \
            [f for f in self._folds(ctx, npts, 1) if f.theta > 0]
        if not fl:
            raise ValueError(
                f"no fold: M / M_cr = {ratio:.6g} must exceed 1 for the "
                "buckled branch (and its critical hub angle) to exist")
        f = max(fl, key=lambda f: f.theta)
        if method == "continuation":
            return float(f.theta)
        z = np.r_[f.q, f.theta] * (1 + 1e-4)
        res = np.empty(self._nres)
        it = sc.fold_direct(self._ks, self._kc, ctx, z, res, 50)
        if it < 0:
            raise RuntimeError("direct fold solve did not converge")
        return float(z[-1])

    def critical_angle_vs_load(self, ratios, method="continuation"):
        """theta_0 [rad] for each load ratio M / M_cr (the tip mass is varied)."""
        ratios = np.atleast_1d(np.asarray(ratios, dtype=float))
        out = np.empty(ratios.shape)
        Mcr = self.params.M_cr
        for r in ratios.flat:
            check_real("ratios", r, low=1.0, low_open=True)
        if method not in ("continuation", "direct"):
            raise ValueError(f"method must be 'continuation' or 'direct', got {method!r}")
        # same discretisation, only the tip mass changes: reuse this model's kernels and
        # a copy of its context with par[M] replaced (no new Model per ratio)
        ctx = self._ctx.copy()
        for i, r in enumerate(ratios.flat):
            ctx[HDR + P_M] = r * Mcr
            out.flat[i] = self._critical_angle(ctx, method, 17, r)
        if np.max(ratios) > ELASTICA_FOLD_BACK_RATIO:
            warnings.warn(
                f"load ratios above {ELASTICA_FOLD_BACK_RATIO:.4f}: there the exact elastica "
                "folds back past 90 deg, which this model cannot represent"
                + ("; above 9 the one-mode model is outside its assumptions" if np.max(ratios) > 9 else ""),
                ModelAssumptionWarning, stacklevel=2)
        return out

    def shape(self, eq, theta=None, npts=201, frame="global"):
        """The beam's centre line for an equilibrium (or any q on the constraint).

        Parameters
        ----------
        eq : Equilibrium or array_like (n,)
            An equilibrium, or modal amplitudes q (then ``theta`` is needed).
        theta : float, optional
            Hub angle [rad] (taken from ``eq`` when it is an Equilibrium).
        npts : int
            Points along eta in [0, eta_A].
        frame : {"global", "local"}
            "global": (x, y) with x = (R + eta) sin th + zeta cos th,
            y = (R + eta) cos th - zeta sin th (paper, section Elastica); "local": (eta, zeta).

        Returns
        -------
        (ndarray, ndarray)
            Coordinates [m].
        """
        from .modes import mode_shapes

        if isinstance(eq, Equilibrium):
            q, theta, eA = eq.q, eq.theta, eq.eta_A
        else:
            if theta is None:
                raise ValueError("theta is required when eq is an array of modal amplitudes")
            q = self._q(eq)
            theta = self._theta(theta)
            eA = self.reduced(q, theta)["eta_A"]
        if frame not in ("global", "local"):
            raise ValueError(f"frame must be 'global' or 'local', got {frame!r}")
        npts = _check_int("npts", npts, 2, 10**6)
        eta = np.linspace(0.0, eA, npts)
        zeta = mode_shapes(self.basis, self.modes, self.params.L, eta, derivatives=0,
                           **self._basis_kw())[0] @ q
        if frame == "local":
            return eta, zeta
        R = self.params.R
        c, s_ = math.cos(theta), math.sin(theta)
        return (R + eta) * s_ + zeta * c, (R + eta) * c - zeta * s_

    def _basis_kw(self):
        if self.basis == "loaded":
            return {"kbar": float(self._bpar[0]), "beta_L": self._bpar[1:].copy()}
        return {}

    # ------------------------------------------------------------------ dynamics API
    # (implemented in rotpend.dynamics and rotpend.linearize; thin delegations here)
    def simulate(self, t_end, q0, qdot0=0.0, **kwargs):
        """Simulate the pendulum; see :func:`rotpend.dynamics.simulate`."""
        from .dynamics import simulate
        return simulate(self, t_end, q0, qdot0, **kwargs)

    def simulate_many(self, t_end, q0s, qdot0s=0.0, **kwargs):
        """Many simulations in parallel; see :func:`rotpend.dynamics.simulate_many`."""
        from .dynamics import simulate_many
        return simulate_many(self, t_end, q0s, qdot0s, **kwargs)

    def basins(self, theta, q0_range, qdot0_range, **kwargs):
        """Basin-of-attraction map at a locked hub angle; see :func:`rotpend.dynamics.basins`."""
        from .dynamics import basins
        return basins(self, theta, q0_range, qdot0_range, **kwargs)

    def linearize(self, equilibrium, hub="driven", **kwargs):
        """State-space linearisation at an equilibrium; see :func:`rotpend.linearize.linearize`."""
        from .linearize import linearize
        return linearize(self, equilibrium, hub=hub, **kwargs)
