"""The tether beyond the massless, dragless rod that may push: its drag, its mass, and slack (the ``tether`` keys).

Equations: ``physics.tether_drag`` (the distributed cross-flow drag, or the lumped quarter rule),
``physics.tethered_wing`` (the line's mass in the angular momentum and the tension along it),
``physics.modes`` (slack and snap). docs/realistic.md.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..errors import InputError
from ..fields import Field, _f
from ..physics.layout import (S_LINE_LOSS, S_RADIUS, S_RADIUS_RATE, S_SLACK, S_SLACK_TIME, S_SNAP_LOSS, S_SNAPS,
                              TETHER_DRAG_DISTRIBUTED, TETHER_DRAG_LUMPED, Y_LENGTH)
from ..physics.reel import reel_command
from ..physics.winch import commanded_speed
from .base import Effect

DRAG_MODELS = {"distributed": TETHER_DRAG_DISTRIBUTED, "lumped": TETHER_DRAG_LUMPED}


@dataclass(frozen=True)
class TetherLine:
    """The tether beyond the massless, dragless rod that may push.

    Parameters
    ----------
    diameter_m : float
        d [m]; 0 gives no drag and no mass.
    drag_coefficient : float
        C_D,t of the tether's cross-flow [-] (about 1 for a cylinder; 0.958 in WinchModels/KiteModels).
    density_kg_m3 : float
        Material density [kg m⁻³] (Dyneema: 970 solid; 724 as a braided line in KiteModels).
    slack : bool
        The tether cannot push: it goes slack and snaps taut again (physics.modes).
    drag_model : str
        ``distributed``: the cross-flow drag of the straight line integrated along it, a moment about the ground
        station (physics.tether_drag); ``lumped``: the field's quarter rule, C_D,t d l / (4 S) added to the
        wing's drag coefficient along its apparent wind, kept for comparison.
    """

    diameter_m: float = 0.0
    drag_coefficient: float = 1.0
    density_kg_m3: float = 970.0
    slack: bool = False
    drag_model: str = "distributed"

    def __post_init__(self):
        if self.drag_model not in DRAG_MODELS:
            raise InputError(f"tether.drag_model: must be one of {', '.join(DRAG_MODELS)}")

    @property
    def line_density_kg_m(self):
        """mu = rho_t pi d^2 / 4 [kg m⁻¹]."""
        return self.density_kg_m3 * math.pi * self.diameter_m ** 2 / 4.0

    @property
    def neutral(self):
        return self.diameter_m == 0.0 and not self.slack


class TetherLineEffect(Effect):
    name = "tether"
    order = 10
    terms = (("drag_coefficient", "tether_drag.lumped_drag_term"), ("line", "tether_drag.line_drag_term"))
    slots = (
        ("P_SLACK", "1: the tether cannot push; it goes slack and snaps taut again"),
        ("P_TETHER_DIAMETER", "d [m]"),
        ("P_TETHER_DRAG", "C_D,t of the tether's cross-flow [-]"),
        ("P_TETHER_LINE_DENSITY", "mu = rho_t pi d^2 / 4 [kg m-1]"),
        ("P_TETHER_DRAG_MODEL", "TETHER_DRAG_DISTRIBUTED (the line's cross-flow drag, a moment) or TETHER_DRAG_LUMPED"),
    )
    section = "tether"
    systems = ("tethered-wing",)
    container = TetherLine
    fields = (
        Field("slack", "bool", "-", "The tether cannot push: where the least tension along it would fall below 0 it "
              "goes slack and the wing flies free; it snaps taut (inelastically) where the wing reaches the tether "
              "length again. The thesis lets the tether push (false).", False),
        _f("diameter_m", "m", "Tether diameter d: its cross-flow drag (drag_model) and its mass rho_t pi d^2 / 4 per "
           "metre. 0 in the thesis (no drag, no mass).", 0.0, 0.0, 0.1),
        Field("drag_model", "choice", "-", "The tether's drag: distributed (the cross-flow drag of the straight "
              "line, 1/2 rho d C_D,t |v_perp| v_perp per metre across it, integrated along it exactly: a moment about "
              "the ground station, no radial force) or lumped (the field's quarter rule: C_D,t d l / (4 S) added to "
              "the wing's drag coefficient along its apparent wind, exact only in still air at constant length; kept "
              "for comparison). docs/realistic.md.", "distributed", choices=tuple(DRAG_MODELS)),
        _f("drag_coefficient", "-", "Cross-flow drag coefficient C_D,t of the tether (about 1 for a cylinder; 0.958 in "
           "KiteModels.jl).", 1.0, 0.0, 3.0),
        _f("density_kg_m3", "kg m⁻³", "Tether material density rho_t (Dyneema SK75: 970; 724 as a braided line in "
           "KiteModels.jl).", 970.0, 0.0, 3000.0),
    )

    def build(self, d, section):
        return TetherLine(section["diameter_m"], section["drag_coefficient"], section["density_kg_m3"],
                          section["slack"], section["drag_model"])

    def lumped_drag(self, obj, system, length_m):
        # the quarter rule C_D,t d l / (4 S), whichever drag model the run flies
        return obj.drag_coefficient * obj.diameter_m * length_m / (4.0 * system.wing.area_m2)

    def values(self, obj, system):
        return (1.0 if obj.slack else 0.0, obj.diameter_m, obj.drag_coefficient, obj.line_density_kg_m,
                DRAG_MODELS[obj.drag_model])

    def states(self, obj):
        if not obj.slack:
            return set()
        wanted = {S_RADIUS, S_RADIUS_RATE, S_SLACK, S_SLACK_TIME, S_SNAPS, S_SNAP_LOSS}
        if obj.line_density_kg_m > 0.0:
            wanted.add(S_LINE_LOSS)
        return wanted

    def initial(self, obj, y0, model, phase):
        slots = model.slots
        if slots[S_RADIUS] >= 0:  # the wing at the tether's end, moving out with the drum
            y0[slots[S_RADIUS]] = y0[Y_LENGTH]
            y0[slots[S_RADIUS_RATE]] = commanded_speed.py_func(reel_command.py_func(y0, phase), model.params)

    def report(self, obj):
        return {"slack": bool(obj.slack), "tether_drag": bool(obj.diameter_m > 0 and obj.drag_coefficient > 0),
                "tether_mass": bool(obj.line_density_kg_m > 0)}
