"""The replay schedule: tabulated controls run piece by piece, each piece a phase that ends at its knot.

A replay table (written by ``tetherwing optimal-control --replay``, ``ocp.replay``) cuts one period of a
periodic motion into pieces at knots: ``time_s`` (from the period's start) and ``theta_rad`` at every knot,
and per piece the bridle angle command ``beta_rad`` and the reel speed command ``reel_speed_m_s`` held through
it. The replay is indexed by theta, as the thesis's switching is: a piece ends where theta reaches the piece's
end knot (an event both engines locate), so that a replay that runs a little early or late resynchronises
at every knot instead of drifting in time. A knot where theta turns (an extremum of the knots' theta: the
stroke's end) cannot be an angle to reach, since a replay that turns a little short of it would never
get there: the piece before it ends where theta' = 0 instead. ``time_s`` is not read by the run; it is
the table's own clock, against which the replay's drift is measured (``ocp.replay``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional, Tuple

import numpy as np

from .bridle import AlphaTrackingBridle, FixedBridle
from .end_conditions import StrokeReaches, ThetaDotReaches, ThetaReaches
from .phases import DEFAULT_MAX_DURATION_S, LengthFeedback, Phase
from .schedules import Schedule, Segment, reel_label


@dataclass(frozen=True)
class ReplayTable:
    """One period of tabulated controls.

    Parameters
    ----------
    time_s : tuple of float
        Knot times from the period's start, 0 first, increasing; the last is the period [s] (n + 1 knots).
    theta_rad : tuple of float
        theta at every knot [rad]; the last equals the first (the period is closed).
    theta_dot_rad_s : tuple of float
        theta' at every knot [rad s⁻¹]; the last equals the first.
    beta_rad : tuple of float
        Bridle angle command of each of the n pieces [rad].
    reel_speed_m_s : tuple of float
        Reel speed command of each piece [m s⁻¹].
    alpha_rad : tuple of float, optional
        The angle of attack of each piece [rad], for the tracking mode (``replay_schedule(..., tracking=True)``).
    length_m : tuple of float, optional
        The tether length at every knot [m], the reference of a length feedback (``replay_schedule(...,
        length_gain_per_s=k)``).
    """

    time_s: Tuple[float, ...]
    theta_rad: Tuple[float, ...]
    theta_dot_rad_s: Tuple[float, ...]
    beta_rad: Tuple[float, ...]
    reel_speed_m_s: Tuple[float, ...]
    alpha_rad: Optional[Tuple[float, ...]] = None
    length_m: Optional[Tuple[float, ...]] = None

    @property
    def pieces(self):
        return len(self.beta_rad)

    @property
    def period_s(self):
        return float(self.time_s[-1])

    def turns(self):
        """Boolean per knot 1..n: theta turns there."""
        return turning_knots(self.theta_rad)

    def rate_knots(self):
        """Boolean per knot 1..n: the piece ending there ends where theta' reaches the knot's (``sync_on_rate``)."""
        return sync_on_rate(self.time_s, self.theta_rad, self.theta_dot_rad_s)


EXIT_PIECES = 4  # theta knots after a stretch synchronised on theta' that are merged over (replay_schedule)
RATE_MARGIN = 0  # knots a stretch synchronised on theta' is widened by, on each side


def sync_on_rate(time_s, theta, theta_dot):
    """Which knots 1..n a piece reaches by theta' rather than by theta.

    A replay a little off the table reaches a knot early or late. Synchronised on theta, a state error
    delta theta ~ e A_theta (A_theta: half the table's range of theta) shifts the knot in time by
    e A_theta / |theta'|; on theta', a delta theta' ~ e A_w (A_w: the table's largest |theta'|) by e A_w / |theta''|.
    A knot syncs on whichever shifts less: on theta' where A_w |theta'| < A_theta |theta''| (near the stroke's
    ends, where theta' passes through 0 and theta hardly moves), provided theta' runs monotonically into the knot
    and out of it (else it could reach the value twice, or never). A turning knot (theta' = 0) always syncs on
    theta'. theta'' at a knot is the slope of theta' between its neighbours in time.
    """
    t, th, w = (np.asarray(v, dtype=float) for v in (time_s, theta, theta_dot))
    n = th.size - 1
    period = t[-1]
    a_theta = 0.5 * (th.max() - th.min())
    a_w = float(np.max(np.abs(w)))
    ext_t = np.concatenate([[t[n - 1] - period], t, [t[1] + period]])  # knot k is index k + 1 here
    ext_w = np.concatenate([[w[n - 1]], w, [w[1]]])
    k = np.arange(1, n + 1) + 1
    w_ddot = (ext_w[k + 1] - ext_w[k - 1]) / (ext_t[k + 1] - ext_t[k - 1])
    into, out = ext_w[k] - ext_w[k - 1], ext_w[k + 1] - ext_w[k]
    monotone = into * out > 0.0
    rate = (monotone & (a_w * np.abs(w[1:]) < a_theta * np.abs(w_ddot))) | turning_knots(th)
    # widen each stretch synchronised on theta' by RATE_MARGIN knots on both sides where theta' is monotone, so
    # that the replay meets its first theta knot after the stretch with a margin (it may run ahead by a piece)
    for _ in range(RATE_MARGIN):
        grown = rate | np.roll(rate, 1) | np.roll(rate, -1)
        rate = grown & (monotone | rate)
    return rate


def turning_knots(theta):
    """Which knots 1..n of a closed table of theta (n + 1 values, the last the first again) are turning points.

    Knot k turns where theta rises into it and falls out of it, or the reverse; the last knot's successor is the
    second (the next period). Returns a boolean array of n entries, for knots 1..n.
    """
    th = np.asarray(theta, dtype=float)
    before = th[1:] - th[:-1]                          # into knot k = 1..n
    after = np.append(th[2:] - th[1:-1], th[1] - th[0])  # out of knot k (knot n continues as knot 0)
    return before * after < 0.0


RESYNC = ("knots", "strokes")  # how a replay's pieces end (replay_schedule)


def replay_schedule(table: ReplayTable, periods: int, max_duration_s=DEFAULT_MAX_DURATION_S, tracking=False,
                    resync="knots", length_gain_per_s=0.0):
    """The phases of ``periods`` periods of ``table``; each period is one ``cycle`` segment.

    ``resync`` says how a piece ends. ``knots`` (below): at its knot in theta, or in theta' near the stroke's
    ends; a wing that a gust makes miss a knot fails there. ``strokes``: at its knot in theta on the table's
    stroke, or where the stroke turns, whichever comes first (``StrokeReaches``); the piece before a turning knot
    ends where the stroke turns. A stroke that turns early passes over its remaining pieces, and one that runs
    ahead over the knots it has passed; the next stroke starts at the turn: the only events a replay must meet
    are the turns, which an oscillating wing always reaches.

    ``length_gain_per_s`` k > 0: each piece's reel speed gets a feedback of the tether length on the table's,
    l'_cmd = v_k + k (l_ref(theta) - l), l_ref linear in theta between the piece's end knots' ``length_m``
    (``LengthFeedback``, ``physics.reel``; a piece next to a turn holds their mean): a stroke that a gust lengthens
    or shortens does not carry its length error into the next period. 0: the table's reel speeds as they are.

    ``tracking``: each piece holds its angle of attack ``alpha_rad`` by the alpha-tracking law (beta = alpha +
    gamma from the measured inflow angle: a feedback on beta that holds the optimum's alpha where a gust turns
    the apparent wind) instead of its bridle angle (open loop).

    Piece k holds its controls until theta reaches knot k + 1, or theta' its value where that knot syncs on the
    rate (``sync_on_rate``; theta' = 0 at a turn). After a stretch synchronised on theta', a replay that runs a
    little ahead could already be past the next theta knot, and would then never reach it: the first
    ``EXIT_PIECES`` theta knots after such a stretch are not ends, their pieces are merged into the piece that
    ends at the next one (each control its mean over them, weighted by the table's durations).
    """
    if resync not in RESYNC:
        raise ValueError(f"resync: expected one of {', '.join(RESYNC)}")
    strokes = resync == "strokes"
    on_rate, turns = table.rate_knots(), table.turns()
    if strokes:
        on_rate = np.zeros_like(on_rate)
    t = np.asarray(table.time_s, dtype=float)
    th = np.asarray(table.theta_rad, dtype=float)
    ends = []  # (last piece index, first piece index) of each phase
    first, since_rate = 0, EXIT_PIECES
    for k in range(table.pieces):
        if strokes or on_rate[k]:
            since_rate = 0
        else:
            since_rate += 1
            if since_rate <= EXIT_PIECES and k + 1 < table.pieces:
                continue  # merged into the next piece
        ends.append((first, k))
        first = k + 1
    phases, segments = [], []
    for p in range(1, periods + 1):
        start = len(phases)
        for a, b in ends:
            w = np.diff(t[a:b + 2])
            beta = float(np.dot(w, table.beta_rad[a:b + 1]) / w.sum())
            law = FixedBridle(beta)
            if tracking:
                law = AlphaTrackingBridle(float(np.dot(w, table.alpha_rad[a:b + 1]) / w.sum()))
            speed = float(np.dot(w, table.reel_speed_m_s[a:b + 1]) / w.sum())
            if strokes:
                direction = 1 if th[b + 1] > th[b] else -1
                end = StrokeReaches(None if turns[b] else float(th[b + 1]), direction)
            elif on_rate[b]:
                end = ThetaDotReaches(0.0 if turns[b] else float(table.theta_dot_rad_s[b + 1]))
            else:
                end = ThetaReaches(float(table.theta_rad[b + 1]))
            feedback = None
            if length_gain_per_s > 0.0:
                l_a, l_b = table.length_m[a], table.length_m[b + 1]
                if turns[b] or (a > 0 and turns[a - 1]):
                    # next to a turn theta hardly moves: a reference linear in theta would be steep there (l'' of
                    # the command spikes), so the piece holds its knots' mean length
                    l_a = l_b = 0.5 * (l_a + l_b)
                feedback = LengthFeedback(length_gain_per_s, th[a], th[b + 1], l_a, l_b)
            label = f"piece {a + 1}" if a == b else f"pieces {a + 1}-{b + 1}"
            phases.append(Phase(f"{label} ({reel_label(speed)})", law, end, speed, max_duration_s, cycle=p,
                                reel_feedback=feedback))
        segments.append(Segment("cycle", p, start, len(phases) - 1))
    return Schedule("replay", tuple(phases), tuple(segments))
