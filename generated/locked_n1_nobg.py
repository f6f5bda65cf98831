# GENERATED FILE -- DO NOT EDIT. Regenerate with `make regenerate`.
# Made by: python -m derive --out generated
# From: derive/ (energies.py, equations.py, codegen.py, scenes.py) for Scene(modes=1, hub='locked', beam_gravity=False)
# SymPy 1.14.0
# SOURCE_HASH e8de118e1b8966a301006e63d648b250b1b2beeb2d67251692b09548e51b30a3

from math import cos, sin, sqrt

from numba import njit

SOURCE_HASH = 'e8de118e1b8966a301006e63d648b250b1b2beeb2d67251692b09548e51b30a3'
SCENE = {'name': 'locked_n1_nobg', 'modes': 1, 'hub': 'locked', 'beam_gravity': False}
PARAMS = ('M', 'EI', 'rho', 'g', 'R', 'J', 'L', 'theta')
COORDINATES = ('q0', 'eA')
OUTPUTS = {
    'constraint': ('F', 'A[0]', 'A[1]'),
    'dynamics': ('D[0,0]', 'D[0,1]', 'D[1,0]', 'D[1,1]', 'h[0]', 'h[1]', 'G[0]', 'G[1]', 'F', 'A[0]', 'A[1]', 'Adot_xd'),
    'energy': ('T', 'U'),
}


@njit(cache=True)
def constraint(x, xd, par, eta, wts, B, tip, out):
    """Kernel 'constraint' of scene locked_n1_nobg: out[0:3] = F, A[0], A[1]."""
    q0 = x[0]
    L = par[6]
    tip1_0 = tip[1, 0]
    I0 = 0.0
    I1 = 0.0
    for k in range(eta.shape[0]):
        b1_0 = B[1, k, 0]
        w_k = wts[k]
        n0 = b1_0**2
        n1 = sqrt(n0*q0**2 + 1)
        I0 += w_k*(n1)
        I1 += w_k*(n0*q0/n1)
    out[0] = I0 - L  # F
    out[1] = I1  # A[0]
    out[2] = sqrt(q0**2*tip1_0**2 + 1)  # A[1]


@njit(cache=True)
def dynamics(x, xd, par, eta, wts, B, tip, out):
    """Kernel 'dynamics' of scene locked_n1_nobg: out[0:12] = D[0,0], D[0,1], D[1,0], D[1,1], h[0], h[1], ...."""
    q0 = x[0]
    qd0 = xd[0]
    eAd = xd[1]
    M = par[0]
    EI = par[1]
    rho = par[2]
    g = par[3]
    L = par[6]
    theta = par[7]
    tip0_0 = tip[0, 0]
    tip1_0 = tip[1, 0]
    tip2_0 = tip[2, 0]
    I0 = 0.0
    I1 = 0.0
    I2 = 0.0
    I3 = 0.0
    I4 = 0.0
    I5 = 0.0
    for k in range(eta.shape[0]):
        b0_0 = B[0, k, 0]
        b1_0 = B[1, k, 0]
        b2_0 = B[2, k, 0]
        w_k = wts[k]
        n0 = b1_0**2
        n1 = q0**2
        n2 = n0*n1 + 1
        n3 = sqrt(n2)
        n4 = b0_0**2
        n5 = (1.0/n3)
        n6 = n0*n5*q0
        n7 = b2_0**2
        I0 += w_k*(n3)
        I1 += w_k*(n3*n4)
        I2 += w_k*(n6)
        I3 += w_k*(n4*n6)
        I4 += w_k*(-b1_0**4*n1/sqrt(n2)**3 + n0*n5)
        I5 += w_k*(-2.5*EI*n0*n7*q0**3/sqrt(n2)**7 + EI*n7*q0/sqrt(n2)**5)
    c0 = tip0_0**2
    c1 = q0*tip1_0
    c2 = M*tip0_0
    c3 = c1*c2
    c4 = q0**2
    c5 = tip1_0**2
    c6 = c4*c5 + 1
    c7 = qd0**2
    c8 = (0.5)*c7
    c9 = eAd*qd0
    c10 = c2*tip1_0
    c11 = eAd**2
    c12 = c2*tip2_0
    c13 = sqrt(c6)
    c14 = c0*c13*rho
    c15 = c11*c4*tip1_0*tip2_0
    c16 = (0.5)*q0
    c17 = c12*c16
    c18 = sin(theta)
    c19 = M*g
    c20 = (1.0/c13)
    out[0] = I1*rho + M*c0  # D[0,0]
    out[1] = c3  # D[0,1]
    out[2] = c3  # D[1,0]
    out[3] = M*c6  # D[1,1]
    out[4] = I3*c8*rho + (0.5)*c10*c9 + c11*c12*q0 + c9*((1.5)*c10 + c14)  # h[0]
    out[5] = M*c15 - c14*c8 + c9*(M*c16*c5 + c17) + c9*((1.5)*M*c5*q0 - c17)  # h[1]
    out[6] = I5 - c18*c19*tip0_0  # G[0]
    out[7] = (0.5)*EI*c4*tip2_0**2/sqrt(c6)**5 + c19*(-c1*c18 + cos(theta))  # G[1]
    out[8] = I0 - L  # F
    out[9] = I2  # A[0]
    out[10] = c13  # A[1]
    out[11] = I4*c7 + c15*c20 + 2*c20*c5*c9*q0  # Adot_xd


@njit(cache=True)
def energy(x, xd, par, eta, wts, B, tip, out):
    """Kernel 'energy' of scene locked_n1_nobg: out[0:2] = T, U."""
    q0 = x[0]
    eA = x[1]
    qd0 = xd[0]
    eAd = xd[1]
    M = par[0]
    EI = par[1]
    rho = par[2]
    g = par[3]
    R = par[4]
    theta = par[7]
    tip0_0 = tip[0, 0]
    tip1_0 = tip[1, 0]
    I0 = 0.0
    I1 = 0.0
    for k in range(eta.shape[0]):
        b0_0 = B[0, k, 0]
        b1_0 = B[1, k, 0]
        b2_0 = B[2, k, 0]
        w_k = wts[k]
        n0 = q0**2
        n1 = b1_0**2*n0 + 1
        I0 += w_k*((0.5)*b0_0**2*sqrt(n1)*qd0**2*rho)
        I1 += w_k*((0.5)*EI*b2_0**2*n0/sqrt(n1)**5)
    out[0] = I0 + (0.5)*M*(eAd**2 + (eAd*q0*tip1_0 + qd0*tip0_0)**2)  # T
    out[1] = I1 + M*g*(-q0*tip0_0*sin(theta) + (R + eA)*cos(theta))  # U


KERNELS = {'constraint': constraint, 'dynamics': dynamics, 'energy': energy}
