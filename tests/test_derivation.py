"""The generated kernels against checks independent of the appendix: finite differences
of the Lagrangian's parts (T, U, F), the Christoffel form of h, beam gravity, n = 2;
and the generator's own guarantees (determinism, no stale kernels, no SymPy at run time)."""
import os
import subprocess
import sys
import textwrap
import types
import warnings
from pathlib import Path

import numpy as np
import pytest

from rotpend.modes import basis_parameters
from rotpend.scenes import evaluate_kernel, load_scene
from rotpend.staleness import StaleGeneratedCodeWarning, check_module

ROOT = Path(__file__).resolve().parent.parent
PAR = np.array([0.04, 0.01375, 0.0495, 9.81, 0.03, 2e-4, 0.315, 0.0])  # M EI rho g R J L theta
NODES = 256  # FD differentiates the quadrature; at 256 nodes its error is below the FD tolerance


def _state(rng, n, hub=True):
    q = rng.uniform(-0.8, 0.8, n)
    eA = rng.uniform(0.6, 0.95) * PAR[6]
    th = rng.uniform(-0.2, 0.2)
    x = np.r_[q, eA, th] if hub else np.r_[q, eA]
    xd = rng.normal(size=x.size)
    return x, xd, th


def _ev(mod, name, x, xd, basis="buckling", th=None):
    n = mod.SCENE["modes"]
    code, bpar = basis_parameters(basis, n)
    par = PAR.copy()
    if th is not None:
        par[7] = th
    return evaluate_kernel(mod, name, x, xd, par, code, bpar, NODES)


def _vec(d, prefix, m):
    return np.array([d[f"{prefix}[{i}]"] for i in range(m)])


def _mat(d, prefix, r, c):
    return np.array([[d[f"{prefix}[{i},{j}]"] for j in range(c)] for i in range(r)])


@pytest.mark.parametrize("n", [1, 2])
@pytest.mark.parametrize("basis", ["buckling", "cantilever"])
def test_D_is_hessian_of_T_and_G_grad_U_and_A_grad_F(n, basis):
    mod = load_scene("driven", n, False)
    rng = np.random.default_rng(10 + n)
    m = n + 2
    for _ in range(8):
        x, xd, th = _state(rng, n)
        dyn = _ev(mod, "dynamics", x, xd, basis)
        D = _mat(dyn, "D", m, m)
        # T is quadratic in xd: its Hessian by central differences is exact up to rounding
        T = lambda v: _ev(mod, "energy", x, v, basis)["T"]  # noqa: E731
        h = 1e-3
        H = np.empty((m, m))
        for i in range(m):
            for j in range(m):
                e_i, e_j = np.eye(m)[i] * h, np.eye(m)[j] * h
                H[i, j] = (T(xd + e_i + e_j) - T(xd + e_i - e_j) - T(xd - e_i + e_j)
                           + T(xd - e_i - e_j)) / (4 * h * h)
        np.testing.assert_allclose(D, H, rtol=1e-7, atol=1e-9 * abs(D).max())
        np.testing.assert_allclose(D, D.T, rtol=1e-13, atol=1e-16)
        assert np.all(np.linalg.eigvalsh(D) > 0)
        # G = grad U, A = grad F (finite differences in x, nodes follow eta_A)
        U = lambda v: _ev(mod, "energy", v, xd, basis)["U"]  # noqa: E731
        F = lambda v: _ev(mod, "constraint", v, xd, basis)["F"]  # noqa: E731
        G = _vec(dyn, "G", m)
        A = _vec(dyn, "A", n + 1)
        for k in range(m):
            s = 1e-6 * (PAR[6] if k == n else 1.0)
            e = np.eye(m)[k] * s
            assert G[k] == pytest.approx((U(x + e) - U(x - e)) / (2 * s), rel=1e-6, abs=1e-8 * abs(G).max())
            dF = (F(x + e) - F(x - e)) / (2 * s)
            if k <= n:
                assert A[k] == pytest.approx(dF, rel=1e-6, abs=1e-9)
            else:
                assert abs(dF) < 1e-12  # the constraint does not depend on theta


