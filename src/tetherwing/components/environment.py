"""Where the wing flies: the plane of motion (horizontal, the thesis's, or vertical with gravity) and the ground.

Equations: ``physics.gravity`` (the weights of the wing, the tether's line and the boom, the
wing's height), as the effect's terms on the ``wing_force``, ``line`` and ``boom`` hooks, and the
ground as its ending (a mode event that ends the run). docs/realistic.md, "Gravity in a vertical plane".
"""

from __future__ import annotations

from dataclasses import dataclass

from ..errors import InputError
from ..fields import Field, _f
from ..physics.layout import SYSTEM_BOOM
from .base import Effect
from .terms import Ending

PLANES = ("horizontal", "vertical")
STANDARD_GRAVITY = 9.81  # [m s⁻²]


@dataclass(frozen=True)
class Environment:
    """The plane of motion and the ground.

    Parameters
    ----------
    plane : str
        ``horizontal``: the thesis's plane, in which gravity has no component; ``vertical``: x downwind along the
        ground, z up, theta the elevation of the tether (boom) from the downwind ground, gravity along -z.
    gravity_m_s2 : float
        g [m s⁻²] in a vertical plane (0 in a horizontal one).
    station_height_m : float
        h [m]: the ground station's (drum's, boom pivot's) height above the ground; the wing is at z = h + r sin theta
        (0 in a horizontal plane).
    """

    plane: str = "horizontal"
    gravity_m_s2: float = 0.0
    station_height_m: float = 0.0

    def __post_init__(self):
        if self.plane not in PLANES:
            raise InputError(f"environment.plane: must be one of {', '.join(PLANES)}")
        if self.plane == "horizontal" and (self.gravity_m_s2 != 0.0 or self.station_height_m != 0.0):
            raise InputError("environment.gravity_m_s2 and environment.station_height_m need environment.plane: "
                             "vertical (gravity has no component in a horizontal plane, which has no ground)")

    @property
    def vertical(self):
        return self.plane == "vertical"

    @property
    def neutral(self):
        return not self.vertical


# the wind models whose direction turns horizontally: in a vertical plane that would tilt the stream out of it
HORIZONTAL_TURNS = {"edc": "wind.model edc (a horizontal change of direction)"}


class EnvironmentEffect(Effect):
    name = "environment"
    order = 50
    terms = (("wing_force", "gravity.wing_weight_term"), ("line", "gravity.line_weight_term"),
             ("boom", "gravity.boom_weight_term"))
    endings = (Ending("ground", "gravity.ground_residual", "gravity.watches_ground",
                      "the wing reaches the ground, z = h + r sin theta = 0 (a vertical plane): the run ends",
                      "the wing reached the ground (z = h + r sin theta = 0) before {goal}"),)
    slots = (
        ("P_VERTICAL", "1: the plane of motion is vertical (theta an elevation, z = h + r sin theta); 0: horizontal"),
        ("P_GRAVITY", "g along -z in the plane [m s-2] (0 in a horizontal plane)"),
        ("P_STATION_HEIGHT", "h, the ground station's (drum's, boom pivot's) height above the ground [m]"),
        ("P_BOOM_MASS_MOMENT", "m_b l_b / 2, the boom's first mass moment about its pivot [kg m] (rigid boom)"),
    )
    section = "environment"
    container = Environment
    fields = (
        Field("plane", "choice", "-", "The plane of motion: horizontal (the thesis's: gravity has no component in "
              "it) or vertical (x downwind along the ground, z up, theta the elevation from the downwind ground, "
              "gravity along -z; the wing's weight, the tether's and the boom's, the ground a failure). "
              "docs/realistic.md.", "horizontal", choices=PLANES),
        _f("gravity_m_s2", "m s⁻²", "Gravitational acceleration g in a vertical plane (needs plane: vertical).", None,
           0.0, 100.0, nullable=True, derived="9.81 in a vertical plane, none in a horizontal one",
           derive=lambda d: STANDARD_GRAVITY if d["environment"]["plane"] == "vertical" else None),
        _f("station_height_m", "m", "Height h of the ground station (the tether's drum, the boom's pivot) above the "
           "ground: the wing is at z = h + r sin theta, and the run fails (ground) where z reaches 0 (needs plane: "
           "vertical).", 0.0, 0.0, 1e5),
    )

    def build(self, d, section):
        g = section["gravity_m_s2"]
        return Environment(section["plane"], 0.0 if g is None else float(g), float(section["station_height_m"]))

    def values(self, obj, system):
        boom_moment = 0.5 * system.boom_mass_kg * system.boom_length_m if system.kind == SYSTEM_BOOM else 0.0
        return 1.0 if obj.vertical else 0.0, obj.gravity_m_s2, obj.station_height_m, boom_moment

    def report(self, obj):
        return {"vertical_plane": obj.vertical, "gravity": obj.vertical and obj.gravity_m_s2 > 0.0}

    def check(self, d, wind):
        e, w = d["environment"], d["wind"]
        if e["plane"] == "horizontal":
            for key in ("gravity_m_s2", "station_height_m"):
                if e[key] not in (None, 0.0):
                    raise InputError(f"environment.{key} needs environment.plane: vertical (a horizontal plane has "
                                     "no component of gravity and no ground)")
            return
        turn = HORIZONTAL_TURNS.get(w["model"]) or ("wind.lateral (turbulence's horizontal lateral component)"
                                                    if w["model"] == "turbulence" and w["lateral"] else None)
        if turn:
            raise InputError(f"{turn} cannot fly in environment.plane: vertical: a direction in the vertical plane is "
                             "the stream's inclination from the horizontal")
