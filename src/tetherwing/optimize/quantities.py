"""What an optimisation can maximise or constrain: named quantities of a run, with units."""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

from ..errors import InputError, named, shown


def _lengths(result, scenario):
    start = scenario.get("tether.initial_length_m") if scenario.system == "tethered-wing" else scenario.get("length_m")
    # l' is constant inside a phase, so the length's extremes are at phase ends
    return [start] + result.phases.column("length_end_m")


def _seg(result, attr):
    s = result.last_complete_segment()
    return None if s is None else getattr(s, attr)


from ..results import DEFAULT_OBJECTIVE, DEFAULT_OBJECTIVE_HELP  # noqa: F401 (the optimiser's default, re-exported)

QUANTITIES = {
    # name: (unit, function(result, scenario) -> float or None, meaning)
    "average_power_W": ("W", lambda r, s: r.average_power("accurate"),
                        "average power of the last complete cycle or set, exact energy"),
    "average_power_thesis_W": ("W", lambda r, s: r.average_power("thesis"), "the same by the thesis's trapezoidal rule"),
    "average_power_electrical_W": ("W", lambda r, s: r.average_power("electrical"),
                                   "electrical average power at the winch's machine (mechanical where none is modelled)"),
    "run_average_power_W": ("W", lambda r, s: r.run_average_power("accurate"),
                            "average power over every complete cycle or set together"),
    "run_average_power_electrical_W": ("W", lambda r, s: r.run_average_power("electrical"),
                                       "electrical average power over every complete cycle or set together"),
    "energy_per_segment_J": ("J", lambda r, s: _seg(r, "energy_J"), "energy of the last complete cycle or set"),
    "segment_duration_s": ("s", lambda r, s: _seg(r, "duration_s"), "duration of the last complete cycle or set"),
    "loyd_ratio": ("-", lambda r, s: r.loyd_ratio("accurate"), "average power / Loyd's crosswind limit"),
    "tension_max_N": ("N", lambda r, s: None if r.tension is None else r.tension.max_N, "largest tether tension"),
    "tension_min_N": ("N", lambda r, s: None if r.tension is None else r.tension.min_N,
                      "smallest tether tension (negative: the tether pushes)"),
    "negative_tension_s": ("s", lambda r, s: None if r.tension is None else r.tension.negative_duration_s,
                           "time with T < 0"),
    "length_min_m": ("m", lambda r, s: min(_lengths(r, s)), "shortest tether length over the run"),
    "length_max_m": ("m", lambda r, s: max(_lengths(r, s)), "longest tether length over the run"),
    "reel_speed_max_m_s": ("m s⁻¹", lambda r, s: max(abs(v) for v in r.phases.column("reel_speed_m_s")),
                           "largest reel speed magnitude"),
    "alpha_max_deg": ("deg", lambda r, s: max(r.phases.column("alpha_max_deg")),
                      "largest |angle of attack| at the solver's steps"),
    "slack_s": ("s", lambda r, s: sum(r.phases.column("slack_s")), "time the tether was slack"),
    "snaps": ("-", lambda r, s: sum(r.phases.column("snaps")), "times the tether snapped taut"),
    "winch_limit_s": ("s", lambda r, s: sum(r.phases.column("winch_limit_s")), "time the winch spent at a limit"),
}


def quantity(name):
    if name not in QUANTITIES:
        raise InputError(f"{named(name, QUANTITIES)}: unknown quantity; choose one of {', '.join(QUANTITIES)}")
    return QUANTITIES[name]


@dataclass(frozen=True)
class Constraint:
    """``quantity <= bound`` or ``quantity >= bound``; margin >= 0 when satisfied."""

    name: str
    op: str
    bound: float

    def margin(self, value):
        if value is None:
            return float("-inf")
        return self.bound - value if self.op == "<=" else value - self.bound

    def __str__(self):
        return f"{self.name} {self.op} {self.bound:g}"


def parse_constraint(text):
    m = re.fullmatch(r"\s*([A-Za-z_][A-Za-z0-9_]*)\s*(<=|>=)\s*([-+0-9.eE]+)\s*", text)
    if not m:
        raise InputError("--constraint: expected QUANTITY<=VALUE or QUANTITY>=VALUE, e.g. --constraint "
                         f"tension_min_N>=0, got {shown(text)}")
    name, op, value = m.groups()
    if name not in QUANTITIES:
        raise InputError(f"--constraint {named(name, QUANTITIES)}: unknown quantity; choose one of "
                         f"{', '.join(QUANTITIES)}")
    try:
        bound = float(value)
    except ValueError:
        bound = math.nan
    if not math.isfinite(bound):
        raise InputError(f"--constraint {name}: the bound is not a finite number; expected e.g. {name}{op}0")
    return Constraint(name, op, bound)
