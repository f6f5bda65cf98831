# GENERATED FILE -- DO NOT EDIT. Regenerate with `make regenerate`.
# Made by: python -m derive --out generated
# From: derive/ (energies.py, equations.py, codegen.py, scenes.py) for Scene(modes=1, hub='static', beam_gravity=False)
# SymPy 1.14.0
# SOURCE_HASH 0b0217fe802757f1c1a2c3d1446b4fbc3ec6a9121cc9ea0296530b6beaefcc3b

from math import cos, sin, sqrt

from numba import njit

SOURCE_HASH = '0b0217fe802757f1c1a2c3d1446b4fbc3ec6a9121cc9ea0296530b6beaefcc3b'
SCENE = {'name': 'static_n1_nobg', 'modes': 1, 'hub': 'static', 'beam_gravity': False}
PARAMS = ('M', 'EI', 'rho', 'g', 'R', 'J', 'L', 'theta')
COORDINATES = ('q0', 'eA')
OUTPUTS = {
    'constraint': ('F', 'A[0]', 'A[1]'),
    'statics': ('U', 'G[0]', 'G[1]', 'G_theta', 'H_U[0,0]', 'H_U[0,1]', 'H_U[1,0]', 'H_U[1,1]', 'dG_dtheta[0]', 'dG_dtheta[1]', 'F', 'A[0]', 'A[1]', 'H_F[0,0]', 'H_F[0,1]', 'H_F[1,0]', 'H_F[1,1]'),
}


@njit(cache=True)
def constraint(x, xd, par, eta, wts, B, tip, out):
    """Kernel 'constraint' of scene static_n1_nobg: out[0:3] = F, A[0], A[1]."""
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
def statics(x, xd, par, eta, wts, B, tip, out):
    """Kernel 'statics' of scene static_n1_nobg: out[0:17] = U, G[0], G[1], G_theta, H_U[0,0], H_U[0,1], ...."""
    q0 = x[0]
    eA = x[1]
    M = par[0]
    EI = par[1]
    g = par[3]
    R = par[4]
    L = par[6]
    theta = par[7]
    tip0_0 = tip[0, 0]
    tip1_0 = tip[1, 0]
    tip2_0 = tip[2, 0]
    tip3_0 = tip[3, 0]
    I0 = 0.0
    I1 = 0.0
    I2 = 0.0
    I3 = 0.0
    I4 = 0.0
    I5 = 0.0
    for k in range(eta.shape[0]):
        b1_0 = B[1, k, 0]
        b2_0 = B[2, k, 0]
        w_k = wts[k]
        n0 = b1_0**2
        n1 = q0**2
        n2 = n0*n1
        n3 = n2 + 1
        n4 = sqrt(n3)
        n5 = (1.0/n4)
        n6 = (1.0/sqrt(n3)**5)
        n7 = b2_0**2
        n8 = EI*n7
        n9 = n6*n8
        n10 = b1_0**4
        n11 = n8/sqrt(n3)**7
        I0 += w_k*(n4)
        I1 += w_k*(n0*n5*q0)
        I2 += w_k*((0.5)*n1*n9)
        I3 += w_k*(n0*n5 - n1*n10/sqrt(n3)**3)
        I4 += w_k*(EI*n6*n7*q0 - 2.5*n0*n11*q0**3)
        I5 += w_k*((17.5)*n10*n8*q0**4/sqrt(n3)**9 - 12.5*n11*n2 + n9)
    c0 = sin(theta)
    c1 = c0*q0
    c2 = cos(theta)
    c3 = R + eA
    c4 = M*g
    c5 = c0*c4
    c6 = q0**2
    c7 = tip2_0**2
    c8 = tip1_0**2
    c9 = c6*c8 + 1
    c10 = (1.0/sqrt(c9)**5)
    c11 = c2*q0
    c12 = (2.5)*EI/sqrt(c9)**7
    c13 = EI*c10*c7*q0 - c12*c7*c8*q0**3 - c5*tip1_0
    c14 = sqrt(c9)
    c15 = (1.0/c14)
    c16 = c15*c8*q0
    out[0] = I2 + c4*(-c1*tip0_0 + c2*c3)  # U
    out[1] = I4 - c5*tip0_0  # G[0]
    out[2] = (0.5)*EI*c10*c6*c7 + c4*(-c1*tip1_0 + c2)  # G[1]
    out[3] = c4*(-c0*c3 - c11*tip0_0)  # G_theta
    out[4] = I5  # H_U[0,0]
    out[5] = c13  # H_U[0,1]
    out[6] = c13  # H_U[1,0]
    out[7] = EI*c10*c6*tip2_0*tip3_0 - c1*c4*tip2_0 - c12*q0**4*tip1_0*tip2_0**3  # H_U[1,1]
    out[8] = -c2*c4*tip0_0  # dG_dtheta[0]
    out[9] = c4*(-c0 - c11*tip1_0)  # dG_dtheta[1]
    out[10] = I0 - L  # F
    out[11] = I1  # A[0]
    out[12] = c14  # A[1]
    out[13] = I3  # H_F[0,0]
    out[14] = c16  # H_F[0,1]
    out[15] = c16  # H_F[1,0]
    out[16] = c15*c6*tip1_0*tip2_0  # H_F[1,1]


KERNELS = {'constraint': constraint, 'statics': statics}
