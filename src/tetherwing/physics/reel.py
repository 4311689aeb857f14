"""The reel speed a phase commands: its prescribed speed, plus a length feedback where the phase has one.

The feedback holds the tether on a reference length that is a function of theta (the replay's tracking
mode, ``control.replay``): over a piece from (theta_a, l_a) to (theta_b, l_b) of the optimum's path,

    l'_cmd = v + k (l_ref(theta) - l),  l_ref = l_a + (l_b - l_a) clip((theta - theta_a) / (theta_b - theta_a), 0, 1),

so that a stroke that a gust lengthens or shortens does not carry its length error into the next: on the
ideal model (l' = l'_cmd) the error e = l - l_ref of a piece at a fixed theta decays as e' = -k e. With
k = 0 (every phase but a tracking replay's) the command is v itself, bit for bit.
"""

from .jit import inlined
from .layout import Y_LENGTH, Y_THETA


@inlined
def reel_command(y, phase):
    """The phase's reel speed command at state y [m s⁻¹] (``phase.reel``: gain, theta_a, theta_b, l_a, l_b)."""
    k = phase.reel[0]
    if k == 0.0:
        return phase.reel_speed
    a, b = phase.reel[1], phase.reel[2]
    s = (y[Y_THETA] - a) / (b - a)
    s = min(max(s, 0.0), 1.0)
    return phase.reel_speed + k * (phase.reel[3] + (phase.reel[4] - phase.reel[3]) * s - y[Y_LENGTH])
