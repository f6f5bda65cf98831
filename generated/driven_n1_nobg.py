# GENERATED FILE -- DO NOT EDIT. Regenerate with `make regenerate`.
# Made by: python -m derive --out generated
# From: derive/ (energies.py, equations.py, codegen.py, scenes.py) for Scene(modes=1, hub='driven', beam_gravity=False)
# SymPy 1.14.0
# SOURCE_HASH 6529e008faaf06b758cf5ba34ace3216b6dbe61c5543f8bff252c1c8cc1e891c

from math import cos, sin, sqrt

from numba import njit

SOURCE_HASH = '6529e008faaf06b758cf5ba34ace3216b6dbe61c5543f8bff252c1c8cc1e891c'
SCENE = {'name': 'driven_n1_nobg', 'modes': 1, 'hub': 'driven', 'beam_gravity': False}
PARAMS = ('M', 'EI', 'rho', 'g', 'R', 'J', 'L', 'theta')
COORDINATES = ('q0', 'eA', 'theta')
OUTPUTS = {
    'constraint': ('F', 'A[0]', 'A[1]'),
    'dynamics': ('D[0,0]', 'D[0,1]', 'D[0,2]', 'D[1,0]', 'D[1,1]', 'D[1,2]', 'D[2,0]', 'D[2,1]', 'D[2,2]', 'h[0]', 'h[1]', 'h[2]', 'G[0]', 'G[1]', 'G[2]', 'F', 'A[0]', 'A[1]', 'Adot_xd'),
    'energy': ('T', 'U'),
    'coriolis': ('Cm[0,00]', 'Cm[0,01]', 'Cm[0,02]', 'Cm[0,11]', 'Cm[0,12]', 'Cm[0,22]', 'Cm[1,00]', 'Cm[1,01]', 'Cm[1,02]', 'Cm[1,11]', 'Cm[1,12]', 'Cm[1,22]', 'Cm[2,00]', 'Cm[2,01]', 'Cm[2,02]', 'Cm[2,11]', 'Cm[2,12]', 'Cm[2,22]'),
}


