# GENERATED FILE -- DO NOT EDIT. Regenerate with `make regenerate`.
# Made by: python -m derive --out generated
# From: derive/ (energies.py, equations.py, codegen.py, scenes.py) for Scene(modes=2, hub='locked', beam_gravity=False)
# SymPy 1.14.0
# SOURCE_HASH be9379dd8837a65e4efd94a320da958770dde4545e4e02ec7ce2ffc5cd5cf8d3

from math import cos, sin, sqrt

from numba import njit

SOURCE_HASH = 'be9379dd8837a65e4efd94a320da958770dde4545e4e02ec7ce2ffc5cd5cf8d3'
SCENE = {'name': 'locked_n2_nobg', 'modes': 2, 'hub': 'locked', 'beam_gravity': False}
PARAMS = ('M', 'EI', 'rho', 'g', 'R', 'J', 'L', 'theta')
COORDINATES = ('q0', 'q1', 'eA')
OUTPUTS = {
    'constraint': ('F', 'A[0]', 'A[1]', 'A[2]'),
    'dynamics': ('D[0,0]', 'D[0,1]', 'D[0,2]', 'D[1,0]', 'D[1,1]', 'D[1,2]', 'D[2,0]', 'D[2,1]', 'D[2,2]', 'h[0]', 'h[1]', 'h[2]', 'G[0]', 'G[1]', 'G[2]', 'F', 'A[0]', 'A[1]', 'A[2]', 'Adot_xd'),
    'energy': ('T', 'U'),
}


@njit(cache=True)
def constraint(x, xd, par, eta, wts, B, tip, out):
    """Kernel 'constraint' of scene locked_n2_nobg: out[0:4] = F, A[0], A[1], A[2]."""
    q0 = x[0]
    q1 = x[1]
    L = par[6]
    tip1_0 = tip[1, 0]
    tip1_1 = tip[1, 1]
    I0 = 0.0
    I1 = 0.0
    I2 = 0.0
    for k in range(eta.shape[0]):
        b1_0 = B[1, k, 0]
        b1_1 = B[1, k, 1]
        w_k = wts[k]
        n0 = b1_0*q0 + b1_1*q1
        n1 = sqrt(n0**2 + 1)
        n2 = n0/n1
        I0 += w_k*(n1)
        I1 += w_k*(b1_0*n2)
        I2 += w_k*(b1_1*n2)
    out[0] = I0 - L  # F
    out[1] = I1  # A[0]
    out[2] = I2  # A[1]
    out[3] = sqrt((q0*tip1_0 + q1*tip1_1)**2 + 1)  # A[2]


