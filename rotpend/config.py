"""Configuration of the command line: TOML files, flag overrides, and the paper defaults.

A configuration has two tables, ``[params]`` (physical parameters, SI units) and
``[model]`` (discretisation). Every key is optional; a missing key keeps the paper
preset's value (:func:`rotpend.presets.paper_params`, :func:`rotpend.presets.paper_model`).
:func:`default_config_text` writes the full default file with every key documented
(``rotpend config --dump``).

How the beam's stiffness and mass are described
-----------------------------------------------
Either as a rectangular strip (``width``, ``thickness``, ``E``, ``density``; then
``EI = E b t^3 / 12`` and ``rho = density b t``), or directly (``EI`` [N m^2] and/or
``rho`` [kg/m]). Inside one layer (one file, or the command-line flags) giving ``EI``
together with ``thickness``/``width``/``E``, or ``rho`` together with
``thickness``/``width``/``density``, is a conflict and an error. Across layers (preset <
file < flags) the higher layer decides: ``--EI`` on the command line overrides a file's
strip stiffness (its mass per length still follows from the strip unless ``rho`` is
given), and ``--thickness`` overrides a file's ``EI``.

The tip mass is ``M`` [kg] or ``load_ratio`` = M / M_cr (M_cr = pi^2 EI / (4 L^2 g),
computed from the final EI, L and g); both in one layer is a conflict.

Errors
------
Every problem raises :class:`ConfigError` (a ``ValueError``) with a one-line message that
names the file and key, says what is wrong and what is allowed.
"""
from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from .model import ACCURACY
from .params import Params
from .presets import PAPER, PAPER_THICKNESS

__all__ = ["ConfigError", "PARAM_KEYS", "MODEL_KEYS", "BASIS_NAMES", "Resolved",
           "DEFAULT_NODES", "PAPER_MODEL",
           "load_config", "parse_config", "resolve", "default_config_text",
           "STATIC_MODES", "DYNAMIC_MODES"]


class ConfigError(ValueError):
    """A configuration (file or flags) is invalid; the message says what and why."""


BASIS_NAMES = ("buckling", "cantilever", "loaded")


#: Default number of Gauss-Legendre nodes (the paper preset's, presets.paper_model).
DEFAULT_NODES = ACCURACY["default"]["nodes"]
#: The paper model's keyword arguments of rotpend.Model.
PAPER_MODEL = {"basis": "buckling", "modes": 1, "nodes": DEFAULT_NODES, "beam_gravity": False}
#: Mode counts with generated kernels (statics; dynamics need a "driven"/"prescribed" scene).
STATIC_MODES = (1, 2, 3, 4, 6, 8)
DYNAMIC_MODES = (1, 2, 3, 4)

# key: (default, unit, help, constraint text, check)
_POS = (lambda v: v > 0, "> 0")
_NONNEG = (lambda v: v >= 0, ">= 0")
PARAM_KEYS = {
    "M": (PAPER["M"], "kg", "tip mass (paper Table 1: 0.04); or give load_ratio instead", *_NONNEG),
    "load_ratio": (None, "-", "tip mass as a multiple of M_cr = pi^2 EI / (4 L^2 g); replaces M",
                   *_POS),
    "L": (PAPER["L"], "m", "beam length (paper: 0.315)", *_POS),
    "R": (PAPER["R"], "m", "hub radius (paper: 0.03)", *_NONNEG),
    "g": (9.81, "m/s^2", "gravitational acceleration", *_NONNEG),
    "width": (PAPER["width"], "m", "strip width b (not in the paper: an assumption)", *_POS),
    "thickness": (PAPER_THICKNESS, "m",
                  "strip thickness t (not in the paper: calibrated so that theta_0 = 2.03 deg)",
                  *_POS),
    "E": (PAPER["E"], "Pa", "Young's modulus (paper: 130 GPa, BeCu)", *_POS),
    "density": (PAPER["density"], "kg/m^3", "material density (paper: 8400)", *_NONNEG),
    "EI": (None, "N m^2", "bending stiffness; replaces the strip's E b t^3 / 12", *_POS),
    "rho": (None, "kg/m", "beam mass per unit length; replaces the strip's density b t",
            *_NONNEG),
    "J": (0.0, "kg m^2", "hub moment of inertia (not in the paper: assumed 0)", *_NONNEG),
    "c_q": (PAPER["c_q"], "N m s", "modal damping in the q row (paper: 0.000134, printed kg/s)",
            *_NONNEG),
    "c_theta": (0.0, "N m s/rad", "hub damping (not in the paper: assumed 0)", *_NONNEG),
}
STRIP_STIFFNESS = ("width", "thickness", "E")
STRIP_MASS = ("width", "thickness", "density")