@njit(cache=True)
def constraint(x, xd, par, eta, wts, B, tip, out):
    """Kernel 'constraint' of scene driven_n1_nobg: out[0:3] = F, A[0], A[1]."""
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
    """Kernel 'dynamics' of scene driven_n1_nobg: out[0:19] = D[0,0], D[0,1], D[0,2], D[1,0], D[1,1], D[1,2], ...."""
    q0 = x[0]
    eA = x[1]
    theta = x[2]
    qd0 = xd[0]
    eAd = xd[1]
    thd = xd[2]
    M = par[0]
    EI = par[1]
    rho = par[2]
    g = par[3]
    R = par[4]
    J = par[5]
    L = par[6]
    tip0_0 = tip[0, 0]
    tip1_0 = tip[1, 0]
    tip2_0 = tip[2, 0]
    I0 = 0.0
    I1 = 0.0
    I2 = 0.0
    I3 = 0.0
    I4 = 0.0
    I5 = 0.0
    I6 = 0.0
    I7 = 0.0
    I8 = 0.0
    I9 = 0.0
    for k in range(eta.shape[0]):
        eta_k = eta[k]
        b0_0 = B[0, k, 0]
        b1_0 = B[1, k, 0]
        b2_0 = B[2, k, 0]
        w_k = wts[k]
        n0 = b1_0**2
        n1 = q0**2
        n2 = n0*n1 + 1
        n3 = sqrt(n2)
        n4 = b0_0**2
        n5 = n3*n4
        n6 = R + eta_k
        n7 = b0_0*n6
        n8 = (1.0/n3)
        n9 = n0*n8*q0
        n10 = n1*n4 + n6**2
        n11 = b2_0**2
        I0 += w_k*(n3)
        I1 += w_k*(n5)
        I2 += w_k*(n3*n7)
        I3 += w_k*(n9)
        I4 += w_k*(n4*n9)
        I5 += w_k*(n10*n3)
        I6 += w_k*(n7*n9)
        I7 += w_k*(-b1_0**4*n1/sqrt(n2)**3 + n0*n8)
        I8 += w_k*(n10*n9 + 2*n5*q0)
        I9 += w_k*(-2.5*EI*n0*n11*q0**3/sqrt(n2)**7 + EI*n11*q0/sqrt(n2)**5)
    c0 = tip0_0**2
    c1 = M*c0
    c2 = M*tip0_0
    c3 = q0*tip1_0
    c4 = c2*c3
    c5 = R + eA
    c6 = I2*rho + c2*c5
    c7 = q0**2
    c8 = tip1_0**2
    c9 = c7*c8 + 1
    c10 = c5*tip1_0 - tip0_0
    c11 = M*c10
    c12 = c11*q0
    c13 = c0*c7 + c5**2
    c14 = qd0**2
    c15 = c14*rho
    c16 = eAd*qd0
    c17 = (0.5)*c2
    c18 = eAd**2
    c19 = q0*tip2_0
    c20 = (0.5)*c11
    c21 = eAd*thd
    c22 = thd**2
    c23 = I8*rho
    c24 = c1*q0
    c25 = sqrt(c9)
    c26 = c25*rho
    c27 = c0*c26
    c28 = M*c5*tip1_0
    c29 = c26*c5*tip0_0
    c30 = c2 + c28 + c29
    c31 = c7*tip1_0
    c32 = c18*tip2_0
    c33 = c31*c32
    c34 = c17*c19
    c35 = M*q0
    c36 = c17 + (0.5)*c28 + (0.5)*c29
    c37 = qd0*thd
    c38 = M*(2*R + 2*c31*tip0_0 + 2*eA)
    c39 = c13*c26
    c40 = sin(theta)
    c41 = cos(theta)
    c42 = M*g
    c43 = (1.0/c25)
    out[0] = I1*rho + c1  # D[0,0]
    out[1] = c4  # D[0,1]
    out[2] = c6  # D[0,2]
    out[3] = c4  # D[1,0]
    out[4] = M*c9  # D[1,1]
    out[5] = c12  # D[1,2]
    out[6] = c6  # D[2,0]
    out[7] = c12  # D[2,1]
    out[8] = I5*rho + J + M*c13  # D[2,2]
    out[9] = (0.5)*I4*c15 + c16*c17*tip1_0 + c16*((1.5)*c2*tip1_0 + c27) + c18*c19*c2 - c20*c21 + c21*(-c20 + c30) + c22*(-0.5*c23 - c24)  # h[0]
    out[10] = M*c33 - 0.5*c14*c27 + c16*(c34 + (0.5)*c35*c8) + c16*((1.5)*M*c8*q0 - c34) + c22*(-0.5*c38 - 0.5*c39) - c36*c37 + c37*(M*c10 - c36)  # h[1]
    out[11] = I6*c15 + c11*c16 + c16*c30 + c21*(c38 + c39) + c32*c35*c5 + c37*(c23 + 2*c24)  # h[2]
    out[12] = I9 - c2*c40*g  # G[0]
    out[13] = (0.5)*EI*c7*tip2_0**2/sqrt(c9)**5 + c42*(-c3*c40 + c41)  # G[1]
    out[14] = c42*(-c40*c5 - c41*q0*tip0_0)  # G[2]
    out[15] = I0 - L  # F
    out[16] = I3  # A[0]
    out[17] = c25  # A[1]
    out[18] = I7*c14 + 2*c16*c43*c8*q0 + c33*c43  # Adot_xd


