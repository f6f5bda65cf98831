# GENERATED FILE -- DO NOT EDIT. Regenerate with `make regenerate`.
# Made by: python -m derive --out generated
# From: derive/ (energies.py, equations.py, codegen.py, scenes.py) for Scene(modes=1, hub='prescribed', beam_gravity=True)
# SymPy 1.14.0
# SOURCE_HASH 25757724077b342b54d67a1c14786ed7755cd0e3d8ccd7a2041dd9201fa5518b

from math import cos, sin, sqrt

from numba import njit

SOURCE_HASH = '25757724077b342b54d67a1c14786ed7755cd0e3d8ccd7a2041dd9201fa5518b'
SCENE = {'name': 'prescribed_n1_bg', 'modes': 1, 'hub': 'prescribed', 'beam_gravity': True}
PARAMS = ('M', 'EI', 'rho', 'g', 'R', 'J', 'L', 'theta')
COORDINATES = ('q0', 'eA', 'theta')
OUTPUTS = {
    'constraint': ('F', 'A[0]', 'A[1]'),
    'dynamics': ('D[0,0]', 'D[0,1]', 'D[0,2]', 'D[1,0]', 'D[1,1]', 'D[1,2]', 'h[0]', 'h[1]', 'G[0]', 'G[1]', 'F', 'A[0]', 'A[1]', 'Adot_xd'),
    'torque': ('D[2,0]', 'D[2,1]', 'D[2,2]', 'h[2]', 'G[2]'),
    'energy': ('T', 'U'),
}


@njit(cache=True)
def constraint(x, xd, par, eta, wts, B, tip, out):
    """Kernel 'constraint' of scene prescribed_n1_bg: out[0:3] = F, A[0], A[1]."""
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
    """Kernel 'dynamics' of scene prescribed_n1_bg: out[0:14] = D[0,0], D[0,1], D[0,2], D[1,0], D[1,1], D[1,2], ...."""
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
        n7 = b0_0*n3
        n8 = (1.0/n3)
        n9 = n0*n8*q0
        n10 = b2_0**2
        n11 = sin(theta)
        I0 += w_k*(n3)
        I1 += w_k*(n5)
        I2 += w_k*(n6*n7)
        I3 += w_k*(n9)
        I4 += w_k*(n4*n9)
        I5 += w_k*(-b1_0**4*n1/sqrt(n2)**3 + n0*n8)
        I6 += w_k*(2*n5*q0 + n9*(n1*n4 + n6**2))
        I7 += w_k*(-2.5*EI*n0*n10*q0**3/sqrt(n2)**7 + EI*n10*q0/sqrt(n2)**5)
        I8 += w_k*(g*n0*n8*q0*rho*(-b0_0*n11*q0 + n6*cos(theta)) - g*n11*n7*rho)
    c0 = tip0_0**2
    c1 = M*c0
    c2 = M*tip0_0
    c3 = c2*tip1_0
    c4 = c3*q0
    c5 = R + eA
    c6 = q0**2
    c7 = tip1_0**2
    c8 = c6*c7 + 1
    c9 = c5*tip1_0 - tip0_0
    c10 = M*c9
    c11 = qd0**2
    c12 = (0.5)*rho
    c13 = c11*c12
    c14 = eAd*qd0
    c15 = (0.5)*c2
    c16 = eAd**2
    c17 = q0*tip2_0
    c18 = (0.5)*c10
    c19 = eAd*thd
    c20 = thd**2
    c21 = sqrt(c8)
    c22 = c21*rho
    c23 = M*c5*tip1_0
    c24 = c5*tip0_0
    c25 = c6*tip1_0
    c26 = c16*c25*tip2_0
    c27 = c15*c17
    c28 = (0.5)*M
    c29 = c7*q0
    c30 = c12*c21
    c31 = c15 + (0.5)*c23 + c24*c30
    c32 = qd0*thd
    c33 = sin(theta)
    c34 = cos(theta)
    c35 = c33*q0
    c36 = (1.0/c21)
    out[0] = I1*rho + c1  # D[0,0]
    out[1] = c4  # D[0,1]
    out[2] = I2*rho + c2*c5  # D[0,2]
    out[3] = c4  # D[1,0]
    out[4] = M*c8  # D[1,1]
    out[5] = c10*q0  # D[1,2]
    out[6] = I4*c13 + c14*c15*tip1_0 + c14*(c0*c22 + (1.5)*c3) + c16*c17*c2 - c18*c19 + c19*(-c18 + c2 + c22*c24 + c23) + c20*(-I6*c12 - c1*q0)  # h[0]
    out[7] = M*c26 - c0*c13*c21 + c14*(c27 + c28*c29) + c14*((1.5)*M*c7*q0 - c27) + c20*(-c28*(2*R + 2*c25*tip0_0 + 2*eA) - c30*(c0*c6 + c5**2)) - c31*c32 + c32*(M*c9 - c31)  # h[1]
    out[8] = I7 + I8 - c2*c33*g  # G[0]
    out[9] = (0.5)*EI*c6*tip2_0**2/sqrt(c8)**5 + M*g*(c34 - c35*tip1_0) + c22*g*(c34*c5 - c35*tip0_0)  # G[1]
    out[10] = I0 - L  # F
    out[11] = I3  # A[0]
    out[12] = c21  # A[1]
    out[13] = I5*c11 + 2*c14*c29*c36 + c26*c36  # Adot_xd


