"""Adaptive explicit Runge-Kutta integration whose time loop runs entirely in Numba.

Two methods are provided, both reproducing the algorithms of SciPy's
:func:`scipy.integrate.solve_ivp` (module ``scipy/integrate/_ivp/rk.py`` and
``dop853_coefficients.py``) step for step:

``"RK45"``
    The Dormand-Prince 5(4) pair [DP80]_ with local extrapolation and Shampine's
    quartic dense output [Sh86]_.
``"DOP853"``
    Hairer's explicit Runge-Kutta method of order 8 with the 5th and 3rd order
    embedded error estimates and the 7th-order dense output, which costs three extra
    right-hand-side evaluations per step ([HNW93]_, Sec. II.5 and II.6).

What is mirrored from SciPy, exactly: the Butcher tableaux, the interpolation
coefficients, the RMS error norm with scale ``atol + rtol * max(|y|, |y_new|)``, the
step-size controller (``SAFETY = 0.9``, ``MIN_FACTOR = 0.2``, ``MAX_FACTOR = 10``,
exponent ``-1 / (error_estimator_order + 1)``, no step increase right after a
rejection), the starting step of ``select_initial_step`` ([HNW93]_, Sec. II.4), the
``max_step``/``first_step`` handling, the minimum step ``10 * spacing(t)``, the event
detection (sign change of ``g`` between consecutive accepted steps, root by Brent's
method on the dense output with ``xtol = rtol = 4 * eps``, the same terminal-event
bookkeeping) and the counting of ``nfev``.  On the same right-hand side the accepted
steps, the dense output, the events and ``nfev`` therefore agree with ``solve_ivp`` to
rounding (about 1e-12 relative, the only differences being the summation order of
dot products).

What is added: Hairer's stiffness test (see :func:`solve`), detection of non-finite
right-hand-side values, a cap on the number of steps, and an optional post-step hook
(projection onto a constraint manifold).

Design
------
The right-hand side, the event function, the post-step hook and the two generated
kernels the right-hand side needs are all passed to the compiled core as Numba
first-class function values (the types in :mod:`rotpend.nbtypes`).  The core is
compiled once, with an explicit signature and ``cache=True``; it calls the functions
through pointers, so regenerating a kernel or writing a new right-hand side never
invalidates (or, worse, silently reuses) the cached integrator.  The integrator never
calls the kernels itself, it only forwards them to ``rhs``/``event``/``post``.

References
----------
.. [DP80] J. R. Dormand, P. J. Prince, "A family of embedded Runge-Kutta formulae",
   Journal of Computational and Applied Mathematics 6(1), 19-26, 1980.
.. [Sh86] L. F. Shampine, "Some practical Runge-Kutta formulas", Mathematics of
   Computation 46(173), 135-150, 1986.
.. [HNW93] E. Hairer, S. P. Norsett, G. Wanner, "Solving Ordinary Differential
   Equations I: Nonstiff Problems", 2nd ed., Springer, 1993: Sec. II.4 (automatic step
   size control and starting step), II.5 (DOP853), II.6 (dense output); the stiffness
   test is the one of Hairer's Fortran codes DOPRI5 and DOP853 described there (see
   also Hairer & Wanner, "Solving ODEs II", Sec. IV.2).
.. [SciPy] P. Virtanen et al., "SciPy 1.0: fundamental algorithms for scientific
   computing in Python", Nature Methods 17, 261-272, 2020; the implementation mirrored
   here is ``scipy.integrate._ivp.rk`` (classes ``RK45`` and ``DOP853``) and
   ``scipy.integrate._ivp.ivp`` (event handling).
"""
from __future__ import annotations

import math
import numbers

import numpy as np
from numba import boolean, float64, int64, njit, types
from numba.core.dispatcher import Dispatcher
from scipy.optimize import OptimizeResult

from rotpend.nbtypes import (
    A1,
    A2,
    A3,
    EVENT_SIG,
    KERNEL_SIG,
    POST_SIG,
    RHS_SIG,
    EventType,
    KernelType,
    PostType,
    RhsType,
)

__all__ = [
    "solve",
    "IntegrationResult",
    "DenseSolution",
    "dummy_kernel",
    "dummy_event",
    "dummy_post",
    "core_dispatcher",
    "CORE_SIG",
    "METHODS",
]

EPS = np.finfo(float).eps

# ----------------------------------------------------------------------------------
# Method codes, status codes
# ----------------------------------------------------------------------------------
METHOD_RK45 = 0
METHOD_DOP853 = 1
METHODS = {"RK45": METHOD_RK45, "DOP853": METHOD_DOP853}

# Reason codes returned by the core (mapped to ``status`` by :func:`solve`).
_CODE_RUNNING = -100
_CODE_FINISHED = 0
_CODE_TERMINAL = 1
_CODE_MAX_STEPS = 2
_CODE_TOO_SMALL = 3
_CODE_STIFF = 4
_CODE_NONFINITE = 5
_CODE_NAN_STEP = 6

# Step-size controller, as in scipy/integrate/_ivp/rk.py.
SAFETY = 0.9
MIN_FACTOR = 0.2
MAX_FACTOR = 10.0

# Hairer's stiffness test: a step "looks stiff" when h*|lambda| exceeds this bound
# (about the size of the real stability interval); 15 such steps without a run of
# 6 non-stiff ones in between stop the integration.
_STIFF_BOUND_RK45 = 3.25
_STIFF_BOUND_DOP853 = 6.1
_STIFF_HITS = 15
_STIFF_RESET = 6

# ----------------------------------------------------------------------------------
# Tableaux (copied from scipy/integrate/_ivp/rk.py and dop853_coefficients.py)
# ----------------------------------------------------------------------------------
_RK45_C = np.array([0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1], dtype=np.float64)
_RK45_A = np.zeros((7, 7))
_RK45_A[:6, :5] = np.array([
    [0, 0, 0, 0, 0],
    [1 / 5, 0, 0, 0, 0],
    [3 / 40, 9 / 40, 0, 0, 0],
    [44 / 45, -56 / 15, 32 / 9, 0, 0],
    [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729, 0],
    [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656],
])
_RK45_B = np.array([35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84])
_RK45_E = np.array([-71 / 57600, 0, 71 / 16695, -71 / 1920, 17253 / 339200, -22 / 525,
                    1 / 40])
_RK45_P = np.array([
    [1, -8048581381 / 2820520608, 8663915743 / 2820520608,
     -12715105075 / 11282082432],
    [0, 0, 0, 0],
    [0, 131558114200 / 32700410799, -68118460800 / 10900136933,
     87487479700 / 32700410799],
    [0, -1754552775 / 470086768, 14199869525 / 1410260304,
     -10690763975 / 1880347072],
    [0, 127303824393 / 49829197408, -318862633887 / 49829197408,
     701980252875 / 199316789632],
    [0, -282668133 / 205662961, 2019193451 / 616988883, -1453857185 / 822651844],
    [0, 40617522 / 29380423, -110615467 / 29380423, 69997945 / 29380423],
])

_DOP_N_STAGES = 12
_DOP_N_STAGES_EXTENDED = 16
_DOP_INTERPOLATOR_POWER = 7

_DOP_C = np.array([
    0.0,
    0.526001519587677318785587544488e-01,
    0.789002279381515978178381316732e-01,
    0.118350341907227396726757197510,
    0.281649658092772603273242802490,
    0.333333333333333333333333333333,
    0.25,
    0.307692307692307692307692307692,
    0.651282051282051282051282051282,
    0.6,
    0.857142857142857142857142857142,
    1.0,
    1.0,
    0.1,
    0.2,
    0.777777777777777777777777777778,
])

_DOP_A = np.zeros((_DOP_N_STAGES_EXTENDED, _DOP_N_STAGES_EXTENDED))
_DOP_A[1, 0] = 5.26001519587677318785587544488e-2

_DOP_A[2, 0] = 1.97250569845378994544595329183e-2
_DOP_A[2, 1] = 5.91751709536136983633785987549e-2

_DOP_A[3, 0] = 2.95875854768068491816892993775e-2
_DOP_A[3, 2] = 8.87627564304205475450678981324e-2

_DOP_A[4, 0] = 2.41365134159266685502369798665e-1
_DOP_A[4, 2] = -8.84549479328286085344864962717e-1
_DOP_A[4, 3] = 9.24834003261792003115737966543e-1

