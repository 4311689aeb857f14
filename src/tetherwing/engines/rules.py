"""The rules every engine applies to a phase, compiled so both engines share them.

- the end condition residual (theta, theta' or l minus its target);
- the stall detectors: *reversed* (theta' turned against the stroke of a theta
  phase) and *at rest* (|theta'| and |theta''| below their thresholds);
- the stroke phases (``END_STROKE_UP``, ``END_STROKE_DOWN``): theta reaches its value on the stroke, or the
  stroke turns, which ends them instead of failing them; one whose stroke is over at its start (turned, or
  past its value) ends at once;
- the tether floor (l reaching ``min_length``);
- the checks at the start of a phase (already there, unreachable or passed, at rest);
- the time limit, which is the end itself of a phase that ends after a duration;
- the thesis metric's sampling grid and the trapezoidal rule.
"""

import math
from collections import namedtuple

import numpy as np

from ..physics import angle_of_attack_at, fold_angle
from ..physics.polar import segment_of
from ..physics.jit import allocating, kernel
from ..physics.layout import (END_DURATION, END_LENGTH, END_LENGTH_OR_PASSED, END_STROKE_DOWN, END_STROKE_UP,
                              END_THETA, END_THETA_DOT,
                              OUTCOME_AT_REST, OUTCOME_TIME_LIMIT,
                              OUTCOME_COMPLETED, OUTCOME_NON_FINITE, OUTCOME_NOT_RUN, OUTCOME_REVERSED,
                              OUTCOME_TETHER_LENGTH, OUTCOME_UNREACHABLE, SYSTEM_TETHER, Y_LENGTH, Y_THETA,
                              Y_THETA_DOT)

Watch = namedtuple("Watch", (
    "end_kind",         # END_* of the phase's end condition
    "end_value",        # its target [rad, rad s-1 or m]
    "sign",             # stroke direction of a theta phase (+1 / -1; 0 for others)
    "reversal",         # watch theta' turning against the stroke (theta phases)
    "rest",             # watch the wing coming to rest (theta and theta' phases)
    "floor",            # watch the tether floor (reeling in)
    "rest_theta_dot",   # rest thresholds [rad s-1] ...
    "rest_theta_ddot",  # ... [rad s-2]
    "min_length",       # the tether floor [m]
))


@kernel
def is_stroke(end_kind):
    """The phase ends where theta reaches its value on a stroke, or where the stroke turns."""
    return end_kind == END_STROKE_UP or end_kind == END_STROKE_DOWN


@kernel
def stroke_sign(end_kind):
    """+1 for a stroke towards larger theta, -1 towards smaller (stroke phases only)."""
    return 1.0 if end_kind == END_STROKE_UP else -1.0


TURN_TOL = 1e-9  # rad s-1: |theta'| below this at a phase's start is a turn located (its sign is theta'')


@kernel
def stroke_over(end_kind, end_value, theta, theta_dot, theta_ddot):
    """Whether a stroke phase has nothing left at its start: the wing is past its value, or no longer moves with
    the stroke (theta' against it; at a turn just located, theta' ~ 0, theta'' against it). A wing at rest (theta'
    and theta'' both 0) is left to the rest rule, which fails the phase."""
    s = stroke_sign(end_kind)
    if s * (end_value - theta) <= 0.0:
        return True
    if abs(theta_dot) <= TURN_TOL:
        return s * theta_ddot < 0.0
    return s * theta_dot < 0.0


@kernel
def reversal_outcome(end_kind):
    """The verdict where theta' turns against the stroke: the stroke phase's end, any other phase's stall."""
    return OUTCOME_COMPLETED if is_stroke(end_kind) else OUTCOME_REVERSED


