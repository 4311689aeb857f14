"""How a phase ends: theta crossing a value, theta' reaching a value, the tether reaching a length, a duration, or
theta reaching a value on a stroke unless the stroke turns first."""

from __future__ import annotations

import math
from dataclasses import dataclass

from typing import Optional

from ..physics.layout import (END_DURATION, END_LENGTH, END_LENGTH_OR_PASSED, END_STROKE_DOWN, END_STROKE_UP,
                              END_THETA, END_THETA_DOT, STROKE_TURN)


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


@dataclass(frozen=True)
class StrokeReaches:
    """The phase ends where theta reaches ``theta_rad`` [rad] on a stroke in ``direction`` (+1: towards larger
    theta, -1: smaller), or where the stroke turns (theta' = 0) before it; ``theta_rad`` None: only where it turns.

    Unlike ``ThetaReaches``, a stroke that turns short of the value ends the phase instead of failing it
    (``reversed``), and a phase whose stroke is over at its start (turned already, or past the value: a wing
    that runs ahead) ends at once: the phases of a stroke that turned early are passed over, and the next
    stroke's start at its turn (``engines.rules.stroke_over``).
    """

    theta_rad: Optional[float]
    direction: int

    def __post_init__(self):
        if self.direction not in (1, -1):
            raise ValueError("StrokeReaches.direction: expected +1 or -1")

    @property
    def kind(self):
        return END_STROKE_UP if self.direction > 0 else END_STROKE_DOWN

    @property
    def value(self):
        return self.direction * STROKE_TURN if self.theta_rad is None else self.theta_rad

    def describe(self):
        way = "up" if self.direction > 0 else "down"
        if self.theta_rad is None:
            return f"the turn of the stroke {way}"
        return f"theta = {math.degrees(self.theta_rad):.6g} deg on the stroke {way}, or its turn"


END_CONDITIONS = {"theta": ThetaReaches, "theta_dot": ThetaDotReaches, "length": LengthReaches,
                  "duration": DurationElapses, "stroke": StrokeReaches}
