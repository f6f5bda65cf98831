"""The declarative scene list: which generated modules exist and what each holds.

A scene fixes the number of modes n, the hub kind and whether the beam's own weight
is modelled. "Model only what a scene requires": each module contains only the
coordinates, rows and kernels its scene needs.

hub kinds
---------
static      no velocities at all: potential, its gradient and Hessian, the constraint,
            for equilibria and continuation (coordinates q, eta_A; theta a parameter).
locked      hub fixed at theta: coordinates (q, eta_A); no theta row, no J.
prescribed  theta(t) given: coordinates (q, eta_A, theta) with theta an input; the
            theta row gives the torque the hub must supply (includes J theta_ddot).
driven      theta a state, torque an input: coordinates (q, eta_A, theta), with J and
            the theta row in the mass matrix.
"""
from __future__ import annotations

from dataclasses import dataclass

HUB_KINDS = ("static", "locked", "prescribed", "driven")


@dataclass(frozen=True)
class Scene:
    modes: int
    hub: str
    beam_gravity: bool = False

    def __post_init__(self):
        if self.hub not in HUB_KINDS:
            raise ValueError(f"hub must be one of {HUB_KINDS}, got {self.hub!r}")
        if not (isinstance(self.modes, int) and 1 <= self.modes <= 10):
            raise ValueError(f"modes must be an int in [1, 10], got {self.modes!r}")

    @property
    def name(self) -> str:
        return f"{self.hub}_n{self.modes}_{'bg' if self.beam_gravity else 'nobg'}"

    @property
    def has_theta_coordinate(self) -> bool:
        return self.hub in ("prescribed", "driven")


STATIC_MODES = (1, 2, 3, 4, 6, 8)
DYNAMIC_MODES = (1, 2, 3, 4)

SCENES = tuple(
    [Scene(n, "static", bg) for bg in (False, True) for n in STATIC_MODES]
    + [Scene(n, hub, bg) for hub in ("locked", "prescribed", "driven")
       for bg in (False, True) for n in DYNAMIC_MODES]
)