_DOP_A[5, 0] = 3.7037037037037037037037037037e-2
_DOP_A[5, 3] = 1.70828608729473871279604482173e-1
_DOP_A[5, 4] = 1.25467687566822425016691814123e-1

_DOP_A[6, 0] = 3.7109375e-2
_DOP_A[6, 3] = 1.70252211019544039314978060272e-1
_DOP_A[6, 4] = 6.02165389804559606850219397283e-2
_DOP_A[6, 5] = -1.7578125e-2

_DOP_A[7, 0] = 3.70920001185047927108779319836e-2
_DOP_A[7, 3] = 1.70383925712239993810214054705e-1
_DOP_A[7, 4] = 1.07262030446373284651809199168e-1
_DOP_A[7, 5] = -1.53194377486244017527936158236e-2
_DOP_A[7, 6] = 8.27378916381402288758473766002e-3

_DOP_A[8, 0] = 6.24110958716075717114429577812e-1
_DOP_A[8, 3] = -3.36089262944694129406857109825
_DOP_A[8, 4] = -8.68219346841726006818189891453e-1
_DOP_A[8, 5] = 2.75920996994467083049415600797e1
_DOP_A[8, 6] = 2.01540675504778934086186788979e1
_DOP_A[8, 7] = -4.34898841810699588477366255144e1

_DOP_A[9, 0] = 4.77662536438264365890433908527e-1
_DOP_A[9, 3] = -2.48811461997166764192642586468
_DOP_A[9, 4] = -5.90290826836842996371446475743e-1
_DOP_A[9, 5] = 2.12300514481811942347288949897e1
_DOP_A[9, 6] = 1.52792336328824235832596922938e1
_DOP_A[9, 7] = -3.32882109689848629194453265587e1
_DOP_A[9, 8] = -2.03312017085086261358222928593e-2

_DOP_A[10, 0] = -9.3714243008598732571704021658e-1
_DOP_A[10, 3] = 5.18637242884406370830023853209
_DOP_A[10, 4] = 1.09143734899672957818500254654
_DOP_A[10, 5] = -8.14978701074692612513997267357
_DOP_A[10, 6] = -1.85200656599969598641566180701e1
_DOP_A[10, 7] = 2.27394870993505042818970056734e1
_DOP_A[10, 8] = 2.49360555267965238987089396762
_DOP_A[10, 9] = -3.0467644718982195003823669022

_DOP_A[11, 0] = 2.27331014751653820792359768449
_DOP_A[11, 3] = -1.05344954667372501984066689879e1
_DOP_A[11, 4] = -2.00087205822486249909675718444
_DOP_A[11, 5] = -1.79589318631187989172765950534e1
_DOP_A[11, 6] = 2.79488845294199600508499808837e1
_DOP_A[11, 7] = -2.85899827713502369474065508674
_DOP_A[11, 8] = -8.87285693353062954433549289258
_DOP_A[11, 9] = 1.23605671757943030647266201528e1
_DOP_A[11, 10] = 6.43392746015763530355970484046e-1

_DOP_A[12, 0] = 5.42937341165687622380535766363e-2
_DOP_A[12, 5] = 4.45031289275240888144113950566
_DOP_A[12, 6] = 1.89151789931450038304281599044
_DOP_A[12, 7] = -5.8012039600105847814672114227
_DOP_A[12, 8] = 3.1116436695781989440891606237e-1
_DOP_A[12, 9] = -1.52160949662516078556178806805e-1
_DOP_A[12, 10] = 2.01365400804030348374776537501e-1
_DOP_A[12, 11] = 4.47106157277725905176885569043e-2

_DOP_A[13, 0] = 5.61675022830479523392909219681e-2
_DOP_A[13, 6] = 2.53500210216624811088794765333e-1
_DOP_A[13, 7] = -2.46239037470802489917441475441e-1
_DOP_A[13, 8] = -1.24191423263816360469010140626e-1
_DOP_A[13, 9] = 1.5329179827876569731206322685e-1
_DOP_A[13, 10] = 8.20105229563468988491666602057e-3
_DOP_A[13, 11] = 7.56789766054569976138603589584e-3
_DOP_A[13, 12] = -8.298e-3

_DOP_A[14, 0] = 3.18346481635021405060768473261e-2
_DOP_A[14, 5] = 2.83009096723667755288322961402e-2
_DOP_A[14, 6] = 5.35419883074385676223797384372e-2
_DOP_A[14, 7] = -5.49237485713909884646569340306e-2
_DOP_A[14, 10] = -1.08347328697249322858509316994e-4
_DOP_A[14, 11] = 3.82571090835658412954920192323e-4
_DOP_A[14, 12] = -3.40465008687404560802977114492e-4
_DOP_A[14, 13] = 1.41312443674632500278074618366e-1

_DOP_A[15, 0] = -4.28896301583791923408573538692e-1
_DOP_A[15, 5] = -4.69762141536116384314449447206
_DOP_A[15, 6] = 7.68342119606259904184240953878
_DOP_A[15, 7] = 4.06898981839711007970213554331
_DOP_A[15, 8] = 3.56727187455281109270669543021e-1
_DOP_A[15, 12] = -1.39902416515901462129418009734e-3
_DOP_A[15, 13] = 2.9475147891527723389556272149
_DOP_A[15, 14] = -9.15095847217987001081870187138

_DOP_B = _DOP_A[_DOP_N_STAGES, :_DOP_N_STAGES].copy()

_DOP_E3 = np.zeros(_DOP_N_STAGES + 1)
_DOP_E3[:-1] = _DOP_B.copy()
_DOP_E3[0] -= 0.244094488188976377952755905512
_DOP_E3[8] -= 0.733846688281611857341361741547
_DOP_E3[11] -= 0.220588235294117647058823529412e-1

_DOP_E5 = np.zeros(_DOP_N_STAGES + 1)
_DOP_E5[0] = 0.1312004499419488073250102996e-1
_DOP_E5[5] = -0.1225156446376204440720569753e+1
_DOP_E5[6] = -0.4957589496572501915214079952
_DOP_E5[7] = 0.1664377182454986536961530415e+1
_DOP_E5[8] = -0.3503288487499736816886487290
_DOP_E5[9] = 0.3341791187130174790297318841
_DOP_E5[10] = 0.8192320648511571246570742613e-1
_DOP_E5[11] = -0.2235530786388629525884427845e-1

# Dense output: the first 3 rows of F are computed separately.
_DOP_D = np.zeros((_DOP_INTERPOLATOR_POWER - 3, _DOP_N_STAGES_EXTENDED))
_DOP_D[0, 0] = -0.84289382761090128651353491142e+1
_DOP_D[0, 5] = 0.56671495351937776962531783590
_DOP_D[0, 6] = -0.30689499459498916912797304727e+1
_DOP_D[0, 7] = 0.23846676565120698287728149680e+1
_DOP_D[0, 8] = 0.21170345824450282767155149946e+1
_DOP_D[0, 9] = -0.87139158377797299206789907490
_DOP_D[0, 10] = 0.22404374302607882758541771650e+1
_DOP_D[0, 11] = 0.63157877876946881815570249290
_DOP_D[0, 12] = -0.88990336451333310820698117400e-1
_DOP_D[0, 13] = 0.18148505520854727256656404962e+2
_DOP_D[0, 14] = -0.91946323924783554000451984436e+1
_DOP_D[0, 15] = -0.44360363875948939664310572000e+1

_DOP_D[1, 0] = 0.10427508642579134603413151009e+2
_DOP_D[1, 5] = 0.24228349177525818288430175319e+3
_DOP_D[1, 6] = 0.16520045171727028198505394887e+3
_DOP_D[1, 7] = -0.37454675472269020279518312152e+3
_DOP_D[1, 8] = -0.22113666853125306036270938578e+2
_DOP_D[1, 9] = 0.77334326684722638389603898808e+1
_DOP_D[1, 10] = -0.30674084731089398182061213626e+2
_DOP_D[1, 11] = -0.93321305264302278729567221706e+1
_DOP_D[1, 12] = 0.15697238121770843886131091075e+2
_DOP_D[1, 13] = -0.31139403219565177677282850411e+2
_DOP_D[1, 14] = -0.93529243588444783865713862664e+1
_DOP_D[1, 15] = 0.35816841486394083752465898540e+2

