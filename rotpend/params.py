"""Physical parameters of the rotating-hub pendulum, validated, in SI units.

Sources
-------
* The paper's Table 1 (M, L, R, E, density, C_q) and its eq. (criticalMass)
  P_cr = pi^2 EI / (4 L^2), so M_cr = P_cr / g.
* model-notes, "State, frame and energies": rho in the energies is mass per unit
  length, rho = density * b * t for a strip of width b and thickness t, EI = E b t^3 / 12.
* model-notes, "Missing or ambiguous": the one-mode model is meant for
  P_cr < M g < 9 P_cr (9 P_cr is the second critical load); C_q is taken as SI in the
  q row (N m s, since q is dimensionless).
"""
from __future__ import annotations

import math
import warnings
from dataclasses import asdict, dataclass, field, replace

__all__ = ["Params", "ModelAssumptionWarning", "check_real"]


class ModelAssumptionWarning(UserWarning):
    """A parameter set lies outside the range the one-mode model was built for."""


def check_real(name, value, *, low=None, high=None, low_open=False, high_open=False):
    """Return ``float(value)`` or raise a ``ValueError`` naming ``name`` and its range.

    Parameters
    ----------
    name : str
        Parameter name used in the message.
    value : object
        Value to check: a real number (bool is rejected), finite.
    low, high : float, optional
        Bounds of the allowed range.
    low_open, high_open : bool
        Whether the bound itself is excluded.
    """
    rng = _range_text(low, high, low_open, high_open)
    if isinstance(value, bool) or not isinstance(value, (int, float)) and not hasattr(value, "__float__"):
        raise ValueError(f"{name} must be a real number {rng}, got {value!r}")
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number {rng}, got {value!r}") from None
    if not math.isfinite(v):
        raise ValueError(f"{name} must be finite {rng}, got {v}")
    if low is not None and (v < low or (low_open and v == low)):
        raise ValueError(f"{name} must be {rng}, got {v:g}")
    if high is not None and (v > high or (high_open and v == high)):
        raise ValueError(f"{name} must be {rng}, got {v:g}")
    return v


def _range_text(low, high, low_open, high_open):
    if low is None and high is None:
        return "(any finite value)"
    if high is None:
        return f"{'>' if low_open else '>='} {low:g}"
    if low is None:
        return f"{'<' if high_open else '<='} {high:g}"
    lb = "(" if low_open else "["
    hb = ")" if high_open else "]"
    return f"in {lb}{low:g}, {high:g}{hb}"


@dataclass(frozen=True)
class Params:
    """Physical parameters (SI units).

    Parameters
    ----------
    L : float
        Beam length [m], > 0.
    R : float
        Hub radius [m], >= 0.
    M : float
        Tip mass [kg], >= 0.
    EI : float
        Bending stiffness [N m^2], > 0.
    rho : float
        Beam mass per unit length [kg/m], >= 0.
    g : float
        Gravitational acceleration [m/s^2], >= 0 (default 9.81).
    J : float
        Hub moment of inertia about its axis [kg m^2], >= 0 (default 0: not given by the
        paper; an assumption, needed only for the torque-driven hub).
    c_q : float
        Modal damping coefficient in the q row [N m s] (the paper's C_q = 0.000134,
        printed as kg/s; q is dimensionless, so the number is taken as SI in that row).
    c_theta : float
        Hub damping [N m s/rad], >= 0 (default 0: not given by the paper).

    Notes
    -----
    ``M_cr = pi^2 EI / (4 L^2 g)`` is the tip mass at the first Euler load of the
    clamped-free column; ``load_ratio = M / M_cr``. ``M < M_cr`` is valid (one,
    unbuckled equilibrium). Above ``9 M_cr`` (the second critical load) the one-mode
    model is outside its assumptions: constructing such a ``Params`` warns with
    :class:`ModelAssumptionWarning`.
    """

    L: float
    R: float
    M: float
    EI: float
    rho: float
    g: float = 9.81
    J: float = 0.0
    c_q: float = 0.0
    c_theta: float = 0.0
    # Provenance only (not used by the physics): how rho and EI were obtained.
    strip: dict | None = field(default=None, compare=False)

    def __post_init__(self):
        vals = {
            "L": check_real("L", self.L, low=0.0, low_open=True),
            "R": check_real("R", self.R, low=0.0),
            "M": check_real("M", self.M, low=0.0),
            "EI": check_real("EI", self.EI, low=0.0, low_open=True),
            "rho": check_real("rho", self.rho, low=0.0),
            "g": check_real("g", self.g, low=0.0),
            "J": check_real("J", self.J, low=0.0),
            "c_q": check_real("c_q", self.c_q, low=0.0),
            "c_theta": check_real("c_theta", self.c_theta, low=0.0),
        }
        for k, v in vals.items():
            object.__setattr__(self, k, v)
        if self.g > 0 and self.load_ratio > 9.0:
            warnings.warn(
                f"M / M_cr = {self.load_ratio:.3g} exceeds 9 (the second critical load): "
                "the one-mode model is outside its assumptions (P_cr < M g < 9 P_cr); "
                "use more modes and compare with the elastica",
                ModelAssumptionWarning,
                stacklevel=3,
            )

    @classmethod
    def from_strip(cls, *, width, thickness, E=130e9, density=8400.0, L, R, M, **kw):
        """Parameters of a rectangular strip of the given width and thickness.

        Parameters
        ----------
        width, thickness : float
            Cross-section b and t [m], > 0.
        E : float
            Young's modulus [Pa], > 0 (default 130 GPa, the paper's BeCu).
        density : float
            Material density [kg/m^3], >= 0 (default 8400, the paper's Table 1).
        L, R, M : float
            Beam length [m], hub radius [m], tip mass [kg].
        **kw
            Further :class:`Params` fields (g, J, c_q, c_theta).

        Notes
        -----
        ``EI = E b t^3 / 12`` and ``rho = density * b * t`` (model-notes).
        """
        b = check_real("width", width, low=0.0, low_open=True)
        t = check_real("thickness", thickness, low=0.0, low_open=True)
        E = check_real("E", E, low=0.0, low_open=True)
        dens = check_real("density", density, low=0.0)
        strip = {"width": b, "thickness": t, "E": E, "density": dens}
        return cls(L=L, R=R, M=M, EI=E * b * t**3 / 12.0, rho=dens * b * t, strip=strip, **kw)

    @property
    def P_cr(self) -> float:
        """First critical (Euler) load of the clamped-free column, pi^2 EI / (4 L^2) [N]."""
        return math.pi**2 * self.EI / (4.0 * self.L**2)

    @property
    def M_cr(self) -> float:
        """Tip mass at the first critical load, P_cr / g [kg] (inf when g = 0)."""
        return self.P_cr / self.g if self.g > 0 else math.inf

    @property
    def load_ratio(self) -> float:
        """M / M_cr (dimensionless)."""
        return self.M / self.M_cr

    @property
    def beam_mass(self) -> float:
        """Beam mass rho * L [kg]."""
        return self.rho * self.L

    def replace(self, **changes) -> "Params":
        """A copy with some fields changed (validated again)."""
        return replace(self, **changes)

    def as_dict(self) -> dict:
        """The physical fields as a plain dict (SI)."""
        d = asdict(self)
        d.pop("strip")
        return d