@kernel
def end_residual(end_kind, end_value, theta, theta_dot, length):
    """Signed distance to the end condition; the phase ends where it crosses zero."""
    if end_kind == END_THETA or is_stroke(end_kind):
        return theta - end_value
    if end_kind == END_THETA_DOT:
        return theta_dot - end_value
    if end_kind == END_DURATION:
        return 1.0  # never crosses: the phase ends on its time limit (``time_limit``)
    return length - end_value


@kernel
def rest_residual(theta_dot, theta_ddot, rest_theta_dot, rest_theta_ddot):
    """Negative when the wing is at rest: max(|theta'|/w_r, |theta''|/a_r) - 1."""
    return max(abs(theta_dot) / rest_theta_dot, abs(theta_ddot) / rest_theta_ddot) - 1.0


@kernel
def watches_rest(end_kind):
    """Length and duration phases end at a known time whatever the wing does, so only theta and theta' phases
    stall."""
    return end_kind == END_THETA or end_kind == END_THETA_DOT or is_stroke(end_kind)


@kernel
def is_length(end_kind):
    """The phase ends on the tether's length (``END_LENGTH`` or ``END_LENGTH_OR_PASSED``)."""
    return end_kind == END_LENGTH or end_kind == END_LENGTH_OR_PASSED


@kernel
def time_limit(t_start, end_kind, end_value, max_duration):
    """The time [s] at which a phase that starts at ``t_start`` stops: its time limit, or the end of its duration
    where it ends after one (whichever comes first)."""
    if end_kind == END_DURATION:
        return t_start + min(end_value, max_duration)
    return t_start + max_duration


@kernel
def limit_outcome(end_kind, end_value, max_duration):
    """The outcome of a phase that reached its stop time (``time_limit``): completed where that is the end of its
    duration, else ``time_limit``."""
    if end_kind == END_DURATION and end_value <= max_duration:
        return OUTCOME_COMPLETED
    return OUTCOME_TIME_LIMIT


@kernel
def watches_length(system, reel_speed):
    """The tether floor matters only while reeling in."""
    return system == SYSTEM_TETHER and reel_speed < 0.0


@kernel
def start_check(system, end_kind, end_value, reel_speed, theta, theta_dot, length, theta_ddot,
                min_length, rest_theta_dot, rest_theta_ddot):
    """Verdict at the start of a phase, before integrating.

    Returns
    -------
    (int, float)
        ``OUTCOME_NOT_RUN`` to integrate (else the outcome reached at once: a non-finite state or
        theta'' is ``OUTCOME_NON_FINITE``), and the
        stroke sign of a theta phase (+1 towards larger theta, -1 otherwise, 0 for others).
    """
    if not (math.isfinite(theta) and math.isfinite(theta_dot) and math.isfinite(length) and math.isfinite(theta_ddot)):
        return OUTCOME_NON_FINITE, 0.0
    r = end_residual(end_kind, end_value, theta, theta_dot, length)
    if r == 0.0:
        return OUTCOME_COMPLETED, 0.0
    sign = 0.0
    if end_kind == END_THETA:
        sign = 1.0 if end_value > theta else -1.0
    if is_stroke(end_kind):
        sign = stroke_sign(end_kind)
        if stroke_over(end_kind, end_value, theta, theta_dot, theta_ddot):
            return OUTCOME_COMPLETED, sign
    if is_length(end_kind):
        if reel_speed == 0.0 or (reel_speed > 0.0) != (end_value > length):
            # moving away from its length: unreachable, or nothing to reel where a passed length ends the phase
            return (OUTCOME_COMPLETED if end_kind == END_LENGTH_OR_PASSED and reel_speed != 0.0
                    else OUTCOME_UNREACHABLE), sign
    if system == SYSTEM_TETHER and length <= min_length:
        return OUTCOME_TETHER_LENGTH, sign
    if watches_rest(end_kind) and rest_residual(theta_dot, theta_ddot, rest_theta_dot, rest_theta_ddot) <= 0.0:
        return OUTCOME_AT_REST, sign
    return OUTCOME_NOT_RUN, sign


