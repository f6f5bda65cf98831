"""Dynamics at the extremes: long undamped runs, very high hub speeds (centrifugal
stiffening), a 10x thicker (1000x stiffer) beam; a correct answer or a clear status,
never NaN or a silent crawl."""
import math

import numpy as np
import pytest

from rotpend import Model, Params
from rotpend.dynamics import Prescribed
from rotpend.presets import paper_params

P0 = paper_params()


def test_undamped_1000_s_energy_drift_bounded():
    m = Model(P0.replace(c_q=0.0), nodes=16)
    s = m.simulate(1000.0, -1.0, theta=math.radians(1.0), rtol=1e-10, atol=1e-12)
    assert s.success
    drift = np.max(np.abs(s.energy - s.energy[0])) / abs(s.energy[0])
    assert drift < 5e-9
    assert np.all(np.isfinite(s.q))


def _frequency(t, q):
    z = q - q.mean()
    idx = np.nonzero((z[:-1] < 0) & (z[1:] >= 0))[0]
    tc = t[idx] - z[idx] * (t[idx + 1] - t[idx]) / (z[idx + 1] - z[idx])
    return 1.0 / np.mean(np.diff(tc))


def test_high_hub_speed_centrifugal_stiffening():
    m = Model(P0.replace(c_q=0.0), nodes=16)
    freqs = []
    for omega in (50.0, 100.0):
        s = m.simulate(2.0, 0.05, hub=Prescribed.ramp(0.0, omega), rtol=1e-10, atol=1e-12,
                       t_eval=np.linspace(0, 2.0, 20001))
        assert s.success
        assert np.all(np.isfinite(s.q))
        # spinning fast, the beam stays nearly radial: eta_A close to L
        assert s.eta_A.min() > 0.95 * m.params.L
        # energy balance with the hub's work (rotating frame is not inertial)
        assert np.max(np.abs(s.energy_error)) < 1e-7 * np.max(np.abs(s.work)) + 1e-12
        freqs.append(_frequency(s.t, s.q[:, 0]))
    # centrifugal stiffening: at high speed the beam's frequency grows ~ in proportion to omega
    assert 1.6 < freqs[1] / freqs[0] < 2.2


def test_thick_beam_explicit_and_implicit_agree():
    thick = Params.from_strip(width=0.0127, thickness=10 * P0.strip["thickness"], L=P0.L,
                              R=P0.R, M=P0.M, c_q=P0.c_q)
    m = Model(thick, nodes=16)
    assert thick.load_ratio < 0.01  # unbuckled and very stiff
    ex = m.simulate(0.5, 0.01, theta=0.0, method="DOP853", rtol=1e-8, atol=1e-11)
    im = m.simulate(0.5, 0.01, theta=0.0, method="scipy-Radau", rtol=1e-8, atol=1e-11)
    assert ex.success and im.success
    assert ex.sol(0.5)[0] == pytest.approx(im.q[-1, 0], abs=1e-7)


def test_explicit_solver_does_not_crawl_silently():
    thick = Params.from_strip(width=0.0127, thickness=10 * P0.strip["thickness"], L=P0.L,
                              R=P0.R, M=P0.M, c_q=P0.c_q)
    m = Model(thick, nodes=16)
    s = m.simulate(100.0, 0.01, theta=0.0, method="DOP853", rtol=1e-8, max_steps=2000)
    assert not s.success and s.status < 0
    assert "step" in s.message or "stiff" in s.message
