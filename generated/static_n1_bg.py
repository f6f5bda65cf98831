# GENERATED FILE -- DO NOT EDIT. Regenerate with `make regenerate`.
# Made by: python -m derive --out generated
# From: derive/ (energies.py, equations.py, codegen.py, scenes.py) for Scene(modes=1, hub='static', beam_gravity=True)
# SymPy 1.14.0
# SOURCE_HASH 80cb56952f07101d012ae5144af3879c9dfaae5da4460f28686b04a3a798ee1d

from math import cos, sin, sqrt

from numba import njit

SOURCE_HASH = '80cb56952f07101d012ae5144af3879c9dfaae5da4460f28686b04a3a798ee1d'
SCENE = {'name': 'static_n1_bg', 'modes': 1, 'hub': 'static', 'beam_gravity': True}
PARAMS = ('M', 'EI', 'rho', 'g', 'R', 'J', 'L', 'theta')
COORDINATES = ('q0', 'eA')
OUTPUTS = {
    'constraint': ('F', 'A[0]', 'A[1]'),
    'statics': ('U', 'G[0]', 'G[1]', 'G_theta', 'H_U[0,0]', 'H_U[0,1]', 'H_U[1,0]', 'H_U[1,1]', 'dG_dtheta[0]', 'dG_dtheta[1]', 'F', 'A[0]', 'A[1]', 'H_F[0,0]', 'H_F[0,1]', 'H_F[1,0]', 'H_F[1,1]'),
}


@njit(cache=True)
def constraint(x, xd, par, eta, wts, B, tip, out):
    """Kernel 'constraint' of scene static_n1_bg: out[0:3] = F, A[0], A[1]."""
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
    """Kernel 'statics' of scene static_n1_bg: out[0:17] = U, G[0], G[1], G_theta, H_U[0,0], H_U[0,1], ...."""
    q0 = x[0]
    eA = x[1]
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
    for k in range(eta.shape[0]):
        eta_k = eta[k]
        b0_0 = B[0, k, 0]
        b1_0 = B[1, k, 0]
        b2_0 = B[2, k, 0]
        w_k = wts[k]
        n0 = b1_0**2
        n1 = q0**2
        n2 = n0*n1
        n3 = n2 + 1
        n4 = sqrt(n3)
        n5 = (1.0/n4)
        n6 = n0*n5*q0
        n7 = (1.0/sqrt(n3)**5)
        n8 = b2_0**2
        n9 = EI*n8
        n10 = n7*n9
        n11 = sin(theta)
        n12 = b0_0*q0
        n13 = cos(theta)
        n14 = R + eta_k
        n15 = -n11*n12 + n13*n14
        n16 = g*rho
        n17 = n16*n4
        n18 = -n11*n14 - n12*n13
        n19 = b1_0**4
        n20 = n1*n19/sqrt(n3)**3
        n21 = n9/sqrt(n3)**7
        n22 = b0_0*n17
        I0 += w_k*(n4)
        I1 += w_k*(n6)
        I2 += w_k*((0.5)*n1*n10)
        I3 += w_k*(n15*n17)
        I4 += w_k*(n17*n18)
        I5 += w_k*(n0*n5 - n20)
        I6 += w_k*(EI*n7*n8*q0 - 2.5*n0*n21*q0**3)
        I7 += w_k*(g*n0*n15*n5*q0*rho - n11*n22)
        I8 += w_k*(g*n0*n18*n5*q0*rho - n13*n22)
        I9 += w_k*(n10 + (17.5)*n19*n9*q0**4/sqrt(n3)**9 - 12.5*n2*n21)
        I10 += w_k*(-2*b0_0*n11*n16*n6 + g*n0*n15*n5*rho - n15*n16*n20)
    c0 = sin(theta)
    c1 = c0*q0
    c2 = cos(theta)
    c3 = R + eA
    c4 = -c1*tip0_0 + c2*c3
    c5 = M*g
    c6 = c0*c5
    c7 = -c1*tip1_0 + c2
    c8 = q0**2
    c9 = tip2_0**2
    c10 = tip1_0**2
    c11 = c10*c8 + 1
    c12 = (1.0/sqrt(c11)**5)
    c13 = EI*c12
    c14 = sqrt(c11)
    c15 = c14*g*rho
    c16 = c2*q0
    c17 = -c0*c3 - c16*tip0_0
    c18 = (2.5)*EI/sqrt(c11)**7
    c19 = (1.0/c14)
    c20 = EI*c12*c9*q0 - c0*c15*tip0_0 - c10*c18*c9*q0**3 + c10*c19*c4*g*q0*rho - c6*tip1_0
    c21 = c8*tip2_0
    c22 = c19*c21*tip1_0
    c23 = c10*c19*q0
    out[0] = I2 + I3 + c4*c5  # U
    out[1] = I6 + I7 - c6*tip0_0  # G[0]
    out[2] = (0.5)*c13*c8*c9 + c15*c4 + c5*c7  # G[1]
    out[3] = I4 + c17*c5  # G_theta
    out[4] = I10 + I9  # H_U[0,0]
    out[5] = c20  # H_U[0,1]
    out[6] = c20  # H_U[1,0]
    out[7] = -c1*c5*tip2_0 + c13*c21*tip3_0 + c15*c7 - c18*q0**4*tip1_0*tip2_0**3 + c22*c4*g*rho  # H_U[1,1]
    out[8] = I8 - c2*c5*tip0_0  # dG_dtheta[0]
    out[9] = c15*c17 + c5*(-c0 - c16*tip1_0)  # dG_dtheta[1]
    out[10] = I0 - L  # F
    out[11] = I1  # A[0]
    out[12] = c14  # A[1]
    out[13] = I5  # H_F[0,0]
    out[14] = c23  # H_F[0,1]
    out[15] = c23  # H_F[1,0]
    out[16] = c22  # H_F[1,1]


KERNELS = {'constraint': constraint, 'statics': statics}
