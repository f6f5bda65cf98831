"""The ``rotpend`` command: every subcommand's table and ``--json`` output, against the API.

The CLI runs in-process through ``rotpend.cli.main(argv)`` (fast); a few tests run the
real ``rotpend`` / ``python -m rotpend`` executables.
"""
import io
import json
import math
import os
import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest

from rotpend import elastica as el
from rotpend import paper_model, paper_params
from rotpend.cli import main
from rotpend.presets import PAPER_THICKNESS

PY = sys.executable
BIN = Path(sys.executable).with_name("rotpend")


def run(*argv):
    """Run the CLI in-process: (exit status, stdout, stderr)."""
    out, err = io.StringIO(), io.StringIO()
    code = main([str(a) for a in argv], stdout=out, stderr=err)
    return code, out.getvalue(), err.getvalue()


def run_json(*argv):
    code, out, err = run(*argv, "--json")
    assert code == 0, err
    return json.loads(out)


@pytest.fixture(scope="module")
def model():
    return paper_model()


# ----------------------------------------------------------------------------- help
@pytest.mark.parametrize("cmd", ["", "paper", "equilibria", "critical", "scurve", "simulate",
                                 "linearize", "calibrate", "sweep", "config"])
def test_help(cmd):
    code, out, err = run(*([cmd] if cmd else []), "--help")
    assert code == 0 and err == ""
    assert "usage: rotpend" in out
    if cmd:
        for opt in ("--json", "--config", "--modes", "--nodes", "--basis", "--beam-gravity"):
            assert opt in out


def test_version():
    code, out, _ = run("--version")
    assert code == 0 and out.startswith("rotpend ")


# ----------------------------------------------------------------------------- equilibria
def test_equilibria_json_matches_api(model):
    d = run_json("equilibria", "--theta", 1)
    eqs = model.equilibria(math.radians(1))
    assert len(d["amm"]) == len(eqs) == 3
    for j, e in zip(d["amm"], eqs):
        assert j["q"] == pytest.approx(list(e.q), abs=1e-12)
        assert j["zeta_A"] == pytest.approx(e.zeta_A, abs=1e-12)
        assert j["eta_A"] == pytest.approx(e.eta_A, abs=1e-12)
        assert j["stable"] == e.stable
        assert j["energy"] == pytest.approx(e.energy, rel=1e-12)
        assert j["hold_torque"] == pytest.approx(e.hold_torque, rel=1e-10, abs=1e-14)
    ee = el.equilibria(paper_params(), math.radians(1))
    assert [j["zeta_A"] for j in d["elastica"]] == pytest.approx([e.zeta_A for e in ee])
    assert d["theta_deg"] == 1.0
    assert d["params"]["M"] == 0.04 and d["model"]["basis"] == "buckling"


def test_equilibria_table_and_plot(tmp_path):
    png = tmp_path / "eq.png"
    code, out, err = run("equilibria", "--theta", 0, "--plot", png)
    assert code == 0, err
    assert "zeta_A [mm]" in out and "elastica" in out
    assert out.count("AMM ") == 3
    assert png.stat().st_size > 10_000


def test_equilibria_flags_override(model):
    d = run_json("equilibria", "--theta", 0, "--M", 0.044, "--no-elastica")
    m = model.with_params(paper_params().replace(M=0.044))
    assert [e["zeta_A"] for e in d["amm"]] == pytest.approx([e.zeta_A for e in m.equilibria(0.0)])
    assert d["elastica"] is None


def test_config_file_and_flags(tmp_path, model):
    f = tmp_path / "c.toml"
    f.write_text("[params]\nM = 0.044\nR = 0.02\n[model]\nnodes = 48\n")
    d = run_json("equilibria", "--theta", 0.5, "--config", f, "--R", 0.01)
    assert d["params"]["M"] == 0.044 and d["params"]["R"] == 0.01  # flag wins
    assert d["model"]["nodes"] == 48
    from rotpend import Model
    m = Model(paper_params().replace(M=0.044, R=0.01), nodes=48)
    assert [e["q"][0] for e in d["amm"]] == pytest.approx(
        [e.q[0] for e in m.equilibria(math.radians(0.5))], abs=1e-12)


def test_direct_EI_keeps_strip_rho():
    d = run_json("config", "--EI", 0.02)
    p = paper_params()
    assert d["params"]["EI"] == 0.02 and d["params"]["rho"] == pytest.approx(p.rho)
    assert d["strip"] is None
    d = run_json("config", "--thickness", 0.0005, "--width", 0.01)
    assert d["params"]["EI"] == pytest.approx(130e9 * 0.01 * 0.0005**3 / 12)
    assert d["params"]["rho"] == pytest.approx(8400 * 0.01 * 0.0005)


def test_load_ratio_flag():
    d = run_json("config", "--load-ratio", 1.5)
    assert d["load_ratio"] == pytest.approx(1.5)


