"""The bridle actuator: the bridle angle follows its law's command with a lag and a rate limit (the ``actuator`` keys).

Equation: ``physics.actuator``; beta becomes a state. docs/realistic.md, "The bridle actuator".
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..errors import InputError
from ..fields import _f
from ..physics.layout import P_BRIDLE_RATE_LIMIT, P_BRIDLE_TIME_CONSTANT, S_BETA
from ..physics.dynamics import bridle_command_at
from .base import Effect

INF = math.inf


@dataclass(frozen=True)
class BridleActuator:
    """How the bridle angle follows its law: a first-order lag with a rate limit (physics.actuator).

    Parameters
    ----------
    time_constant_s : float
        tau_beta [s]; 0: beta is its law's command at once (the thesis).
    max_rate_rad_s : float
        |d beta / dt| limit [rad s⁻¹]; inf for none.
    """

    time_constant_s: float = 0.0
    max_rate_rad_s: float = INF

    @property
    def neutral(self):
        return self.time_constant_s == 0.0


class ActuatorEffect(Effect):
    name = "actuator"
    section = "actuator"
    container = BridleActuator
    fields = (
    _f("time_constant_s", "s", "The bridle angle follows its law's command with this first-order lag; 0: at once "
       "(the thesis).", 0.0, 0.0, 100.0),
    _f("max_rate_deg_s", "deg s⁻¹", "The actuator's largest rate |d beta / dt| (needs a time constant > 0).", None,
       1e-3, 1e6, nullable=True, derived="no limit"),
    )

    def build(self, d, a):
        rate = math.inf if a["max_rate_deg_s"] is None else math.radians(a["max_rate_deg_s"])
        return BridleActuator(a["time_constant_s"], rate)

    def pack(self, a, p, system):
        p[P_BRIDLE_TIME_CONSTANT] = a.time_constant_s
        p[P_BRIDLE_RATE_LIMIT] = a.max_rate_rad_s

    def states(self, a):
        return set() if a.neutral else {S_BETA}

    def initial(self, a, y0, model, phase):
        if model.slots[S_BETA] >= 0:  # the bridle at its law's command
            y0[model.slots[S_BETA]] = float(bridle_command_at(0.0, y0, model, phase))

    def check(self, d, wind):
        a = d["actuator"]
        if a["max_rate_deg_s"] is not None and a["time_constant_s"] == 0.0:
            raise InputError("actuator.max_rate_deg_s needs actuator.time_constant_s > 0 (a rate limit on a bridle "
                             "angle that follows its law at once has no meaning)")
