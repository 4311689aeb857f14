"""What acts on the wing with the effects beyond the thesis: where it is, its flow, its forces (both systems).

``wing_loads`` is the common first part of the right-hand sides with effects (``tethered_wing``,
``rigid_boom``): the bridle angle through its actuator, the wing's position and speed (slack or
taut), the stream at the wing (``terms.wind_at_wing``: the free stream at the wing's height), the
flow and the polar, the aerodynamic force with what effects lump into the drag coefficient
(``terms.drag_coefficient``: a lumped tether, a pod) and add to the force (``terms.wing_force_terms``:
the wing's weight in a vertical plane), their polar components, and the added-mass force beyond the
added inertia (``added_mass.fluid_force``; the added mass has no weight).
"""

import math

from .actuator import actuated_rate
from .added_mass import chord_normal, fluid_force
from .aerodynamics import aerodynamic_force, flow
from .jit import inlined
from .kinematics import wing_motion
from .laws import bridle_command
from .layout import (P_ADDED_MASS, P_AREA, P_ASPECT_RATIO, P_DENSITY, P_LIFT_FACTOR, P_SPAN_EFFICIENCY, S_BETA,
                     Y_THETA, Y_THETA_DOT)
from .polar import piece_coefficients
from .terms import drag_coefficient, wind_at_wing, wing_force_terms
from .wind import free_stream_rate


@inlined
def general_kinematics(t, y, model, phase):
    """(beta [rad], beta command [rad], l' [m s⁻¹], slack, r [m], r' [m s⁻¹]) at (t, y)."""
    slots = model.slots
    beta_command = bridle_command(t, y, model, phase)
    beta = y[slots[S_BETA]] if slots[S_BETA] >= 0 else beta_command
    l_dot, slack, r, r_dot = wing_motion(y, model, phase)
    return beta, beta_command, l_dot, slack, r, r_dot


@inlined
def wing_loads(t, y, model, phase, piece):
    """The wing's kinematics and loads at (t, y), for the right-hand sides with effects.

    Returns
    -------
    tuple
        (beta [rad], beta command [rad], beta' [rad s⁻¹], l' [m s⁻¹], slack, r [m], r' [m s⁻¹], theta in the wind's
        frame [rad], its cos and sin, v_a (x, y) [m s⁻¹], alpha [rad], C_L, C_D [-], q = 1/2 rho S |v_a|^2 [N], the
        aerodynamic force and the wing's weight (x, y) in the wind's frame [N], F_r, F_theta [N] (their polar
        components with the added-mass force beyond the added inertia), n_r, n_theta [-], V at the wing [m s⁻¹],
        phi [rad]).
    """
    p = model.params
    slots = model.slots
    theta = y[Y_THETA]
    theta_dot = y[Y_THETA_DOT]
    beta, beta_command, l_dot, slack, r, r_dot = general_kinematics(t, y, model, phase)
    wind, direction = wind_at_wing(t, theta, r, model, phase)
    theta = theta - direction  # the aerodynamics and their projections in the wind's frame (physics.wind)
    vax, vay, alpha = flow(theta, theta_dot, r, r_dot, beta, wind)
    c_l, c_d = piece_coefficients(alpha, piece, model.nodes, model.cl, model.cd, p[P_ASPECT_RATIO],
                                  p[P_SPAN_EFFICIENCY], p[P_LIFT_FACTOR])
    c_d = drag_coefficient(y, model, slack, c_d)
    fx, fy, q = aerodynamic_force(vax, vay, c_l, c_d, p[P_DENSITY], p[P_AREA])
    fx, fy = wing_force_terms(t, y, model, phase, direction, fx, fy)
    c = math.cos(theta)
    s = math.sin(theta)
    f_r = c * fx + s * fy
    f_theta = c * fy - s * fx
    m_a = p[P_ADDED_MASS]
    n_r, n_theta = chord_normal(beta)
    beta_rate = actuated_rate(beta_command, beta, y, slots, p) if slots[S_BETA] >= 0 else 0.0
    if m_a != 0.0:
        # the added-mass force beyond the added inertia: the chord turning at theta' - beta', the fluid accelerating
        dv, dphi = free_stream_rate(t, model, phase)
        g_r, g_theta = fluid_force(m_a, n_r, n_theta, theta_dot - beta_rate, -(c * vax + s * vay),
                                   -(c * vay - s * vax), dv * c + wind * dphi * s, wind * dphi * c - dv * s)
        f_r += g_r
        f_theta += g_theta
    return (beta, beta_command, beta_rate, l_dot, slack, r, r_dot, theta, c, s, vax, vay, alpha, c_l, c_d, q, fx, fy,
            f_r, f_theta, n_r, n_theta, wind, direction)