MODEL_KEYS = {
    "basis": ("buckling", "assumed-mode basis: " + " | ".join(f'"{b}"' for b in BASIS_NAMES)),
    "modes": (1, "number of assumed modes: statics " + ", ".join(map(str, STATIC_MODES))
              + "; dynamics " + ", ".join(map(str, DYNAMIC_MODES))),
    "nodes": (DEFAULT_NODES, "Gauss-Legendre quadrature nodes, 1..512"),
    "beam_gravity": (False, "model the beam's own weight (the paper's appendix omits it)"),
    "kbar": (None, '"loaded" basis only: L sqrt(P / EI), >= 0 (< pi/2 unless beta_L is given)'),
    "beta_L": (None, '"loaded" basis only: list of beta_i L, one per mode'),
}


@dataclass
class Resolved:
    """The outcome of resolving a configuration.

    Attributes
    ----------
    params : Params
        Validated physical parameters (SI).
    model : dict
        Keyword arguments of :class:`rotpend.model.Model` (basis, modes, nodes,
        beam_gravity, and kbar / beta_L for the loaded basis).
    strip : dict or None
        The strip (width, thickness, E, density) when it defines EI and rho.
    sources : dict
        For each parameter key, where its value came from ("preset", a file name, "flag").
    """

    params: Params
    model: dict
    strip: dict | None = None
    sources: dict = field(default_factory=dict)


def _where(src, key, table="params"):
    return f"{src}: [{table}] {key}" if src not in ("flag", "flags") else f"--{key.replace('_', '-')}"


def _check_number(src, key, value, table="params"):
    default, unit, _, ok, rng = PARAM_KEYS[key]
    where = _where(src, key, table)
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ConfigError(f"{where} must be a number [{unit}] {rng}, got "
                          f"{type(value).__name__} {value!r}")
    v = float(value)
    if not math.isfinite(v):
        raise ConfigError(f"{where} must be a finite number [{unit}] {rng}, got {value!r}")
    if not ok(v):
        raise ConfigError(f"{where} must be {rng} [{unit}], got {v:g}")
    return v


def _check_model(src, key, value):
    where = _where(src, key, "model")
    if key == "basis":
        if not isinstance(value, str) or value not in BASIS_NAMES:
            raise ConfigError(f"{where} must be one of {', '.join(BASIS_NAMES)}, got {value!r}")
        return value
    if key in ("modes", "nodes"):
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(f"{where} must be an integer, got {type(value).__name__} {value!r}")
        if key == "modes" and value not in STATIC_MODES:
            raise ConfigError(f"{where} must be one of {', '.join(map(str, STATIC_MODES))} "
                              f"(modes with generated kernels), got {value}")
        if key == "nodes" and not 1 <= value <= 512:
            raise ConfigError(f"{where} must be an integer in [1, 512], got {value}")
        return int(value)
    if key == "beam_gravity":
        if not isinstance(value, bool):
            raise ConfigError(f"{where} must be true or false, got {type(value).__name__} {value!r}")
        return value
    if key == "kbar":
        if isinstance(value, bool) or not isinstance(value, (int, float)) \
                or not math.isfinite(value) or value < 0:
            raise ConfigError(f"{where} must be a finite number >= 0, got {value!r}")
        return float(value)
    if key == "beta_L":
        if not isinstance(value, list) or not value or any(
                isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v)
                or v <= 0 for v in value):
            raise ConfigError(f"{where} must be a list of finite numbers > 0 (one per mode), "
                              f"got {value!r}")
        return [float(v) for v in value]
    raise ConfigError(f"unknown [model] key {key!r}")  # pragma: no cover


