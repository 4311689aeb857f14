"""The rigid boom (chapter 2): its right-hand side, the thesis's and with the effects beyond it.

``thesis_rhs``: the wing on a boom of length l_b pivoting at a generator, (I_boom + I_kite) theta'' =
tau_kite - k_gen theta' (Eq. 2.20), exactly the thesis's operations. ``general_rhs``: with a bridle
actuator, the added mass of the wing (``loads.wing_loads``) and the moments effects add (``terms.boom_terms``: in
a vertical plane the boom's weight, M_b = -m_b g (l_b / 2) cos theta, ``gravity``; the wing's is in F):
(I + m_a l_b^2 n_theta^2) theta'' = l_b F_theta - k_gen theta' + m_a l_b^2 n_theta n_r theta'^2 + M_b.
"""

import math

from .actuator import lead_rate
from .aerodynamics import wing_force
from .boom import boom_angular_acceleration, generator_power, torque_of_force
from .jit import inlined
from .laws import bridle_command
from .layout import (P_ADDED_MASS, P_AREA, P_ASPECT_RATIO, P_BOOM_LENGTH, P_DENSITY, P_GENERATOR_CONSTANT,
                     P_INERTIA, P_LIFT_FACTOR, P_SLACK, P_SPAN_EFFICIENCY, P_WING_MASS, S_BETA, S_LEAD,
                     Y_ENERGY, Y_LENGTH, Y_THETA, Y_THETA_DOT)
from .loads import wing_loads
from .outputs import write_outputs
from .terms import boom_terms, state_rates
from .tether import tether_tension
from .wind import free_stream


@inlined
def thesis_rhs(t, y, model, phase, piece, dydt, aux):
    """dy/dt and the auxiliary outputs of the thesis's rigid boom (A.1.2); "tension" is the wing's radial pull on
    the boom tip."""
    p = model.params
    beta = bridle_command(t, y, model, phase)
    r = p[P_BOOM_LENGTH]
    theta_dot = y[Y_THETA_DOT]
    wind, direction = free_stream(t, model, phase)
    # the forces in the wind's frame (physics.wind); theta - 0.0 is theta: a steady wind changes no bit
    theta = y[Y_THETA] - direction
    fx, fy, alpha, speed, c_l, c_d, q = wing_force(theta, theta_dot, r, 0.0, beta, wind, p[P_DENSITY], p[P_AREA],
                                                   p[P_ASPECT_RATIO], p[P_SPAN_EFFICIENCY], p[P_LIFT_FACTOR],
                                                   model.nodes, model.cl, model.cd, piece)
    k_gen = p[P_GENERATOR_CONSTANT]
    acc = boom_angular_acceleration(torque_of_force(theta, fx, fy, r), theta_dot, k_gen, p[P_INERTIA])
    tension = tether_tension(theta, theta_dot, r, fx, fy, p[P_WING_MASS], 0.0)
    power = generator_power(theta_dot, k_gen)
    dydt[Y_THETA] = theta_dot
    dydt[Y_THETA_DOT] = acc
    dydt[Y_LENGTH] = phase.reel_speed
    dydt[Y_ENERGY] = power
    write_outputs(aux, tension, alpha, speed, beta, power, c_l, c_d, q * c_l, q * c_d, power, tension, 0.0, beta,
                  tension, 0.0, wind, direction)


@inlined
def boom_motion(t, y, model, phase, theta_dot, f_theta, arm, m_a, n_r, n_theta, beta_rate, dydt):
    """The rigid boom with added mass and a bridle actuator:
    (I + m_a l_b^2 n_theta^2) theta'' = l_b F_theta - k_gen theta' + m_a l_b^2 n_theta n_r theta'^2 + M_b, F_theta with
    the added-mass force beyond the added inertia (and the wing's weight), M_b [N m] the moments the effects add
    (``terms.boom_terms``)."""
    p = model.params
    slots = model.slots
    k_gen = p[P_GENERATOR_CONSTANT]
    inertia = p[P_INERTIA] + m_a * arm * arm * n_theta * n_theta
    torque = arm * f_theta - k_gen * theta_dot + m_a * arm * arm * n_theta * n_r * theta_dot * theta_dot
    torque = boom_terms(t, y, model, phase, torque)
    dydt[Y_THETA] = theta_dot
    dydt[Y_THETA_DOT] = torque / inertia
    dydt[Y_LENGTH] = 0.0
    dydt[Y_ENERGY] = k_gen * theta_dot * theta_dot
    if slots[S_BETA] >= 0:
        dydt[slots[S_BETA]] = beta_rate


@inlined
def general_rhs(t, y, model, phase, piece, dydt, aux):
    """dy/dt and the auxiliary outputs of the rigid boom with the effects of the model's parameters."""
    p = model.params
    slots = model.slots
    theta_dot = y[Y_THETA_DOT]
    (beta, beta_command, beta_rate, _, _, r, _, _, _, _, vax, vay, alpha, c_l, c_d, q, _, _, f_r, f_theta, n_r,
     n_theta, wind, direction) = wing_loads(t, y, model, phase, piece)
    m = p[P_WING_MASS]
    m_a = p[P_ADDED_MASS]
    boom_motion(t, y, model, phase, theta_dot, f_theta, r, m_a, n_r, n_theta, beta_rate, dydt)
    if slots[S_LEAD] >= 0:
        dydt[slots[S_LEAD]] = lead_rate(beta_command, y, slots, p)
    state_rates(t, y, model, phase, wind, dydt)
    # the wing's radial pull on the boom tip: its radial balance with a = (-r theta'^2, r theta'')
    a_r = -r * theta_dot * theta_dot
    pull = f_r - m * a_r - m_a * n_r * (n_r * a_r + n_theta * r * dydt[Y_THETA_DOT])
    power = p[P_GENERATOR_CONSTANT] * theta_dot * theta_dot
    write_outputs(aux, max(pull, 0.0) if p[P_SLACK] > 0.0 else pull, alpha, math.sqrt(vax * vax + vay * vay), beta,
                  power, c_l, c_d, q * c_l, q * c_d, power, 0.0, 0.0, beta_command, pull, 0.0, wind, direction)
