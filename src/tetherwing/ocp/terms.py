"""The symbolic model's terms, one function per effect, written from the same equations as ``tetherwing.physics``.

Every function takes CasADi expressions (SX or MX; floats work too) in SI units and radians and returns
expressions, in the wind's frame (i downwind, the free stream V_inf i; the wing at r = r u_r with
u_r = (cos theta, sin theta), u_theta = (-sin theta, cos theta)). Each names the function of ``physics`` it
transcribes; the operations are in the same order, so that both agree to rounding
(tests/test_ocp_model.py). ``model`` sums them into the equations of motion.

Two differences from the compiled code, both for the NLP's derivatives and both exact where the NLP
looks: the inflow angle is atan2(cross, dot), which is ``physics.aerodynamics.inflow_angle`` everywhere
but on its branch cut (v_a pointing along -u_r); the angle of attack beta - gamma is not folded into
(-pi, pi] (the NLP bounds it inside, and keeps beta on the branch where it is).

The branches of the compiled code that remain are written with ``if_else`` on both sides: the tether's drag
moment, exact and piecewise where the cross-flow changes sign along the line (``drag_moment``: twice
continuously differentiable away from V sin theta = theta' = 0, so IPOPT's Hessian does not jump).
"""

from __future__ import annotations

import math

from .backend import ca

SIGN_EPS = 0.15  # [m s-1], as physics.winch.SIGN_EPS (tested equal)


# --- kinematics and aerodynamics (physics.aerodynamics, physics.polar) -------------------------------------------

def apparent_wind(theta, theta_dot, radius, radius_rate, wind_speed):
    """v_a = V_inf i - v_k, v_k = r' u_r + r theta' u_theta [m s⁻¹] (``aerodynamics.apparent_wind``)."""
    c = ca.cos(theta)
    s = ca.sin(theta)
    vkx = radius_rate * c - radius * theta_dot * s
    vky = radius_rate * s + radius * theta_dot * c
    return wind_speed - vkx, -vky


def inflow_angle(theta, vax, vay):
    """gamma, the signed angle from u_r to v_a [rad] (``aerodynamics.inflow_angle``), as atan2(cross, dot)."""
    c = ca.cos(theta)
    s = ca.sin(theta)
    dot = c * vax + s * vay
    cross_z = vax * s - vay * c
    return ca.atan2(cross_z, dot)


def induced_drag(c_lift, aspect_ratio, span_efficiency):
    """C_L^2 / (pi e AR) [-] (``polar.induced_drag``, Eq. 2.8)."""
    return c_lift * c_lift / (math.pi * span_efficiency * aspect_ratio)


def wing_coefficients(alpha, section, aspect_ratio, span_efficiency, lift_factor):
    """(C_L, C_D) [-]: C_L = f c_l(alpha), C_D = c_d(alpha) + C_L^2 / (pi e AR) (``polar.wing_coefficients``).

    ``section`` maps alpha [rad] to the section's (c_l, c_d): the simulator's linear table or the NLP's
    smooth interpolant (``ocp.polars``).
    """
    c_l2, c_d2 = section(alpha)
    c_l = lift_factor * c_l2
    return c_l, c_d2 + induced_drag(c_l, aspect_ratio, span_efficiency)


def aerodynamic_force(vax, vay, c_lift, c_drag, density, area):
    """(F_x, F_y, q S) [N]: F = L lambda_L + D lambda_D (``aerodynamics.aerodynamic_force``, Eqs. 2.6-2.13).

    The still-air branch of the compiled code (|v_a| = 0) is left out: the NLP never flies with the wind.
    """
    speed_sq = vax * vax + vay * vay
    speed = ca.sqrt(speed_sq)
    q = 0.5 * density * area * speed_sq
    dx = vax / speed
    dy = vay / speed
    return q * (c_drag * dx - c_lift * dy), q * (c_drag * dy + c_lift * dx), q


def polar_components(theta, fx, fy):
    """(F . u_r, F . u_theta) [N]."""
    c = ca.cos(theta)
    s = ca.sin(theta)
    return c * fx + s * fy, c * fy - s * fx


# --- the tethered wing (physics.tether) ---------------------------------------------------------------------------

def tether_angular_acceleration(theta, theta_dot, length, length_rate, fx, fy, mass):
    """theta'' = F . u_theta / (m l) - 2 l' theta' / l [rad s⁻²] (``tether.tether_angular_acceleration``)."""
    f_theta = ca.cos(theta) * fy - ca.sin(theta) * fx
    return f_theta / (mass * length) - 2.0 * length_rate * theta_dot / length