@kernel
def watch_for(system, end_kind, end_value, reel_speed, sign, rest_theta_dot, rest_theta_ddot, min_length):
    """The rules that apply to a phase (see ``Watch``)."""
    return Watch(end_kind, end_value, sign, end_kind == END_THETA or is_stroke(end_kind), watches_rest(end_kind),
                 watches_length(system, reel_speed), rest_theta_dot, rest_theta_ddot, min_length)


@kernel
def end_residual_at(watch, y):
    """``end_residual`` of the phase at state y."""
    return end_residual(watch.end_kind, watch.end_value, y[Y_THETA], y[Y_THETA_DOT], y[Y_LENGTH])


@kernel
def reversal_residual(watch, y):
    """Positive while theta' runs with the stroke; the stroke stalled (reversed) where it crosses 0."""
    return watch.sign * y[Y_THETA_DOT]


@kernel
def rest_residual_at(watch, y, theta_ddot):
    """``rest_residual`` at state y with theta'' = ``theta_ddot`` [rad s-2]."""
    return rest_residual(y[Y_THETA_DOT], theta_ddot, watch.rest_theta_dot, watch.rest_theta_ddot)


@kernel
def floor_residual(watch, y):
    """Tether length above the floor [m]."""
    return y[Y_LENGTH] - watch.min_length


@kernel
def end_crossed(r0, r1):
    """The end condition was reached between residuals r0 and r1: r1 on the target or beyond it."""
    return r1 == 0.0 or (r0 > 0.0 and r1 < 0.0) or (r0 < 0.0 and r1 > 0.0)


@kernel
def detector_crossed(r0, r1):
    """A stall detector or the floor fired: its residual went from >= 0 to <= 0 (and was not 0 all along)."""
    return r0 >= 0.0 and r1 <= 0.0 and not (r0 == 0.0 and r1 == 0.0)


@kernel
def rule_before_edge(watch, end0, end1, rev0, rev1, floor0, floor1):
    """Outcome of a rule that fired at (almost) the instant a polar-piece edge was crossed, or OUTCOME_NOT_RUN.

    An engine that stops at a piece edge asks this first, with the end condition, reversal
    and floor residuals at the piece's start (…0) and at the edge (…1): once past the edge,
    the next piece would start beyond the rule's crossing and never see it.
    """
    if end_crossed(end0, end1):
        return OUTCOME_COMPLETED
    if watch.reversal and detector_crossed(rev0, rev1):
        return reversal_outcome(watch.end_kind)
    if watch.floor and detector_crossed(floor0, floor1):
        return OUTCOME_TETHER_LENGTH
    return OUTCOME_NOT_RUN


@allocating
def thesis_grid(t_start, t_end, t_final, n):
    """Appendix A's output times of one phase: linspace(t_start, t_final, n) before t_end, then t_end."""
    if t_start < t_final and n >= 2:
        h = (t_final - t_start) / (n - 1)
        k = int(math.floor((t_end - t_start) / h)) + 1
        if k > n:
            k = n
        # linspace(t_start, t_final, n)[:k] keeps the points strictly before t_end
        while k > 0 and t_start + (k - 1) * h >= t_end:
            k -= 1
        if k < 1:
            k = 1
        out = np.empty(k + 1)
        for i in range(k):
            out[i] = t_start + i * h
        out[k] = t_end
        return out
    out = np.empty(2)
    out[0] = t_start
    out[1] = t_end
    return out


@kernel
def trapezoid(t, y):
    """Trapezoidal rule (MATLAB trapz)."""
    s = 0.0
    for i in range(t.shape[0] - 1):
        s += 0.5 * (t[i + 1] - t[i]) * (y[i] + y[i + 1])
    return s


