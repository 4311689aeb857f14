"""Tethered wing (chapters 3-4): point-mass wing on a massless straight tether.

The reel speed l' is prescribed per phase and l'' = 0 inside a phase (as in
A.3.2 line 52), so the only dynamic coordinate is theta.
"""

import math

from .jit import inlined


@inlined
def tether_angular_acceleration(theta, theta_dot, length, length_rate, fx, fy, mass):
    """theta'' = F . u_theta / (m l) - 2 l' theta' / l [rad s⁻²] (A.3.2 line 57)."""
    f_theta = math.cos(theta) * fy - math.sin(theta) * fx
    return f_theta / (mass * length) - 2.0 * length_rate * theta_dot / length


@inlined
def tether_tension(theta, theta_dot, length, fx, fy, mass, length_accel):
    """T = F . u_r + m l theta'^2 - m l'' [N] (A.3.2 line 53); T < 0 means the tether pushes."""
    f_r = math.cos(theta) * fx + math.sin(theta) * fy
    return f_r + mass * length * theta_dot * theta_dot - mass * length_accel


@inlined
def drum_power(tension, length_rate):
    """P = T l' [W] (Eq. 3.5): positive when the drum is driven (reel-out under tension)."""
    return tension * length_rate
