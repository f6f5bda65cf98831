# GENERATED FILE -- DO NOT EDIT. Regenerate with `make regenerate`.
# Made by: python -m derive --out generated
# From: derive/ (energies.py, equations.py, codegen.py, scenes.py) for Scene(modes=3, hub='static', beam_gravity=False)
# SymPy 1.14.0
# SOURCE_HASH 5443ec86d039e2f4ad52056acf422de1b2e7f366c4fca235029ed14acecdba26

from math import cos, sin, sqrt

from numba import njit

SOURCE_HASH = '5443ec86d039e2f4ad52056acf422de1b2e7f366c4fca235029ed14acecdba26'
SCENE = {'name': 'static_n3_nobg', 'modes': 3, 'hub': 'static', 'beam_gravity': False}
PARAMS = ('M', 'EI', 'rho', 'g', 'R', 'J', 'L', 'theta')
COORDINATES = ('q0', 'q1', 'q2', 'eA')
OUTPUTS = {
    'constraint': ('F', 'A[0]', 'A[1]', 'A[2]', 'A[3]'),
    'statics': ('U', 'G[0]', 'G[1]', 'G[2]', 'G[3]', 'G_theta', 'H_U[0,0]', 'H_U[0,1]', 'H_U[0,2]', 'H_U[0,3]', 'H_U[1,0]', 'H_U[1,1]', 'H_U[1,2]', 'H_U[1,3]', 'H_U[2,0]', 'H_U[2,1]', 'H_U[2,2]', 'H_U[2,3]', 'H_U[3,0]', 'H_U[3,1]', 'H_U[3,2]', 'H_U[3,3]', 'dG_dtheta[0]', 'dG_dtheta[1]', 'dG_dtheta[2]', 'dG_dtheta[3]', 'F', 'A[0]', 'A[1]', 'A[2]', 'A[3]', 'H_F[0,0]', 'H_F[0,1]', 'H_F[0,2]', 'H_F[0,3]', 'H_F[1,0]', 'H_F[1,1]', 'H_F[1,2]', 'H_F[1,3]', 'H_F[2,0]', 'H_F[2,1]', 'H_F[2,2]', 'H_F[2,3]', 'H_F[3,0]', 'H_F[3,1]', 'H_F[3,2]', 'H_F[3,3]'),
}


@njit(cache=True)
def constraint(x, xd, par, eta, wts, B, tip, out):
    """Kernel 'constraint' of scene static_n3_nobg: out[0:5] = F, A[0], A[1], A[2], A[3]."""
    q0 = x[0]
    q1 = x[1]
    q2 = x[2]
    L = par[6]
    tip1_0 = tip[1, 0]
    tip1_1 = tip[1, 1]
    tip1_2 = tip[1, 2]
    I0 = 0.0
    I1 = 0.0
    I2 = 0.0
    I3 = 0.0
    for k in range(eta.shape[0]):
        b1_0 = B[1, k, 0]
        b1_1 = B[1, k, 1]
        b1_2 = B[1, k, 2]
        w_k = wts[k]
        n0 = b1_0*q0 + b1_1*q1 + b1_2*q2
        n1 = sqrt(n0**2 + 1)
        n2 = n0/n1
        I0 += w_k*(n1)
        I1 += w_k*(b1_0*n2)
        I2 += w_k*(b1_1*n2)
        I3 += w_k*(b1_2*n2)
    out[0] = I0 - L  # F
    out[1] = I1  # A[0]
    out[2] = I2  # A[1]
    out[3] = I3  # A[2]
    out[4] = sqrt((q0*tip1_0 + q1*tip1_1 + q2*tip1_2)**2 + 1)  # A[3]


