# GENERATED FILE -- DO NOT EDIT. Regenerate with `make regenerate`.
# Made by: python -m derive --out generated
# From: derive/ (energies.py, equations.py, codegen.py, scenes.py) for Scene(modes=1, hub='locked', beam_gravity=True)
# SymPy 1.14.0
# SOURCE_HASH 1b6b989f399f6ec2a4877fbdd0ce35c5f77e2539aaa2993a3e95d767dca51149

from math import cos, sin, sqrt

from numba import njit

SOURCE_HASH = '1b6b989f399f6ec2a4877fbdd0ce35c5f77e2539aaa2993a3e95d767dca51149'
SCENE = {'name': 'locked_n1_bg', 'modes': 1, 'hub': 'locked', 'beam_gravity': True}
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
    """Kernel 'constraint' of scene locked_n1_bg: out[0:3] = F, A[0], A[1]."""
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
    """Kernel 'dynamics' of scene locked_n1_bg: out[0:12] = D[0,0], D[0,1], D[1,0], D[1,1], h[0], h[1], ...."""
    q0 = x[0]
    eA = x[1]
    qd0 = xd[0]
    eAd = xd[1]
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
    I0 = 0.0
    I1 = 0.0
    I2 = 0.0
    I3 = 0.0
    I4 = 0.0
    I5 = 0.0
    I6 = 0.0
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
        n5 = (1.0/n3)
        n6 = n0*n5*q0
        n7 = b2_0**2
        n8 = b0_0*sin(theta)
        I0 += w_k*(n3)
        I1 += w_k*(n3*n4)
        I2 += w_k*(n6)
        I3 += w_k*(n4*n6)
        I4 += w_k*(-b1_0**4*n1/sqrt(n2)**3 + n0*n5)
        I5 += w_k*(-2.5*EI*n0*n7*q0**3/sqrt(n2)**7 + EI*n7*q0/sqrt(n2)**5)
        I6 += w_k*(g*n0*n5*q0*rho*(-n8*q0 + (R + eta_k)*cos(theta)) - g*n3*n8*rho)
    c0 = tip0_0**2
    c1 = M*q0
    c2 = tip0_0*tip1_0
    c3 = c1*c2
    c4 = q0**2
    c5 = tip1_0**2
    c6 = c4*c5 + 1
    c7 = qd0**2
    c8 = (0.5)*c7
    c9 = eAd*qd0
    c10 = M*c2
    c11 = eAd**2*tip2_0
    c12 = c1*tip0_0
    c13 = sqrt(c6)
    c14 = c13*rho
    c15 = c0*c14
    c16 = c11*c4*tip1_0
    c17 = (0.5)*c12*tip2_0
    c18 = sin(theta)
    c19 = M*g
    c20 = cos(theta)
    c21 = c18*q0
    c22 = (1.0/c13)
    out[0] = I1*rho + M*c0  # D[0,0]
    out[1] = c3  # D[0,1]
    out[2] = c3  # D[1,0]
    out[3] = M*c6  # D[1,1]
    out[4] = I3*c8*rho + (0.5)*c10*c9 + c11*c12 + c9*((1.5)*c10 + c15)  # h[0]
    out[5] = M*c16 - c15*c8 + c9*((0.5)*c1*c5 + c17) + c9*((1.5)*M*c5*q0 - c17)  # h[1]
    out[6] = I5 + I6 - c18*c19*tip0_0  # G[0]
    out[7] = (0.5)*EI*c4*tip2_0**2/sqrt(c6)**5 + c14*g*(c20*(R + eA) - c21*tip0_0) + c19*(c20 - c21*tip1_0)  # G[1]
    out[8] = I0 - L  # F
    out[9] = I2  # A[0]
    out[10] = c13  # A[1]
    out[11] = I4*c7 + c16*c22 + 2*c22*c5*c9*q0  # Adot_xd


@njit(cache=True)
def energy(x, xd, par, eta, wts, B, tip, out):
    """Kernel 'energy' of scene locked_n1_bg: out[0:2] = T, U."""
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
    I2 = 0.0
    for k in range(eta.shape[0]):
        eta_k = eta[k]
        b0_0 = B[0, k, 0]
        b1_0 = B[1, k, 0]
        b2_0 = B[2, k, 0]
        w_k = wts[k]
        n0 = q0**2
        n1 = b1_0**2*n0 + 1
        n2 = sqrt(n1)*rho
        I0 += w_k*((0.5)*b0_0**2*n2*qd0**2)
        I1 += w_k*((0.5)*EI*b2_0**2*n0/sqrt(n1)**5)
        I2 += w_k*(g*n2*(-b0_0*q0*sin(theta) + (R + eta_k)*cos(theta)))
    out[0] = I0 + (0.5)*M*(eAd**2 + (eAd*q0*tip1_0 + qd0*tip0_0)**2)  # T
    out[1] = I1 + I2 + M*g*(-q0*tip0_0*sin(theta) + (R + eA)*cos(theta))  # U


