"""Physical systems and the polar, as thin containers over the physics."""

from .effects import AddedMass, BridleActuator, TetherLine, Winch
from .polar import Polar
from .state import InitialState
from .systems import RigidBoom, TetheredWing, Wind, Wing
from .wind import ExtremeDirectionChange, ExtremeOperatingGust, SteadyWind, WindHistory, WindSeries

__all__ = ["AddedMass", "BridleActuator", "ExtremeDirectionChange", "ExtremeOperatingGust", "InitialState", "Polar", "RigidBoom",
           "SteadyWind", "TetherLine", "TetheredWing", "Winch", "Wind", "WindHistory", "WindSeries", "Wing"]
