"""Schedules as the thesis runs them: phases in order, grouped into cycles or sets.

- rigid boom (chapter 2): theta = 0 -> theta_end -> -theta_end -> 0 per cycle,
  after a lead-in from the start angle to 0; beta flips at the stroke ends;
- half cycle (chapter 3): reel in until theta' reaches its target, then reel out
  until theta' = 0;
- CLRS / RRS (chapter 4): a set is ``cycles_per_set`` cycles of four phases, then
  the retraction phase back to the initial tether length (or by length balance, or after a duration).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Tuple

from ..records import frozen_record
from .bridle import as_law
from .end_conditions import DurationElapses, LengthReaches, ThetaDotReaches, ThetaReaches
from .phases import DEFAULT_MAX_DURATION_S, Phase


@dataclass(frozen=True)
class Segment:
    """A reporting unit: phases ``first``..``last`` (inclusive) form one cycle or set."""

    kind: str
    index: int
    first: int
    last: int


@dataclass(frozen=True)
class Schedule:
    """Phases in the order they run, and how they group into cycles or sets."""

    name: str
    phases: Tuple[Phase, ...]
    segments: Tuple[Segment, ...]

    @property
    def segment_kind(self):
        return self.segments[0].kind if self.segments else "cycle"


def reel_label(reel_speed_m_s):
    """'reel-in', 'constant-length' or 'reel-out' from the sign of l'."""
    if reel_speed_m_s < 0:
        return "reel-in"
    if reel_speed_m_s > 0:
        return "reel-out"
    return "constant-length"


def boom_cycles(theta_end_rad, deploy_bridle, return_bridle, cycles, max_duration_s=DEFAULT_MAX_DURATION_S):
    """Rigid-boom schedule of Appendix A.1/A.2: lead-in to 0, then ``cycles`` cycles 0 -> 0.

    Parameters
    ----------
    theta_end_rad : float
        Stroke end theta_end > 0 [rad]; the return stroke ends at -theta_end.
    deploy_bridle, return_bridle : bridle law
        Law on the deploy (towards +theta_end) and return strokes.
    cycles : int
        Number of complete cycles after the lead-in.
    """
    phases = [Phase("lead-in", deploy_bridle, ThetaReaches(0.0), 0.0, max_duration_s, cycle=0)]
    segments = []
    for c in range(1, cycles + 1):
        first = len(phases)
        phases += [
            Phase("deploy-out", deploy_bridle, ThetaReaches(theta_end_rad), 0.0, max_duration_s, cycle=c),
            Phase("return", return_bridle, ThetaReaches(-theta_end_rad), 0.0, max_duration_s, cycle=c),
            Phase("deploy-in", deploy_bridle, ThetaReaches(0.0), 0.0, max_duration_s, cycle=c),
        ]
        segments.append(Segment("cycle", c, first, len(phases) - 1))
    return Schedule("boom-cycle", tuple(phases), tuple(segments))


def half_cycle(beta1_rad, reel_speed1_m_s, theta_dot_target_rad_s, beta2_rad, reel_speed2_m_s,
               theta_dot_final_rad_s=0.0, max_duration_s=DEFAULT_MAX_DURATION_S):
    """Chapter 3: reel in at l'_1 until theta' reaches its target, then reel out until theta' = final."""
    phases = (
        Phase(f"phase 1 ({reel_label(reel_speed1_m_s)})", as_law(beta1_rad), ThetaDotReaches(theta_dot_target_rad_s),
              reel_speed1_m_s, max_duration_s, cycle=1),
        Phase(f"phase 2 ({reel_label(reel_speed2_m_s)})", as_law(beta2_rad), ThetaDotReaches(theta_dot_final_rad_s),
              reel_speed2_m_s, max_duration_s, cycle=1),
    )
    return Schedule("half-cycle", phases, (Segment("half-cycle", 1, 0, 1),))


@dataclass(frozen=True)
class StrokePhase:
    """One of the four phases of a CLRS/RRS cycle: bridle angle [rad] or law, reel speed [m s⁻¹], end angle [rad]."""

    beta_rad: float
    reel_speed_m_s: float
    end_theta_rad: float


