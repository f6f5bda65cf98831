# GENERATED FILE -- DO NOT EDIT. Regenerate with `make regenerate`.
# Made by: python -m derive --out generated
# From: derive/ (energies.py, equations.py, codegen.py, scenes.py) for Scene(modes=2, hub='static', beam_gravity=False)
# SymPy 1.14.0
# SOURCE_HASH 59353fa6d714856445d768ddb7c51aba954d6fccdb892f3566766e24b78abb34

from math import cos, sin, sqrt

from numba import njit

SOURCE_HASH = '59353fa6d714856445d768ddb7c51aba954d6fccdb892f3566766e24b78abb34'
SCENE = {'name': 'static_n2_nobg', 'modes': 2, 'hub': 'static', 'beam_gravity': False}
PARAMS = ('M', 'EI', 'rho', 'g', 'R', 'J', 'L', 'theta')
COORDINATES = ('q0', 'q1', 'eA')
OUTPUTS = {
    'constraint': ('F', 'A[0]', 'A[1]', 'A[2]'),
    'statics': ('U', 'G[0]', 'G[1]', 'G[2]', 'G_theta', 'H_U[0,0]', 'H_U[0,1]', 'H_U[0,2]', 'H_U[1,0]', 'H_U[1,1]', 'H_U[1,2]', 'H_U[2,0]', 'H_U[2,1]', 'H_U[2,2]', 'dG_dtheta[0]', 'dG_dtheta[1]', 'dG_dtheta[2]', 'F', 'A[0]', 'A[1]', 'A[2]', 'H_F[0,0]', 'H_F[0,1]', 'H_F[0,2]', 'H_F[1,0]', 'H_F[1,1]', 'H_F[1,2]', 'H_F[2,0]', 'H_F[2,1]', 'H_F[2,2]'),
}


@njit(cache=True)
def constraint(x, xd, par, eta, wts, B, tip, out):
    """Kernel 'constraint' of scene static_n2_nobg: out[0:4] = F, A[0], A[1], A[2]."""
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
def statics(x, xd, par, eta, wts, B, tip, out):
    """Kernel 'statics' of scene static_n2_nobg: out[0:30] = U, G[0], G[1], G[2], G_theta, H_U[0,0], ...."""
    q0 = x[0]
    q1 = x[1]
    eA = x[2]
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
    tip0_1 = tip[0, 1]
    tip1_1 = tip[1, 1]
    tip2_1 = tip[2, 1]
    tip3_1 = tip[3, 1]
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
    for k in range(eta.shape[0]):
        b1_0 = B[1, k, 0]
        b2_0 = B[2, k, 0]
        b1_1 = B[1, k, 1]
        b2_1 = B[2, k, 1]
        w_k = wts[k]
        n0 = b1_0*q0 + b1_1*q1
        n1 = n0**2
        n2 = n1 + 1
        n3 = sqrt(n2)
        n4 = b2_0*q0 + b2_1*q1
        n5 = n4**2
        n6 = (1.0/sqrt(n2)**5)
        n7 = EI*n6
        n8 = (1.0/n3)
        n9 = n0*n8
        n10 = b1_0**2
        n11 = n1/sqrt(n2)**3
        n12 = b1_1**2
        n13 = b1_0*b1_1
        n14 = EI*n5
        n15 = (1.0/sqrt(n2)**7)
        n16 = (2.5)*n15
        n17 = n14*n16
        n18 = n0*n17
        n19 = n10*n14
        n20 = 10*EI*n0*n15*n4
        n21 = (1.0/sqrt(n2)**9)
        n22 = (17.5)*n1*n21
        n23 = 5*EI*n0*n15*n4
        I0 += w_k*(n3)
        I1 += w_k*((0.5)*n5*n7)
        I2 += w_k*(b1_0*n9)
        I3 += w_k*(b1_1*n9)
        I4 += w_k*(-n10*n11 + n10*n8)
        I5 += w_k*(-n11*n12 + n12*n8)
        I6 += w_k*(b1_0*b1_1*n8 - n11*n13)
        I7 += w_k*(EI*b2_0*n4*n6 - b1_0*n18)
        I8 += w_k*(EI*b2_1*n4*n6 - b1_1*n18)
        I9 += w_k*(-b1_0*b2_0*n20 + b2_0**2*n7 - n16*n19 + n19*n22)
        I10 += w_k*(-b1_1*b2_1*n20 + b2_1**2*n7 + n12*n14*n22 - n12*n17)
        I11 += w_k*((17.5)*EI*b1_0*b1_1*n1*n21*n5 + EI*b2_0*b2_1*n6 - b1_0*b2_1*n23 - b1_1*b2_0*n23 - n13*n17)
    c0 = cos(theta)
    c1 = R + eA
    c2 = sin(theta)
    c3 = q0*tip0_0 + q1*tip0_1
    c4 = M*g
    c5 = c2*c4
    c6 = q0*tip1_0 + q1*tip1_1
    c7 = q0*tip2_0
    c8 = q1*tip2_1
    c9 = c7 + c8
    c10 = c9**2
    c11 = c6**2 + 1
    c12 = (1.0/sqrt(c11)**5)
    c13 = EI*c10*c6/sqrt(c11)**7
    c14 = (2.5)*c13
    c15 = EI*c12*c9*tip2_0 - c14*tip1_0 - c5*tip1_0
    c16 = EI*c12*c9*tip2_1 - c14*tip1_1 - c5*tip1_1
    c17 = 2*c7 + 2*c8
    c18 = c0*c4
    c19 = sqrt(c11)
    c20 = c6/c19
    c21 = c20*tip1_0
    c22 = c20*tip1_1
    out[0] = I1 + c4*(c0*c1 - c2*c3)  # U
    out[1] = I7 - c5*tip0_0  # G[0]
    out[2] = I8 - c5*tip0_1  # G[1]
    out[3] = (0.5)*EI*c10*c12 + c4*(c0 - c2*c6)  # G[2]
    out[4] = c4*(-c0*c3 - c1*c2)  # G_theta
    out[5] = I9  # H_U[0,0]
    out[6] = I11  # H_U[0,1]
    out[7] = c15  # H_U[0,2]
    out[8] = I11  # H_U[1,0]
    out[9] = I10  # H_U[1,1]
    out[10] = c16  # H_U[1,2]
    out[11] = c15  # H_U[2,0]
    out[12] = c16  # H_U[2,1]
    out[13] = (0.5)*EI*c12*c9*(2*q0*tip3_0 + 2*q1*tip3_1) - 1.25*c13*c17 - c5*c9  # H_U[2,2]
    out[14] = -c18*tip0_0  # dG_dtheta[0]
    out[15] = -c18*tip0_1  # dG_dtheta[1]
    out[16] = c4*(-c0*c6 - c2)  # dG_dtheta[2]
    out[17] = I0 - L  # F
    out[18] = I2  # A[0]
    out[19] = I3  # A[1]
    out[20] = c19  # A[2]
    out[21] = I4  # H_F[0,0]
    out[22] = I6  # H_F[0,1]
    out[23] = c21  # H_F[0,2]
    out[24] = I6  # H_F[1,0]
    out[25] = I5  # H_F[1,1]
    out[26] = c22  # H_F[1,2]
    out[27] = c21  # H_F[2,0]
    out[28] = c22  # H_F[2,1]
    out[29] = (0.5)*c17*c20  # H_F[2,2]


KERNELS = {'constraint': constraint, 'statics': statics}