@pytest.mark.parametrize("n", [1, 2])
def test_h_is_christoffel_form_of_D(n):
    """h_i = sum_jk (dD_ij/dx_k - 1/2 dD_jk/dx_i) xd_j xd_k, dD by finite differences."""
    mod = load_scene("driven", n, False)
    rng = np.random.default_rng(20 + n)
    m = n + 2
    for _ in range(6):
        x, xd, th = _state(rng, n)
        h_gen = _vec(_ev(mod, "dynamics", x, xd), "h", m)
        dD = np.empty((m, m, m))
        for k in range(m):
            s = 1e-6 * (PAR[6] if k == n else 1.0)
            e = np.eye(m)[k] * s
            Dp = _mat(_ev(mod, "dynamics", x + e, xd), "D", m, m)
            Dm = _mat(_ev(mod, "dynamics", x - e, xd), "D", m, m)
            dD[:, :, k] = (Dp - Dm) / (2 * s)
        h_fd = np.einsum("ijk,j,k->i", dD, xd, xd) - 0.5 * np.einsum("jki,j,k->i", dD, xd, xd)
        np.testing.assert_allclose(h_gen, h_fd, rtol=1e-6, atol=1e-8 * abs(h_fd).max())


@pytest.mark.parametrize("n", [1, 2])
def test_adot_xd(n):
    """(dA/dt) . xd equals the time derivative of A . xd along xd (finite differences)."""
    mod = load_scene("driven", n, False)
    rng = np.random.default_rng(30 + n)
    x, xd, th = _state(rng, n)
    dyn = _ev(mod, "dynamics", x, xd)
    s = 1e-6
    Ap = _vec(_ev(mod, "dynamics", x + s * xd, xd), "A", n + 1)
    Am = _vec(_ev(mod, "dynamics", x - s * xd, xd), "A", n + 1)
    assert dyn["Adot_xd"] == pytest.approx(((Ap - Am) / (2 * s)) @ xd[: n + 1], rel=1e-6)


@pytest.mark.parametrize("n", [1, 2])
def test_beam_gravity_adds_exactly_the_beam_weight(n):
    """With beam gravity on, G differs from the appendix model (off) by the gradient of
    U_p^g = int_0^eta_A rho g ((R + eta) cos th - zeta sin th) w d eta, computed here
    independently with numpy quadrature and finite differences."""
    from rotpend.modes import mode_shapes

    on, off = load_scene("driven", n, True), load_scene("driven", n, False)
    rng = np.random.default_rng(40 + n)
    M, EI, rho, g, R, J, L, _ = PAR
    m = n + 2

    def Ug(x):
        q, eA, th = x[:n], x[n], x[n + 1]
        xi, wi = np.polynomial.legendre.leggauss(NODES)
        eta = 0.5 * eA * (1 + xi)
        s = mode_shapes("buckling", n, L, eta, derivatives=1)
        z, zp = s[0] @ q, s[1] @ q
        return 0.5 * eA * np.sum(wi * rho * g * ((R + eta) * np.cos(th) - z * np.sin(th)) * np.sqrt(1 + zp**2))

    for _ in range(5):
        x, xd, th = _state(rng, n)
        dG = _vec(_ev(on, "dynamics", x, xd), "G", m) - _vec(_ev(off, "dynamics", x, xd), "G", m)
        for k in range(m):
            s = 1e-6 * (L if k == n else 1.0)
            e = np.eye(m)[k] * s
            assert dG[k] == pytest.approx((Ug(x + e) - Ug(x - e)) / (2 * s), rel=1e-6, abs=1e-10)
        # and the mass matrix does not change with the switch
        np.testing.assert_allclose(_mat(_ev(on, "dynamics", x, xd), "D", m, m),
                                   _mat(_ev(off, "dynamics", x, xd), "D", m, m), rtol=1e-14)


