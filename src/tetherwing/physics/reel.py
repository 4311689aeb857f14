"""The reel speed a phase commands: its prescribed speed, plus a length feedback where the phase has one.

The feedback holds the tether on a reference length that is a function of theta (the replay's tracking
mode, ``control.replay``): over a piece from (theta_a, l_a) to (theta_b, l_b) of the optimum's path,

    l'_cmd = v + k (l_ref(theta) - l),  l_ref = l_a + (l_b - l_a) clip((theta - theta_a) / (theta_b - theta_a), 0, 1),

so that a stroke that a gust lengthens or shortens does not carry its length error into the next: on the
ideal model (l' = l'_cmd) the error e = l - l_ref obeys e' = (v - l_ref'(theta) theta') - k e, and along the
optimum's path, where l_ref'(theta) theta' is about v, it decays as e' = -k e. A kinematic reel under the
command accelerates at its time derivative, l'' = k (l_ref'(theta) theta' - l') (``reel_acceleration``), which
loads the tension (T = F_r + m l theta'^2 - m l''). With k = 0 (every phase but a tracking replay's) the command
is v itself and l'' = 0, bit for bit.
"""

from .jit import inlined
from .layout import Y_LENGTH, Y_THETA, Y_THETA_DOT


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


@inlined
def reel_acceleration(y, phase, l_dot):
    """l'' [m s⁻²] of a reel that follows ``reel_command`` exactly, at reel speed l' = ``l_dot``: 0 without a
    feedback, else k (l_ref'(theta) theta' - l'), l_ref' the reference's slope where theta lies between the
    piece's ends (0 where it is held beyond them)."""
    k = phase.reel[0]
    if k == 0.0:
        return 0.0
    a, b = phase.reel[1], phase.reel[2]
    s = (y[Y_THETA] - a) / (b - a)
    slope = (phase.reel[4] - phase.reel[3]) / (b - a) if 0.0 < s < 1.0 else 0.0
    return k * (slope * y[Y_THETA_DOT] - l_dot)