# ----------------------------------------------------------------------------- critical
def test_critical_json_matches_api(model, tmp_path):
    png = tmp_path / "crit.png"
    d = run_json("critical", "--plot", png)
    assert d["theta0_deg"] == pytest.approx(math.degrees(model.critical_angle()), abs=1e-12)
    assert d["theta0_deg"] == pytest.approx(2.03, abs=1e-9)
    assert d["elastica_theta0_deg"] == pytest.approx(
        math.degrees(el.critical_angle(paper_params())), abs=1e-12)
    assert d["fold"]["theta_deg"] == pytest.approx(d["theta0_deg"], abs=1e-9)
    assert png.stat().st_size > 10_000
    d2 = run_json("critical", "--method", "direct", "--no-elastica")
    assert d2["theta0_deg"] == pytest.approx(
        math.degrees(model.critical_angle(method="direct")), abs=1e-12)
    assert d2["elastica_theta0_deg"] is None


def test_critical_table():
    code, out, err = run("critical")
    assert code == 0, err
    assert "theta_0 [deg]" in out and "2.03" in out and "exact elastica" in out


# ----------------------------------------------------------------------------- scurve
def test_scurve_json_matches_api(model, tmp_path):
    csv = tmp_path / "s.csv"
    d = run_json("scurve", "--theta-min", -3, "--theta-max", 3, "--npts", 801, "--csv", csv)
    sc = model.scurve(math.radians(-3), math.radians(3), npts=801)
    assert np.degrees(sc.theta) == pytest.approx(d["amm"]["theta_deg"], abs=1e-12)
    assert d["amm"]["zeta_A"] == pytest.approx(list(sc.zeta_A), abs=1e-14)
    assert d["amm"]["stable"] == [bool(s) for s in sc.stable]
    assert [f["theta_deg"] for f in d["amm"]["folds"]] == pytest.approx(
        [math.degrees(f.theta) for f in sc.folds], abs=1e-12)
    assert len(d["elastica"]["folds"]) == 2
    lines = csv.read_text().splitlines()
    assert lines[0].startswith("theta_deg,q1,eta_A_m,zeta_A_m") and len(lines) == len(sc.theta) + 1


def test_scurve_table_and_plot(tmp_path):
    png = tmp_path / "s.png"
    code, out, err = run("scurve", "--rows", 5, "--plot", png)
    assert code == 0, err
    assert "saddle nodes" in out and "AMM branch" in out
    assert png.stat().st_size > 10_000


# ----------------------------------------------------------------------------- simulate
def test_simulate_json_matches_api(model, tmp_path):
    csv = tmp_path / "sim.csv"
    d = run_json("simulate", "--t-end", 30, "--samples", 301, "--csv", csv)
    ts = np.linspace(0, 30, 301)
    r = model.simulate(30.0, -1.0, 0.0, theta=math.radians(1), rtol=1e-8, atol=1e-10, t_eval=ts)
    s = d["summary"]
    assert s["q_end"] == pytest.approx(list(r.q[-1]), abs=1e-12)
    assert s["t_trapped"] == pytest.approx(r.t_settle, abs=1e-8)
    assert s["settled_well"] == r.settled_well
    assert s["switches"] == len(r.switches)
    assert d["series"]["t"] == pytest.approx(list(ts))
    assert np.asarray(d["series"]["q"])[:, 0] == pytest.approx(r.q[:, 0], abs=1e-8)
    assert len(csv.read_text().splitlines()) == 302


def test_simulate_table_plot_and_hubs(tmp_path):
    png = tmp_path / "sim.png"
    code, out, err = run("simulate", "--t-end", 20, "--plot", png)
    assert code == 0, err
    assert "crossings of the unstable equilibrium" in out
    assert png.stat().st_size > 10_000
    d = run_json("simulate", "--hub", "prescribed", "--profile", "sine", "--amplitude", 2,
                 "--frequency", 0.5, "--t-end", 4, "--samples", 5)
    assert d["hub"] == "prescribed"
    assert d["series"]["theta_deg"][0] == pytest.approx(1.0)
    d = run_json("simulate", "--hub", "driven", "--torque", 0.0, "--t-end", 1, "--samples", 3)
    assert d["hub"] == "driven" and d["summary"]["success"]


# ----------------------------------------------------------------------------- linearize
def test_linearize_json(model):
    pytest.importorskip("rotpend.linearize")
    eqs = model.equilibria(math.radians(1))
    for hub in ("driven", "locked"):
        d = run_json("linearize", "--theta", 1, "--hub", hub)
        assert len(d["equilibria"]) == len(eqs) == 3
        for j, e in zip(d["equilibria"], eqs):
            lin = model.linearize(e, hub=hub)
            got = np.array([complex(z["re"], z["im"]) for z in j["eigenvalues"]])
            assert got == pytest.approx(np.asarray(lin.eigenvalues, dtype=complex), abs=1e-9)
            assert j["natural_frequencies_hz"] == pytest.approx(list(lin.natural_frequencies))
            assert np.asarray(j["A"]) == pytest.approx(np.asarray(lin.A))
            if hub == "locked":  # hub held: dynamic stability = static stability
                assert j["asymptotically_stable"] == e.stable