def parse_config(data: dict, src: str = "config") -> dict:
    """Validate a configuration mapping (as read from TOML).

    Parameters
    ----------
    data : dict
        ``{"params": {...}, "model": {...}}``; both tables optional.
    src : str
        Name used in error messages (the file name).

    Returns
    -------
    dict
        ``{"params": {key: float}, "model": {key: value}}`` with checked values.

    Raises
    ------
    ConfigError
        Unknown tables or keys, wrong types, out-of-range values, conflicting keys.
    """
    if not isinstance(data, dict):
        raise ConfigError(f"{src}: a configuration must be a table, got {type(data).__name__}")
    out = {"params": {}, "model": {}}
    for table, value in data.items():
        if table not in out:
            raise ConfigError(f"{src}: unknown table or key {table!r}; allowed tables: "
                              "[params], [model]")
        if not isinstance(value, dict):
            raise ConfigError(f"{src}: {table!r} must be a table ([{table}]), got "
                              f"{type(value).__name__}")
        allowed = PARAM_KEYS if table == "params" else MODEL_KEYS
        for key, v in value.items():
            if key not in allowed:
                raise ConfigError(f"{src}: unknown key {key!r} in [{table}]; allowed: "
                                  + ", ".join(allowed))
            out[table][key] = (_check_number(src, key, v) if table == "params"
                               else _check_model(src, key, v))
    check_layer(out["params"], src)
    return out


def check_layer(params: dict, src: str) -> None:
    """Raise ConfigError when one layer's parameter keys conflict (see module doc)."""
    def name(k):
        return f"--{k.replace('_', '-')}" if src in ("flag", "flags") else k

    pre = "" if src in ("flag", "flags") else f"{src}: [params] "
    if "M" in params and "load_ratio" in params:
        raise ConfigError(f"{pre}{name('M')} conflicts with {name('load_ratio')}: give the tip "
                          "mass or the load ratio M / M_cr, not both")
    if "EI" in params:
        bad = [k for k in STRIP_STIFFNESS if k in params]
        if bad:
            raise ConfigError(f"{pre}{name('EI')} conflicts with {name(bad[0])}: give EI directly "
                              "or the strip (width, thickness, E), not both")
    if "rho" in params:
        bad = [k for k in STRIP_MASS if k in params]
        if bad:
            raise ConfigError(f"{pre}{name('rho')} conflicts with {name(bad[0])}: give rho directly "
                              "or the strip (width, thickness, density), not both")


def load_config(path) -> dict:
    """Read and validate a TOML configuration file (see :func:`parse_config`).

    Raises
    ------
    ConfigError
        The file cannot be read, is not valid TOML, or its content is invalid.
    """
    p = Path(path)
    try:
        raw = p.read_bytes()
    except FileNotFoundError:
        raise ConfigError(f"cannot read config file {str(p)!r}: no such file") from None
    except IsADirectoryError:
        raise ConfigError(f"cannot read config file {str(p)!r}: it is a directory") from None
    except OSError as e:
        raise ConfigError(f"cannot read config file {str(p)!r}: {e.strerror or e}") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError:
        raise ConfigError(f"config file {str(p)!r} is not UTF-8 text (a TOML file is expected)") \
            from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise ConfigError(f"config file {str(p)!r} is not valid TOML: {e}") from None
    return parse_config(data, src=str(p))


