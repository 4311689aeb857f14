"""The components of the model beyond the thesis, each declared once (``base.Effect``), and their registry.

``EFFECTS`` is the ordered registry: the schema adds their keys to its sections, the builder builds
each into its container on the system, the systems fill the parameter vector and say whether they
are neutral by looping over it, the plan asks each for its optional states, ``Result.effects``
reports each, and the scenario checks run each's rules. A new effect is a module here with its
declaration, its entry below, its slots in ``physics.layout`` and its term in ``physics``
(docs/architecture.md).
"""

from .actuator import ActuatorEffect, BridleActuator
from .added_mass import AddedMass, AddedMassEffect, added_mass_conflict
from .base import Effect
from .environment import Environment, EnvironmentEffect
from .shear import Shear, ShearEffect
from .tether_line import DRAG_MODELS, TetherLine, TetherLineEffect
from .winch import CONTROLS, Winch, WinchEffect

EFFECTS = (TetherLineEffect(), WinchEffect(), ActuatorEffect(), AddedMassEffect(), EnvironmentEffect(), ShearEffect())


def effect(name):
    """The registered effect of this name."""
    for e in EFFECTS:
        if e.name == name:
            return e
    raise KeyError(name)


def effects_for(system_label):
    """The registered effects that apply to a system (by its label, ``rigid-boom`` or ``tethered-wing``)."""
    return tuple(e for e in EFFECTS if e.applies(system_label))


__all__ = ["EFFECTS", "effect", "effects_for", "Effect", "Environment", "EnvironmentEffect", "Shear", "ShearEffect", "ActuatorEffect", "BridleActuator", "AddedMass", "AddedMassEffect",
           "added_mass_conflict", "DRAG_MODELS", "TetherLine", "TetherLineEffect", "CONTROLS", "Winch", "WinchEffect"]
