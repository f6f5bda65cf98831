"""Bad input: every invocation below must end with one line on stderr,

    rotpend: error: <what is wrong and what is allowed>

exit status 2 for usage errors (1 for failures while computing), and no traceback
(``--debug`` adds it). Most cases run in-process through ``rotpend.cli.main``; a few run
the real executable.
"""
import io
import os
import subprocess
import sys

import pytest

from rotpend.cli import main

# name -> file content (written into a temporary folder; {d} in argv is that folder)
FILES = {
    "wrong_type.toml": '[params]\nM = "heavy"\n',
    "unknown_key.toml": "[params]\nmass = 0.04\n",
    "unknown_table.toml": "[solver]\nrtol = 1e-8\n",
    "top_level_key.toml": "M = 0.04\n",
    "params_not_table.toml": 'params = 3\n',
    "malformed.toml": "[params\nM = 0.04\n",
    "conflict.toml": "[params]\nEI = 0.0137\nthickness = 0.00046\n",
    "mass_conflict.toml": "[params]\nM = 0.04\nload_ratio = 1.2\n",
    "nan.toml": "[params]\nL = nan\n",
    "inf.toml": "[params]\nR = inf\n",
    "negative.toml": "[params]\nL = -0.3\n",
    "zero_thickness.toml": "[params]\nthickness = 0.0\n",
    "modes_float.toml": "[model]\nmodes = 1.5\n",
    "modes_range.toml": "[model]\nmodes = 5\n",
    "basis_unknown.toml": '[model]\nbasis = "fourier"\n',
    "gravity_str.toml": '[model]\nbeam_gravity = "yes"\n',
    "nodes_range.toml": "[model]\nnodes = 0\n",
    "bool_number.toml": "[params]\nM = true\n",
    "unbuckled.toml": "[params]\nthickness = 0.0006\n",
}
BINARY = b"\xff\xfe\x00\x01[params]\n"