_DOP_D[2, 0] = 0.19985053242002433820987653617e+2
_DOP_D[2, 5] = -0.38703730874935176555105901742e+3
_DOP_D[2, 6] = -0.18917813819516756882830838328e+3
_DOP_D[2, 7] = 0.52780815920542364900561016686e+3
_DOP_D[2, 8] = -0.11573902539959630126141871134e+2
_DOP_D[2, 9] = 0.68812326946963000169666922661e+1
_DOP_D[2, 10] = -0.10006050966910838403183860980e+1
_DOP_D[2, 11] = 0.77771377980534432092869265740
_DOP_D[2, 12] = -0.27782057523535084065932004339e+1
_DOP_D[2, 13] = -0.60196695231264120758267380846e+2
_DOP_D[2, 14] = 0.84320405506677161018159903784e+2
_DOP_D[2, 15] = 0.11992291136182789328035130030e+2

_DOP_D[3, 0] = -0.25693933462703749003312586129e+2
_DOP_D[3, 5] = -0.15418974869023643374053993627e+3
_DOP_D[3, 6] = -0.23152937917604549567536039109e+3
_DOP_D[3, 7] = 0.35763911791061412378285349910e+3
_DOP_D[3, 8] = 0.93405324183624310003907691704e+2
_DOP_D[3, 9] = -0.37458323136451633156875139351e+2
_DOP_D[3, 10] = 0.10409964950896230045147246184e+3
_DOP_D[3, 11] = 0.29840293426660503123344363579e+2
_DOP_D[3, 12] = -0.43533456590011143754432175058e+2
_DOP_D[3, 13] = 0.96324553959188282948394950600e+2
_DOP_D[3, 14] = -0.39177261675615439165231486172e+2
_DOP_D[3, 15] = -0.14972683625798562581422125276e+3

# Number of interpolation coefficient rows per step.
_NCOEF_RK45 = 4
_NCOEF_DOP853 = _DOP_INTERPOLATOR_POWER

# Brent's method settings used by solve_ivp for events.
_BRENT_XTOL = 4 * EPS
_BRENT_RTOL = 4 * EPS
_BRENT_MAXITER = 100


# ----------------------------------------------------------------------------------
# Dummy functions for callers without kernels / events / post hook
# ----------------------------------------------------------------------------------
@njit(KERNEL_SIG, cache=True)
def dummy_kernel(x, xd, par, eta, wts, B, tip, out):
    """Kernel with ``nbtypes.KERNEL_SIG`` that does nothing (placeholder argument)."""
    return None


@njit(EVENT_SIG, cache=True)
def dummy_event(kernel_a, kernel_b, t, y, ctx, g):
    """Event function with ``nbtypes.EVENT_SIG`` that writes nothing (use with m = 0)."""
    return None


@njit(POST_SIG, cache=True)
def dummy_post(kernel_a, kernel_b, t, y, ctx):
    """Post-step hook with ``nbtypes.POST_SIG`` that leaves ``y`` unchanged."""
    return None


# ----------------------------------------------------------------------------------
# Small compiled helpers
# ----------------------------------------------------------------------------------
@njit(cache=True, error_model="numpy")
def _pymax(a, b):
    """Python's ``max(a, b)``: ``a`` unless ``b > a`` (so a NaN ``b`` is ignored)."""
    return b if b > a else a


@njit(cache=True, error_model="numpy")
def _pymin(a, b):
    """Python's ``min(a, b)``: ``a`` unless ``b < a``."""
    return b if b < a else a


@njit(cache=True, error_model="numpy")
def _all_finite(x):
    for i in range(x.shape[0]):
        if not math.isfinite(x[i]):
            return False
    return True


@njit(cache=True, error_model="numpy")
def _mv(K, s, coeffs, out):
    """``out = K[:s].T @ coeffs[:s]``, computed the way NumPy computes it.

    Rounding matters here: the embedded error estimate is a sum of nearly cancelling
    terms, so a different summation order changes ``error_norm`` in its 6th-8th digit
    and the step sequence would drift away from SciPy's.  NumPy evaluates this product
    with BLAS ``gemv`` (``ddot`` when ``n == 1``); Numba's ``np.dot`` calls the same
    BLAS routines (through SciPy's BLAS), which gives bit-identical results.
    """
    n = K.shape[1]
    if n == 1:
        out[0] = np.dot(K.reshape(K.shape[0] * K.shape[1])[:s], coeffs[:s])
    else:
        np.dot(K[:s].T, coeffs[:s], out)


@njit(cache=True, error_model="numpy")
def _rms_sq(x):
    """``np.linalg.norm(x) ** 2`` as NumPy computes it: ``sqrt(dot(x, x)) ** 2``."""
    return math.sqrt(np.dot(x, x)) ** 2


@njit(cache=True, error_model="numpy")
def _grow1(a, cap):
    b = np.empty(cap, dtype=a.dtype)
    b[: a.shape[0]] = a
    return b


@njit(cache=True, error_model="numpy")
def _grow2(a, cap):
    b = np.empty((cap, a.shape[1]), dtype=a.dtype)
    b[: a.shape[0], :] = a
    return b


@njit(cache=True, error_model="numpy")
def _grow3(a, cap):
    b = np.empty((cap, a.shape[1], a.shape[2]), dtype=a.dtype)
    b[: a.shape[0], :, :] = a
    return b


@njit(cache=True, error_model="numpy")
def _dense_eval(method, t_old, h, y_old, coef, t, out):
    """Evaluate one step's interpolant at ``t`` into ``out`` (SciPy's formulas)."""
    n = y_old.shape[0]
    x = (t - t_old) / h
    if method == METHOD_RK45:
        # y = y_old + h * Q @ [x, x^2, x^3, x^4]   (RkDenseOutput)
        p1 = x
        p2 = p1 * x
        p3 = p2 * x
        p4 = p3 * x
        for i in range(n):
            s = coef[0, i] * p1 + coef[1, i] * p2 + coef[2, i] * p3 + coef[3, i] * p4
            out[i] = h * s + y_old[i]
    else:
        # Dop853DenseOutput: Horner-like scheme alternating x and (1 - x).
        nc = coef.shape[0]
        xm = 1 - x
        for i in range(n):
            y = 0.0
            for k in range(nc):
                y += coef[nc - 1 - k, i]
                if k % 2 == 0:
                    y *= x
                else:
                    y *= xm
            out[i] = y + y_old[i]


@njit(cache=True, error_model="numpy")
def _build_dense(method, rhs, kernel_a, kernel_b, ctx, t_old, h, y_old, y_new, K, acc,
                 ytmp, coef):
    """Interpolation coefficients of the last step into ``coef``.

    Returns the number of right-hand-side evaluations spent (3 for DOP853, 0 for RK45).
    """
    n = y_old.shape[0]
    if method == METHOD_RK45:
        # Q = K.T @ P, stored transposed: coef[k, i] = Q[i, k]
        for k in range(_NCOEF_RK45):
            for i in range(n):
                s = 0.0
                for j in range(7):
                    p = _RK45_P[j, k]
                    if p != 0.0:
                        s += K[j, i] * p
                coef[k, i] = s
        return 0
    # DOP853: three extra stages, then F.
    for s in range(_DOP_N_STAGES + 1, _DOP_N_STAGES_EXTENDED):
        _mv(K, s, _DOP_A[s], acc)
        for i in range(n):
            ytmp[i] = y_old[i] + acc[i] * h
        rhs(kernel_a, kernel_b, t_old + _DOP_C[s] * h, ytmp, ctx, K[s])
    for i in range(n):
        f_old = K[0, i]
        f_new = K[_DOP_N_STAGES, i]
        dy = y_new[i] - y_old[i]
        coef[0, i] = dy
        coef[1, i] = h * f_old - dy
        coef[2, i] = 2 * dy - h * (f_new + f_old)
        for r in range(_DOP_INTERPOLATOR_POWER - 3):
            s = 0.0
            for j in range(_DOP_N_STAGES_EXTENDED):
                d = _DOP_D[r, j]
                if d != 0.0:
                    s += d * K[j, i]
            coef[3 + r, i] = h * s
    return 3


@njit(cache=True, error_model="numpy")
def _event_value(j, tq, method, t_old, h, y_old, coef, event, kernel_a, kernel_b, ctx,
                 yi, gtmp):
    _dense_eval(method, t_old, h, y_old, coef, tq, yi)
    event(kernel_a, kernel_b, tq, yi, ctx, gtmp)
    return gtmp[j]


