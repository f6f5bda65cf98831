"""Numba type signatures shared by the generated kernels and the runtime.

Every generated kernel has the same signature, ``KERNEL_SIG``, so that the runtime can
take kernels *as arguments* typed ``KernelType`` (a first-class function type). This is
what keeps Numba's on-disk cache honest: a ``cache=True`` runtime function that receives
a kernel as a ``FunctionType`` argument calls it through a pointer, so a regenerated
kernel is picked up without recompiling (or mis-caching) the runtime. A runtime function
that called a generated kernel as a *global* would keep calling the old, cached kernel,
because Numba only invalidates a cache entry when the function's own file changes.

Kernel arguments (all SI, C-contiguous float64)::

    x    (nx,)          generalised coordinates (q_1..q_n, eta_A[, theta])
    xd   (nx,)          generalised velocities (ignored by static kernels)
    par  (npar,)        physical parameters, layout given by the module's PARAMS
    eta  (N,)           Gauss-Legendre nodes mapped to [0, eta_A]   [m]
    wts  (N,)           matching weights, already scaled by eta_A/2  [m]
    B    (3, N, n)      B[d, k, i] = d^d phi_i / d eta^d at eta[k], d = 0, 1, 2
    tip  (4, n)         tip[d, i]  = d^d phi_i / d eta^d at eta_A,  d = 0..3
    out  (nout,)        output, written element by element (layout in the module's OUTPUTS)
"""
from numba import float64, types, void

A1 = types.float64[::1]
A2 = types.float64[:, ::1]
A3 = types.float64[:, :, ::1]

KERNEL_SIG = void(A1, A1, A1, A1, A1, A3, A2, A1)
KernelType = types.FunctionType(KERNEL_SIG)

# Right-hand side of a first-order system y' = f(t, y), as the Numba integrator calls it:
#   rhs(kernel_a, kernel_b, t, y, ctx, dydt)
# kernel_a / kernel_b: the generated kernels the model needs (test problems ignore them);
# ctx: a flat float64 array with everything else the model needs (parameters, nodes, ...).
RHS_SIG = void(KernelType, KernelType, float64, A1, A1, A1)
RhsType = types.FunctionType(RHS_SIG)

# Event functions: event(kernel_a, kernel_b, t, y, ctx, g) writes the values of all
# event functions into g (m,); an event is a sign change of g[j].
EVENT_SIG = void(KernelType, KernelType, float64, A1, A1, A1)
EventType = types.FunctionType(EVENT_SIG)

# Post-step hook (projection onto the constraint manifold): modifies y in place.
POST_SIG = void(KernelType, KernelType, float64, A1, A1)
PostType = types.FunctionType(POST_SIG)