def test_scenes_overlap_identically():
    """Where scenes overlap, the numbers are identical: the locked scene is the driven
    scene's (q, eta_A) block at theta_dot = 0; the static scene's gradient is G."""
    rng = np.random.default_rng(5)
    x, xd, th = _state(rng, 1)
    xd[2] = 0.0
    drv = _ev(load_scene("driven", 1, False), "dynamics", x, xd)
    lck = _ev(load_scene("locked", 1, False), "dynamics", x[:2], xd[:2], th=th)
    st = _ev(load_scene("static", 1, False), "statics", x[:2], xd[:2], th=th)
    for i in range(2):
        assert lck[f"G[{i}]"] == pytest.approx(drv[f"G[{i}]"], rel=1e-14)
        assert st[f"G[{i}]"] == pytest.approx(drv[f"G[{i}]"], rel=1e-14)
        assert lck[f"h[{i}]"] == pytest.approx(drv[f"h[{i}]"], rel=1e-12, abs=1e-16)
        for j in range(2):
            assert lck[f"D[{i},{j}]"] == pytest.approx(drv[f"D[{i},{j}]"], rel=1e-14)
    assert st["G_theta"] == pytest.approx(drv["G[2]"], rel=1e-14)


def test_generated_modules_are_fresh_and_stale_ones_warn():
    from rotpend.generated import SCENES
    for name, sc in SCENES.items():
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            assert check_module(load_scene(sc["hub"], sc["modes"], sc["beam_gravity"]))
    fake = types.SimpleNamespace(__name__="rotpend.generated.fake",
                                 SCENE={"modes": 1, "hub": "static", "beam_gravity": False},
                                 SOURCE_HASH="0" * 64)
    with pytest.warns(StaleGeneratedCodeWarning, match="make regenerate"):
        assert not check_module(fake)


def test_generated_header():
    src = (ROOT / "generated" / "static_n1_nobg.py").read_text().splitlines()
    assert src[0].startswith("# GENERATED FILE -- DO NOT EDIT")
    assert any("python -m derive" in s for s in src[:5])
    assert any(s.startswith("# SymPy 1.14.0") for s in src[:5])
    assert any(s.startswith("# SOURCE_HASH ") for s in src[:5])
    body = "\n".join(src)
    assert "np.array([" not in body and "array([" not in body


@pytest.mark.parametrize("seed", ["1", "12345"])
def test_regeneration_is_deterministic(tmp_path, seed):
    pytest.importorskip("sympy")
    only = "static_n1_nobg,driven_n1_nobg,locked_n2_bg"
    env = dict(os.environ, PYTHONHASHSEED=seed)
    subprocess.run([sys.executable, "-m", "derive", "--out", str(tmp_path), "--only", only],
                   cwd=ROOT, env=env, check=True, capture_output=True)
    for name in only.split(","):
        assert (tmp_path / f"{name}.py").read_bytes() == (ROOT / "generated" / f"{name}.py").read_bytes()


_PROBE = textwrap.dedent('''
    import importlib.util, json, sys
    import numpy as np
    spec = importlib.util.spec_from_file_location("kmod", sys.argv[1])
    kmod = importlib.util.module_from_spec(spec); spec.loader.exec_module(kmod)
    from rotpend import statics_core as sc, paper_model
    m = paper_model(nodes=16)
    Q = np.array([[0.4]]); R = np.empty((1, sc.res_size(1)))
    sc.reduced_many(kmod.statics, kmod.constraint, m._ctx, Q, 0.01, R)
    hits = sum(sc.reduced_many.stats.cache_hits.values())
    print(json.dumps({"V": R[0, sc.R_V], "hits": hits}))
''')