def test_linearize_table():
    pytest.importorskip("rotpend.linearize")
    code, out, err = run("linearize", "--theta", 0, "--hub", "prescribed")
    assert code == 0, err
    assert "eigenvalue" in out


# ----------------------------------------------------------------------------- calibrate
def test_calibrate_json_matches_api(tmp_path):
    cfgfile = tmp_path / "cal.toml"
    d = run_json("calibrate", "--theta0", 2.03, "--save", cfgfile)
    r = d["result"]
    assert r["thickness"] == pytest.approx(PAPER_THICKNESS, rel=1e-9)
    assert r["theta0_check_deg"] == pytest.approx(2.03, abs=1e-9)
    # the saved config reproduces the preset
    d2 = run_json("config", "--config", cfgfile)
    assert d2["params"]["EI"] == pytest.approx(paper_params().EI, rel=1e-9)
    d3 = run_json("calibrate", "--theta0", 3, "--free", "EI", "--EI", 0.01)
    from rotpend import Model
    from rotpend.params import Params
    p = Params(**{k: d3["result"][k] for k in ("EI", "rho", "M")}, L=0.315, R=0.03, c_q=0.000134)
    assert math.degrees(Model(p, nodes=64).critical_angle()) == pytest.approx(3.0, abs=1e-8)


# ----------------------------------------------------------------------------- config
def test_config_dump_roundtrip(tmp_path):
    code, out, err = run("config", "--dump")
    assert code == 0 and err == ""
    data = tomllib.loads(out)
    assert set(data) == {"params", "model"}
    f = tmp_path / "default.toml"
    code, out, _ = run("config", "--dump", "--out", f)
    assert code == 0 and f.read_text().count("#") > 20  # every key documented
    d = run_json("config", "--config", f)
    p = paper_params()
    for k, v in p.as_dict().items():
        assert d["params"][k] == pytest.approx(v, rel=1e-15), k
    from rotpend.config import PAPER_MODEL
    assert d["model"] == PAPER_MODEL


def test_config_table():
    code, out, err = run("config", "--M", 0.05)
    assert code == 0 and "load_ratio" in out and "0.05" in out


# ----------------------------------------------------------------------------- sweep
def test_sweep_json_matches_api(tmp_path):
    from rotpend.sweep import sweep
    csv = tmp_path / "sw.csv"
    png = tmp_path / "sw.png"
    d = run_json("sweep", "n_equilibria", "--grid", "theta=0,1,2.5", "--grid",
                 "M=0.04,0.05", "--processes", 1, "--csv", csv, "--plot", png)
    r = sweep("n_equilibria", {"theta": [0.0, math.radians(1), math.radians(2.5)],
                               "M": [0.04, 0.05]}, processes=1)
    assert d["values"] == r.values.tolist()
    assert d["axes"]["theta_deg"] == [0.0, 1.0, 2.5]
    assert d["shape"] == [3, 2]
    assert png.stat().st_size > 10_000
    assert csv.read_text().splitlines()[0] == "theta_deg,M,n_equilibria,error"
    d = run_json("sweep", "theta0", "--grid", "load_ratio=0.9:1.35:4", "--processes", 1)
    assert d["unit"] == "deg" and d["values"][0] is None and "no fold" in d["errors"][0]
    m = paper_model()
    assert d["values"][-1] == pytest.approx(
        math.degrees(m.with_params(paper_params().replace(M=1.35 * paper_params().M_cr))
                     .critical_angle()), abs=1e-12)


def test_sweep_table_quiet_no_progress():
    code, out, err = run("sweep", "zeta_A_stable", "--grid", "theta=-1,1", "--processes", 1)
    assert code == 0  # stderr is not a TTY: no progress bar
    assert [ln for ln in err.splitlines() if not ln.startswith("rotpend: warning:")] == []
    assert "zeta_A_stable [m]" in out


# ----------------------------------------------------------------------------- subprocess
def _env():
    env = dict(os.environ)
    env.pop("PYTHONWARNINGS", None)
    return env


def test_subprocess_console_script_json():
    exe = str(BIN) if BIN.exists() else None
    cmd = [exe] if exe else [PY, "-m", "rotpend"]
    p = subprocess.run(cmd + ["equilibria", "--theta", "3", "--json"], capture_output=True,
                       text=True, env=_env(), timeout=300)
    assert p.returncode == 0, p.stderr
    d = json.loads(p.stdout)
    assert len(d["amm"]) == 1 and d["amm"][0]["stable"]
    assert "Traceback" not in p.stderr


def test_subprocess_python_m():
    p = subprocess.run([PY, "-m", "rotpend", "critical", "--no-elastica"], capture_output=True,
                       text=True, env=_env(), timeout=300)
    assert p.returncode == 0, p.stderr
    assert "2.03" in p.stdout
    # not a TTY: no progress output (warnings, e.g. about stale generated code, may appear)
    assert [ln for ln in p.stderr.splitlines() if not ln.startswith("rotpend: warning:")] == []