@njit(cache=True, error_model="numpy")
def _brent_event(j, xa, xb, method, t_old, h, y_old, coef, event, kernel_a, kernel_b,
                 ctx, yi, gtmp):
    """Root of ``g_j(t, sol(t))`` in ``[xa, xb]`` by Brent's method.

    Same algorithm and tolerances as ``scipy.optimize.brentq(..., xtol=4*eps,
    rtol=4*eps)`` used by ``solve_ivp``.  If the interpolant does not bracket a sign
    change (possible when a post-step projection moved the end point, or by
    rounding), the end of the step is returned.
    """
    xtol = _BRENT_XTOL
    rtol = _BRENT_RTOL
    xpre = xa
    xcur = xb
    fpre = _event_value(j, xpre, method, t_old, h, y_old, coef, event, kernel_a,
                        kernel_b, ctx, yi, gtmp)
    fcur = _event_value(j, xcur, method, t_old, h, y_old, coef, event, kernel_a,
                        kernel_b, ctx, yi, gtmp)
    if fpre * fcur > 0:
        return xb
    if fpre == 0:
        return xpre
    if fcur == 0:
        return xcur
    xblk = 0.0
    fblk = 0.0
    spre = 0.0
    scur = 0.0
    for _ in range(_BRENT_MAXITER):
        if fpre * fcur < 0:
            xblk = xpre
            fblk = fpre
            spre = xcur - xpre
            scur = spre
        if abs(fblk) < abs(fcur):
            xpre, xcur, xblk = xcur, xblk, xcur
            fpre, fcur, fblk = fcur, fblk, fcur
        delta = (xtol + rtol * abs(xcur)) / 2
        sbis = (xblk - xcur) / 2
        if fcur == 0 or abs(sbis) < delta:
            return xcur
        if abs(spre) > delta and abs(fcur) < abs(fpre):
            if xpre == xblk:
                # secant (linear interpolation)
                stry = -fcur * (xcur - xpre) / (fcur - fpre)
            else:
                # inverse quadratic extrapolation
                dpre = (fpre - fcur) / (xpre - xcur)
                dblk = (fblk - fcur) / (xblk - xcur)
                stry = -fcur * (fblk * dblk - fpre * dpre) / (dblk * dpre * (fblk - fpre))
            if 2 * abs(stry) < min(abs(spre), 3 * abs(sbis) - delta):
                spre = scur
                scur = stry
            else:
                spre = sbis
                scur = sbis
        else:
            spre = sbis
            scur = sbis
        xpre = xcur
        fpre = fcur
        if abs(scur) > delta:
            xcur += scur
        else:
            xcur += delta if sbis > 0 else -delta
        fcur = _event_value(j, xcur, method, t_old, h, y_old, coef, event, kernel_a,
                            kernel_b, ctx, yi, gtmp)
    return xcur


# ----------------------------------------------------------------------------------
# The core
# ----------------------------------------------------------------------------------
_CORE_RETURN = types.Tuple((
    int64,     # 0  reason code
    float64,   # 1  final t
    float64,   # 2  t where the problem was diagnosed (failure codes)
    int64,     # 3  nfev
    int64,     # 4  nsteps (accepted)
    int64,     # 5  nrejected
    int64,     # 6  number of output points nts
    A1,        # 7  ts buffer (>= nts)
    A2,        # 8  ys buffer (>= nts, n)
    int64,     # 9  number of stored segments nseg
    A1,        # 10 seg_t_old
    A1,        # 11 seg_h
    A2,        # 12 seg_y_old (nseg, n)
    A3,        # 13 seg_coef (nseg, ncoef, n)
    int64,     # 14 number of t_eval points filled
    A2,        # 15 y_eval (len(t_eval), n)
    int64,     # 16 number of recorded events
    types.int64[::1],  # 17 event component of each recorded event
    A1,        # 18 event times
    A2,        # 19 event states (nev, n)
))

CORE_SIG = _CORE_RETURN(
    RhsType,            # rhs
    KernelType,         # kernel_a
    KernelType,         # kernel_b
    A1,                 # ctx
    float64,            # t0
    float64,            # t_end
    A1,                 # y0
    float64,            # rtol
    A1,                 # atol (n,)
    float64,            # first_step (<= 0: automatic)
    float64,            # max_step
    int64,              # method code
    A1,                 # t_eval (may be empty)
    EventType,          # event
    types.int64[::1],   # direction (m,)
    types.int64[::1],   # terminal (m,)
    PostType,           # post
    boolean,            # use_post
    int64,              # max_steps
    boolean,            # stiffness_check
    boolean,            # dense (store per-step interpolants)
)