@njit(cache=True)
def statics(x, xd, par, eta, wts, B, tip, out):
    """Kernel 'statics' of scene static_n3_nobg: out[0:47] = U, G[0], G[1], G[2], G[3], G_theta, ...."""
    q0 = x[0]
    q1 = x[1]
    q2 = x[2]
    eA = x[3]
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
    tip0_2 = tip[0, 2]
    tip1_2 = tip[1, 2]
    tip2_2 = tip[2, 2]
    tip3_2 = tip[3, 2]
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
    I17 = 0.0
    I18 = 0.0
    I19 = 0.0
    for k in range(eta.shape[0]):
        b1_0 = B[1, k, 0]
        b2_0 = B[2, k, 0]
        b1_1 = B[1, k, 1]
        b2_1 = B[2, k, 1]
        b1_2 = B[1, k, 2]
        b2_2 = B[2, k, 2]
        w_k = wts[k]
        n0 = b1_0*q0 + b1_1*q1 + b1_2*q2
        n1 = n0**2
        n2 = n1 + 1
        n3 = sqrt(n2)
        n4 = b2_0*q0 + b2_1*q1 + b2_2*q2
        n5 = n4**2
        n6 = (1.0/sqrt(n2)**5)
        n7 = (1.0/n3)
        n8 = n0*n7
        n9 = b1_0**2
        n10 = n1/sqrt(n2)**3
        n11 = b1_1**2
        n12 = b1_2**2
        n13 = b1_0*n7
        n14 = b1_0*n10
        n15 = b1_1*b1_2
        n16 = EI*n5
        n17 = (1.0/sqrt(n2)**7)
        n18 = (2.5)*n17
        n19 = n16*n18
        n20 = n0*n19
        n21 = EI*n0*n17*n4
        n22 = 10*n21
        n23 = (1.0/sqrt(n2)**9)
        n24 = b1_0*n19
        n25 = 5*n21
        n26 = b1_0*n25
        n27 = b2_0*n25
        I0 += w_k*(n3)
        I1 += w_k*((0.5)*EI*n5*n6)
        I2 += w_k*(b1_0*n8)
        I3 += w_k*(b1_1*n8)
        I4 += w_k*(b1_2*n8)
        I5 += w_k*(-n10*n9 + n7*n9)
        I6 += w_k*(-n10*n11 + n11*n7)
        I7 += w_k*(-n10*n12 + n12*n7)
        I8 += w_k*(b1_1*n13 - b1_1*n14)
        I9 += w_k*(b1_2*n13 - b1_2*n14)
        I10 += w_k*(-n10*n15 + n15*n7)
        I11 += w_k*(EI*b2_0*n4*n6 - b1_0*n20)
        I12 += w_k*(EI*b2_1*n4*n6 - b1_1*n20)
        I13 += w_k*(EI*b2_2*n4*n6 - b1_2*n20)
        I14 += w_k*(EI*b2_0**2*n6 + (17.5)*EI*n1*n23*n5*n9 - b1_0*b2_0*n22 - n16*n18*n9)
        I15 += w_k*(EI*b2_1**2*n6 + (17.5)*EI*n1*n11*n23*n5 - b1_1*b2_1*n22 - n11*n19)
        I16 += w_k*(EI*b2_2**2*n6 + (17.5)*EI*n1*n12*n23*n5 - b1_2*b2_2*n22 - n12*n19)
        I17 += w_k*((17.5)*EI*b1_0*b1_1*n1*n23*n5 + EI*b2_0*b2_1*n6 - b1_1*n24 - b1_1*n27 - b2_1*n26)
        I18 += w_k*((17.5)*EI*b1_0*b1_2*n1*n23*n5 + EI*b2_0*b2_2*n6 - b1_2*n24 - b1_2*n27 - b2_2*n26)
        I19 += w_k*((17.5)*EI*b1_1*b1_2*n1*n23*n5 + EI*b2_1*b2_2*n6 - b1_1*b2_2*n25 - b1_2*b2_1*n25 - n15*n19)
    c0 = cos(theta)
    c1 = R + eA
    c2 = sin(theta)
    c3 = q0*tip0_0 + q1*tip0_1 + q2*tip0_2
    c4 = M*g
    c5 = c2*c4
    c6 = q0*tip1_0 + q1*tip1_1 + q2*tip1_2
    c7 = q0*tip2_0
    c8 = q1*tip2_1
    c9 = q2*tip2_2
    c10 = c7 + c8 + c9
    c11 = c10**2
    c12 = c6**2 + 1
    c13 = (1.0/sqrt(c12)**5)
    c14 = EI*c11*c6/sqrt(c12)**7
    c15 = (2.5)*c14
    c16 = EI*c10*c13*tip2_0 - c15*tip1_0 - c5*tip1_0
    c17 = EI*c10*c13*tip2_1 - c15*tip1_1 - c5*tip1_1
    c18 = EI*c10*c13*tip2_2 - c15*tip1_2 - c5*tip1_2
    c19 = 2*c7 + 2*c8 + 2*c9
    c20 = c0*c4
    c21 = sqrt(c12)
    c22 = c6/c21
    c23 = c22*tip1_0
    c24 = c22*tip1_1
    c25 = c22*tip1_2
    out[0] = I1 + c4*(c0*c1 - c2*c3)  # U
    out[1] = I11 - c5*tip0_0  # G[0]
    out[2] = I12 - c5*tip0_1  # G[1]
    out[3] = I13 - c5*tip0_2  # G[2]
    out[4] = (0.5)*EI*c11*c13 + c4*(c0 - c2*c6)  # G[3]
    out[5] = c4*(-c0*c3 - c1*c2)  # G_theta
    out[6] = I14  # H_U[0,0]
    out[7] = I17  # H_U[0,1]
    out[8] = I18  # H_U[0,2]
    out[9] = c16  # H_U[0,3]
    out[10] = I17  # H_U[1,0]
    out[11] = I15  # H_U[1,1]
    out[12] = I19  # H_U[1,2]
    out[13] = c17  # H_U[1,3]
    out[14] = I18  # H_U[2,0]
    out[15] = I19  # H_U[2,1]
    out[16] = I16  # H_U[2,2]
    out[17] = c18  # H_U[2,3]
    out[18] = c16  # H_U[3,0]
    out[19] = c17  # H_U[3,1]
    out[20] = c18  # H_U[3,2]
    out[21] = (0.5)*EI*c10*c13*(2*q0*tip3_0 + 2*q1*tip3_1 + 2*q2*tip3_2) - c10*c5 - 1.25*c14*c19  # H_U[3,3]
    out[22] = -c20*tip0_0  # dG_dtheta[0]
    out[23] = -c20*tip0_1  # dG_dtheta[1]
    out[24] = -c20*tip0_2  # dG_dtheta[2]
    out[25] = c4*(-c0*c6 - c2)  # dG_dtheta[3]
    out[26] = I0 - L  # F
    out[27] = I2  # A[0]
    out[28] = I3  # A[1]
    out[29] = I4  # A[2]
    out[30] = c21  # A[3]
    out[31] = I5  # H_F[0,0]
    out[32] = I8  # H_F[0,1]
    out[33] = I9  # H_F[0,2]
    out[34] = c23  # H_F[0,3]
    out[35] = I8  # H_F[1,0]
    out[36] = I6  # H_F[1,1]
    out[37] = I10  # H_F[1,2]
    out[38] = c24  # H_F[1,3]
    out[39] = I9  # H_F[2,0]
    out[40] = I10  # H_F[2,1]
    out[41] = I7  # H_F[2,2]
    out[42] = c25  # H_F[2,3]
    out[43] = c23  # H_F[3,0]
    out[44] = c24  # H_F[3,1]
    out[45] = c25  # H_F[3,2]
    out[46] = (0.5)*c19*c22  # H_F[3,3]


KERNELS = {'constraint': constraint, 'statics': statics}