def test_regenerating_a_changed_scene_changes_results(tmp_path):
    """A cached runtime function takes kernels as arguments, so after the generated file
    changes (here: the same path now holds the beam-gravity scene) the results change,
    even though the runtime itself loads from Numba's cache."""
    import json

    from rotpend import paper_model
    from rotpend import statics_core as sc

    kfile = tmp_path / "kmod.py"
    probe = tmp_path / "probe.py"
    probe.write_text(_PROBE)
    out = []
    for scene in ("static_n1_nobg", "static_n1_bg"):
        kfile.write_text((ROOT / "generated" / f"{scene}.py").read_text())
        r = subprocess.run([sys.executable, str(probe), str(kfile)], capture_output=True,
                           text=True, check=True, cwd=tmp_path)
        out.append(json.loads(r.stdout.strip().splitlines()[-1]))
    assert out[0]["V"] != out[1]["V"]
    assert out[1]["hits"] >= 1  # the runtime came from the cache and still saw the new kernel
    m = paper_model(nodes=16)
    for scene, o in zip(("static_n1_nobg", "static_n1_bg"), out):
        mod = load_scene("static", 1, scene.endswith("_bg"))
        Q = np.array([[0.4]]); R = np.empty((1, sc.res_size(1)))
        sc.reduced_many(mod.statics, mod.constraint, m._ctx, Q, 0.01, R)
        assert o["V"] == R[0, sc.R_V]


def test_runtime_imports_without_sympy():
    code = ("import sys; sys.modules['sympy'] = None\n"
            "import rotpend, math\n"
            "m = rotpend.paper_model(nodes=16)\n"
            "assert len(m.equilibria(0.0)) == 3\n"
            "assert 'derive' not in sys.modules\n"
            "print('ok')")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip().endswith("ok")


@pytest.mark.parametrize("hub,n", [("driven", 1), ("driven", 2), ("locked", 1), ("prescribed", 2)])
def test_jacobian_kernel_matches_finite_differences(hub, n):
    """The generated partial derivatives for implicit integrators (df/dx, df/dxd with
    f = -h - G, dD/dx, dA/dx, d(Adot xd)/dx, d(Adot xd)/dxd) against central differences
    of the dynamics kernel."""
    mod = load_scene(hub, n, False)
    rng = np.random.default_rng(50 + n)
    m = len(mod.COORDINATES)
    rows = n + 1 if hub == "prescribed" else m
    x, xd, th = _state(rng, n, hub=(m == n + 2))

    def parts(xv, xdv):
        d = _ev(mod, "dynamics", xv, xdv, th=th)
        f = -(_vec(d, "h", rows) + _vec(d, "G", rows))
        D = np.array([[d[f"D[{i},{j}]"] for j in range(m)] for i in range(rows)])
        return f, D, _vec(d, "A", n + 1), d["Adot_xd"]

    J = _ev(mod, "jacobian", x, xd, th=th)
    for k in range(m):
        s = 1e-6 * (PAR[6] if k == n else 1.0)
        e = np.eye(m)[k] * s
        fp, Dp, Ap, ap = parts(x + e, xd)
        fm, Dm, Am, am = parts(x - e, xd)
        for a in range(rows):
            assert J[f"df_dx[{a},{k}]"] == pytest.approx((fp[a] - fm[a]) / (2 * s), rel=1e-5, abs=1e-8)
            for j in range(m):
                assert J[f"dD_dx[{a},{j},{k}]"] == pytest.approx((Dp[a, j] - Dm[a, j]) / (2 * s), rel=1e-5, abs=1e-10)
        if k <= n:
            for i in range(n + 1):
                assert J[f"dA_dx[{i},{k}]"] == pytest.approx((Ap[i] - Am[i]) / (2 * s), rel=1e-5, abs=1e-9)
            assert J[f"dAdot_dx[{k}]"] == pytest.approx((ap - am) / (2 * s), rel=1e-5, abs=1e-8)
        ev = np.eye(m)[k] * 1e-6
        fp, _, _, ap = parts(x, xd + ev)
        fm, _, _, am = parts(x, xd - ev)
        for a in range(rows):
            assert J[f"df_dxd[{a},{k}]"] == pytest.approx((fp[a] - fm[a]) / 2e-6, rel=1e-5, abs=1e-8)
        if k <= n:
            assert J[f"dAdot_dxd[{k}]"] == pytest.approx((ap - am) / 2e-6, rel=1e-5, abs=1e-8)
