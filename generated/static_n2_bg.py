# GENERATED FILE -- DO NOT EDIT. Regenerate with `make regenerate`.
# Made by: python -m derive --out generated
# From: derive/ (energies.py, equations.py, codegen.py, scenes.py) for Scene(modes=2, hub='static', beam_gravity=True)
# SymPy 1.14.0
# SOURCE_HASH f4741bf37c7203a92c8e3cf601b30c7d8b7e3ce7f4583b3a9c63420c95105456

from math import cos, sin, sqrt

from numba import njit

SOURCE_HASH = 'f4741bf37c7203a92c8e3cf601b30c7d8b7e3ce7f4583b3a9c63420c95105456'
SCENE = {'name': 'static_n2_bg', 'modes': 2, 'hub': 'static', 'beam_gravity': True}
PARAMS = ('M', 'EI', 'rho', 'g', 'R', 'J', 'L', 'theta')
COORDINATES = ('q0', 'q1', 'eA')
OUTPUTS = {
    'constraint': ('F', 'A[0]', 'A[1]', 'A[2]'),
    'statics': ('U', 'G[0]', 'G[1]', 'G[2]', 'G_theta', 'H_U[0,0]', 'H_U[0,1]', 'H_U[0,2]', 'H_U[1,0]', 'H_U[1,1]', 'H_U[1,2]', 'H_U[2,0]', 'H_U[2,1]', 'H_U[2,2]', 'dG_dtheta[0]', 'dG_dtheta[1]', 'dG_dtheta[2]', 'F', 'A[0]', 'A[1]', 'A[2]', 'H_F[0,0]', 'H_F[0,1]', 'H_F[0,2]', 'H_F[1,0]', 'H_F[1,1]', 'H_F[1,2]', 'H_F[2,0]', 'H_F[2,1]', 'H_F[2,2]'),
}