@njit(cache=True)
def jacobian(x, xd, par, eta, wts, B, tip, out):
    """Kernel 'jacobian' of scene locked_n1_bg: out[0:24] = df_dx[0,0], df_dx[0,1], df_dx[1,0], df_dx[1,1], df_dxd[0,0], df_dxd[0,1], ...."""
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
    tip2_0 = tip[2, 0]
    tip3_0 = tip[3, 0]
    I0 = 0.0
    I1 = 0.0
    I2 = 0.0
    I3 = 0.0
    I4 = 0.0
    I5 = 0.0
    for k in range(eta.shape[0]):
        eta_k = eta[k]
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
        n6 = n1*n5
        n7 = b1_0**4
        n8 = n7/sqrt(n4)**3
        n9 = n2*n8
        n10 = (1.0/sqrt(n4)**5)
        n11 = EI*b2_0**2
        n12 = b0_0*q0*sin(theta)
        n13 = -n12 + (R + eta_k)*cos(theta)
        I0 += w_k*(n0*n6*q0)
        I1 += w_k*(n1*n5 - n9)
        I2 += w_k*(3*b1_0**6*n10*q0**3 - 3*n8*q0)
        I3 += w_k*(n0*n1*n5 - n0*n9)
        I4 += w_k*(n10*n11 - 12.5*n11*n3/sqrt(n4)**7 + (17.5)*n11*n7*q0**4/sqrt(n4)**9)
        I5 += w_k*(g*n1*n13*n5*rho - 2*g*n12*n6*rho - g*n13*n9*rho)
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
    c18 = c17*tip2_0
    c19 = c18*q0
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
    c34 = c31*q0
    c35 = cos(theta)
    c36 = g*rho*(-c34*tip0_0 + c35*(R + eA))
    c37 = -2.5*EI*c29*c32*c33*c7 - M*c31*g*tip1_0 - c10*c31*g*rho*tip0_0 + c13*c36 + c29*c30*q0
    c38 = 2*c3
    c39 = c3*c8
    c40 = c39*tip3_0
    c41 = c29*c39
    c42 = (0.5)*c16
    c43 = q0**4
    c44 = I0*rho
    c45 = c4*tip1_0
    c46 = (0.5)*c45
    c47 = c14*c21
    c48 = (1.5)*c45 + c47
    c49 = c5*q0
    c50 = 2*eAd
    c51 = c27*q0
    c52 = (1.5)*M*c7*q0 - c51
    c53 = c26*q0 + c51
    c54 = 2*c18*c8
    c55 = c20*q0
    c56 = c49 + c55
    c57 = 2*c6
    c58 = c24*q0*tip2_0
    c59 = (1.0/sqrt(c9)**3)
    c60 = c59*c8*tip1_0**4
    c61 = c3*c59
    c62 = c32*tip1_0**3*tip2_0
    c63 = 2*qd0
    out[0] = -I3*c2 - I4 - I5 - c13*c15*c6 - c3*c5  # df_dx[0,0]
    out[1] = -c26*c6 - c27*c6 - c28 - c3*(c16 + c19) - c37 - c6*(c15*c25 + (1.5)*c20 + 2*c22 + (1.5)*c5)  # df_dx[0,1]
    out[2] = -c19*c38 + c28 - c37 - c6*(c26 + c27) - c6*((1.5)*M*c7 - c27)  # df_dx[1,0]
    out[3] = (2.5)*EI*c33*c43*tip1_0*tip2_0**3 + M*c31*g*q0*tip2_0 - M*c41 - c0*(-c1*c14*c25 - c22) - c17*c40 - c21*g*(-c34*tip1_0 + c35) - c23*c30*tip3_0 - c25*c36 - c6*((1.5)*c19 + c42) - c6*((2.5)*M*q0*tip1_0*tip2_0 - c42)  # df_dx[1,1]
    out[4] = -c44*qd0 - c46*eAd - c48*eAd  # df_dxd[0,0]
    out[5] = -c46*qd0 - c48*qd0 - c49*c50  # df_dxd[0,1]
    out[6] = c10*c14*qd0*rho - c52*eAd - c53*eAd  # df_dxd[1,0]
    out[7] = -c52*qd0 - c53*qd0 - c54*eAd  # df_dxd[1,1]
    out[8] = c44  # dD_dx[0,0,0]
    out[9] = 2*c45 + c47  # dD_dx[0,0,1]
    out[10] = c45  # dD_dx[0,1,0]
    out[11] = c56  # dD_dx[0,1,1]
    out[12] = c45  # dD_dx[1,0,0]
    out[13] = c56  # dD_dx[1,0,1]
    out[14] = 2*c55  # dD_dx[1,1,0]
    out[15] = c54  # dD_dx[1,1,1]
    out[16] = I1  # dA_dx[0,0]
    out[17] = c13  # dA_dx[0,1]
    out[18] = c13  # dA_dx[1,0]
    out[19] = c25  # dA_dx[1,1]
    out[20] = I2*c0 + c12*c57 + c38*c58 - c57*c60 - c61*c62  # dAdot_dx[0]
    out[21] = c0*(c11*c7 - c60) + c11*c41 + c24*c40 - c29*c43*c61*c7 - c57*c59*c62 + 4*c58*c6  # dAdot_dx[1]
    out[22] = I1*c63 + c13*c50  # dAdot_dxd[0]
    out[23] = c13*c63 + c25*c50  # dAdot_dxd[1]


KERNELS = {'constraint': constraint, 'dynamics': dynamics, 'energy': energy, 'jacobian': jacobian}
