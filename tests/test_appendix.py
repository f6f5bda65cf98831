"""The generated kernels against the paper's hand-derived appendix (n = 1, beam gravity
off), entry by entry, at random states on and off the constraint, for two bases."""
import numpy as np
import pytest

from rotpend.modes import basis_parameters, mode_shapes
from rotpend.params import Params
from rotpend.scenes import evaluate_kernel, load_scene

from appendix import OUR_PAIR_FOR_APPENDIX_COLUMN, appendix

P = Params(L=0.315, R=0.03, M=0.04, EI=0.01375, rho=0.0495, g=9.81, J=2e-4)
NODES = 16


def _par(theta):
    return np.array([P.M, P.EI, P.rho, P.g, P.R, P.J, P.L, theta])


def _states(seed, k=50):
    rng = np.random.default_rng(seed)
    q = rng.uniform(-1, 1, k)
    theta = rng.uniform(-0.2, 0.2, k)
    vel = rng.normal(size=(k, 3))
    on = np.zeros(k, bool)
    on[: k // 2] = True  # half on the constraint, half off it
    eA = rng.uniform(0.5 * P.L, P.L, k)
    return q, theta, vel, on, eA


def _on_constraint(mod, code, bpar, q, theta):
    from scipy.optimize import brentq

    def F(e):
        return evaluate_kernel(mod, "constraint", [q, e, theta], [0, 0, 0], _par(theta),
                               code, bpar, 64)["F"]
    return brentq(F, 1e-6, P.L, xtol=1e-15)


@pytest.mark.parametrize("basis", ["buckling", "cantilever"])
def test_generated_equals_appendix(basis):
    mod = load_scene("driven", 1, False)
    code, bpar = basis_parameters(basis, 1)

    def shapes(eta):
        s = mode_shapes(basis, 1, P.L, eta, derivatives=2)
        return s[0, :, 0], s[1, :, 0], s[2, :, 0]

    q, theta, vel, on, eA = _states(1 if basis == "buckling" else 2)
    worst = 0.0
    for k in range(len(q)):
        e = _on_constraint(mod, code, bpar, q[k], theta[k]) if on[k] else eA[k]
        x = [q[k], e, theta[k]]
        dyn = evaluate_kernel(mod, "dynamics", x, vel[k], _par(theta[k]), code, bpar, NODES)
        cor = evaluate_kernel(mod, "coriolis", x, vel[k], _par(theta[k]), code, bpar, NODES)
        D, C, G, A = appendix(q[k], e, theta[k], P, shapes, NODES)
        for i in range(3):
            for j in range(3):
                ours = dyn[f"D[{i},{j}]"]
                assert ours == pytest.approx(D[i, j], rel=1e-12, abs=1e-14 * abs(D).max()), f"D{i+1}{j+1}"
            for col in range(6):
                pair = ["00", "01", "02", "11", "12", "22"][OUR_PAIR_FOR_APPENDIX_COLUMN[col]]
                ours = cor[f"Cm[{i},{pair}]"]
                scale = np.abs(C).max()
                assert ours == pytest.approx(C[i, col], rel=1e-12, abs=1e-13 * scale), f"C{i+1}{col+1}"
                worst = max(worst, abs(ours - C[i, col]) / scale)
            assert dyn[f"G[{i}]"] == pytest.approx(G[i], rel=1e-12, abs=1e-13 * np.abs(G).max()), f"G{i+1}"
        assert dyn["A[0]"] == pytest.approx(A[0], rel=1e-12, abs=1e-15)
        assert dyn["A[1]"] == pytest.approx(A[1], rel=1e-12)
        # h from the monomial coefficients equals the kernel's h
        qd = vel[k]
        pairs = [(0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)]
        for i in range(3):
            h = sum(cor[f"Cm[{i},{a}{b}]"] * qd[a] * qd[b] for a, b in pairs)
            assert dyn[f"h[{i}]"] == pytest.approx(h, rel=1e-11, abs=1e-14)