CASES = [
    # (id, argv, exit status, text the message must contain)
    ("no-command", [], 2, "a command is required"),
    ("unknown-command", ["frobnicate"], 2, "invalid choice"),
    ("unknown-flag", ["critical", "--frobnicate"], 2, "unrecognized arguments"),
    ("missing-theta", ["equilibria"], 2, "--theta"),
    ("theta-out-of-range", ["equilibria", "--theta", "200"], 2, "[-180, 180]"),
    ("theta-negative-out-of-range", ["equilibria", "--theta", "-180.5"], 2, "[-180, 180]"),
    ("theta-nan", ["equilibria", "--theta", "nan"], 2, "finite"),
    ("theta-not-a-number", ["equilibria", "--theta", "one"], 2, "must be a number"),
    ("mass-negative", ["critical", "--M", "-0.04"], 2, "--M must be >= 0"),
    ("length-zero", ["critical", "--L", "0"], 2, "--L must be > 0"),
    ("length-negative", ["equilibria", "--theta", "1", "--L", "-1"], 2, "--L must be > 0"),
    ("radius-negative", ["critical", "--R", "-0.01"], 2, "--R must be >= 0"),
    ("thickness-zero", ["critical", "--thickness", "0"], 2, "--thickness must be > 0"),
    ("EI-inf", ["critical", "--EI", "inf"], 2, "finite"),
    ("density-negative", ["critical", "--density", "-8400"], 2, "--density must be >= 0"),
    ("damping-negative", ["simulate", "--c-q", "-1"], 2, "--c-q must be >= 0"),
    ("load-ratio-zero", ["critical", "--load-ratio", "0"], 2, "--load-ratio must be > 0"),
    ("unbuckled-critical", ["critical", "--thickness", "0.0006"], 2, "M / M_cr > 1"),
    ("unbuckled-critical-mass", ["critical", "--M", "0.02"], 2, "M / M_cr > 1"),
    ("unbuckled-paper", ["paper", "--out", "{d}/out", "--load-ratio", "0.8"], 2, "M / M_cr > 1"),
    ("unbuckled-config", ["critical", "--config", "{d}/unbuckled.toml"], 2, "M / M_cr > 1"),
    ("conflict-EI-thickness", ["critical", "--EI", "0.01", "--thickness", "0.0004"], 2,
     "--EI conflicts with --thickness"),
    ("conflict-EI-E", ["critical", "--EI", "0.01", "--E", "1e11"], 2, "--EI conflicts with --E"),
    ("conflict-rho-density", ["critical", "--rho", "0.05", "--density", "8000"], 2,
     "--rho conflicts with --density"),
    ("conflict-M-load-ratio", ["critical", "--M", "0.04", "--load-ratio", "1.2"], 2,
     "--M conflicts with --load-ratio"),
    ("config-missing", ["critical", "--config", "{d}/nope.toml"], 2, "no such file"),
    ("config-directory", ["critical", "--config", "{d}"], 2, "it is a directory"),
    ("config-binary", ["critical", "--config", "{d}/binary.toml"], 2, "not UTF-8"),
    ("config-malformed", ["critical", "--config", "{d}/malformed.toml"], 2, "not valid TOML"),
    ("config-wrong-type", ["critical", "--config", "{d}/wrong_type.toml"], 2,
     "M must be a number"),
    ("config-bool-as-number", ["critical", "--config", "{d}/bool_number.toml"], 2,
     "M must be a number"),
    ("config-unknown-key", ["critical", "--config", "{d}/unknown_key.toml"], 2,
     "unknown key 'mass'"),
    ("config-unknown-table", ["critical", "--config", "{d}/unknown_table.toml"], 2,
     "allowed tables"),
    ("config-top-level-key", ["critical", "--config", "{d}/top_level_key.toml"], 2,
     "unknown table or key 'M'"),
    ("config-params-not-table", ["critical", "--config", "{d}/params_not_table.toml"], 2,
     "must be a table"),
    ("config-conflict", ["critical", "--config", "{d}/conflict.toml"], 2,
     "EI conflicts with thickness"),
    ("config-mass-conflict", ["critical", "--config", "{d}/mass_conflict.toml"], 2,
     "M conflicts with load_ratio"),
    ("config-nan", ["critical", "--config", "{d}/nan.toml"], 2, "finite"),
    ("config-inf", ["critical", "--config", "{d}/inf.toml"], 2, "finite"),
    ("config-negative-length", ["critical", "--config", "{d}/negative.toml"], 2, "L must be > 0"),
    ("config-zero-thickness", ["critical", "--config", "{d}/zero_thickness.toml"], 2,
     "thickness must be > 0"),
    ("config-modes-float", ["critical", "--config", "{d}/modes_float.toml"], 2,
     "modes must be an integer"),
    ("config-modes-range", ["critical", "--config", "{d}/modes_range.toml"], 2,
     "modes must be one of"),
    ("config-basis-unknown", ["critical", "--config", "{d}/basis_unknown.toml"], 2,
     "basis must be one of"),
    ("config-gravity-str", ["critical", "--config", "{d}/gravity_str.toml"], 2,
     "true or false"),
    ("config-nodes-range", ["critical", "--config", "{d}/nodes_range.toml"], 2, "[1, 512]"),
    ("basis-unknown", ["critical", "--basis", "fourier"], 2, "invalid choice: 'fourier'"),
    ("basis-loaded-no-kbar", ["critical", "--basis", "loaded"], 2, "needs kbar"),
    ("beta-L-wrong-basis", ["critical", "--beta-L", "1.0"], 2, 'only used by the "loaded"'),
    ("modes-out-of-range", ["critical", "--modes", "5"], 2, "must be one of 1, 2, 3, 4, 6, 8"),
    ("modes-zero", ["equilibria", "--theta", "0", "--modes", "0"], 2, "must be one of"),
    ("modes-not-int", ["critical", "--modes", "two"], 2, "must be an integer"),
    ("modes-dynamics", ["simulate", "--modes", "8"], 2, "dynamics have kernels for modes"),
    ("nodes-out-of-range", ["critical", "--nodes", "1000"], 2, "[1, 512]"),
    ("t-end-zero", ["simulate", "--t-end", "0"], 2, "must be > 0"),
    ("samples-too-few", ["simulate", "--samples", "1"], 2, "[2, 1000000]"),
    ("q0-not-number", ["simulate", "--q0", "abc"], 2, "comma-separated list"),
    ("q0-wrong-length", ["simulate", "--q0", "1,2,3"], 2, "--q0 needs 1 or 1 values"),
    ("hub-option-mismatch", ["simulate", "--torque", "0.1"], 2, "--torque is an option of"),
    ("profile-option-mismatch", ["simulate", "--hub", "prescribed", "--profile", "sine",
                                 "--rate", "1"], 2, "does not apply to --profile sine"),
    ("kp-negative", ["simulate", "--hub", "driven", "--kp", "-1"], 2, "--kp must be >= 0"),
    ("method-unknown", ["simulate", "--method", "Euler"], 2, "invalid choice: 'Euler'"),
    ("theta-range-reversed", ["scurve", "--theta-min", "3", "--theta-max", "-3"], 2,
     "must be smaller"),
    ("calibrate-zero", ["calibrate", "--theta0", "0"], 2, "--theta0 must be in (0"),
    ("calibrate-too-large", ["calibrate", "--theta0", "90"], 2, "--theta0 must be in (0"),
    ("calibrate-thickness-without-strip", ["calibrate", "--theta0", "2", "--EI", "0.01"], 2,
     "--free thickness needs the beam given as a strip"),
    ("plot-not-png", ["equilibria", "--theta", "1", "--plot", "{d}/fig.pdf"], 2, "end in .png"),
    ("plot-missing-folder", ["equilibria", "--theta", "1", "--plot", "{d}/no/such/fig.png"], 2,
     "does not exist"),
    ("csv-is-directory", ["scurve", "--csv", "{d}"], 2, "is a directory"),
    ("sweep-unknown-key", ["sweep", "theta0", "--grid", "mass=0.04"], 2, "unknown key 'mass'"),
    ("sweep-bad-values", ["sweep", "theta0", "--grid", "M=a,b"], 2, "finite numbers"),
    ("sweep-bad-range", ["sweep", "theta0", "--grid", "M=0.04:0.05"], 2, "start:stop:num"),
    ("sweep-nan-value", ["sweep", "theta0", "--grid", "M=0.04,nan"], 2, "finite numbers"),
    ("sweep-theta-out-of-range", ["sweep", "n_equilibria", "--grid", "theta=0,270"], 2,
     "[-180, 180]"),
    ("sweep-duplicate-key", ["sweep", "theta0", "--grid", "M=0.04", "--grid", "M=0.05"], 2,
     "given twice"),
    ("sweep-no-equals", ["sweep", "theta0", "--grid", "M"], 2, "KEY=v1,v2"),
    ("sweep-grid-conflict", ["sweep", "theta0", "--grid", "M=0.04", "--grid",
                             "load_ratio=1.2"], 2, "conflict"),
    ("sweep-unknown-quantity", ["sweep", "energy", "--grid", "M=0.04"], 2, "invalid choice"),
    ("sweep-plot-3d", ["sweep", "n_equilibria", "--grid", "theta=0,1", "--grid", "M=0.04,0.05",
                       "--grid", "R=0.02,0.03", "--plot", "{d}/x.png"], 2, "1-D or 2-D"),
    ("sweep-missing-grid", ["sweep", "theta0"], 2, "--grid"),
    ("sweep-bad-scheduler", ["sweep", "theta0", "--grid", "M=0.04", "--scheduler", "nowhere"],
     2, "tcp://host:port"),
    ("sweep-processes-with-scheduler", ["sweep", "theta0", "--grid", "M=0.04", "--scheduler",
                                        "tcp://127.0.0.1:8786", "--processes", "2"], 2,
     "conflicts with --scheduler"),
    ("sweep-processes-zero", ["sweep", "theta0", "--grid", "M=0.04", "--processes", "0"], 2,
     "[1, 4096]"),
    ("sweep-strip-key-without-strip", ["sweep", "theta0", "--EI", "0.0137", "--grid",
                                       "thickness=0.0004,0.0005"], 2,
     "need base parameters given as a strip"),
    ("paper-out-is-a-file", ["paper", "--out", "{d}/malformed.toml"], 2,
     "cannot create the output folder"),
    ("config-out-without-dump", ["config", "--out", "{d}/x.toml"], 2, "--out is used with --dump"),
    # failures while computing: exit status 1
    ("scheduler-unreachable", ["sweep", "theta0", "--grid", "M=0.04", "--scheduler",
                               "tcp://127.0.0.1:9", "--scheduler-timeout", "1"], 1,
     "cannot connect to the Dask scheduler"),
    ("simulation-step-limit", ["simulate", "--t-end", "10", "--max-steps", "10"], 1,
     "the simulation failed: Maximum number of steps reached"),
    ("max-steps-zero", ["simulate", "--max-steps", "0"], 2, "[1, 1000000000]"),
]


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    d = tmp_path_factory.mktemp("bad")
    for name, text in FILES.items():
        (d / name).write_text(text)
    (d / "binary.toml").write_bytes(BINARY)
    return d


