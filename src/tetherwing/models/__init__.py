"""Physical systems and the polar, as thin containers over the physics."""

from .polar import Polar
from .state import InitialState
from .systems import RigidBoom, TetheredWing, Wind, Wing

__all__ = ["InitialState", "Polar", "RigidBoom", "TetheredWing", "Wind", "Wing"]