# --- kinks of the right-hand side ---------------------------------------------------------
# The polar is piecewise linear in alpha, so with a fixed bridle angle the right-hand side is
# smooth between polar nodes and only continuous across them; a step across such a kink costs
# a high-order method its order. With ``split_kinks`` the engines integrate each smooth piece
# with that segment's formula (extended past its nodes, physics.polar.interp_segment), stop
# where alpha leaves the segment (located like an end condition on the dense output, which is
# exact for the smooth extension) and continue on the next segment.
# Whether a law's phases are split is the law's own declaration (``control.bridle``, ``splits``),
# carried by the phase record: the torque-maximising law's are not (it parks alpha on a polar
# node, and the table's interpolation error makes alpha graze the node inside every cell).

@kernel
def splits(phase, split_kinks):
    """Whether the phase is integrated piece by piece: kinks split, and the phase's law allows it."""
    return split_kinks and phase.split


@kernel
def current_segment(t, y, model, phase):
    """Polar segment of the smooth piece holding the state (y at time t)."""
    return segment_of(angle_of_attack_at(t, y, model, phase), model.nodes)[0]


@kernel
def segment_edges(t, y, model, phase, seg):
    """(alpha above the segment's lower node, below its upper node) [rad]; the piece ends where one is 0.

    The two edges are watched apart: the one just crossed starts at 0 and grows, the other
    starts positive, so a segment crossed within a single step is still seen.
    """
    return edges_of(angle_of_attack_at(t, y, model, phase), model.nodes, seg)


@kernel
def edges_of(alpha, nodes, seg):
    """``segment_edges`` for a known alpha [rad]."""
    return fold_angle(alpha - nodes[seg]), fold_angle(nodes[seg + 1] - alpha)


EDGE_TOL = 1e-12  # rad: alpha this close to a node is on it (the edges are located to this)


@kernel
def hidden_dip(g0, d0, g1, d1, h):
    """Where a piece-edge residual positive at both ends of a step may dip below zero inside it.

    alpha can pass a polar node and come back within one step: the edge residual g is then
    positive at both ends and the crossing is invisible to a sign test. The cubic Hermite
    interpolant of g from its values g0, g1 and rates d0, d1 [rad s⁻¹] at the ends of a step of
    h [s] shows such a dip; where its minimum inside the step comes below half the smaller end
    value, the engine searches the dense output for the true minimum.

    Returns
    -------
    float
        The Hermite minimum's fraction of the step in (0, 1) where a search is due, else -1.
    """
    c = h * d0
    a = 2.0 * (g0 - g1) + h * (d0 + d1)
    b = 3.0 * (g1 - g0) - h * (2.0 * d0 + d1)
    # H(s) = a s^3 + b s^2 + c s + g0; its minima in (0, 1) are roots of 3 a s^2 + 2 b s + c with H'' > 0
    best_s = -1.0
    best = math.inf
    if a == 0.0:
        roots = (-c / (2.0 * b) if b != 0.0 else -1.0, -1.0)
    else:
        disc = b * b - 3.0 * a * c
        if disc < 0.0:
            return -1.0
        q = -(b + math.copysign(math.sqrt(disc), b))
        roots = (q / (3.0 * a), c / q if q != 0.0 else -1.0)
    for s in roots:
        if 0.0 < s < 1.0 and 6.0 * a * s + 2.0 * b > 0.0:
            v = g0 + s * (c + s * (b + s * a))
            if v < best:
                best, best_s = v, s
    if best_s > 0.0 and best < 0.5 * min(g0, g1):
        return best_s
    return -1.0


@kernel
def enters(edge, alpha_rate):
    """Whether alpha, on a node it just reached through ``edge`` (0: the lower, 1: the upper),
    moves on into the next segment (True) or already back into its own (False: a touch)."""
    return alpha_rate < 0.0 if edge == 0 else alpha_rate > 0.0


@kernel
def next_segment(seg, edge, n_segments):
    """Segment after leaving ``seg`` through edge 0 (down) or 1 (up); the polar wraps round."""
    return (seg - 1) % n_segments if edge == 0 else (seg + 1) % n_segments
