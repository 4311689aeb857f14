"""The symbolic model's terms, one function per effect, written from the same equations as ``tetherwing.physics``.

Every function takes CasADi expressions (SX or MX; floats work too) in SI units and radians and returns
expressions, in the wind's frame (i downwind, the free stream V_inf i; the wing at r = r u_r with
u_r = (cos theta, sin theta), u_theta = (-sin theta, cos theta)). Each names the function of ``physics`` it
transcribes; the operations are in the same order, so that both agree to rounding
(tests/test_ocp_model.py). A term of an effect that changes (the tether's drag, its mass, the added mass,
being corrected in ``physics.realistic``) is one more function here and one more line where
``model`` sums the forces.

Two differences from the compiled code, both for the NLP's derivatives and both exact where the NLP
looks: the inflow angle is atan2(cross, dot), which is ``physics.aerodynamics.inflow_angle`` everywhere
but on its branch cut (v_a pointing along -u_r); the angle of attack beta - gamma is not folded into
(-pi, pi] (the NLP bounds it inside, and keeps beta on the branch where it is).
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


# --- the rigid boom (physics.boom) --------------------------------------------------------------------------------

def torque_of_force(theta, fx, fy, boom_length):
    """(r x F) . k for r = l_b u_r [N m] (``boom.torque_of_force``)."""
    return boom_length * (ca.cos(theta) * fy - ca.sin(theta) * fx)


def boom_angular_acceleration(kite_torque, theta_dot, generator_constant, inertia):
    """theta'' = (tau_kite - k_gen theta') / I [rad s⁻²] (``boom.boom_angular_acceleration``, Eq. 2.20)."""
    return (kite_torque - generator_constant * theta_dot) / inertia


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
