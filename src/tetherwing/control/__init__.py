"""Bridle laws, end conditions, phases and schedules."""

from .bridle import (BRIDLE_LAWS, AlphaTrackingBridle, BridleGrid, BridleLaw, BridleTable, FixedBridle, TorqueMaxBridle,
                     as_law)
from .end_conditions import END_CONDITIONS, LengthReaches, StrokeReaches, ThetaDotReaches, ThetaReaches
from .phases import DEFAULT_MAX_DURATION_S, Phase
from .schedules import Schedule, Segment, StrokePhase, boom_cycles, half_cycle, reeling_sets

__all__ = [
    "BRIDLE_LAWS", "AlphaTrackingBridle", "BridleGrid", "BridleLaw", "BridleTable", "FixedBridle", "TorqueMaxBridle",
    "as_law",
    "END_CONDITIONS", "LengthReaches", "StrokeReaches", "ThetaDotReaches", "ThetaReaches",
    "DEFAULT_MAX_DURATION_S", "Phase",
    "Schedule", "Segment", "StrokePhase", "boom_cycles", "half_cycle", "reeling_sets",
]
