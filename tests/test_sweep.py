"""rotpend.sweep: grids, the built-in quantities, and local vs Dask execution.

The Dask tests run a ``LocalCluster`` of two worker processes on loopback; its results
must equal the local (in-process and process-pool) ones exactly.
"""
import math

import numpy as np
import pytest

import rotpend.sweep as S
from rotpend import Model, paper_model, paper_params
from rotpend import elastica as el
from rotpend.config import DEFAULT_NODES
from rotpend.params import Params

GRID = {"load_ratio": [0.95, 1.1, 1.2], "theta": [0.0, math.radians(1.5)]}


def doubled_theta0(model, point):
    """A user quantity (module level, so that worker processes can unpickle it)."""
    return 2.0 * model.critical_angle()


@pytest.fixture(scope="module")
def serial():
    return {q: S.sweep(q, GRID, processes=1)
            for q in ("theta0", "n_equilibria", "zeta_A_stable")}


# ----------------------------------------------------------------------------- values
def test_builtin_values_match_api(serial):
    p0 = paper_params()
    r = serial["theta0"]
    assert r.shape == (3, 2) and r.unit == "rad"
    assert [pt["load_ratio"] for pt in r.points[::2]] == GRID["load_ratio"]
    for pt, v, e in zip(r.points, r.values, r.errors):
        p = p0.replace(M=pt["load_ratio"] * p0.M_cr)
        if pt["load_ratio"] <= 1:
            assert math.isnan(v) and "no fold" in e
        else:
            assert e is None
            assert v == Model(p, nodes=DEFAULT_NODES).critical_angle()
    n = serial["n_equilibria"].array()
    assert n[0].tolist() == [1.0, 1.0]      # unbuckled: one equilibrium
    assert n[1].tolist() == [3.0, 1.0]      # theta_0(1.1) ~ 1.23 deg < 1.5 deg
    assert n[2].tolist() == [3.0, 3.0]
    z = serial["zeta_A_stable"]
    for pt, v in zip(z.points, z.values):
        m = Model(p0.replace(M=pt["load_ratio"] * p0.M_cr), nodes=DEFAULT_NODES)
        eqs = [e for e in m.equilibria(pt["theta"]) if e.stable]
        assert v == max(e.zeta_A for e in eqs)


def test_simulation_quantities_match_api():
    grid = {"q0": [-1.0, 0.2]}
    fixed = {"theta": math.radians(1), "t_end": 40.0}
    ts = S.sweep("settle_time", grid, processes=1, fixed=fixed)
    wl = S.sweep("settled_well", grid, processes=1, fixed=fixed)
    m = paper_model()
    for q0, t, w in zip(grid["q0"], ts.values, wl.values):
        r = m.simulate(40.0, q0, 0.0, theta=math.radians(1), stop_on_settle=True)
        assert t == pytest.approx(r.t_settle, abs=1e-9)
        assert w == r.settled_well
    assert wl.values[0] == 1.0   # the paper's case: over the wells into the zeta_A > 0 one


def test_strip_and_direct_keys():
    base = paper_params()
    p = S.point_params(base, {"thickness": 5e-4, "M": 0.05})
    q = Params.from_strip(width=0.0127, thickness=5e-4, E=130e9, density=8400, L=base.L,
                          R=base.R, M=0.05, c_q=base.c_q)
    assert p == q
    p = S.point_params(base, {"EI": 0.02, "load_ratio": 1.3})
    assert p.EI == 0.02 and p.load_ratio == pytest.approx(1.3)
    with pytest.raises(ValueError, match="strip"):
        S.point_params(base.replace(strip=None), {"width": 0.01})


@pytest.mark.parametrize("grid,msg", [
    ({}, "non-empty"),
    ({"mass": [1]}, "unknown grid key"),
    ({"M": []}, "empty"),
    ({"M": "0.04"}, "list of numbers"),
    ({"M": [float("nan")]}, "finite"),
    ({"M": [True]}, "real numbers"),
    ({"theta": [4.0]}, "theta"),
    ({"M": [0.04], "load_ratio": [1.2]}, "conflict"),
    ({"EI": [0.01], "thickness": [4e-4]}, "conflicts"),
    ({"L": [-1.0]}, "L must be"),
])
def test_bad_grids(grid, msg):
    with pytest.raises(ValueError, match=msg):
        S.sweep("theta0", grid, processes=1)


def test_bad_arguments():
    with pytest.raises(ValueError, match="unknown quantity"):
        S.sweep("energy", {"M": [0.04]})
    with pytest.raises(ValueError, match="processes"):
        S.sweep("theta0", {"M": [0.04]}, processes=0)
    with pytest.raises(ValueError, match="fixed"):
        S.sweep("theta0", {"M": [0.04]}, processes=1, fixed={"M": 0.04})