def tether_tension(theta, theta_dot, length, fx, fy, mass, length_accel):
    """T = F . u_r + m l theta'^2 - m l'' [N] (``tether.tether_tension``); T < 0: the tether pushes."""
    f_r = ca.cos(theta) * fx + ca.sin(theta) * fy
    return f_r + mass * length * theta_dot * theta_dot - mass * length_accel


def drum_power(tension, length_rate):
    """P = T l' [W] (``tether.drum_power``, Eq. 3.5)."""
    return tension * length_rate


def taut_motion(length, l_dot, theta_dot, f_r, f_theta, mass, m_a, n_r, n_theta, mu, l_ddot):
    """(theta'' [rad s⁻²], T_0 [N], T_l [N]) of the taut massive line with the wing's added mass, for a given l''
    (``realistic.taut_motion``): the angular momentum of wing, fluid and line about the ground station gives theta'',
    the wing's radial balance the tension at the wing T_l, the line's element by element the tension at the drum
    T_0 = T_l + mu l^2 theta'^2 / 2 - mu l l''. ``f_theta`` carries the tether's drag moment over l."""
    m_theta = mass + m_a * n_theta * n_theta
    w2 = theta_dot * theta_dot
    b = (f_theta - 2.0 * m_theta * l_dot * theta_dot + m_a * n_theta * n_r * (length * w2 - l_ddot)
         - mu * length * l_dot * theta_dot)
    theta_ddot = b / (m_theta * length + mu * length * length / 3.0)
    a_r = l_ddot - length * w2
    a_theta = length * theta_ddot + 2.0 * l_dot * theta_dot
    tension_wing = f_r - mass * a_r - m_a * n_r * (n_r * a_r + n_theta * a_theta)
    return theta_ddot, tension_wing + mu * length * length * w2 / 2.0 - mu * length * l_ddot, tension_wing


# --- the tether's drag (physics.tether_drag) ----------------------------------------------------------------------

def lumped_drag_share(length, drag_coefficient, diameter, area):
    """C_D,t d l / (4 S) [-]: the lumped quarter rule's share of the wing's drag coefficient
    (``tether_drag.tether_drag_coefficient``)."""
    return 0.25 * drag_coefficient * diameter * length / area


def moment_polynomial(a, b, s):
    """int_0^s x (a - b x)^2 dx = a^2 s^2 / 2 - 2 a b s^3 / 3 + b^2 s^4 / 4 (``tether_drag._moment_polynomial``)."""
    s2 = s * s
    return s2 * (0.5 * a * a - (2.0 / 3.0) * a * b * s + 0.25 * b * b * s2)


def drag_moment(a, b, length):
    """int_0^l s |a - b s| (a - b s) ds [m⁴ s⁻²] exactly (``tether_drag.drag_moment``), both pieces as ``if_else``.

    Where the zero s* = a / b of the cross-flow lies inside (0, l) the integral is sigma_a (2 P(s*) - P(l)), else
    sigma P(l). The two agree with their first and second derivatives where s* reaches 0 or l (P'(s*) = P''(s*) = 0
    there), so the moment is twice continuously differentiable except at a = b = 0; and the derivatives through s*
    vanish, so CasADi's derivatives of this expression are the moment's. b = 0 takes a safe divisor (the branch is
    not taken there, and ``if_else`` drops the other branch's value and derivative).
    """
    full = moment_polynomial(a, b, length)
    b_nonzero = b != 0.0
    root = a / ca.if_else(b_nonzero, b, 1.0)
    inside = ca.logic_and(b_nonzero, ca.logic_and(root > 0.0, root < length))
    inner = moment_polynomial(a, b, ca.if_else(inside, root, 0.0))
    sign_in = ca.if_else(a > 0.0, 1.0, -1.0)
    end = a - b * length
    sign = ca.if_else(ca.logic_or(a > 0.0, ca.logic_and(a == 0.0, end > 0.0)), 1.0, -1.0)
    return ca.if_else(inside, sign_in * inner - sign_in * (full - inner), sign * full)


def tether_drag_moment(sin_theta_wind, wind_speed, theta_dot, length, density, diameter, drag_coefficient):
    """M_t = 1/2 rho d C_D,t int_0^l s |v_perp| v_perp ds [N m], v_perp = -V sin(theta - phi) - s theta', positive
    towards +theta (``tether_drag.tether_drag_moment``, the distributed model)."""
    k = 0.5 * density * diameter * drag_coefficient
    return k * drag_moment(-wind_speed * sin_theta_wind, theta_dot, length)


# --- added mass (physics.added_mass) ------------------------------------------------------------------------------