def _argv(argv, d):
    return [a.replace("{d}", str(d)) for a in argv]


def run(argv):
    out, err = io.StringIO(), io.StringIO()
    code = main(argv, stdout=out, stderr=err)
    return code, out.getvalue(), err.getvalue()


def test_corpus_size():
    assert len(CASES) >= 30
    assert len({c[0] for c in CASES}) == len(CASES)


@pytest.mark.parametrize("name,argv,code,text", CASES, ids=[c[0] for c in CASES])
def test_bad_input(folder, name, argv, code, text):
    got, out, err = run(_argv(argv, folder))
    assert got == code, err
    lines = [ln for ln in err.splitlines() if not ln.startswith("rotpend: warning:")]
    assert len(lines) == 1, err
    assert lines[0].startswith("rotpend: error: "), err
    assert text in lines[0], err
    assert "Traceback" not in err
    assert out == ""


@pytest.mark.parametrize("name", ["config-wrong-type", "unbuckled-critical", "theta-nan"])
def test_debug_shows_traceback(folder, name):
    argv = _argv(next(c[1] for c in CASES if c[0] == name), folder)
    code, _, err = run(argv + ["--debug"])
    assert code == 2
    assert "Traceback (most recent call last)" in err
    assert err.rstrip().splitlines()[-1].startswith("rotpend: error: ")


def test_help_is_not_an_error():
    assert run(["critical", "--help"])[0] == 0


@pytest.mark.parametrize("argv,code", [
    (["equilibria", "--theta", "999"], 2),
    (["critical", "--config", "{d}/malformed.toml"], 2),
    (["critical", "--EI", "0.01", "--thickness", "0.0004"], 2),
])
def test_subprocess_bad_input(folder, argv, code):
    env = dict(os.environ)
    p = subprocess.run([sys.executable, "-m", "rotpend", *_argv(argv, folder)],
                       capture_output=True, text=True, env=env, timeout=300)
    assert p.returncode == code
    assert p.stdout == ""
    assert p.stderr.count("\n") == 1 and p.stderr.startswith("rotpend: error: ")
    assert "Traceback" not in p.stderr