@njit(cache=True)
def torque(x, xd, par, eta, wts, B, tip, out):
    """Kernel 'torque' of scene prescribed_n1_bg: out[0:5] = D[2,0], D[2,1], D[2,2], h[2], G[2]."""
    q0 = x[0]
    eA = x[1]
    theta = x[2]
    qd0 = xd[0]
    eAd = xd[1]
    thd = xd[2]
    M = par[0]
    rho = par[2]
    g = par[3]
    R = par[4]
    J = par[5]
    tip0_0 = tip[0, 0]
    tip1_0 = tip[1, 0]
    tip2_0 = tip[2, 0]
    I0 = 0.0
    I1 = 0.0
    I2 = 0.0
    I3 = 0.0
    I4 = 0.0
    for k in range(eta.shape[0]):
        eta_k = eta[k]
        b0_0 = B[0, k, 0]
        b1_0 = B[1, k, 0]
        w_k = wts[k]
        n0 = b1_0**2
        n1 = q0**2
        n2 = sqrt(n0*n1 + 1)
        n3 = R + eta_k
        n4 = b0_0*n3
        n5 = b0_0**2
        n6 = n1*n5 + n3**2
        n7 = n0*q0/n2
        I0 += w_k*(n2*n4)
        I1 += w_k*(n2*n6)
        I2 += w_k*(n4*n7)
        I3 += w_k*(g*n2*rho*(-b0_0*q0*cos(theta) - n3*sin(theta)))
        I4 += w_k*(2*n2*n5*q0 + n6*n7)
    c0 = R + eA
    c1 = M*tip0_0
    c2 = c0*tip1_0 - tip0_0
    c3 = M*q0
    c4 = q0**2
    c5 = tip0_0**2
    c6 = c0**2 + c4*c5
    c7 = eAd*qd0
    c8 = rho*sqrt(c4*tip1_0**2 + 1)
    out[0] = I0*rho + c0*c1  # D[2,0]
    out[1] = c2*c3  # D[2,1]
    out[2] = I1*rho + J + M*c6  # D[2,2]
    out[3] = I2*qd0**2*rho + M*c2*c7 + c0*c3*eAd**2*tip2_0 + c7*(M*c0*tip1_0 + c0*c8*tip0_0 + c1) + eAd*thd*(M*(2*R + 2*c4*tip0_0*tip1_0 + 2*eA) + c6*c8) + qd0*thd*(I4*rho + 2*c3*c5)  # h[2]
    out[4] = I3 + M*g*(-c0*sin(theta) - q0*tip0_0*cos(theta))  # G[2]


@njit(cache=True)
def energy(x, xd, par, eta, wts, B, tip, out):
    """Kernel 'energy' of scene prescribed_n1_bg: out[0:2] = T, U."""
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
    I2 = 0.0
    for k in range(eta.shape[0]):
        eta_k = eta[k]
        b0_0 = B[0, k, 0]
        b1_0 = B[1, k, 0]
        b2_0 = B[2, k, 0]
        w_k = wts[k]
        n0 = q0**2
        n1 = b1_0**2*n0 + 1
        n2 = R + eta_k
        n3 = sqrt(n1)*rho
        I0 += w_k*((0.5)*EI*b2_0**2*n0/sqrt(n1)**5)
        I1 += w_k*(g*n3*(-b0_0*q0*sin(theta) + n2*cos(theta)))
        I2 += w_k*((0.5)*n3*(b0_0**2*n0*thd**2 + (b0_0*qd0 + n2*thd)**2))
    c0 = q0*tip0_0
    c1 = R + eA
    out[0] = I2 + (0.5)*J*thd**2 + (0.5)*M*((-c0*thd + eAd)**2 + (c1*thd + eAd*q0*tip1_0 + qd0*tip0_0)**2)  # T
    out[1] = I0 + I1 + M*g*(-c0*sin(theta) + c1*cos(theta))  # U


KERNELS = {'constraint': constraint, 'dynamics': dynamics, 'torque': torque, 'energy': energy}