def chord_normal(beta):
    """(n_r, n_theta) = (sin beta, cos beta): the chord's unit normal in the wing's polar frame
    (``added_mass.chord_normal``)."""
    return ca.sin(beta), ca.cos(beta)


def fluid_force(m_a, n_r, n_theta, omega, u_r, u_theta, dv_r, dv_theta):
    """The added-mass force beyond the added inertia, m_a [n (n . V') - n' (n . u) - n (n' . u)] with
    n' = omega k x n, in the polar frame [N] (``added_mass.fluid_force``); omega = theta' - beta' [rad s⁻¹], u the
    wing's velocity relative to the fluid [m s⁻¹], V' the free stream's acceleration [m s⁻²]."""
    nu = n_r * u_r + n_theta * u_theta
    ndu = omega * (n_r * u_theta - n_theta * u_r)
    nv = n_r * dv_r + n_theta * dv_theta
    return (m_a * (n_r * (nv - ndu) + omega * n_theta * nu),
            m_a * (n_theta * (nv - ndu) - omega * n_r * nu))


# --- the rigid boom (physics.boom) --------------------------------------------------------------------------------

def torque_of_force(theta, fx, fy, boom_length):
    """(r x F) . k for r = l_b u_r [N m] (``boom.torque_of_force``)."""
    return boom_length * (ca.cos(theta) * fy - ca.sin(theta) * fx)


def boom_angular_acceleration(kite_torque, theta_dot, generator_constant, inertia):
    """theta'' = (tau_kite - k_gen theta') / I [rad s⁻²] (``boom.boom_angular_acceleration``, Eq. 2.20)."""
    return (kite_torque - generator_constant * theta_dot) / inertia


def boom_angular_acceleration_added_mass(theta_dot, f_theta, arm, m_a, n_r, n_theta, generator_constant, inertia):
    """theta'' of the boom with the wing's added mass [rad s⁻²] (``realistic._boom_rhs``):
    (I + m_a l_b^2 n_theta^2) theta'' = l_b F_theta - k_gen theta' + m_a l_b^2 n_theta n_r theta'^2, F_theta with the
    added-mass force beyond the added inertia."""
    inertia_eff = inertia + m_a * arm * arm * n_theta * n_theta
    torque = arm * f_theta - generator_constant * theta_dot + m_a * arm * arm * n_theta * n_r * theta_dot * theta_dot
    return torque / inertia_eff


def generator_power(theta_dot, generator_constant):
    """P = k_gen theta'^2 [W] (``boom.generator_power``, Eq. 2.21)."""
    return generator_constant * theta_dot * theta_dot


# --- the winch (physics.winch) ------------------------------------------------------------------------------------

def smooth_sign(x, eps):
    """x / sqrt(x^2 + eps^2) [-] (``winch.smooth_sign``)."""
    return x / ca.sqrt(x * x + eps * eps)


def friction_force(reel_speed, viscous, coulomb):
    """F_f = c_v l' + F_c s(l') [N] (``winch.friction_force``)."""
    return viscous * reel_speed + coulomb * smooth_sign(reel_speed, SIGN_EPS)


def speed_loop_acceleration(command, reel_speed, time_constant):
    """l'' = (command - l') / tau_w [m s⁻²] (``winch.speed_control_acceleration`` inside its limits: the NLP
    bounds |command| <= v_max and |l''| <= a_max instead of clipping, so the clip never acts)."""
    return (command - reel_speed) / time_constant


def machine_force(tension, drum_mass, reel_accel, friction):
    """F_m = T - (J / r_d^2) l'' - F_f [N]: the drum's equation of motion solved for the machine's braking force
    (``realistic.general_rhs``, speed control)."""
    return tension - drum_mass * reel_accel - friction


def electrical_power(shaft_power, generated, generator_efficiency, motor_efficiency):
    """Electrical power [W] of ``winch.electrical_power`` written without its branch: with
    P = P_gen - P_mot, P_gen = ``generated`` >= max(P, 0), it is eta_g P_gen - P_mot / eta_m.

    Equal to eta_g P (P >= 0) or P / eta_m (P < 0) when ``generated`` = max(P, 0); the NLP makes
    ``generated`` a variable bounded below by 0 and by P, and since eta_g < 1 / eta_m every watt of
    ``generated`` above max(P, 0) costs power, so the optimum has it there.
    """
    return generator_efficiency * generated - (generated - shaft_power) / motor_efficiency


def winch_loss(friction, reel_speed, shaft_power, electrical):
    """Friction and conversion losses [W] (``realistic.general_rhs``: F_f l' + P - P_el)."""
    return friction * reel_speed + shaft_power - electrical