def _integrate_impl(rhs, kernel_a, kernel_b, ctx, t0, t_end, y0, rtol, atol, first_step,
                    max_step, method, t_eval, event, direction, terminal, post, use_post,
                    max_steps, stiffness_check, dense):
    """Compiled time loop (compiled with ``CORE_SIG``, see :func:`core_dispatcher`).

    Parameters
    ----------
    rhs : RhsType
        ``rhs(kernel_a, kernel_b, t, y, ctx, dydt)``.
    kernel_a, kernel_b : KernelType
        Forwarded to `rhs`, `event` and `post`, never called here.
    ctx : float64[::1]
        Forwarded to `rhs`, `event` and `post`.
    t0, t_end : float
        Integration interval, ``t0 < t_end``.
    y0 : float64[::1], shape (n,)
        Initial state.
    rtol : float
        Relative tolerance.
    atol : float64[::1], shape (n,)
        Absolute tolerances.
    first_step : float
        Initial step; ``<= 0`` selects it automatically (SciPy's rule).
    max_step : float
        Maximum step (may be ``inf``).
    method : int
        ``METHOD_RK45`` (0) or ``METHOD_DOP853`` (1).
    t_eval : float64[::1]
        Increasing output times in ``[t0, t_end]`` (may be empty).
    event : EventType
        ``event(kernel_a, kernel_b, t, y, ctx, g)`` writing ``g`` (m,); not called when
        ``m == 0``.
    direction, terminal : int64[::1], shape (m,)
        Per-component crossing direction (-1, 0, +1) and terminal count (0 = never).
    post : PostType
        Post-step hook ``post(kernel_a, kernel_b, t, y, ctx)``.
    use_post : bool
        Whether to call `post`.
    max_steps : int
        Maximum number of accepted steps.
    stiffness_check : bool
        Whether to run Hairer's stiffness test.
    dense : bool
        Whether to store every step's interpolation coefficients.

    Returns
    -------
    tuple
        ``(code, t, t_info, nfev, nsteps, nrejected, nts, ts, ys, nseg, seg_t_old,
        seg_h, seg_y_old, seg_coef, n_eval_done, y_eval, nev, ev_comp, ev_t, ev_y)``:
        the reason code (``_CODE_*``), final time, time at which a failure was
        diagnosed, counters, and growable buffers of which only the first ``nts``
        (steps), ``nseg`` (segments), ``n_eval_done`` (t_eval points) and ``nev``
        (events) rows are valid.
    """
    n = y0.shape[0]
    m = direction.shape[0]
    n_eval = t_eval.shape[0]

    if method == METHOD_RK45:
        A = _RK45_A
        B = _RK45_B
        C = _RK45_C
        n_stages = 6
        n_ext = 7
        ncoef = _NCOEF_RK45
        error_exponent = -1.0 / 5.0
        est_order = 4
        stiff_bound = _STIFF_BOUND_RK45
    else:
        A = _DOP_A
        B = _DOP_B
        C = _DOP_C
        n_stages = _DOP_N_STAGES
        n_ext = _DOP_N_STAGES_EXTENDED
        ncoef = _NCOEF_DOP853
        error_exponent = -1.0 / 8.0
        est_order = 7
        stiff_bound = _STIFF_BOUND_DOP853

    # --- work arrays
    K = np.empty((n_ext, n))
    acc = np.empty(n)
    ytmp = np.empty(n)
    y = y0.copy()
    y_old = y0.copy()
    y_new = np.empty(n)
    f = np.empty(n)
    scale = np.empty(n)
    err5 = np.empty(n)
    err3 = np.empty(n)
    coef = np.zeros((ncoef, n))
    yi = np.empty(n)
    g = np.empty(m)
    g_new = np.empty(m)
    gtmp = np.empty(m)
    event_count = np.zeros(m, dtype=np.int64)
    active = np.empty(m, dtype=np.int64)
    roots = np.empty(m)

    # --- growable outputs
    cap = 256
    ts = np.empty(cap)
    ys = np.empty((cap, n))
    nts = 0
    seg_cap = 256 if dense else 1
    seg_t_old = np.empty(seg_cap)
    seg_h = np.empty(seg_cap)
    seg_y_old = np.empty((seg_cap, n))
    seg_coef = np.empty((seg_cap, ncoef, n))
    nseg = 0
    y_eval = np.empty((n_eval, n))
    ie = 0
    ev_cap = 16
    ev_comp = np.empty(ev_cap, dtype=np.int64)
    ev_t = np.empty(ev_cap)
    ev_y = np.empty((ev_cap, n))
    nev = 0

    ts[0] = t0
    ys[0, :] = y0
    nts = 1

    nfev = 0
    nsteps = 0
    nrejected = 0
    code = _CODE_RUNNING
    t_info = t0
    t = t0

    rhs(kernel_a, kernel_b, t0, y, ctx, f)
    nfev += 1
    if not _all_finite(f):
        return (_CODE_NONFINITE, t0, t0, nfev, nsteps, nrejected, nts, ts, ys, nseg,
                seg_t_old, seg_h, seg_y_old, seg_coef, ie, y_eval, nev, ev_comp, ev_t,
                ev_y)

    # --- initial step (scipy's select_initial_step, direction = +1)
    interval_length = abs(t_end - t0)
    if first_step > 0.0:
        h_abs = first_step
    else:
        for i in range(n):
            scale[i] = atol[i] + abs(y0[i]) * rtol
        for i in range(n):
            err5[i] = y0[i] / scale[i]
            err3[i] = f[i] / scale[i]
        d0 = math.sqrt(np.dot(err5, err5)) / n ** 0.5
        d1 = math.sqrt(np.dot(err3, err3)) / n ** 0.5
        if d0 < 1e-5 or d1 < 1e-5:
            h0 = 1e-6
        else:
            h0 = 0.01 * d0 / d1
        h0 = _pymin(h0, interval_length)
        for i in range(n):
            ytmp[i] = y0[i] + h0 * f[i]
        rhs(kernel_a, kernel_b, t0 + h0, ytmp, ctx, acc)
        nfev += 1
        for i in range(n):
            err5[i] = (acc[i] - f[i]) / scale[i]
        d2 = math.sqrt(np.dot(err5, err5)) / n ** 0.5 / h0
        if d1 <= 1e-15 and d2 <= 1e-15:
            h1 = _pymax(1e-6, h0 * 1e-3)
        else:
            h1 = (0.01 / _pymax(d1, d2)) ** (1.0 / (est_order + 1))
        h_abs = _pymin(_pymin(_pymin(100 * h0, h1), interval_length), max_step)

    # --- events at t0
    if m > 0:
        event(kernel_a, kernel_b, t0, y, ctx, g)

    # --- stiffness detection state (Hairer)
    iasti = 0
    nonsti = 0
    hlamb = 0.0

    while code == _CODE_RUNNING:
        if nsteps >= max_steps:
            code = _CODE_MAX_STEPS
            t_info = t
            break

        # ---------------- one step (scipy's RungeKutta._step_impl)
        min_step = 10 * abs(np.nextafter(t, np.inf) - t)
        if h_abs > max_step:
            h_abs = max_step
        elif h_abs < min_step:
            h_abs = min_step

        step_accepted = False
        step_rejected = False
        nonfinite_seen = False
        h = 0.0
        t_new = t
        while not step_accepted:
            if not h_abs >= min_step:  # scipy: h_abs < min_step; this also stops on NaN
                if h_abs != h_abs:
                    code = _CODE_NAN_STEP
                    t_info = t
                elif nonfinite_seen:
                    code = _CODE_NONFINITE
                else:
                    code = _CODE_TOO_SMALL
                    t_info = t
                break
            h = h_abs
            t_new = t + h
            if t_new - t_end > 0:
                t_new = t_end
            h = t_new - t
            h_abs = abs(h)

            for i in range(n):
                K[0, i] = f[i]
            bad = False
            t_bad = t
            for s in range(1, n_stages):
                _mv(K, s, A[s], acc)
                for i in range(n):
                    ytmp[i] = y[i] + acc[i] * h
                ts_stage = t + C[s] * h
                rhs(kernel_a, kernel_b, ts_stage, ytmp, ctx, K[s])
                nfev += 1
                if not _all_finite(K[s]):
                    bad = True
                    t_bad = ts_stage
                    break
            if not bad:
                _mv(K, n_stages, B, acc)
                for i in range(n):
                    y_new[i] = y[i] + h * acc[i]
                if not _all_finite(y_new):
                    bad = True
                    t_bad = t + h
                else:
                    rhs(kernel_a, kernel_b, t + h, y_new, ctx, K[n_stages])
                    nfev += 1
                    if not _all_finite(K[n_stages]):
                        bad = True
                        t_bad = t + h
            if bad:
                # Treated like a failed error test with error_norm = NaN in scipy:
                # the step shrinks by MIN_FACTOR.
                nonfinite_seen = True
                t_info = t_bad
                h_abs *= MIN_FACTOR
                step_rejected = True
                nrejected += 1
                continue

            for i in range(n):
                scale[i] = atol[i] + max(abs(y[i]), abs(y_new[i])) * rtol

            if method == METHOD_RK45:
                _mv(K, 7, _RK45_E, acc)
                for i in range(n):
                    err5[i] = acc[i] * h / scale[i]
                error_norm = math.sqrt(np.dot(err5, err5)) / n ** 0.5
            else:
                _mv(K, _DOP_N_STAGES + 1, _DOP_E5, acc)
                for i in range(n):
                    err5[i] = acc[i] / scale[i]
                _mv(K, _DOP_N_STAGES + 1, _DOP_E3, acc)
                for i in range(n):
                    err3[i] = acc[i] / scale[i]
                e5s = _rms_sq(err5)
                e3s = _rms_sq(err3)
                if e5s == 0 and e3s == 0:
                    error_norm = 0.0
                else:
                    denom = e5s + 0.01 * e3s
                    error_norm = abs(h) * e5s / math.sqrt(denom * n)

            if error_norm < 1:
                if error_norm == 0:
                    factor = MAX_FACTOR
                else:
                    factor = _pymin(MAX_FACTOR, SAFETY * error_norm ** error_exponent)
                if step_rejected:
                    factor = _pymin(1.0, factor)
                h_abs *= factor
                step_accepted = True
            else:
                h_abs *= _pymax(MIN_FACTOR, SAFETY * error_norm ** error_exponent)
                step_rejected = True
                nrejected += 1

        if not step_accepted:
            break

        # ---------------- the step is accepted
        nsteps += 1
        t_old = t
        for i in range(n):
            y_old[i] = y[i]
        t = t_new

        # Hairer's stiffness test: h * ||f(y_new) - f(y_s)|| / ||y_new - y_s||, where
        # y_s is the argument of the last stage (which is also evaluated at t + h).
        stiff = False
        if stiffness_check:
            stnum = 0.0
            stden = 0.0
            for i in range(n):
                dk = K[n_stages, i] - K[n_stages - 1, i]
                dyv = y_new[i] - ytmp[i]
                stnum += dk * dk
                stden += dyv * dyv
            if stden > 0.0:
                hlamb = abs(h) * math.sqrt(stnum / stden)
            if hlamb > stiff_bound:
                nonsti = 0
                iasti += 1
                if iasti == _STIFF_HITS:
                    stiff = True
            else:
                nonsti += 1
                if nonsti == _STIFF_RESET:
                    iasti = 0

        have_dense = False
        if dense:
            nfev += _build_dense(method, rhs, kernel_a, kernel_b, ctx, t_old, h, y_old,
                                 y_new, K, acc, ytmp, coef)
            have_dense = True
            if nseg == seg_t_old.shape[0]:
                new_cap = 2 * nseg
                seg_t_old = _grow1(seg_t_old, new_cap)
                seg_h = _grow1(seg_h, new_cap)
                seg_y_old = _grow2(seg_y_old, new_cap)
                seg_coef = _grow3(seg_coef, new_cap)
            seg_t_old[nseg] = t_old
            seg_h[nseg] = h
            seg_y_old[nseg, :] = y_old
            seg_coef[nseg, :, :] = coef
            nseg += 1

        # ---------------- post-step hook (projection)
        for i in range(n):
            y[i] = y_new[i]
        if use_post:
            post(kernel_a, kernel_b, t, y, ctx)
            changed = False
            for i in range(n):
                if y[i] != y_new[i]:
                    changed = True
                    break
            if changed:
                rhs(kernel_a, kernel_b, t, y, ctx, f)
                nfev += 1
            else:
                for i in range(n):
                    f[i] = K[n_stages, i]
        else:
            for i in range(n):
                f[i] = K[n_stages, i]

        # ---------------- events (scipy's solve_ivp loop)
        terminate = False
        t_here = t
        if m > 0:
            event(kernel_a, kernel_b, t, y, ctx, g_new)
            n_active = 0
            for j in range(m):
                up = g[j] <= 0 and g_new[j] >= 0
                down = g[j] >= 0 and g_new[j] <= 0
                d = direction[j]
                if (up and d > 0) or (down and d < 0) or ((up or down) and d == 0):
                    active[n_active] = j
                    n_active += 1
            if n_active > 0:
                if not have_dense:
                    nfev += _build_dense(method, rhs, kernel_a, kernel_b, ctx, t_old, h,
                                         y_old, y_new, K, acc, ytmp, coef)
                    have_dense = True
                for a_i in range(n_active):
                    event_count[active[a_i]] += 1
                for a_i in range(n_active):
                    roots[a_i] = _brent_event(active[a_i], t_old, t, method, t_old, h,
                                              y_old, coef, event, kernel_a, kernel_b,
                                              ctx, yi, gtmp)
                for a_i in range(n_active):
                    j = active[a_i]
                    if terminal[j] > 0 and event_count[j] >= terminal[j]:
                        terminate = True
                if terminate:
                    # stable insertion sort by root time
                    for a_i in range(1, n_active):
                        rj = roots[a_i]
                        aj = active[a_i]
                        b_i = a_i - 1
                        while b_i >= 0 and roots[b_i] > rj:
                            roots[b_i + 1] = roots[b_i]
                            active[b_i + 1] = active[b_i]
                            b_i -= 1
                        roots[b_i + 1] = rj
                        active[b_i + 1] = aj
                    for a_i in range(n_active):
                        j = active[a_i]
                        if terminal[j] > 0 and event_count[j] >= terminal[j]:
                            n_active = a_i + 1
                            break
                for a_i in range(n_active):
                    if nev == ev_t.shape[0]:
                        ev_comp = _grow1(ev_comp, 2 * nev)
                        ev_t = _grow1(ev_t, 2 * nev)
                        ev_y = _grow2(ev_y, 2 * nev)
                    ev_comp[nev] = active[a_i]
                    ev_t[nev] = roots[a_i]
                    _dense_eval(method, t_old, h, y_old, coef, roots[a_i], ev_y[nev])
                    nev += 1
                if terminate:
                    t_here = roots[n_active - 1]
            for j in range(m):
                g[j] = g_new[j]

        # ---------------- t_eval
        while ie < n_eval and t_eval[ie] <= t_here:
            if not have_dense:
                nfev += _build_dense(method, rhs, kernel_a, kernel_b, ctx, t_old, h,
                                     y_old, y_new, K, acc, ytmp, coef)
                have_dense = True
            _dense_eval(method, t_old, h, y_old, coef, t_eval[ie], y_eval[ie])
            ie += 1

        # ---------------- step output
        if nts > 1 and ts[nts - 1] == t_here and dense:
            nseg -= 1  # degenerate zero-length last segment (as scipy does)
        else:
            if nts == ts.shape[0]:
                ts = _grow1(ts, 2 * nts)
                ys = _grow2(ys, 2 * nts)
            ts[nts] = t_here
            if terminate:
                _dense_eval(method, t_old, h, y_old, coef, t_here, ys[nts])
            else:
                ys[nts, :] = y
            nts += 1

        if terminate:
            code = _CODE_TERMINAL
            t = t_here
        elif t - t_end >= 0:
            code = _CODE_FINISHED
        elif use_post and not _all_finite(f):
            code = _CODE_NONFINITE
            t_info = t
        elif stiff:
            code = _CODE_STIFF
            t_info = t

    return (code, t, t_info, nfev, nsteps, nrejected, nts, ts, ys, nseg, seg_t_old,
            seg_h, seg_y_old, seg_coef, ie, y_eval, nev, ev_comp, ev_t, ev_y)