def test_result_tables(serial, tmp_path):
    r = serial["n_equilibria"]
    text = r.to_csv(tmp_path / "r.csv")
    assert text.splitlines()[0] == "load_ratio,theta,n_equilibria,error"
    assert len(text.splitlines()) == 7
    d = r.to_dict()
    assert d["shape"] == [3, 2] and d["values"] == r.values.tolist()
    import json
    assert json.loads(r.to_json())["axes"] == {k: list(v) for k, v in GRID.items()}
    nan = serial["theta0"].to_dict()
    assert nan["values"][0] is None and nan["errors"][0].startswith("ValueError")


def test_module_is_callable():
    import rotpend
    r = rotpend.sweep("n_equilibria", {"theta": [0.0]}, processes=1)
    assert r.values.tolist() == [3.0]
    assert S("n_equilibria", {"theta": [0.0]}, processes=1).values.tolist() == [3.0]


# ----------------------------------------------------------------------------- execution
def test_process_pool_equals_serial(serial):
    r = S.sweep("theta0", GRID, processes=2)
    assert np.array_equal(r.values, serial["theta0"].values, equal_nan=True)
    assert r.errors == serial["theta0"].errors
    u = S.sweep(doubled_theta0, {"load_ratio": [1.1, 1.2]}, processes=2)
    assert u.values.tolist() == [2 * v for v in serial["theta0"].values[2::2]]


@pytest.fixture(scope="module")
def cluster():
    distributed = pytest.importorskip("dask.distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  host="127.0.0.1", dashboard_address=None) as c:
        with distributed.Client(c) as client:
            yield c, client


def test_dask_client_equals_local(cluster, serial):
    _, client = cluster
    for q in ("theta0", "n_equilibria", "zeta_A_stable"):
        r = S.sweep(q, GRID, client=client)
        assert np.array_equal(r.values, serial[q].values, equal_nan=True), q
        assert r.errors == serial[q].errors
        assert r.points == serial[q].points


def test_dask_scheduler_address_equals_local(cluster, serial):
    c, _ = cluster
    r = S.sweep("theta0", GRID, scheduler=c.scheduler_address)
    assert np.array_equal(r.values, serial["theta0"].values, equal_nan=True)


def test_dask_simulation_quantity_equals_local(cluster):
    _, client = cluster
    grid = {"q0": [-1.0, 0.3], "theta": [math.radians(0.5)]}
    fixed = {"t_end": 30.0}
    loc = S.sweep("settled_well", grid, processes=1, fixed=fixed)
    das = S.sweep("settled_well", grid, client=client, fixed=fixed)
    assert das.values.tolist() == loc.values.tolist()


def test_cli_sweep_on_cluster(cluster, serial):
    import io
    import json

    from rotpend.cli import main
    c, _ = cluster
    out, err = io.StringIO(), io.StringIO()
    code = main(["sweep", "theta0", "--grid", "load_ratio=0.95,1.1,1.2", "--grid", "theta=0,1.5",
                 "--scheduler", c.scheduler_address, "--json"], stdout=out, stderr=err)
    assert code == 0, err.getvalue()
    d = json.loads(out.getvalue())
    exp = [None if math.isnan(v) else math.degrees(v) for v in serial["theta0"].values]
    assert d["values"] == exp


def test_elastica_reference_in_sweep():
    """A user callable may use the elastica too: theta_0 of the exact elastica."""
    r = S.sweep(_elastica_theta0, {"load_ratio": [1.1, 1.3]}, processes=1)
    p0 = paper_params()
    assert r.values.tolist() == [el.critical_angle(p0.replace(M=x * p0.M_cr))
                                 for x in (1.1, 1.3)]


def _elastica_theta0(model, point):
    return el.critical_angle(model.params)


def test_result_plots(serial, tmp_path):
    f2 = serial["n_equilibria"].plot(tmp_path / "heat.png")
    assert f2.stat().st_size > 10_000
    f1 = S.sweep("theta0", {"load_ratio": [1.05, 1.1, 1.2]}, processes=1).plot(tmp_path / "l.png")
    assert f1.stat().st_size > 10_000
    r3 = S.sweep("n_equilibria", {"theta": [0.0, 0.01], "M": [0.04, 0.042], "R": [0.02, 0.03]},
                 processes=1)
    with pytest.raises(ValueError, match="1-D or 2-D"):
        r3.plot(tmp_path / "x.png")
