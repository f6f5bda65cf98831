# GENERATED FILE -- DO NOT EDIT. Regenerate with `make regenerate`.
# Made by: python -m derive --out generated
# From: derive/ (energies.py, equations.py, codegen.py, scenes.py) for Scene(modes=1, hub='locked', beam_gravity=False)
# SymPy 1.14.0
# SOURCE_HASH 1d8099f351e0919c815f80cb0c6de35d3f0eb76ca3ea0f8af0a23516a95123f0

from math import cos, sin, sqrt

from numba import njit

SOURCE_HASH = '1d8099f351e0919c815f80cb0c6de35d3f0eb76ca3ea0f8af0a23516a95123f0'
SCENE = {'name': 'locked_n1_nobg', 'modes': 1, 'hub': 'locked', 'beam_gravity': False}
PARAMS = ('M', 'EI', 'rho', 'g', 'R', 'J', 'L', 'theta')
COORDINATES = ('q0', 'eA')
OUTPUTS = {
    'constraint': ('F', 'A[0]', 'A[1]'),
    'dynamics': ('D[0,0]', 'D[0,1]', 'D[1,0]', 'D[1,1]', 'h[0]', 'h[1]', 'G[0]', 'G[1]', 'F', 'A[0]', 'A[1]', 'Adot_xd'),
    'energy': ('T', 'U'),
    'jacobian': ('df_dx[0,0]', 'df_dx[0,1]', 'df_dx[1,0]', 'df_dx[1,1]', 'df_dxd[0,0]', 'df_dxd[0,1]', 'df_dxd[1,0]', 'df_dxd[1,1]', 'dD_dx[0,0,0]', 'dD_dx[0,0,1]', 'dD_dx[0,1,0]', 'dD_dx[0,1,1]', 'dD_dx[1,0,0]', 'dD_dx[1,0,1]', 'dD_dx[1,1,0]', 'dD_dx[1,1,1]', 'dA_dx[0,0]', 'dA_dx[0,1]', 'dA_dx[1,0]', 'dA_dx[1,1]', 'dAdot_dx[0]', 'dAdot_dx[1]', 'dAdot_dxd[0]', 'dAdot_dxd[1]'),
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


@njit(cache=True)
def jacobian(x, xd, par, eta, wts, B, tip, out):
    """Kernel 'jacobian' of scene locked_n1_nobg: out[0:24] = df_dx[0,0], df_dx[0,1], df_dx[1,0], df_dx[1,1], df_dxd[0,0], df_dxd[0,1], ...."""
    q0 = x[0]
    qd0 = xd[0]
    eAd = xd[1]
    M = par[0]
    EI = par[1]
    rho = par[2]
    g = par[3]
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
    for k in range(eta.shape[0]):
        b0_0 = B[0, k, 0]
        b1_0 = B[1, k, 0]
        b2_0 = B[2, k, 0]
        w_k = wts[k]
        n0 = b0_0**2
        n1 = b1_0**2
        n2 = q0**2
        n3 = n1*n2
        n4 = n3 + 1
        n5 = (1.0/sqrt(n4))
        n6 = b1_0**4
        n7 = n6/sqrt(n4)**3
        n8 = n2*n7
        n9 = (1.0/sqrt(n4)**5)
        n10 = EI*b2_0**2
        I0 += w_k*(n0*n1*n5*q0)
        I1 += w_k*(n1*n5 - n8)
        I2 += w_k*(3*b1_0**6*n9*q0**3 - 3*n7*q0)
        I3 += w_k*(n0*n1*n5 - n0*n8)
        I4 += w_k*(-12.5*n10*n3/sqrt(n4)**7 + n10*n9 + (17.5)*n10*n6*q0**4/sqrt(n4)**9)
    c0 = qd0**2
    c1 = (0.5)*rho
    c2 = c0*c1
    c3 = eAd**2
    c4 = M*tip0_0
    c5 = c4*tip2_0
    c6 = eAd*qd0
    c7 = tip1_0**2
    c8 = q0**2
    c9 = c7*c8 + 1
    c10 = sqrt(c9)
    c11 = (1.0/c10)
    c12 = c11*c7
    c13 = c12*q0
    c14 = tip0_0**2
    c15 = c14*rho
    c16 = c4*q0*tip3_0
    c17 = M*tip1_0
    c18 = q0*tip2_0
    c19 = c17*c18
    c20 = M*c7
    c21 = c10*rho
    c22 = c21*tip0_0*tip1_0
    c23 = c8*tip2_0
    c24 = c11*tip1_0
    c25 = c23*c24
    c26 = (0.5)*c20
    c27 = (0.5)*c5
    c28 = c13*c14*c2
    c29 = tip2_0**2
    c30 = EI/sqrt(c9)**5
    c31 = sin(theta)
    c32 = q0**3
    c33 = (1.0/sqrt(c9)**7)
    c34 = -2.5*EI*c29*c32*c33*c7 - M*c31*g*tip1_0 + c29*c30*q0
    c35 = 2*c3
    c36 = c3*c8
    c37 = c36*tip3_0
    c38 = c29*c36
    c39 = (0.5)*c16
    c40 = q0**4
    c41 = I0*rho
    c42 = c4*tip1_0
    c43 = (0.5)*c42
    c44 = c14*c21
    c45 = (1.5)*c42 + c44
    c46 = c5*q0
    c47 = 2*eAd
    c48 = c27*q0
    c49 = (1.5)*M*c7*q0 - c48
    c50 = c26*q0 + c48
    c51 = 2*c17*c23
    c52 = c20*q0
    c53 = c46 + c52
    c54 = 2*c6
    c55 = c18*c24
    c56 = (1.0/sqrt(c9)**3)
    c57 = c56*c8*tip1_0**4
    c58 = c3*c56
    c59 = c32*tip1_0**3*tip2_0
    c60 = 2*qd0
    out[0] = -I3*c2 - I4 - c13*c15*c6 - c3*c5  # df_dx[0,0]
    out[1] = -c26*c6 - c27*c6 - c28 - c3*(c16 + c19) - c34 - c6*(c15*c25 + (1.5)*c20 + 2*c22 + (1.5)*c5)  # df_dx[0,1]
    out[2] = -c19*c35 + c28 - c34 - c6*(c26 + c27) - c6*((1.5)*M*c7 - c27)  # df_dx[1,0]
    out[3] = (2.5)*EI*c33*c40*tip1_0*tip2_0**3 + M*c31*g*q0*tip2_0 - M*c38 - c0*(-c1*c14*c25 - c22) - c17*c37 - c23*c30*tip3_0 - c6*((1.5)*c19 + c39) - c6*((2.5)*M*q0*tip1_0*tip2_0 - c39)  # df_dx[1,1]
    out[4] = -c41*qd0 - c43*eAd - c45*eAd  # df_dxd[0,0]
    out[5] = -c43*qd0 - c45*qd0 - c46*c47  # df_dxd[0,1]
    out[6] = c10*c14*qd0*rho - c49*eAd - c50*eAd  # df_dxd[1,0]
    out[7] = -c49*qd0 - c50*qd0 - c51*eAd  # df_dxd[1,1]
    out[8] = c41  # dD_dx[0,0,0]
    out[9] = 2*c42 + c44  # dD_dx[0,0,1]
    out[10] = c42  # dD_dx[0,1,0]
    out[11] = c53  # dD_dx[0,1,1]
    out[12] = c42  # dD_dx[1,0,0]
    out[13] = c53  # dD_dx[1,0,1]
    out[14] = 2*c52  # dD_dx[1,1,0]
    out[15] = c51  # dD_dx[1,1,1]
    out[16] = I1  # dA_dx[0,0]
    out[17] = c13  # dA_dx[0,1]
    out[18] = c13  # dA_dx[1,0]
    out[19] = c25  # dA_dx[1,1]
    out[20] = I2*c0 + c12*c54 + c35*c55 - c54*c57 - c58*c59  # dAdot_dx[0]
    out[21] = c0*(c11*c7 - c57) + c11*c38 + c24*c37 - c29*c40*c58*c7 - c54*c56*c59 + 4*c55*c6  # dAdot_dx[1]
    out[22] = I1*c60 + c13*c47  # dAdot_dxd[0]
    out[23] = c13*c60 + c25*c47  # dAdot_dxd[1]


KERNELS = {'constraint': constraint, 'dynamics': dynamics, 'energy': energy, 'jacobian': jacobian}