_CORE = None


def core_dispatcher():
    """The compiled core (a Numba dispatcher), compiled or loaded from cache on first use.

    Its only signature is ``CORE_SIG`` (arguments and results documented in
    ``_integrate_impl``); it can also be called from other ``@njit`` code.  The module
    attribute ``integrate_core`` is the same object.  ``core_dispatcher().stats
    .cache_hits`` tells whether it was loaded from Numba's on-disk cache in this process.
    Compiling takes 15-30 s; loading from the cache about 0.1 s.
    """
    global _CORE
    if _CORE is None:
        _CORE = njit(CORE_SIG, cache=True, nogil=True,
                     error_model="numpy")(_integrate_impl)
    return _CORE


def __getattr__(name):
    # ``rotpend.integrate.integrate_core``: the compiled core, compiled (or loaded from
    # the cache) on first access rather than at import time.
    if name == "integrate_core":
        return core_dispatcher()
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


# ----------------------------------------------------------------------------------
# Python side: dense output object and result
# ----------------------------------------------------------------------------------
class DenseSolution:
    """Continuous solution, like :class:`scipy.integrate.OdeSolution`.

    Built from the per-step interpolation coefficients stored by the compiled core.
    A time equal to a breakpoint ``ts[i]`` uses the segment with the lower index, and
    times outside ``[t_min, t_max]`` are extrapolated with the first/last segment, as
    in SciPy.

    Parameters
    ----------
    ts : ndarray, shape (n_segments + 1,)
        Breakpoints (``t0``, the accepted step ends; the last one is the terminal event
        time when integration stopped on an event).
    t_old, h : ndarray, shape (n_segments,)
        Start and length of each step.
    y_old : ndarray, shape (n_segments, n)
        State at the start of each step.
    coef : ndarray, shape (n_segments, ncoef, n)
        Interpolation coefficients: the transposed ``Q`` matrix of SciPy's
        ``RkDenseOutput`` (RK45, ``ncoef = 4``) or the ``F`` array of
        ``Dop853DenseOutput`` (DOP853, ``ncoef = 7``).
    method : {"RK45", "DOP853"}

    Attributes
    ----------
    t_min, t_max : float
        Time range of the interpolation.
    n_segments : int
        Number of steps.
    """

    def __init__(self, ts, t_old, h, y_old, coef, method):
        self.ts = np.asarray(ts, dtype=float)
        self.t_old = np.asarray(t_old, dtype=float)
        self.h = np.asarray(h, dtype=float)
        self.y_old = np.asarray(y_old, dtype=float)
        self.coef = np.asarray(coef, dtype=float)
        self.method = method
        self.n_segments = self.t_old.shape[0]
        if self.ts.shape != (self.n_segments + 1,):
            raise ValueError("Numbers of time stamps and interpolants don't match.")
        self.t_min = self.ts[0]
        self.t_max = self.ts[-1]

    def __repr__(self):
        return (f"DenseSolution(method={self.method!r}, n_segments={self.n_segments}, "
                f"t_min={self.t_min!r}, t_max={self.t_max!r})")

    def __call__(self, t):
        """Evaluate the solution.

        Parameters
        ----------
        t : float or array_like, shape (n_points,)
            Points to evaluate at (any order).

        Returns
        -------
        y : ndarray, shape (n_states,) or (n_states, n_points)
            Computed values; the shape depends on whether `t` is a scalar or a 1-D
            array.
        """
        t = np.asarray(t, dtype=float)
        if t.ndim > 1:
            raise ValueError("`t` must be a float or a 1-D array.")
        scalar = t.ndim == 0
        tt = np.atleast_1d(t)
        seg = np.searchsorted(self.ts, tt, side="left") - 1
        np.clip(seg, 0, self.n_segments - 1, out=seg)
        h = self.h[seg][:, None]
        x = ((tt - self.t_old[seg]) / self.h[seg])[:, None]
        coef = self.coef
        if self.method == "RK45":
            p = x
            s = coef[seg, 0, :] * p
            for k in range(1, coef.shape[1]):
                p = p * x
                s = s + coef[seg, k, :] * p
            y = h * s + self.y_old[seg]
        else:
            nc = coef.shape[1]
            xm = 1 - x
            y = np.zeros((tt.shape[0], self.y_old.shape[1]))
            for k in range(nc):
                y += coef[seg, nc - 1 - k, :]
                if k % 2 == 0:
                    y *= x
                else:
                    y *= xm
            y += self.y_old[seg]
        return y[0] if scalar else y.T


