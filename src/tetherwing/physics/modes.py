"""Mode events of the model: the tether going slack, and snapping taut again; the wing reaching the ground.

A tether that cannot push (``P_SLACK``) goes slack where the least tension along it falls to zero
(``A_TAUT_TENSION``: with a massive line the tension varies along it and is least at the drum or at the
wing): the wing then flies free (``realistic.free_motion``) while the drum follows its own control. The
slack line carries no load from the wing; its material is still hauled in or paid out along its own
length with the drum, as while taut (its inertia mu l loads the drum), but it stops turning: its
rotational kinetic energy mu l^3 theta'^2 / 6 at that instant is lost and booked (``S_LINE_LOSS``).
It snaps taut where the wing's distance from the ground station reaches the tether length again.

The snap is inelastic (docs/realistic.md says why: a 1.5 mm Dyneema line of 200 m stretches with a
period of about 0.3 s under this 1 kg wing, below the seconds of a stroke, and its damping ends the
oscillation within a few): an impulse along the line brings wing, line and drum at once onto the
motion of the taut tether. With the wing's inertia m I + m_a n n^T (added mass along the chord normal
n), the drum's M = J / r_d^2, the line (line density mu, length l) moving along itself at l'- and not
turning before, in rigid rotation after, the post-snap reel speed x and the wing's tangential speed
w = l theta' solve

    (m I + m_a n n^T)(v+ - v-) . u_r + (M + mu l)(x - l'-) = 0        (radial momentum)
    (m I + m_a n n^T)(v+ - v-) . u_theta + mu l w / 3 = 0             (angular momentum about the station / l)

with v+ = (x, w): the impulse along the tether changes the tangential velocity too unless n_r n_theta = 0.
Where the reel speed is prescribed (M infinite) x = l'- and the drum takes the impulse J_0, whose work
J_0 l' the machine converts (electricity and losses, as its power). The kinetic energy destroyed is
Carnot's, 1/2 (v+ - v-)^T (m I + m_a n n^T)(v+ - v-) + 1/2 (M + mu l)(x - l'-)^2 + mu l w^2 / 6.
The engines locate both events on the dense output, like the polar's nodes, and apply ``switch_mode``
there.

The effects' mode events that end the run (``Effect.endings``: in a vertical plane the wing reaching the
ground, its height z = h + r sin theta falling to 0, ``gravity.ground_residual``) follow the tether's two
(``terms.ending_residual``), located the same way; they have no reset: each ends the run with its outcome
(``mode_outcome``, ``ground``), through the event policy (``engines.policy``).
"""

import numpy as np

from .added_mass import chord_normal
from .jit import kernel
from .layout import (A_DRAG, A_LIFT, A_TAUT_TENSION, M_SLACKEN, M_SNAP, N_RESET_EVENTS, OUTCOME_NOT_RUN,
                     P_ADDED_MASS, P_DRUM_MASS, P_TETHER_LINE_DENSITY, P_WING_MASS,
                     S_ELECTRICAL, S_LINE_LOSS, S_RADIUS, S_RADIUS_RATE, S_REEL_SPEED, S_SLACK, S_SNAP_LOSS, S_SNAPS,
                     S_WINCH_LOSS, Y_ENERGY, Y_LENGTH, Y_THETA_DOT)
from .loads import general_kinematics
from .terms import ending_outcome, ending_residual, watches_endings
from .winch import electrical_power


@kernel
def has_modes(model):
    """Whether the model has mode events (a tether that can go slack; an effect's ending, the ground in a vertical
    plane)."""
    return model.slots[S_SLACK] >= 0 or watches_endings(model)


@kernel
def mode_outcome(k):
    """The outcome mode event k ends the run with (an effect's ending: the ground), or ``OUTCOME_NOT_RUN`` for an
    event after which the run goes on (the reset of ``switch_mode``)."""
    return ending_outcome(k)


@kernel
def mode_residual(k, y, model, aux):
    """Residual of mode event k at state y (``aux``: the right-hand side's outputs there); it fires at 0.

    Slackening: the taut tension, while taut. Snapping: l - r, while slack. An effect's ending (the ground: the
    wing's height) after them. 1 where the event cannot occur.
    """
    if k >= N_RESET_EVENTS:
        return ending_residual(k, y, model)
    slots = model.slots
    if slots[S_SLACK] < 0:
        return 1.0
    slack = y[slots[S_SLACK]] > 0.5
    if k == M_SLACKEN:
        return 1.0 if slack else aux[A_TAUT_TENSION]
    return y[Y_LENGTH] - y[slots[S_RADIUS]] if slack else 1.0


