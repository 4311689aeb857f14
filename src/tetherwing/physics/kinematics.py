"""Where the wing is and how fast it moves along the tether, whatever the effects on: (l', slack, r, r')."""

from .jit import inlined
from .layout import P_BOOM_LENGTH, S_RADIUS, S_RADIUS_RATE, S_REEL_SPEED, S_SLACK, SYSTEM_BOOM, Y_LENGTH
from .reel import reel_command
from .winch import commanded_speed


@inlined
def wing_motion(y, model, phase):
    """(l' [m s⁻¹], slack, r [m], r' [m s⁻¹]): the reel speed, whether the tether is slack, and the wing's
    distance from the ground station and its rate.

    The rigid boom: (0, False, l_b, 0). The tether: the drum's speed (a state where the winch has
    dynamics, else the phase's command within the speed limit); while taut r = l and r' = l', while
    slack r and r' are states of their own.
    """
    p = model.params
    slots = model.slots
    if model.kind == SYSTEM_BOOM:
        return 0.0, False, p[P_BOOM_LENGTH], 0.0
    l_dot = y[slots[S_REEL_SPEED]] if slots[S_REEL_SPEED] >= 0 else commanded_speed(reel_command(y, phase), p)
    if slots[S_SLACK] >= 0 and y[slots[S_SLACK]] > 0.5:
        return l_dot, True, y[slots[S_RADIUS]], y[slots[S_RADIUS_RATE]]
    return l_dot, False, y[Y_LENGTH], l_dot