@njit(cache=True)
def dynamics(x, xd, par, eta, wts, B, tip, out):
    """Kernel 'dynamics' of scene locked_n2_nobg: out[0:20] = D[0,0], D[0,1], D[0,2], D[1,0], D[1,1], D[1,2], ...."""
    q0 = x[0]
    q1 = x[1]
    qd0 = xd[0]
    qd1 = xd[1]
    eAd = xd[2]
    M = par[0]
    EI = par[1]
    rho = par[2]
    g = par[3]
    L = par[6]
    theta = par[7]
    tip0_0 = tip[0, 0]
    tip1_0 = tip[1, 0]
    tip2_0 = tip[2, 0]
    tip0_1 = tip[0, 1]
    tip1_1 = tip[1, 1]
    tip2_1 = tip[2, 1]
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
    I10 = 0.0
    I11 = 0.0
    I12 = 0.0
    I13 = 0.0
    I14 = 0.0
    I15 = 0.0
    I16 = 0.0
    for k in range(eta.shape[0]):
        b0_0 = B[0, k, 0]
        b1_0 = B[1, k, 0]
        b2_0 = B[2, k, 0]
        b0_1 = B[0, k, 1]
        b1_1 = B[1, k, 1]
        b2_1 = B[2, k, 1]
        w_k = wts[k]
        n0 = b1_0*q0 + b1_1*q1
        n1 = n0**2
        n2 = n1 + 1
        n3 = sqrt(n2)
        n4 = b0_0**2
        n5 = b0_1**2
        n6 = b0_0*b0_1
        n7 = (1.0/n3)
        n8 = n0*n7
        n9 = b1_0*n8
        n10 = b1_1*n8
        n11 = b1_0**2
        n12 = n1/sqrt(n2)**3
        n13 = b1_1**2
        n14 = b2_0*q0 + b2_1*q1
        n15 = (1.0/sqrt(n2)**5)
        n16 = (2.5)*EI*n0*n14**2/sqrt(n2)**7
        I0 += w_k*(n3)
        I1 += w_k*(n3*n4)
        I2 += w_k*(n3*n5)
        I3 += w_k*(n3*n6)
        I4 += w_k*(n9)
        I5 += w_k*(n10)
        I6 += w_k*(n4*n9)
        I7 += w_k*(n10*n4)
        I8 += w_k*(n5*n9)
        I9 += w_k*(n10*n5)
        I10 += w_k*(n6*n9)
        I11 += w_k*(n10*n6)
        I12 += w_k*(-n11*n12 + n11*n7)
        I13 += w_k*(-n12*n13 + n13*n7)
        I14 += w_k*(-b1_0*b1_1*n12 + b1_0*b1_1*n7)
        I15 += w_k*(EI*b2_0*n14*n15 - b1_0*n16)
        I16 += w_k*(EI*b2_1*n14*n15 - b1_1*n16)
    c0 = tip0_0**2
    c1 = M*tip0_0
    c2 = I3*rho + c1*tip0_1
    c3 = q0*tip1_0 + q1*tip1_1
    c4 = c1*c3
    c5 = tip0_1**2
    c6 = M*tip0_1
    c7 = c3*c6
    c8 = c3**2 + 1
    c9 = I10*rho
    c10 = (0.5)*c9
    c11 = qd0*qd1
    c12 = qd0**2
    c13 = (0.5)*rho
    c14 = eAd*qd0
    c15 = (0.5)*tip1_0
    c16 = qd1**2
    c17 = I11*rho
    c18 = c1*tip1_1
    c19 = c6*tip1_0
    c20 = (0.5)*c19
    c21 = -c20
    c22 = eAd*qd1
    c23 = eAd**2
    c24 = q0*tip2_0
    c25 = q1*tip2_1
    c26 = c24 + c25
    c27 = c23*c26
    c28 = sqrt(c8)
    c29 = c28*rho
    c30 = c0*c29
    c31 = c29*tip0_0*tip0_1
    c32 = (0.5)*c17
    c33 = c22*tip1_1
    c34 = (0.5)*c18
    c35 = c29*c5
    c36 = M*c3
    c37 = (0.5)*c36
    c38 = c23*(2*c24 + 2*c25)
    c39 = (0.5)*c26
    c40 = c1*c39
    c41 = c39*c6
    c42 = (0.5)*c31
    c43 = sin(theta)
    c44 = c43*g
    c45 = c3/c28
    c46 = 2*c45
    out[0] = I1*rho + M*c0  # D[0,0]
    out[1] = c2  # D[0,1]
    out[2] = c4  # D[0,2]
    out[3] = c2  # D[1,0]
    out[4] = I2*rho + M*c5  # D[1,1]
    out[5] = c7  # D[1,2]
    out[6] = c4  # D[2,0]
    out[7] = c7  # D[2,1]
    out[8] = M*c8  # D[2,2]
    out[9] = I6*c12*c13 + c1*c14*c15 + c1*c27 + c10*c11 + c11*(I7*rho - c10) + c14*((1.5)*c1*tip1_0 + c30) + c16*(-0.5*I8*rho + c17) + c22*(c18 + c21) + c22*(c18 + c20 + c31)  # h[0]
    out[10] = I9*c13*c16 + c11*c32 + c11*(I8*rho - c32) + c12*(-0.5*I7*rho + c9) + c14*(M*tip0_1*tip1_0 - c34) + c14*(c19 + c31 + c34) + c22*(c35 + (1.5)*c6*tip1_1) + c27*c6 + (0.5)*c33*c6  # h[1]
    out[11] = c11*(-c20 + c34 - c42) + c11*(-c21 - c34 - c42) - 0.5*c12*c30 + c14*(c15*c36 + c40) + c14*((1.5)*M*c3*tip1_0 - c40) - 0.5*c16*c35 + c22*(c37*tip1_1 + c41) + c22*((1.5)*M*c3*tip1_1 - c41) + c37*c38  # h[2]
    out[12] = I15 - c1*c44  # G[0]
    out[13] = I16 - c44*c6  # G[1]
    out[14] = (0.5)*EI*c26**2/sqrt(c8)**5 + M*g*(-c3*c43 + cos(theta))  # G[2]
    out[15] = I0 - L  # F
    out[16] = I4  # A[0]
    out[17] = I5  # A[1]
    out[18] = c28  # A[2]
    out[19] = I12*c12 + I13*c16 + 2*I14*c11 + c14*c46*tip1_0 + c33*c46 + (0.5)*c38*c45  # Adot_xd


@njit(cache=True)
def energy(x, xd, par, eta, wts, B, tip, out):
    """Kernel 'energy' of scene locked_n2_nobg: out[0:2] = T, U."""
    q0 = x[0]
    q1 = x[1]
    eA = x[2]
    qd0 = xd[0]
    qd1 = xd[1]
    eAd = xd[2]
    M = par[0]
    EI = par[1]
    rho = par[2]
    g = par[3]
    R = par[4]
    theta = par[7]
    tip0_0 = tip[0, 0]
    tip1_0 = tip[1, 0]
    tip0_1 = tip[0, 1]
    tip1_1 = tip[1, 1]
    I0 = 0.0
    I1 = 0.0
    for k in range(eta.shape[0]):
        b0_0 = B[0, k, 0]
        b1_0 = B[1, k, 0]
        b2_0 = B[2, k, 0]
        b0_1 = B[0, k, 1]
        b1_1 = B[1, k, 1]
        b2_1 = B[2, k, 1]
        w_k = wts[k]
        n0 = (b1_0*q0 + b1_1*q1)**2 + 1
        I0 += w_k*((0.5)*sqrt(n0)*rho*(b0_0*qd0 + b0_1*qd1)**2)
        I1 += w_k*((0.5)*EI*(b2_0*q0 + b2_1*q1)**2/sqrt(n0)**5)
    out[0] = I0 + (0.5)*M*(eAd**2 + (eAd*(q0*tip1_0 + q1*tip1_1) + qd0*tip0_0 + qd1*tip0_1)**2)  # T
    out[1] = I1 + M*g*((R + eA)*cos(theta) - (q0*tip0_0 + q1*tip0_1)*sin(theta))  # U


KERNELS = {'constraint': constraint, 'dynamics': dynamics, 'energy': energy}