def retraction(bridle, speed_m_s, length_m, end="length", duration_s=None, max_duration_s=DEFAULT_MAX_DURATION_S,
               set_index=0, reel_out_speed_m_s=None):
    """Phase 5 of a set as ``end`` says (the scenario's ``schedule.retraction_end``; docs/control.md).

    - ``length``: reel at ``speed_m_s`` until the tether is ``length_m`` long (A.4.1); a tether already
      past it is ``unreachable``;
    - ``balance``: back at ``length_m`` from either side: a reel-in phase at -|speed| and a reel-out phase at
      ``reel_out_speed_m_s`` (the set's own reel-out speed; |speed| where None), each ending at the length
      and at once where the tether is already past it (so exactly one of them reels, unless the tether is
      there already);
    - ``duration``: reel at ``speed_m_s`` for ``duration_s`` [s].
    """
    law = as_law(bridle)
    name = "phase 5 (retraction)"
    if end == "length":
        return (Phase(name, law, LengthReaches(length_m), speed_m_s, max_duration_s, set=set_index),)
    if end == "duration":
        return (Phase(name, law, DurationElapses(duration_s), speed_m_s, max_duration_s, set=set_index),)
    if end == "balance":
        out = abs(speed_m_s) if reel_out_speed_m_s is None else reel_out_speed_m_s
        return tuple(Phase(f"phase 5 (retraction, {reel_label(s)})", law, LengthReaches(length_m, or_passed=True), s,
                           max_duration_s, set=set_index) for s in (-abs(speed_m_s), out))
    raise ValueError(f"retraction end: expected one of length, balance, duration (got {end!r})")


def reeling_sets(strokes, retraction_beta_rad, retraction_speed_m_s, retraction_length_m, cycles_per_set, sets,
                 max_duration_s=DEFAULT_MAX_DURATION_S, retraction_end="length", retraction_duration_s=None):
    """Chapter 4 (A.4.1): each set is ``cycles_per_set`` x phases 1-4, then the retraction phase 5.

    Parameters
    ----------
    strokes : sequence of 4 StrokePhase
        Phases 1-4 of a cycle.
    retraction_beta_rad, retraction_speed_m_s, retraction_length_m : float
        Phase 5: bridle angle [rad] (or law), reel speed [m s⁻¹] and the length it ends at [m].
    retraction_end : {"length", "balance", "duration"}
        How phase 5 ends (``retraction``); ``retraction_duration_s`` [s] for ``duration``. By ``balance`` a
        tether the set left short is reeled out at phase 2's reel speed (where it reels out, else at
        |``retraction_speed_m_s``|): the set's own reel-out, not the retraction's fast reel-in reversed.
    """
    phases = []
    segments = []
    reel_out = strokes[1].reel_speed_m_s if strokes[1].reel_speed_m_s > 0 else None
    # each stroke's name, law and end once: a cycle's phases differ only in their cycle and set numbers, and are
    # made without Phase's __init__ (records.frozen_record; every field in Phase's order)
    made = [(f"phase {k} ({reel_label(sp.reel_speed_m_s)})", as_law(sp.beta_rad), ThetaReaches(sp.end_theta_rad),
             sp.reel_speed_m_s) for k, sp in enumerate(strokes, start=1)]
    for s in range(1, sets + 1):
        first = len(phases)
        for c in range(1, cycles_per_set + 1):
            phases += [frozen_record(Phase, {"name": name, "bridle": law, "end": end, "reel_speed_m_s": reel,
                                             "max_duration_s": max_duration_s, "cycle": c, "set": s,
                                             "reel_feedback": None})
                       for name, law, end, reel in made]
        phases += retraction(retraction_beta_rad, retraction_speed_m_s, retraction_length_m, retraction_end,
                             retraction_duration_s, max_duration_s, s, reel_out)
        segments.append(Segment("set", s, first, len(phases) - 1))
    return Schedule("set", tuple(phases), tuple(segments))
