"""The event policy of a phase, once for both engines: where a piece of the integration ends and what happens there.

An engine integrates a phase piece by piece; between its steps it watches the residuals of
``rules`` (end condition, stall detectors, tether floor; slots ``R_END`` .. ``R_FLOOR``), the two
edges of the polar piece it integrates (``R_EDGE``, ``R_EDGE + 1``) and the model's mode events
(``R_MODE`` ..). What it does with them is decided here, by compiled functions that the compiled
engine inlines and the scipy engine calls:

- ``begin_phase``: the mode settled at the phase's start (a taut tether that pushes goes slack),
  the start's verdict (``rules.start_check``), the rules that apply (``rules.watch_for``), whether
  the phase is integrated piece by piece (the law's ``split`` flag) and the first piece;
- ``classify``: what a residual did over a step (nothing, a crossing to locate, a step that ended
  on a node, a dip inside the step to search for);
- ``rule_outcome``: the verdict of a rule's slot; ``hit_outcome``: whether the event an engine located
  ends the phase, and with which verdict (a rule; a mode event that ends the run, the ground);
- ``after_edge``: at a piece's edge, whether alpha enters the next segment or touched the node and
  goes back, and which residual starts the new piece at 0; ``is_bounce`` and ``unsplit_end``: zero-
  length pieces in a row mean the dynamics pin alpha on the node, and the engine steps across it
  unsplit for a few steps;
- ``apply_mode``: a mode event's reset, and a snap into a push slackening at once;
- ``cross_knot``: the wind's next formula at its knot, and the mode it may change.

Each engine keeps only what is its own: its steps, its dense output, locating a crossing on it.
"""

import numpy as np

from ..physics import PhaseSpec, mode_outcome, mode_residual, rhs_at, settle_after, settle_mode, switch_mode
from ..physics.jit import kernel
from ..physics.laws import known_law
from ..physics.layout import (N_MODE_EVENTS, OUTCOME_AT_REST, OUTCOME_COMPLETED, OUTCOME_NOT_RUN,
                              OUTCOME_TETHER_LENGTH, OUTCOME_UNKNOWN_LAW, P_MIN_LENGTH, Y_LENGTH, Y_THETA, Y_THETA_DOT)
from .rules import (EDGE_TOL, current_segment, detector_crossed, end_crossed, enters, hidden_dip, next_segment,
                    reversal_outcome, splits, start_check, watch_for)

# residual slots: end condition, reversal, rest, tether floor, the two edges of the polar piece, the model's mode
# events (physics.modes); the tension is watched apart (for its sign changes), in R_TENSION
R_END, R_REV, R_REST, R_FLOOR, R_EDGE = 0, 1, 2, 3, 4
R_MODE = 6
N_RES = R_MODE + N_MODE_EVENTS
R_TENSION = N_RES

# what a residual did over a step (classify)
EV_NONE = 0      # nothing to do
EV_LOCATE = 1    # it crossed: locate the crossing on the dense output
EV_ON_NODE = 2   # a piece edge reached its node at the step's end (within EDGE_TOL): the next step starts on it
EV_DIP = 3       # a piece edge may have dipped through its node inside the step: search the dense output

UNSPLIT_STEPS = 4.0  # an unsplit stretch across a node that pins alpha lasts this many of the last step
BOUNCE = 1e-12       # a piece shorter than this (relative to t, at least 1 s) is a bounce off its node


@kernel
def rule_outcome(slot, end_kind):
    """The verdict of a rule's residual slot (R_END .. R_FLOOR) in a phase that ends by ``end_kind``."""
    if slot == R_END:
        return OUTCOME_COMPLETED
    if slot == R_REV:
        return reversal_outcome(end_kind)  # a stroke phase ends where its stroke turns
    if slot == R_REST:
        return OUTCOME_AT_REST
    return OUTCOME_TETHER_LENGTH


@kernel
def hit_outcome(hit, end_kind):
    """The verdict the event in slot ``hit`` ends the phase with: a rule's (R_END .. R_FLOOR), a mode event's that
    ends the run (``physics.modes.mode_outcome``: the ground); ``OUTCOME_NOT_RUN`` where the phase goes on (no
    event, a piece edge, a mode event with a reset)."""
    if hit < 0:
        return OUTCOME_NOT_RUN
    if hit < R_EDGE:
        return rule_outcome(hit, end_kind)
    if hit >= R_MODE:
        return mode_outcome(hit - R_MODE)
    return OUTCOME_NOT_RUN


@kernel
def start_outcome(y, model, aux):
    """The verdict of a mode event that ends the run and has happened already at a phase's start (the wing on or
    under the ground), else ``OUTCOME_NOT_RUN``."""
    for k in range(N_MODE_EVENTS):
        verdict = mode_outcome(k)
        if verdict != OUTCOME_NOT_RUN and mode_residual(k, y, model, aux) <= 0.0:
            return verdict
    return OUTCOME_NOT_RUN


@kernel
def watched(k, reversal, rest, floor, split, modes):
    """Whether residual slot ``k`` is watched in this phase (and piece): the rules ``watch.reversal``, ``.rest``,
    ``.floor`` that apply (``rules.Watch``), ``split``: the piece's edges, ``modes``: the model's mode events."""
    if k == R_REV:
        return reversal
    if k == R_REST:
        return rest
    if k == R_FLOOR:
        return floor
    if k >= R_MODE:
        return modes
    if k >= R_EDGE:
        return split
    return True


@kernel
def triggered(k, r0, r1):
    """Residual k fired between r0 (step start) and r1 (step end)."""
    if k == R_END:
        return end_crossed(r0, r1)
    return detector_crossed(r0, r1)


