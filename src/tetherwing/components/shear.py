"""Wind shear in a vertical plane: the wind's speed grows with height (the ``wind.shear`` keys).

Equations: ``physics.shear`` (the power and log profiles, and the effect's terms: the stream at the
wing's height, on the ``stream`` hook that the forces, the angle of attack and the laws that measure the
flow read, and the rate of the wind the wing meets); the tether's drag at each element's height reads
the profile (``physics.tether_drag``). docs/realistic.md, "Wind shear".
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional

from ..errors import InputError
from ..fields import Field, _f
from ..physics.layout import S_WIND_SEEN, SHEAR_LOG, SHEAR_NONE, SHEAR_POWER
from .base import Effect
from .terms import State

PROFILES = {"none": SHEAR_NONE, "power": SHEAR_POWER, "log": SHEAR_LOG}
PROFILE_KEY = {"power": "shear_exponent", "log": "roughness_length_m"}  # each profile's own key


@dataclass(frozen=True)
class Shear:
    """The wind's profile over height, V(z) = V_ref f(z), V_ref the wind's speed (and history) at ``reference_height_m``.

    Parameters
    ----------
    profile : str
        ``none`` (uniform: the thesis), ``power`` (f = (z / z_ref)^a) or ``log`` (f = ln(z / z_0) / ln(z_ref / z_0)).
    exponent : float, optional
        a [-] of the power law.
    roughness_length_m : float, optional
        z_0 [m] of the log law.
    reference_height_m : float
        z_ref [m], where the wind's speed is V_ref.
    """

    profile: str = "none"
    exponent: Optional[float] = None
    roughness_length_m: Optional[float] = None
    reference_height_m: float = 10.0

    def __post_init__(self):
        if self.profile not in PROFILES:
            raise InputError(f"wind.shear: must be one of {', '.join(PROFILES)}")
        problem = shear_conflict(self.profile, self.exponent, self.roughness_length_m, self.reference_height_m)
        if problem:
            raise InputError(problem)

    @property
    def neutral(self):
        return self.profile == "none"


def shear_conflict(profile, exponent, roughness, reference_height):
    """Why these shear keys cannot make a profile, or None (the one statement of the rule)."""
    given = {"shear_exponent": exponent, "roughness_length_m": roughness}
    own = PROFILE_KEY.get(profile)
    for key, value in given.items():
        if value is not None and key != own:
            return f"wind.{key} is read by wind.shear {'power' if key == 'shear_exponent' else 'log'} only"
    if own and given[own] is None:
        return (f"wind.{own}: required for wind.shear {profile} (a finite number in "
                f"{'[0, 1]' if profile == 'power' else '(0, 10] [m]'})")
    if profile == "log" and not reference_height > roughness:
        return (f"wind.reference_height_m = {reference_height:g} must exceed wind.roughness_length_m = "
                f"{roughness:g} (the log law is 0 at z_0)")
    return None


class ShearEffect(Effect):
    name = "shear"
    order = 60
    terms = (("stream", "shear.stream_term"), ("rates", "shear.wind_seen_rate"))
    own_states = (State("S_WIND_SEEN", "wind_seen_m", "the integral of the wind speed at the wing, V(z(t), t) [m] "
                        "(its mean is Loyd's wind)", quadrature=True),)
    slots = (
        ("P_SHEAR", "SHEAR_NONE, SHEAR_POWER or SHEAR_LOG (physics.shear)"),
        ("P_SHEAR_EXPONENT", "power law: V(z) = V_ref (z / z_ref)^this [-]"),
        ("P_SHEAR_ROUGHNESS", "log law: V(z) = V_ref ln(z / z_0) / ln(z_ref / z_0), z_0 [m]"),
        ("P_SHEAR_HEIGHT", "z_ref, where the wind's speed is V_ref (wind.speed_m_s and its history) [m]"),
    )
    section = "wind"
    container = Shear
    fields = (
        Field("shear", "choice", "-", "The wind's profile over height in a vertical plane (environment.plane: "
              "vertical): none (uniform, the thesis), power (V(z) = V (z / z_ref)^a) or log (V(z) = V ln(z / z_0) / "
              "ln(z_ref / z_0)); V is speed_m_s (and its history) at z_ref = reference_height_m. The wing sees V at "
              "its height, the tether's drag at each element's; Loyd's limit is taken at the mean wind the wing "
              "sees. docs/realistic.md.", "none", choices=tuple(PROFILES)),
        _f("shear_exponent", "-", "Exponent a of the power law (1/7 over open flat land; 0.2 in the normal wind "
           "profile of IEC 61400-1).", None, 0.0, 1.0, nullable=True, derived="required for shear: power"),
        _f("roughness_length_m", "m", "Roughness length z_0 of the log law (0.0002 m open sea, 0.03 m open grass "
           "land, 0.1 m crops).", None, 1e-6, 10.0, nullable=True, derived="required for shear: log"),
        _f("reference_height_m", "m", "Height z_ref at which the wind's speed is speed_m_s (and its history) when "
           "wind.shear is on (10 m: the meteorological standard).", 10.0, 0.01, 1e4),
    )

    def build(self, d, w):
        return Shear(w["shear"], w["shear_exponent"], w["roughness_length_m"], w["reference_height_m"])

    def values(self, obj, system):
        return PROFILES[obj.profile], obj.exponent or 0.0, obj.roughness_length_m or 0.0, obj.reference_height_m

    def states(self, obj):
        return set() if obj.neutral else {S_WIND_SEEN}

    def report(self, obj):
        return {"shear": not obj.neutral}

    def run_wind_m_s(self, obj, slots, y0, y_end, t_run):
        # the integral of V(z(t), t) at the wing's height, the state wind_seen_m, over the run's duration
        k = int(slots[S_WIND_SEEN])
        if obj.neutral or k < 0 or not math.isfinite(y_end[k]):
            return None
        return float(y_end[k] - y0[k]) / t_run

    def check(self, d, wind):
        w = d["wind"]
        problem = shear_conflict(w["shear"], w["shear_exponent"], w["roughness_length_m"], w["reference_height_m"])
        if problem is None and w["shear"] != "none":
            problem = _needs(d["environment"]["plane"], d["wing"].get("added_mass", False))
        if problem:
            raise InputError(problem)

    def check_system(self, obj, system):
        if not obj.neutral:
            problem = _needs(system.environment.plane, system.added_mass.on)
            if problem:
                raise InputError(problem)


def _needs(plane, added_mass):
    if plane != "vertical":
        return "wind.shear needs environment.plane: vertical (a profile over height has no meaning in a horizontal plane)"
    if added_mass:
        return ("wing.added_mass cannot fly in wind.shear: the added-mass force of a wing crossing a sheared stream "
                "is not modelled (docs/realistic.md)")
    return None
