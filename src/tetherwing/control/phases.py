"""A phase: a bridle law, a reel speed and an end condition, with a time limit."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional, Union

from .bridle import BridleLaw
from .end_conditions import LengthReaches, ThetaDotReaches, ThetaReaches

DEFAULT_MAX_DURATION_S = 2000.0  # the time horizon of every ode45 call in Appendix A


@dataclass(frozen=True)
class LengthFeedback:
    """A feedback of the tether length on a phase's reel speed: l'_cmd = v + k (l_ref(theta) - l) (``physics.reel``).

    Parameters
    ----------
    gain_per_s : float
        k [s⁻¹], > 0.
    theta_a_rad, theta_b_rad : float
        The piece's ends in theta [rad] (different).
    length_a_m, length_b_m : float
        The reference length at them [m]; linear in theta between them, held beyond.
    """

    gain_per_s: float
    theta_a_rad: float
    theta_b_rad: float
    length_a_m: float
    length_b_m: float

    def __post_init__(self):
        if not self.gain_per_s > 0.0:
            raise ValueError("LengthFeedback.gain_per_s: expected a number > 0 [s⁻¹]")
        if not self.theta_a_rad != self.theta_b_rad:
            raise ValueError("LengthFeedback.theta_b_rad: expected a theta other than theta_a_rad")

    def params(self):
        """``PhaseSpec.reel``: (k, theta_a, theta_b, l_a, l_b)."""
        return (float(self.gain_per_s), float(self.theta_a_rad), float(self.theta_b_rad), float(self.length_a_m),
                float(self.length_b_m))


@dataclass(frozen=True)
class Phase:
    """One phase of a schedule.

    Parameters
    ----------
    name : str
        Label, e.g. ``reel-in``.
    bridle : BridleLaw
        Bridle-angle law (``FixedBridle``, ``TorqueMaxBridle``, ...).
    end : ThetaReaches, ThetaDotReaches or LengthReaches
        End condition.
    reel_speed_m_s : float
        Prescribed l' [m s⁻¹], negative when reeling in (0 for the rigid boom).
    max_duration_s : float
        The phase fails with ``time_limit`` after this long [s].
    cycle, set : int or None
        1-based cycle and set numbers, for reports.
    reel_feedback : LengthFeedback, optional
        A length feedback added to the reel speed (the replay's tracking mode); None: the speed as prescribed.
    """

    name: str
    bridle: BridleLaw
    end: Union[ThetaReaches, ThetaDotReaches, LengthReaches]
    reel_speed_m_s: float = 0.0
    max_duration_s: float = DEFAULT_MAX_DURATION_S
    cycle: Optional[int] = None
    set: Optional[int] = None
    reel_feedback: Optional[LengthFeedback] = None