class IntegrationResult(OptimizeResult):
    """Result of :func:`solve`, shaped like SciPy's ``OdeResult`` (dict + attributes).

    Attributes
    ----------
    t : ndarray, shape (n_points,)
        Accepted step times (with ``t0``), or the reached `t_eval` points.
    y : ndarray, shape (n_states, n_points)
        Solution values at `t`.
    sol : DenseSolution or None
        Continuous solution (None when ``dense_output=False`` or no step was taken).
    t_events : list of ndarray or None
        For each event component, the times at which it occurred.
    y_events : list of ndarray or None
        For each event component, the states at those times, shape (k, n_states).
    nfev : int
        Number of right-hand-side evaluations (events are not counted, as in SciPy).
    njev, nlu : int
        Always 0 (explicit methods).
    nsteps, nrejected : int
        Numbers of accepted and rejected steps.
    status : int
        0: reached ``t_end``; 1: terminal event; -1: step size too small or
        `max_steps` reached; -2: the problem appears stiff; -3: the right-hand side
        became NaN/inf.
    message : str
        Human-readable description of the termination reason.
    success : bool
        ``status >= 0``.
    """


_MESSAGES = {
    0: "The solver successfully reached the end of the integration interval.",
    1: "A termination event occurred.",
}


def _check_function(fun, sig, name, what):
    """Make sure `fun` is a Numba dispatcher usable as ``types.FunctionType(sig)``."""
    if not isinstance(fun, Dispatcher):
        raise TypeError(
            f"`{name}` must be a Numba @njit function with signature {what} "
            f"(e.g. @njit(rotpend.nbtypes.{what}, cache=True)); got {type(fun).__name__}")
    args = tuple(sig.args)
    if args not in fun.signatures:
        try:
            fun.compile(args)
        except Exception as exc:  # pragma: no cover - depends on the user's function
            raise TypeError(
                f"`{name}` could not be compiled for rotpend.nbtypes.{what}: {exc}"
            ) from exc
    return fun


def _as_int_array(value, m, name, default):
    if value is None:
        return np.full(m, default, dtype=np.int64)
    arr = np.asarray(value)
    if arr.ndim == 0:
        arr = np.full(m, arr.item())
    if arr.shape != (m,):
        raise ValueError(f"`{name}` must be a scalar or have shape ({m},) (one entry per "
                         f"event component); got shape {arr.shape}")
    return arr


