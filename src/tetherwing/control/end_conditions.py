"""How a phase ends: theta crossing a value, theta' reaching a value, or the tether reaching a length."""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..physics.layout import END_LENGTH, END_THETA, END_THETA_DOT


@dataclass(frozen=True)
class ThetaReaches:
    """The phase ends when theta crosses ``theta_rad`` [rad]."""

    theta_rad: float
    kind = END_THETA

    @property
    def value(self):
        return self.theta_rad

    def describe(self):
        return f"theta = {math.degrees(self.theta_rad):.6g} deg"


@dataclass(frozen=True)
class ThetaDotReaches:
    """The phase ends when theta' reaches ``theta_dot_rad_s`` [rad s⁻¹]."""

    theta_dot_rad_s: float
    kind = END_THETA_DOT

    @property
    def value(self):
        return self.theta_dot_rad_s

    def describe(self):
        return f"theta' = {self.theta_dot_rad_s:.6g} rad/s"


@dataclass(frozen=True)
class LengthReaches:
    """The phase ends when the tether length reaches ``length_m`` [m]."""

    length_m: float
    kind = END_LENGTH

    @property
    def value(self):
        return self.length_m

    def describe(self):
        return f"l = {self.length_m:.6g} m"


END_CONDITIONS = {"theta": ThetaReaches, "theta_dot": ThetaDotReaches, "length": LengthReaches}
