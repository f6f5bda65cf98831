"""The paper's Appendix, transcribed by hand as independent numpy code (n = 1).

Every entry is typed exactly as printed (D11..D33, C11..C36, G1..G3, A1, A2), with the
integrals over [0, eta_A] done by Gauss-Legendre quadrature on the same nodes the
kernels use, so a comparison tests the algebra, not the quadrature. Velocity-monomial
meaning of C_ij (model-notes item 4): C_i1 qd*etad, C_i2 thd*etad, C_i3 qd*thd,
C_i4 qd^2, C_i5 etad^2, C_i6 thd^2. Beam gravity is off (as in the appendix).
"""
import numpy as np


def appendix(q, eA, theta, p, shapes, nodes):
    """D (3x3), C (3x6), G (3,), A (2,) as printed in the appendix.

    shapes(eta) -> (phi, phi', phi'') arrays at the points eta (one mode).
    p: object with M, EI, rho, g, R, J.
    """
    M, EI, rho, g, R, J = p.M, p.EI, p.rho, p.g, p.R, p.J
    xi, wi = np.polynomial.legendre.leggauss(nodes)
    eta = 0.5 * eA * (1 + xi)
    w8 = 0.5 * eA * wi
    ph, dph, ddph = shapes(eta)
    phA, dphA, ddphA = (a[0] for a in shapes(np.array([eA])))
    sq = np.sqrt(1 + q**2 * dph**2)
    sqA = np.sqrt(1 + q**2 * dphA**2)
    I = lambda f: np.sum(w8 * f)  # noqa: E731

    D = np.empty((3, 3))
    D[0, 0] = rho * I(ph**2 * sq) + M * phA**2
    D[0, 1] = M * q * phA * dphA
    D[0, 2] = rho * I(ph * (R + eta) * sq) + M * (R + eA) * phA
    D[1, 0] = M * q * phA * dphA
    D[1, 1] = M * (1 + q**2 * dphA**2)
    D[1, 2] = M * q * ((R + eA) * dphA - phA)
    D[2, 0] = rho * I(sq * ((R + eta) * ph)) + M * (R + eA) * phA
    D[2, 1] = M * q * (-phA + (R + eA) * dphA)
    D[2, 2] = rho * I(sq * (q**2 * ph**2 + (R + eta) ** 2)) + J + M * q**2 * phA**2 + M * (R + eA) ** 2

    C = np.empty((3, 6))
    C[0, 0] = 2 * M * phA * dphA + rho * phA**2 * sqA
    C[0, 1] = 2 * M * phA + rho * phA * (R + eA) * sqA
    C[0, 2] = 0.0
    C[0, 3] = rho / 2 * I(q * ph**2 * dph**2 / sq)
    C[0, 4] = M * q * phA * ddphA
    C[0, 5] = -M * q * phA**2 - q * rho / 2 * I(((q**2 * ph**2 + (R + eta) ** 2) * dph**2
                                                  + 2 * ph**2 * (1 + q**2 * dph**2)) / sq)
    C[1, 0] = 2 * M * q * dphA**2
    C[1, 1] = 0.0
    C[1, 2] = -2 * M * phA - rho * (R + eA) * phA * sqA
    C[1, 3] = -0.5 * rho * sqA * phA**2
    C[1, 4] = M * q**2 * dphA * ddphA
    C[1, 5] = -M * (R + eA) - M * q**2 * phA * dphA - 0.5 * rho * sqA * (phA**2 * q**2 + (R + eA) ** 2)
    C[2, 0] = (R + eA) * (rho * sqA * phA + 2 * M * dphA)
    C[2, 1] = rho * sqA * (q**2 * phA**2 + (R + eA) ** 2) + 2 * M * q**2 * phA * dphA + 2 * M * (R + eA)
    C[2, 2] = 2 * M * q * phA**2 + rho * I(q * dph**2 * (q**2 * ph**2 + (R + eta) ** 2) / sq
                                           + 2 * q * ph**2 * sq)
    C[2, 3] = rho * I(q * ph * dph**2 * (R + eta) / sq)
    C[2, 4] = M * q * (R + eA) * ddphA
    C[2, 5] = 0.0

    G = np.empty(3)
    G[0] = EI / 2 * I(q * (2 - 3 * q**2 * dph**2) * ddph**2 / (1 + q**2 * dph**2) ** 3.5) \
        - M * g * phA * np.sin(theta)
    G[1] = M * g * (np.cos(theta) - q * dphA * np.sin(theta)) \
        + EI * q**2 * ddphA**2 / (2 * (1 + q**2 * dphA**2) ** 2.5)
    G[2] = -M * g * (q * phA * np.cos(theta) + (R + eA) * np.sin(theta))

    A = np.array([I(q * dph**2 / sq), sqA])
    return D, C, G, A


# Our monomial order (derive.equations.velocity_monomials for x = (q, eta_A, theta)):
# pairs 00, 01, 02, 11, 12, 22  ->  the appendix's C_i4, C_i1, C_i3, C_i5, C_i2, C_i6.
OUR_PAIR_FOR_APPENDIX_COLUMN = {0: 1, 1: 4, 2: 2, 3: 0, 4: 3, 5: 5}