def solve(rhs, t_span, y0, *, kernels=None, ctx=None, method="DOP853", rtol=1e-8,
          atol=1e-10, first_step=None, max_step=np.inf, t_eval=None, dense_output=True,
          events=None, direction=None, terminal=None, n_events=None, post=None,
          max_steps=1_000_000, stiffness_check=True):
    """Integrate ``y' = rhs(t, y)`` with a compiled adaptive Runge-Kutta method.

    The whole time loop (steps, error control, dense output, `t_eval`, event location,
    post-step hook) runs inside one cached Numba function; Python is only entered
    before and after.  Only forward integration (``t_span[0] < t_span[1]``) is
    supported.

    Parameters
    ----------
    rhs : numba dispatcher
        ``rhs(kernel_a, kernel_b, t, y, ctx, dydt)`` compiled with
        ``nbtypes.RHS_SIG``; writes ``dydt`` (n,) in place.  `kernel_a`/`kernel_b` are
        the generated kernels from `kernels`, forwarded untouched; `ctx` is `ctx`.
        Example::

            @njit(RHS_SIG, cache=True)
            def decay(kernel_a, kernel_b, t, y, ctx, dydt):
                dydt[0] = -ctx[0] * y[0]

    t_span : (float, float)
        ``(t0, t_end)``, finite, with ``t0 < t_end``.
    y0 : array_like, shape (n,)
        Finite initial state (real).
    kernels : (dispatcher, dispatcher), optional
        The two kernels with ``nbtypes.KERNEL_SIG`` passed to `rhs`, `events` and
        `post`.  Default ``(dummy_kernel, dummy_kernel)``.
    ctx : array_like of float, optional
        Flat float64 array passed to `rhs`, `events` and `post`.  Default: empty.
    method : {"DOP853", "RK45"}
        Dormand-Prince 5(4) or DOP853 8(5,3), as in SciPy.
    rtol : float
        Relative tolerance, in ``[100*eps, 1)``.
    atol : float or array_like, shape (n,)
        Absolute tolerance(s), finite and ``>= 0``.
    first_step : float, optional
        Initial step, ``0 < first_step <= t_end - t0``; default: chosen as SciPy's
        ``select_initial_step`` does (one extra evaluation).
    max_step : float
        Maximum step size (``> 0``, may be ``inf``).
    t_eval : array_like, optional
        Strictly increasing times within `t_span` at which to store the solution
        (evaluated with the dense output, inside the compiled loop).  Then ``t`` and
        ``y`` of the result hold these points instead of the steps.
    dense_output : bool
        Store every step's interpolant and return ``sol``.  DOP853 spends 3 extra
        evaluations per step on it (as SciPy does); without it, they are only spent in
        steps that contain an event or a `t_eval` point.
    events : numba dispatcher, optional
        Vector event function ``event(kernel_a, kernel_b, t, y, ctx, g)`` compiled with
        ``nbtypes.EVENT_SIG``, writing ``g`` (m,).  Component ``j`` occurs where
        ``g[j]`` changes sign between accepted steps; its time is located on the dense
        output by Brent's method (``xtol = rtol = 4*eps``, as SciPy).
    direction : int or array_like of int, shape (m,), optional
        Per component: +1 only rising (negative to positive) crossings, -1 only
        falling, 0 both (default).
    terminal : int/bool or array_like, shape (m,), optional
        Per component: number of occurrences after which integration stops
        (``True`` = 1; ``0``/``False`` = never, the default).
    n_events : int, optional
        Number m of event components; inferred from `direction` or `terminal` when
        they are arrays.
    post : numba dispatcher, optional
        Post-step hook ``post(kernel_a, kernel_b, t, y, ctx)`` compiled with
        ``nbtypes.POST_SIG``, modifying ``y`` in place (e.g. a projection onto a
        constraint manifold).  It is called on every accepted ``y``; the projected
        ``y`` is stored in the output and is what the next step starts from (if the
        hook changed ``y``, the derivative at the new point is re-evaluated, costing
        one extra evaluation).  The dense output of a step is built from that step's
        own (unprojected) stage values, so ``sol`` may jump by the size of the
        projection at step boundaries, and the values obtained from it (`t_eval`
        points, ``y_events``, the state at a terminal event) are not projected.
        ``y0`` is not projected either.  ``None`` disables the hook.
    max_steps : int
        Maximum number of accepted steps (``> 0``); when it is reached the result has
        ``status = -1``.
    stiffness_check : bool
        Hairer's stiffness test (as in his DOPRI5/DOP853 codes): after every accepted
        step, ``h * ||f(y_new) - f(y_s)|| / ||y_new - y_s||`` (``y_s`` the argument of
        the last stage, also at ``t + h``) estimates ``h*|lambda|``; when it exceeds
        the method's stability bound (3.25 for RK45, 6.1 for DOP853) in 15 steps not
        separated by 6 consecutive non-stiff steps, integration stops with
        ``status = -2``.

    Returns
    -------
    IntegrationResult
        See :class:`IntegrationResult`.

    Raises
    ------
    ValueError
        For invalid arguments, naming the parameter and the allowed range.
    TypeError
        If `rhs`, `kernels`, `events` or `post` is not a Numba function that can be
        typed with the signature it needs.

    Notes
    -----
    Non-finite right-hand-side values in a trial step are treated like a failed
    error test (the step is retried 5 times smaller, which is also what SciPy ends up
    doing); if the step size reaches the minimum ``10*spacing(t)`` this way, the
    result has ``status = -3`` and reports the time of the offending evaluation.
    """
    # --- method
    if method not in METHODS:
        raise ValueError(f"`method` must be one of {sorted(METHODS)}; got {method!r}")
    method_code = METHODS[method]

    # --- t_span
    try:
        t0, t_end = (float(v) for v in t_span)
    except (TypeError, ValueError):
        raise ValueError("`t_span` must be a pair of floats (t0, t_end)") from None
    if not (math.isfinite(t0) and math.isfinite(t_end)):
        raise ValueError(f"`t_span` must be finite; got ({t0}, {t_end})")
    if not t0 < t_end:
        raise ValueError(
            f"`t_span` must satisfy t_span[0] < t_span[1]; got ({t0}, {t_end}) "
            "(only forward integration is supported)")

    # --- y0
    y0 = np.asarray(y0)
    if np.iscomplexobj(y0):
        raise ValueError("`y0` must be real (complex states are not supported)")
    if y0.ndim != 1:
        raise ValueError(f"`y0` must be a 1-D array of shape (n,); got ndim = {y0.ndim}")
    y0 = np.array(y0, dtype=np.float64, copy=True)
    n = y0.shape[0]
    if n == 0:
        raise ValueError("`y0` must have at least one component")
    if not np.all(np.isfinite(y0)):
        raise ValueError("`y0` must be finite (no NaN or inf)")

    # --- tolerances
    rtol_f = float(rtol) if np.ndim(rtol) == 0 else None
    if rtol_f is None:
        raise ValueError("`rtol` must be a scalar in [100*eps, 1)")
    if not (100 * EPS <= rtol_f < 1):
        raise ValueError(f"`rtol` must be in [100*eps, 1) = [{100 * EPS:.3g}, 1); "
                         f"got {rtol_f!r}")
    atol_a = np.asarray(atol, dtype=np.float64)
    if atol_a.ndim == 0:
        atol_a = np.full(n, float(atol_a))
    elif atol_a.shape != (n,):
        raise ValueError(f"`atol` must be a scalar or have shape ({n},); got shape "
                         f"{atol_a.shape}")
    else:
        atol_a = np.ascontiguousarray(atol_a)
    if not np.all(np.isfinite(atol_a)) or np.any(atol_a < 0):
        raise ValueError("`atol` must be finite and >= 0")

    # --- steps
    max_step = float(max_step)
    if not max_step > 0:  # also rejects NaN
        raise ValueError(f"`max_step` must be > 0 (inf allowed); got {max_step!r}")
    if first_step is None:
        first_step_f = 0.0
    else:
        first_step_f = float(first_step)
        if not (0 < first_step_f <= t_end - t0):
            raise ValueError("`first_step` must be in (0, t_end - t0] = "
                             f"(0, {t_end - t0}]; got {first_step_f!r}")
    if isinstance(max_steps, bool) or not isinstance(max_steps, numbers.Integral) \
            or max_steps <= 0:
        raise ValueError(f"`max_steps` must be a positive integer; got {max_steps!r}")

    # --- t_eval
    if t_eval is None:
        t_eval_a = np.empty(0)
    else:
        t_eval_a = np.ascontiguousarray(np.asarray(t_eval, dtype=np.float64))
        if t_eval_a.ndim != 1:
            raise ValueError("`t_eval` must be 1-dimensional")
        if not np.all(np.isfinite(t_eval_a)) or np.any(t_eval_a < t0) \
                or np.any(t_eval_a > t_end):
            raise ValueError(
                f"Values in `t_eval` must lie within t_span = [{t0}, {t_end}]")
        if np.any(np.diff(t_eval_a) <= 0):
            raise ValueError("Values in `t_eval` must be strictly increasing")

    # --- functions and context
    if kernels is None:
        kernels = (dummy_kernel, dummy_kernel)
    if len(kernels) != 2:
        raise ValueError("`kernels` must be a pair (kernel_a, kernel_b)")
    kernel_a = _check_function(kernels[0], KERNEL_SIG, "kernels[0]", "KERNEL_SIG")
    kernel_b = _check_function(kernels[1], KERNEL_SIG, "kernels[1]", "KERNEL_SIG")
    rhs = _check_function(rhs, RHS_SIG, "rhs", "RHS_SIG")
    if ctx is None:
        ctx_a = np.empty(0)
    else:
        ctx_a = np.ascontiguousarray(np.asarray(ctx, dtype=np.float64).reshape(-1))

    # --- events
    if events is None:
        if n_events not in (None, 0):
            raise ValueError("`n_events` given without `events`")
        event_fn = dummy_event
        m = 0
        dir_a = np.zeros(0, dtype=np.int64)
        term_a = np.zeros(0, dtype=np.int64)
    else:
        event_fn = _check_function(events, EVENT_SIG, "events", "EVENT_SIG")
        if n_events is not None:
            m = int(n_events)
        elif direction is not None and np.ndim(direction) == 1:
            m = len(direction)
        elif terminal is not None and np.ndim(terminal) == 1:
            m = len(terminal)
        else:
            raise ValueError("the number of event components is unknown: pass "
                             "`n_events`, or `direction`/`terminal` as arrays")
        if m < 0:
            raise ValueError(f"`n_events` must be >= 0; got {m}")
        d = _as_int_array(direction, m, "direction", 0)
        if not np.all(np.isin(d, (-1, 0, 1))):
            raise ValueError("`direction` entries must be -1, 0 or +1")
        dir_a = np.ascontiguousarray(d.astype(np.int64))
        tm = _as_int_array(terminal, m, "terminal", 0)
        if tm.dtype == bool:
            tm = tm.astype(np.int64)
        if not np.all(np.equal(np.mod(tm, 1), 0)) or np.any(tm < 0):
            raise ValueError("`terminal` entries must be booleans or integers >= 0 "
                             "(occurrences before stopping; 0 = never)")
        term_a = np.ascontiguousarray(tm.astype(np.int64))

    if post is None:
        post_fn = dummy_post
        use_post = False
    else:
        post_fn = _check_function(post, POST_SIG, "post", "POST_SIG")
        use_post = True

    core = core_dispatcher()
    out = core(rhs, kernel_a, kernel_b, ctx_a, t0, t_end, y0, rtol_f, atol_a,
               first_step_f, max_step, method_code, t_eval_a, event_fn, dir_a, term_a,
               post_fn, use_post, int(max_steps), bool(stiffness_check),
               bool(dense_output))
    (code, t_final, t_info, nfev, nsteps, nrejected, nts, ts, ys, nseg, seg_t_old, seg_h,
     seg_y_old, seg_coef, n_done, y_eval, nev, ev_comp, ev_t, ev_y) = out

    if code == _CODE_FINISHED:
        status, message = 0, _MESSAGES[0]
    elif code == _CODE_TERMINAL:
        status, message = 1, _MESSAGES[1]
    elif code == _CODE_MAX_STEPS:
        status = -1
        message = (f"Maximum number of steps reached (max_steps={max_steps}) at "
                   f"t = {t_info:.17g} before t_end = {t_end:.17g}.")
    elif code == _CODE_TOO_SMALL:
        status = -1
        message = ("Required step size is less than spacing between numbers "
                   f"(step size below 10*spacing(t) at t = {t_info:.17g}).")
    elif code == _CODE_STIFF:
        status = -2
        message = (f"The problem appears stiff at t = {t_info:.17g}; use method='Radau' "
                   "or 'BDF' (Hairer's stiffness test; pass stiffness_check=False to "
                   "continue anyway).")
    elif code == _CODE_NAN_STEP:
        status = -1
        message = (f"The step size became NaN at t = {t_info:.17g}: the error norm is "
                   "undefined (e.g. atol = 0 for a component that is exactly zero).")
    else:
        status = -3
        message = (f"The right-hand side became NaN/inf at t = {t_info:.17g} "
                   "(step size reduced to the minimum without recovering).")

    if t_eval is None:
        t_out = ts[:nts].copy()
        y_out = ys[:nts].T.copy()
    else:
        t_out = t_eval_a[:n_done].copy()
        y_out = y_eval[:n_done].T.copy()

    sol = None
    if dense_output and nseg > 0:
        sol = DenseSolution(ts[:nts].copy(), seg_t_old[:nseg].copy(), seg_h[:nseg].copy(),
                            seg_y_old[:nseg].copy(), seg_coef[:nseg].copy(), method)

    if events is None:
        t_events = None
        y_events = None
    else:
        comp = ev_comp[:nev]
        t_events = [ev_t[:nev][comp == j].copy() for j in range(m)]
        y_events = [ev_y[:nev][comp == j].copy() for j in range(m)]

    return IntegrationResult(
        t=t_out, y=y_out, sol=sol, t_events=t_events, y_events=y_events, nfev=int(nfev),
        njev=0, nlu=0, nsteps=int(nsteps), nrejected=int(nrejected), status=status,
        message=message, success=status >= 0)