@kernel
def switch_mode(k, t, y, model, phase):
    """Apply mode event k to the state y in place (see the module docstring); an event that ends the run
    (``mode_outcome``) changes nothing."""
    if mode_outcome(k) != OUTCOME_NOT_RUN:
        return
    slots = model.slots
    p = model.params
    mu = p[P_TETHER_LINE_DENSITY]
    length = y[Y_LENGTH]
    if k == M_SLACKEN:
        _, _, l_dot, _, _, _ = general_kinematics(t, y, model, phase)
        if slots[S_LINE_LOSS] >= 0:
            w = length * y[Y_THETA_DOT]
            y[slots[S_LINE_LOSS]] += mu * length * w * w / 6.0
        y[slots[S_SLACK]] = 1.0
        y[slots[S_RADIUS]] = length
        y[slots[S_RADIUS_RATE]] = l_dot
        return
    beta, _, l_dot, _, r, r_dot = general_kinematics(t, y, model, phase)
    n_r, n_theta = chord_normal(beta)
    m = p[P_WING_MASS]
    m_a = p[P_ADDED_MASS]
    a11 = m + m_a * n_r * n_r
    a12 = m_a * n_r * n_theta
    a22 = m + m_a * n_theta * n_theta
    w_before = r * y[Y_THETA_DOT]
    line_r = mu * length
    line_t = mu * length / 3.0
    b_t = a12 * r_dot + a22 * w_before
    if slots[S_REEL_SPEED] >= 0:
        drum = p[P_DRUM_MASS]
        b_r = a11 * r_dot + a12 * w_before + (drum + line_r) * l_dot
        k11 = a11 + drum + line_r
        k22 = a22 + line_t
        det = k11 * k22 - a12 * a12
        x = (b_r * k22 - a12 * b_t) / det
        w = (k11 * b_t - a12 * b_r) / det
        drum_work = 0.5 * drum * (x * x - l_dot * l_dot)
        lost = 0.5 * (drum + line_r) * (x - l_dot) ** 2
        y[slots[S_REEL_SPEED]] = x
    else:
        x = l_dot
        w = (b_t - a12 * x) / (a22 + line_t)
        impulse = -(a11 * (x - r_dot) + a12 * (w - w_before))  # on the drum, along +l (the line's radial speed holds)
        drum_work = impulse * l_dot
        lost = 0.0
        if slots[S_ELECTRICAL] >= 0:  # the machine converts the impulse's work as it does its power
            electrical = electrical_power(drum_work, p)
            y[slots[S_ELECTRICAL]] += electrical
            y[slots[S_WINCH_LOSS]] += drum_work - electrical
    dr = x - r_dot
    dw = w - w_before
    lost += 0.5 * (a11 * dr * dr + 2.0 * a12 * dr * dw + a22 * dw * dw) + 0.5 * line_t * w * w
    y[Y_THETA_DOT] = w / length
    y[slots[S_RADIUS]] = length
    y[slots[S_RADIUS_RATE]] = x
    y[slots[S_SLACK]] = 0.0
    y[slots[S_SNAPS]] += 1.0
    y[slots[S_SNAP_LOSS]] += lost
    y[Y_ENERGY] += drum_work


@kernel
def controlled_states(y, model, n_controlled, n_controlled_taut):
    """How many leading states the error estimate sees in the current mode: while taut, r and r' equal l and l'
    and are left out, so that a slack tether that never goes slack integrates as the thesis's."""
    slots = model.slots
    if slots[S_SLACK] >= 0 and y[slots[S_SLACK]] > 0.5:
        return n_controlled
    return n_controlled_taut


SNAP_PUSH_TOL = 1e-9  # a taut tension below -this x (1 + |L| + |D|) right after a snap is a push, not rounding


@kernel
def settle_after(k, t, y, model, phase, aux):
    """After mode event k at (t, y) (``aux``: the outputs there, in the new mode): a snap whose taut tether would
    push at once goes slack again (the impulse matched the radial speeds of wing and drum; the forces part them).
    Returns whether it switched. Within rounding of 0 the tether stays taut (the next step's event decides)."""
    if k != M_SNAP or model.slots[S_SLACK] < 0:
        return False
    if aux[A_TAUT_TENSION] < -SNAP_PUSH_TOL * (1.0 + abs(aux[A_LIFT]) + abs(aux[A_DRAG])):
        switch_mode(np.int64(M_SLACKEN), t, y, model, phase)
        return True
    return False


@kernel
def settle_mode(t, y, model, phase, aux):
    """Bring the mode in line with the state at a phase's start (``aux`` at (t, y)): a taut tether whose
    tension is negative goes slack at once. Returns whether it switched."""
    if model.slots[S_SLACK] >= 0 and mode_residual(np.int64(M_SLACKEN), y, model, aux) < 0.0:
        switch_mode(np.int64(M_SLACKEN), t, y, model, phase)
        return True
    return False
