"""How a phase ends: theta crossing a value, theta' reaching a value, the tether reaching a length, or a duration."""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..physics.layout import END_DURATION, END_LENGTH, END_LENGTH_OR_PASSED, END_THETA, END_THETA_DOT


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
    """The phase ends when the tether length reaches ``length_m`` [m].

    A phase that starts with the tether on the far side of it (its reel speed leads away) cannot reach it:
    ``unreachable``, unless ``or_passed``, where it ends at once with nothing to reel (the two halves of a
    retraction by length balance, of which one runs).
    """

    length_m: float
    or_passed: bool = False

    @property
    def kind(self):
        return END_LENGTH_OR_PASSED if self.or_passed else END_LENGTH

    @property
    def value(self):
        return self.length_m

    def describe(self):
        return f"l = {self.length_m:.6g} m" + (" (at once if already past)" if self.or_passed else "")


@dataclass(frozen=True)
class DurationElapses:
    """The phase ends ``duration_s`` [s] after it starts (capped by its time limit, which then fails it)."""

    duration_s: float
    kind = END_DURATION

    @property
    def value(self):
        return self.duration_s

    def describe(self):
        return f"after {self.duration_s:.6g} s"


END_CONDITIONS = {"theta": ThetaReaches, "theta_dot": ThetaDotReaches, "length": LengthReaches,
                  "duration": DurationElapses}