@njit(cache=True)
def constraint(x, xd, par, eta, wts, B, tip, out):
    """Kernel 'constraint' of scene static_n2_bg: out[0:4] = F, A[0], A[1], A[2]."""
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
    """Kernel 'statics' of scene static_n2_bg: out[0:30] = U, G[0], G[1], G[2], G_theta, H_U[0,0], ...."""
    q0 = x[0]
    q1 = x[1]
    eA = x[2]
    M = par[0]
    EI = par[1]
    rho = par[2]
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
    I12 = 0.0
    I13 = 0.0
    I14 = 0.0
    I15 = 0.0
    I16 = 0.0
    I17 = 0.0
    I18 = 0.0
    I19 = 0.0
    I20 = 0.0
    for k in range(eta.shape[0]):
        eta_k = eta[k]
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
        n4 = b2_0*q0 + b2_1*q1
        n5 = n4**2
        n6 = (1.0/sqrt(n2)**5)
        n7 = EI*n6
        n8 = cos(theta)
        n9 = R + eta_k
        n10 = sin(theta)
        n11 = b0_0*q0 + b0_1*q1
        n12 = -n10*n11 + n8*n9
        n13 = g*rho
        n14 = n13*n3
        n15 = (1.0/n3)
        n16 = n0*n15
        n17 = b1_0*n16
        n18 = b1_1*n16
        n19 = -n10*n9 - n11*n8
        n20 = b1_0**2
        n21 = n1/sqrt(n2)**3
        n22 = n20*n21
        n23 = b1_1**2
        n24 = n21*n23
        n25 = b1_0*b1_1
        n26 = n21*n25
        n27 = n10*n14
        n28 = n14*n8
        n29 = EI*n5
        n30 = (1.0/sqrt(n2)**7)
        n31 = (2.5)*n30
        n32 = n29*n31
        n33 = n0*n32
        n34 = n10*n13
        n35 = b0_0*n34
        n36 = n12*n13
        n37 = b0_1*n34
        n38 = n20*n29
        n39 = 10*EI*n0*n30*n4
        n40 = (1.0/sqrt(n2)**9)
        n41 = (17.5)*n1*n40
        n42 = 5*EI*n0*n30*n4
        I0 += w_k*(n3)
        I1 += w_k*((0.5)*n5*n7)
        I2 += w_k*(n12*n14)
        I3 += w_k*(n17)
        I4 += w_k*(n18)
        I5 += w_k*(n14*n19)
        I6 += w_k*(n15*n20 - n22)
        I7 += w_k*(n15*n23 - n24)
        I8 += w_k*(b1_0*b1_1*n15 - n26)
        I9 += w_k*(-b0_0*n27 + b1_0*g*n0*n12*n15*rho)
        I10 += w_k*(-b0_1*n27 + b1_1*g*n0*n12*n15*rho)
        I11 += w_k*(-b0_0*n28 + b1_0*g*n0*n15*n19*rho)
        I12 += w_k*(-b0_1*n28 + b1_1*g*n0*n15*n19*rho)
        I13 += w_k*(EI*b2_0*n4*n6 - b1_0*n33)
        I14 += w_k*(EI*b2_1*n4*n6 - b1_1*n33)
        I15 += w_k*(g*n12*n15*n20*rho - 2*n17*n35 - n22*n36)
        I16 += w_k*(g*n12*n15*n23*rho - 2*n18*n37 - n24*n36)
        I17 += w_k*(-b1_0*b2_0*n39 + b2_0**2*n7 - n31*n38 + n38*n41)
        I18 += w_k*(-b1_1*b2_1*n39 + b2_1**2*n7 + n23*n29*n41 - n23*n32)
        I19 += w_k*(b1_0*b1_1*g*n12*n15*rho - n17*n37 - n18*n35 - n26*n36)
        I20 += w_k*((17.5)*EI*b1_0*b1_1*n1*n40*n5 + EI*b2_0*b2_1*n6 - b1_0*b2_1*n42 - b1_1*b2_0*n42 - n25*n32)
    c0 = cos(theta)
    c1 = R + eA
    c2 = sin(theta)
    c3 = q0*tip0_0 + q1*tip0_1
    c4 = c0*c1 - c2*c3
    c5 = M*g
    c6 = c2*c5
    c7 = q0*tip1_0 + q1*tip1_1
    c8 = c0 - c2*c7
    c9 = q0*tip2_0
    c10 = q1*tip2_1
    c11 = c10 + c9
    c12 = c11**2
    c13 = c7**2 + 1
    c14 = (1.0/sqrt(c13)**5)
    c15 = (0.5)*EI*c14
    c16 = sqrt(c13)
    c17 = c16*g*rho
    c18 = -c0*c3 - c1*c2
    c19 = I19 + I20
    c20 = c17*c2
    c21 = EI*c12*c7/sqrt(c13)**7
    c22 = (2.5)*c21
    c23 = (1.0/c16)
    c24 = EI*c11*c14*tip2_0 - c20*tip0_0 - c22*tip1_0 + c23*c4*c7*g*rho*tip1_0 - c6*tip1_0
    c25 = EI*c11*c14*tip2_1 - c20*tip0_1 - c22*tip1_1 + c23*c4*c7*g*rho*tip1_1 - c6*tip1_1
    c26 = 2*c10 + 2*c9
    c27 = c23*c7
    c28 = (0.5)*c26*c27
    c29 = c0*c5
    c30 = c27*tip1_0
    c31 = c27*tip1_1
    out[0] = I1 + I2 + c4*c5  # U
    out[1] = I13 + I9 - c6*tip0_0  # G[0]
    out[2] = I10 + I14 - c6*tip0_1  # G[1]
    out[3] = c12*c15 + c17*c4 + c5*c8  # G[2]
    out[4] = I5 + c18*c5  # G_theta
    out[5] = I15 + I17  # H_U[0,0]
    out[6] = c19  # H_U[0,1]
    out[7] = c24  # H_U[0,2]
    out[8] = c19  # H_U[1,0]
    out[9] = I16 + I18  # H_U[1,1]
    out[10] = c25  # H_U[1,2]
    out[11] = c24  # H_U[2,0]
    out[12] = c25  # H_U[2,1]
    out[13] = c11*c15*(2*q0*tip3_0 + 2*q1*tip3_1) - c11*c6 + c17*c8 - 1.25*c21*c26 + c28*c4*g*rho  # H_U[2,2]
    out[14] = I11 - c29*tip0_0  # dG_dtheta[0]
    out[15] = I12 - c29*tip0_1  # dG_dtheta[1]
    out[16] = c17*c18 + c5*(-c0*c7 - c2)  # dG_dtheta[2]
    out[17] = I0 - L  # F
    out[18] = I3  # A[0]
    out[19] = I4  # A[1]
    out[20] = c16  # A[2]
    out[21] = I6  # H_F[0,0]
    out[22] = I8  # H_F[0,1]
    out[23] = c30  # H_F[0,2]
    out[24] = I8  # H_F[1,0]
    out[25] = I7  # H_F[1,1]
    out[26] = c31  # H_F[1,2]
    out[27] = c30  # H_F[2,0]
    out[28] = c31  # H_F[2,1]
    out[29] = c28  # H_F[2,2]


KERNELS = {'constraint': constraint, 'statics': statics}