@njit(cache=True)
def energy(x, xd, par, eta, wts, B, tip, out):
    """Kernel 'energy' of scene driven_n1_nobg: out[0:2] = T, U."""
    q0 = x[0]
    eA = x[1]
    theta = x[2]
    qd0 = xd[0]
    eAd = xd[1]
    thd = xd[2]
    M = par[0]
    EI = par[1]
    rho = par[2]
    g = par[3]
    R = par[4]
    J = par[5]
    tip0_0 = tip[0, 0]
    tip1_0 = tip[1, 0]
    I0 = 0.0
    I1 = 0.0
    for k in range(eta.shape[0]):
        eta_k = eta[k]
        b0_0 = B[0, k, 0]
        b1_0 = B[1, k, 0]
        b2_0 = B[2, k, 0]
        w_k = wts[k]
        n0 = q0**2
        n1 = b1_0**2*n0 + 1
        I0 += w_k*((0.5)*EI*b2_0**2*n0/sqrt(n1)**5)
        I1 += w_k*((0.5)*sqrt(n1)*rho*(b0_0**2*n0*thd**2 + (b0_0*qd0 + thd*(R + eta_k))**2))
    c0 = q0*tip0_0
    c1 = R + eA
    out[0] = I1 + (0.5)*J*thd**2 + (0.5)*M*((-c0*thd + eAd)**2 + (c1*thd + eAd*q0*tip1_0 + qd0*tip0_0)**2)  # T
    out[1] = I0 + M*g*(-c0*sin(theta) + c1*cos(theta))  # U


@njit(cache=True)
def coriolis(x, xd, par, eta, wts, B, tip, out):
    """Kernel 'coriolis' of scene driven_n1_nobg: out[0:18] = Cm[0,00], Cm[0,01], Cm[0,02], Cm[0,11], Cm[0,12], Cm[0,22], ...."""
    q0 = x[0]
    eA = x[1]
    M = par[0]
    rho = par[2]
    R = par[4]
    tip0_0 = tip[0, 0]
    tip1_0 = tip[1, 0]
    tip2_0 = tip[2, 0]
    I0 = 0.0
    I1 = 0.0
    I2 = 0.0
    for k in range(eta.shape[0]):
        eta_k = eta[k]
        b0_0 = B[0, k, 0]
        b1_0 = B[1, k, 0]
        w_k = wts[k]
        n0 = b0_0**2
        n1 = n0*q0
        n2 = b1_0**2
        n3 = q0**2
        n4 = sqrt(n2*n3 + 1)
        n5 = n2/n4
        n6 = R + eta_k
        n7 = n5*q0
        I0 += w_k*(n1*n5)
        I1 += w_k*(b0_0*n6*n7)
        I2 += w_k*(2*n1*n4 + n7*(n0*n3 + n6**2))
    c0 = (0.5)*rho
    c1 = M*tip0_0
    c2 = 2*tip1_0
    c3 = tip0_0**2
    c4 = q0**2
    c5 = tip1_0**2
    c6 = sqrt(c4*c5 + 1)
    c7 = c6*rho
    c8 = R + eA
    c9 = M*(c8*tip1_0 - tip0_0)
    c10 = M*c8*tip1_0 + c1 + c7*c8*tip0_0
    c11 = c10 - c9
    c12 = I2*rho
    c13 = M*q0
    c14 = c13*c3
    c15 = c0*c6
    c16 = M*(2*R + c2*c4*tip0_0 + 2*eA)
    c17 = c3*c4 + c8**2
    out[0] = I0*c0  # Cm[0,00]
    out[1] = c1*c2 + c3*c7  # Cm[0,01]
    out[2] = 0  # Cm[0,02]
    out[3] = c1*q0*tip2_0  # Cm[0,11]
    out[4] = c11  # Cm[0,12]
    out[5] = -0.5*c12 - c14  # Cm[0,22]
    out[6] = -c15*c3  # Cm[1,00]
    out[7] = 2*c13*c5  # Cm[1,01]
    out[8] = -c11  # Cm[1,02]
    out[9] = M*c4*tip1_0*tip2_0  # Cm[1,11]
    out[10] = 0  # Cm[1,12]
    out[11] = -c15*c17 - 0.5*c16  # Cm[1,22]
    out[12] = I1*rho  # Cm[2,00]
    out[13] = c10 + c9  # Cm[2,01]
    out[14] = c12 + 2*c14  # Cm[2,02]
    out[15] = c13*c8*tip2_0  # Cm[2,11]
    out[16] = c16 + c17*c7  # Cm[2,12]
    out[17] = 0  # Cm[2,22]


KERNELS = {'constraint': constraint, 'dynamics': dynamics, 'energy': energy, 'coriolis': coriolis}