def resolve(layers) -> Resolved:
    """Merge configuration layers over the paper preset and build the parameters.

    Parameters
    ----------
    layers : sequence of (str, dict)
        ``(source name, {"params": {...}, "model": {...}})`` in increasing priority
        (e.g. a file, then the flags), each already validated by :func:`parse_config`.

    Returns
    -------
    Resolved
    """
    strip = {k: PARAM_KEYS[k][0] for k in ("width", "thickness", "E", "density")}
    EI = rho = None
    mass = ("M", PAPER["M"])
    rest = {k: PARAM_KEYS[k][0] for k in ("L", "R", "g", "J", "c_q", "c_theta")}
    model = {k: v for k, v in MODEL_KEYS.items()}
    model = {k: v[0] for k, v in model.items()}
    sources = {k: "preset" for k in PARAM_KEYS}
    for src, layer in layers:
        par = layer.get("params", {})
        check_layer(par, src)
        for k, v in par.items():
            sources[k] = src
            if k in strip:
                strip[k] = v
            if k in rest:
                rest[k] = v
        if "EI" in par:
            EI = par["EI"]
        elif any(k in par for k in STRIP_STIFFNESS):
            EI = None
        if "rho" in par:
            rho = par["rho"]
        elif any(k in par for k in STRIP_MASS):
            rho = None
        if "M" in par:
            mass = ("M", par["M"])
        elif "load_ratio" in par:
            mass = ("load_ratio", par["load_ratio"])
        model.update(layer.get("model", {}))
    b, t, E, dens = strip["width"], strip["thickness"], strip["E"], strip["density"]
    EI_v = EI if EI is not None else E * b * t**3 / 12.0
    rho_v = rho if rho is not None else dens * b * t
    L, g = rest["L"], rest["g"]
    if mass[0] == "M":
        M = mass[1]
    else:
        if g <= 0:
            raise ConfigError("load_ratio needs g > 0 (M_cr = pi^2 EI / (4 L^2 g))")
        M = mass[1] * math.pi**2 * EI_v / (4.0 * L**2 * g)
    use_strip = EI is None and rho is None
    try:
        if use_strip:
            params = Params.from_strip(width=b, thickness=t, E=E, density=dens, M=M, **rest)
        else:
            params = Params(M=M, EI=EI_v, rho=rho_v, **rest)
    except ValueError as e:
        raise ConfigError(str(e)) from None
    # model consistency
    if model["basis"] == "loaded":
        if model["kbar"] is None:
            raise ConfigError('basis "loaded" needs kbar (--kbar or [model] kbar), '
                              "the load parameter L sqrt(P / EI) >= 0")
    else:
        for k in ("kbar", "beta_L"):
            if model[k] is not None:
                raise ConfigError(f'{k} is only used by the "loaded" basis, not by '
                                  f'{model["basis"]!r}')
    if model["beta_L"] is not None and len(model["beta_L"]) != model["modes"]:
        raise ConfigError(f"beta_L must hold one value per mode ({model['modes']}), got "
                          f"{len(model['beta_L'])}")
    mk = {"basis": model["basis"], "modes": model["modes"], "nodes": model["nodes"],
          "beam_gravity": model["beam_gravity"]}
    if model["basis"] == "loaded":
        mk["kbar"] = model["kbar"]
        if model["beta_L"] is not None:
            mk["beta_L"] = model["beta_L"]
    return Resolved(params=params, model=mk, strip=dict(strip) if use_strip else None,
                    sources=sources)


def _toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return f'"{v}"'
    if isinstance(v, float):
        return repr(v)
    return str(v)


def default_config_text() -> str:
    """The full default configuration (the paper preset) as documented TOML."""
    lines = [
        "# rotpend configuration (TOML), the paper preset. Use with: rotpend <command> --config FILE",
        "# Units are SI (m, kg, s, N, Pa). Every key is optional: a missing key keeps the value",
        "# shown here; command-line flags override the file. Unknown keys are errors.",
        "#",
        "# Assumptions of the preset (the paper does not give them): strip width 12.7 mm, thickness",
        "# calibrated so that the one-mode critical hub angle is 2.03 deg, buckling basis, one mode,",
        "# beam gravity off (the beam weighs about 0.39 M; its weight changes the tip deflection by",
        "# 20-30 %), J = c_theta = 0.",
        "",
        "[params]",
    ]
    strip_note_done = False
    for k, (default, unit, help_, _ok, rng) in PARAM_KEYS.items():
        if k == "width" and not strip_note_done:
            lines += ["# The beam's cross-section: a strip (width, thickness, E, density) gives",
                      "# EI = E b t^3 / 12 and rho = density b t. Alternatively give EI and/or rho",
                      "# directly (below) and remove the strip keys they replace."]
            strip_note_done = True
        lines.append(f"# {help_} [{unit}], {rng}")
        if default is None:
            ex = {"load_ratio": 1.1472749050614297,
                  "EI": 0.013754438255604068, "rho": 0.04951179641951008}[k]
            lines.append(f"# {k} = {_toml_value(ex)}")
        else:
            lines.append(f"{k} = {_toml_value(float(default))}")
    lines += ["", "[model]"]
    for k, (default, help_) in MODEL_KEYS.items():
        lines.append(f"# {help_}")
        if default is None:
            ex = {"kbar": 1.5, "beta_L": [1.0]}[k]
            lines.append(f"# {k} = {ex!r}")
        else:
            lines.append(f"{k} = {_toml_value(default)}")
    return "\n".join(lines) + "\n"
