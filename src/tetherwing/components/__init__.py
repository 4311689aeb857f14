"""The components of the model beyond the thesis, each declared once (``base.Effect``), and their registry.

``EFFECTS`` is the ordered registry: the schema adds their keys to its sections, the builder builds
each into its container on the system, the systems fill the parameter vector and say whether they
are neutral by looping over it, the plan asks each for its optional states, ``Result.effects``
reports each, and the scenario checks run each's rules. A new effect is a module here with its
declaration (registered by being in this package, at its ``order``) and its equations in ``physics``;
``scripts/write_effects.py`` numbers its parameter slots and endings into ``physics/layout.py`` and
chains its terms into the right-hand sides' hooks in ``physics/terms.py`` (docs/architecture.md). The
names imported below are the ones other modules import from here.
"""

import importlib
import pkgutil
import sys

from .actuator import ActuatorEffect, BridleActuator
from .added_mass import AddedMass, AddedMassEffect, added_mass_conflict
from .base import Effect
from .environment import Environment, EnvironmentEffect
from .shear import Shear, ShearEffect
from .tether_line import DRAG_MODELS, TetherLine, TetherLineEffect
from .winch import CONTROLS, Winch, WinchEffect


def declared(package):
    """An instance of every ``Effect`` subclass that a module of ``package`` (this one: ``EFFECTS``) declares, in
    ``order`` (each module imported); two at one order, or two of one name, are a model error."""
    for module in sorted(m.name for m in pkgutil.iter_modules(package.__path__)):
        importlib.import_module(f"{package.__name__}.{module}")
    found, stack = [], list(Effect.__subclasses__())
    while stack:
        cls = stack.pop()
        stack.extend(cls.__subclasses__())
        if cls.__module__.startswith(package.__name__ + ".") and cls.name:
            found.append(cls())
    found.sort(key=lambda e: e.order)
    for what in ("order", "name"):
        values = [getattr(e, what) for e in found]
        if len(set(values)) != len(values):
            raise RuntimeError(f"two effects declare one {what}: {sorted(values)}")
    return tuple(found)


EFFECTS = declared(sys.modules[__name__])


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
