"""``rotpend paper``: every figure and the report are written, and the report's numbers
are the API's."""
import io
import json
import math

import numpy as np
import pytest

from rotpend import elastica as el
from rotpend import paper_model, paper_params
from rotpend.cli import main
from rotpend.paper import DYNAMIC_CASE, FIGURES
from rotpend.presets import EXPERIMENT_ANGLES_DEG, PAPER_THICKNESS


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out_dir = tmp_path_factory.mktemp("paper") / "out"
    out, err = io.StringIO(), io.StringIO()
    code = main(["paper", "--out", str(out_dir)], stdout=out, stderr=err)
    assert code == 0, err.getvalue()
    return out_dir, out.getvalue(), err.getvalue()


@pytest.fixture(scope="module")
def report(run):
    return json.loads((run[0] / "report.json").read_text())


@pytest.fixture(scope="module")
def model():
    return paper_model()


def test_files_written(run):
    d, out, err = run
    for name in FIGURES.values():
        f = d / name
        assert f.is_file(), name
        assert f.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert f.stat().st_size > 30_000, name  # a real figure, not an empty canvas
    assert (d / "report.md").is_file() and (d / "report.json").is_file()
    assert "paper" in out and "rotpend" in out and "2.03" in out
    assert "Traceback" not in err and "rotpend: error" not in err


def test_critical_angles(report, model):
    r = report["results"]
    assert r["theta0_amm_deg"] == math.degrees(model.critical_angle())
    assert r["theta0_amm_deg"] == pytest.approx(2.03, abs=1e-9)
    assert r["theta0_amm_direct_deg"] == pytest.approx(
        math.degrees(model.critical_angle(method="direct")), abs=1e-12)
    assert r["theta0_elastica_deg"] == math.degrees(el.critical_angle(paper_params()))
    rows = {row["quantity"]: row for row in report["comparison"]}
    sim = rows["critical hub angle theta_0,sim (one-mode AMM)"]
    assert sim["paper"] == 2.03 and sim["rotpend"] == r["theta0_amm_deg"]
    assert rows["critical hub angle theta_0,exp (experiment)"]["paper"] == 2.36


def test_equilibrium_counts(report, model):
    c = report["results"]["equilibrium_counts"]
    p = paper_params()
    for deg in (0, 1, 2, 3):
        th = math.radians(deg)
        assert c[str(deg)]["amm"] == len(model.equilibria(th))
        assert c[str(deg)]["elastica"] == len(el.equilibria(p, th))
    assert [c[k]["amm"] for k in ("0", "1", "fold", "3")] == [3, 3, 2, 1]   # the paper's
    assert [c[k]["elastica"] for k in ("0", "1", "fold", "3")] == [3, 3, 2, 1]
    assert c["2"]["amm"] == 3   # exactly 2.00 deg lies below the fold
    assert c["fold_minus"]["amm"] == 3 and c["fold_plus"]["amm"] == 1
    assert c["fold"]["theta_deg"] == pytest.approx(2.03, abs=1e-9)


def test_equilibria_tables(report, model):
    eqs = report["results"]["equilibria"]
    assert list(eqs) == ["0", "1", "2", "3"]
    for k, t in eqs.items():
        api = model.equilibria(math.radians(float(k)))
        assert [e["zeta_A"] for e in t["amm"]] == [e.zeta_A for e in api]
        assert [e["stable"] for e in t["amm"]] == [e.stable for e in api]
    rows = report["results"]["experiment_angles"]
    assert [r["theta_deg"] for r in rows] == [float(a) for a in EXPERIMENT_ANGLES_DEG]
    for r in rows:
        st = [e for e in model.equilibria(math.radians(r["theta_deg"])) if e.stable]
        assert [e["zeta_A"] for e in r["amm_stable"]] == [e.zeta_A for e in st]


def test_calibration(report):
    cal = report["results"]["calibration"]
    p = paper_params()
    assert cal["thickness"] == PAPER_THICKNESS and cal["width"] == 0.0127
    assert cal["EI"] == p.EI and cal["load_ratio"] == p.load_ratio and cal["M_cr"] == p.M_cr
    assert cal["beam_mass_over_M"] == pytest.approx(0.39, abs=0.005)


def test_dynamics(report, model):
    d = report["results"]["dynamics"]
    assert (d["theta_deg"], d["q0"], d["qdot0"]) == (1.0, -1.0, 0.0)
    r = model.simulate(DYNAMIC_CASE["t_end"], -1.0, 0.0, theta=math.radians(1),
                       t_eval=np.linspace(0, DYNAMIC_CASE["t_end"], 30001))
    assert d["success"] and r.success
    assert d["t_trapped"] == pytest.approx(r.t_settle, abs=1e-6)
    assert d["settled_well"] == r.settled_well == 1
    assert d["switches"] == len(r.switches) >= 1   # the tip passes over the wells first
    assert d["final_equilibrium"]["zeta_A"] == pytest.approx(r.settled_equilibrium.zeta_A)
    # settled: within 2 % of the equilibrium before the end
    assert d["t_settle"] < DYNAMIC_CASE["t_end"]
    k = np.searchsorted(r.t, d["t_settle"])
    qe = r.settled_equilibrium.q[0]
    assert np.all(np.abs(r.q[k:, 0] - qe) <= 0.02 * abs(qe) + 1e-6)


def test_theta0_vs_load(report, model):
    t = report["results"]["theta0_vs_load"]
    ratios = np.array(t["load_ratio"])
    p = paper_params()
    i = len(ratios) // 3
    m = model.with_params(p.replace(M=ratios[i] * p.M_cr))
    assert t["amm_deg"][i] == pytest.approx(math.degrees(m.critical_angle()), abs=1e-12)
    assert t["elastica_deg"][i] == pytest.approx(
        math.degrees(el.critical_angle(p.replace(M=ratios[i] * p.M_cr))), abs=1e-12)
    assert np.all(np.diff(t["amm_deg"]) > 0) and np.all(np.diff(t["elastica_deg"]) > 0)


def test_beam_gravity_statement(report, run):
    bg = report["results"]["beam_gravity"]
    assert bg["beam_mass_over_M"] == pytest.approx(0.39, abs=0.005)
    assert 20 <= bg["elastica_zeta_A_change_pct"] <= 30
    assert bg["elastica_tip_angle_deg_on"] == pytest.approx(79, abs=1)
    assert bg["elastica_tip_angle_deg_off"] == pytest.approx(59, abs=1)
    text = (run[0] / "report.md").read_text()
    for s in ("12.7 mm", "calibrated", "buckling", "beam gravity OFF", "0.39 M", "20-30 %",
              "| critical hub angle theta_0,sim (one-mode AMM) | deg | 2.03 | 2.03 |"):
        assert s in text, s
    assert report["assumptions"][0].startswith("strip width b = 12.7 mm")