@kernel
def classify(k, r0, r1, rate0, rate1, h, reversal, rest, floor, split, modes):
    """What residual slot k did over a step of h [s] from r0 to r1 (``EV_*``); ``rate0``, ``rate1``: d alpha/dt at
    the step's ends [rad s⁻¹], for the piece edges (the lower edge's residual grows with alpha, the upper's falls);
    the flags as for ``watched`` (plain values, so that the scipy engine calls it cheaply)."""
    if not watched(k, reversal, rest, floor, split, modes):
        return EV_NONE
    fired = triggered(k, r0, r1)
    edge = k >= R_EDGE and k < R_MODE
    if edge and fired and r1 >= -EDGE_TOL:
        return EV_ON_NODE
    if not fired and edge and r0 > 0.0 and r1 > 0.0:
        d0, d1 = (rate0, rate1) if k == R_EDGE else (-rate0, -rate1)
        return EV_DIP if hidden_dip(r0, d0, r1, d1, h) >= 0.0 else EV_NONE
    return EV_LOCATE if fired else EV_NONE


@kernel
def is_bounce(piece_length, t):
    """A piece this short [s] at time t [s] is a bounce off its node (zero-length pieces in a row pin alpha)."""
    return piece_length <= BOUNCE * max(1.0, abs(t))


@kernel
def after_edge(edge, seg, n_segments, rate):
    """At the edge ``edge`` (0: lower, 1: upper) of segment ``seg`` reached with d alpha/dt = ``rate`` [rad s⁻¹]:
    (the segment to go on in, the residual slot that starts the new piece at 0). alpha moves on into the next
    segment (and the new piece starts on its opposite edge), or touched the node and moves back (it stays, on the
    edge it touched: no zero-length piece is taken)."""
    if enters(edge, rate):
        return next_segment(seg, edge, n_segments), R_EDGE + (edge ^ 1)
    return seg, R_EDGE + edge


@kernel
def unsplit_end(t, t_limit, last_step):
    """Where the unsplit stretch across a node that pins alpha ends [s]."""
    return min(t_limit, t + UNSPLIT_STEPS * last_step)


@kernel
def begin_phase(t, y, model, phase, end_kind, end_value, opts, dydt, aux):
    """The start of a phase at (t, y): the mode settled (``y`` changed in place), dy/dt and the outputs there in
    ``dydt`` and ``aux``, and (verdict, stroke sign, right-hand-side evaluations): ``OUTCOME_NOT_RUN`` to integrate,
    else the outcome reached at once (``rules.start_check``)."""
    rhs_at(t, y, model, phase, np.int64(-1), dydt, aux)
    n_rhs = 1
    if not known_law(phase.law):
        return OUTCOME_UNKNOWN_LAW, 1.0, n_rhs
    ended = start_outcome(y, model, aux)
    if ended != OUTCOME_NOT_RUN:
        return ended, 1.0, n_rhs
    if settle_mode(t, y, model, phase, aux):  # e.g. a taut tether whose tension is negative goes slack
        rhs_at(t, y, model, phase, np.int64(-1), dydt, aux)
        n_rhs += 1
    verdict, sign = start_check(model.kind, end_kind, end_value, phase.reel_speed, y[Y_THETA], y[Y_THETA_DOT],
                                y[Y_LENGTH], dydt[Y_THETA_DOT], model.params[P_MIN_LENGTH], opts.rest_theta_dot,
                                opts.rest_theta_ddot)
    return verdict, sign, n_rhs


@kernel
def phase_rules(t, y, model, phase, end_kind, end_value, sign, opts):
    """(the rules that apply, whether the phase is integrated piece by piece, the first piece's segment or -1)."""
    # a length feedback may reel in whatever the phase's own speed: the floor is watched
    reeling = -1.0 if phase.reel[0] != 0.0 else phase.reel_speed
    watch = watch_for(model.kind, end_kind, end_value, reeling, sign, opts.rest_theta_dot,
                      opts.rest_theta_ddot, model.params[P_MIN_LENGTH])
    split = splits(phase, opts.split_kinks)
    return watch, split, current_segment(t, y, model, phase) if split else -1


@kernel
def apply_mode(k, t, y, model, phase, split, dydt, aux):
    """Mode event k at (t, y): its reset (``physics.modes.switch_mode``), y changed in place; a snap after which the
    taut tether would push slackens at once (``settle_after``). dy/dt and the outputs there in ``dydt``, ``aux``;
    returns (the segment of the piece that starts here or -1, right-hand-side evaluations): alpha may jump."""
    switch_mode(k, t, y, model, phase)
    seg = current_segment(t, y, model, phase) if split else -1
    rhs_at(t, y, model, phase, seg, dydt, aux)
    n_rhs = 1
    if settle_after(k, t, y, model, phase, aux):
        seg = current_segment(t, y, model, phase) if split else -1
        rhs_at(t, y, model, phase, seg, dydt, aux)
        n_rhs += 1
    return seg, n_rhs


@kernel
def cross_knot(t, y, model, phase, dydt, aux):
    """At a knot of the wind at t: the phase record with the wind's next row (from here on), and whether the mode
    changed (a step of the wind makes alpha and the tension jump: a taut tether may go slack; y changed in place).
    dy/dt and the outputs at (t, y) in ``dydt``, ``aux``."""
    phase = PhaseSpec(phase.law, phase.law_params, phase.reel_speed, phase.wind + 1, phase.split, phase.reel)
    rhs_at(t, y, model, phase, np.int64(-1), dydt, aux)
    return phase, settle_mode(t, y, model, phase, aux)
