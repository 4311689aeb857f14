"""Gravity in a vertical plane of motion: the weights of the wing, the tether's line and the boom, and the height.

In a vertical plane (``P_VERTICAL``) the x axis runs downwind along the ground and z upwards; theta
is the elevation of the tether (boom) from the downwind ground, and the wing at r u_r is at the
height z = h + r sin theta above the ground (h: the ground station's height, ``P_STATION_HEIGHT``).
Gravity is g along -z. docs/realistic.md ("Gravity in a vertical plane") derives:

- the wing's weight -m g e_z: F_r += -m g sin theta, F_theta += -m g cos theta (the added mass is
  fluid that the wing carries along, not matter the wing holds up: it has no weight);
- the straight taut line of line density mu: its weight's moment about the ground station,
  int_0^l s u_r x (-mu g e_z) ds = -mu g l^2 cos(theta) / 2, and its component along the line,
  which the drum end carries less than the wing end: T_0 = T_l + ... - mu g l sin theta;
- the rigid boom (a uniform rod of mass m_b): the moment -m_b g (l_b / 2) cos theta.

The potential energy is m g z + mu g l (h + l sin theta / 2) (+ m_b g (h + l_b sin theta / 2)).
The effect's terms (``terms``, each 0 where g is): ``wing_weight_term``, ``line_weight_term``,
``boom_weight_term``, and the ground as a mode event that ends the run (``ground_residual``, watched
where ``watches_ground``).
"""

import math

from .jit import inlined
from .layout import (P_BOOM_LENGTH, P_BOOM_MASS_MOMENT, P_GRAVITY, P_STATION_HEIGHT, P_TETHER_LINE_DENSITY,
                     P_VERTICAL, P_WING_MASS, S_RADIUS, S_SLACK, SYSTEM_BOOM, Y_LENGTH, Y_THETA)


@inlined
def weight_in_wind_frame(mass, g, direction):
    """The weight -m g e_z [N] in the wind's frame (x along the wind, at ``direction`` phi [rad] from the ground's
    x axis): (-m g sin phi, -m g cos phi)."""
    return -mass * g * math.sin(direction), -mass * g * math.cos(direction)


@inlined
def line_weight_moment(mu, g, length, theta):
    """Moment of the straight line's weight about the ground station, -mu g l^2 cos(theta) / 2 [N m], positive towards
    +theta (``theta``: the elevation [rad], the ground frame's)."""
    return -0.5 * mu * g * length * length * math.cos(theta)


@inlined
def line_weight_along(mu, g, length, theta):
    """The line's weight along it, towards the ground station: mu g l sin theta [N]; the drum end of the tether carries
    this much less tension than the wing end."""
    return mu * g * length * math.sin(theta)


@inlined
def boom_weight_moment(theta, p):
    """Moment of the boom's weight about its pivot, -m_b g (l_b / 2) cos theta [N m]."""
    return -p[P_BOOM_MASS_MOMENT] * p[P_GRAVITY] * math.cos(theta)


@inlined
def height(theta, r, p):
    """z = h + r sin theta [m]: the height above the ground of a point at r [m] along the tether (boom) at the
    elevation theta [rad]."""
    return p[P_STATION_HEIGHT] + r * math.sin(theta)


@inlined
def wing_height(y, model):
    """The wing's height z [m] at state y: the boom's length, the tether's while taut, the wing's own distance
    while slack."""
    p = model.params
    slots = model.slots
    if model.kind == SYSTEM_BOOM:
        r = p[P_BOOM_LENGTH]
    elif slots[S_SLACK] >= 0 and y[slots[S_SLACK]] > 0.5:
        r = y[slots[S_RADIUS]]
    else:
        r = y[Y_LENGTH]
    return height(y[Y_THETA], r, p)


@inlined
def ground_residual(y, model):
    """The wing's height z [m] (the run ends where it falls to 0); read only where ``watches_ground`` holds (the
    ending's predicate, ``terms.ending_residual``)."""
    return wing_height(y, model)


@inlined
def watches_ground(model):
    """Whether the model has a ground: a vertical plane."""
    return model.params[P_VERTICAL] > 0.0


@inlined
def wing_weight_term(t, y, model, phase, direction, fx, fy):
    """The term of ``terms.wing_force_terms``: (``fx``, ``fy``) [N] with the wing's weight in the wind's frame
    (``weight_in_wind_frame``; ``direction``: phi [rad])."""
    p = model.params
    g = p[P_GRAVITY]
    if g != 0.0:
        wx, wy = weight_in_wind_frame(p[P_WING_MASS], g, direction)
        fx += wx
        fy += wy
    return fx, fy


@inlined
def line_weight_term(t, y, model, phase, sin_theta_wind, wind, theta_dot, length, f_extra, w_line):
    """The term of ``terms.line_terms``: the taut line's weight, its moment over l [N] added to ``f_extra`` and its
    component along the line [N] to ``w_line`` (``line_weight_moment``, ``line_weight_along``)."""
    p = model.params
    g = p[P_GRAVITY]
    mu = p[P_TETHER_LINE_DENSITY]
    if g != 0.0 and mu != 0.0:
        f_extra += line_weight_moment(mu, g, length, y[Y_THETA]) / length
        w_line += line_weight_along(mu, g, length, y[Y_THETA])
    return f_extra, w_line


@inlined
def boom_weight_term(t, y, model, phase, torque):
    """The term of ``terms.boom_terms``: ``torque`` [N m] with the boom's weight moment (``boom_weight_moment``)."""
    p = model.params
    if p[P_GRAVITY] != 0.0:
        weight = boom_weight_moment(y[Y_THETA], p)
        if weight != 0.0:
            torque += weight
    return torque
