"""The containers of the effects beyond the thesis's idealisations (declared in ``tetherwing.components``).

Re-exported here for the model layer's users: ``TetherLine``, ``Winch``, ``BridleActuator``, ``AddedMass``.
"""

from ..components import (CONTROLS, DRAG_MODELS, AddedMass, BridleActuator, TetherLine, Winch,  # noqa: F401
                          added_mass_conflict)

__all__ = ["CONTROLS", "DRAG_MODELS", "AddedMass", "BridleActuator", "TetherLine", "Winch", "added_mass_conflict"]
