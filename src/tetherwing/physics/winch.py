"""The ground station: a drum of radius r_d and inertia J driven by a machine with limits and efficiencies.

Forces are taken at the tether: the machine's torque tau is the force F_m = tau / r_d it brakes the
tether with (positive: it resists paying out, so it generates when the reel speed is positive), the
inertia J of drum, gearbox and machine is the mass J / r_d^2 of the reel motion, friction is a force.
The drum's equation of motion is

    (J / r_d^2) l'' = T - F_m - F_f(l'),   F_f = c_v l' + F_c s(l'),

with T the tension at the drum and s a smooth sign (WinchModels.jl: x / sqrt(x^2 + eps^2), here with
eps = 0.15 m/s, its 6 rad/s at the TU Delft machine's shaft through its 6.2 gearbox and 0.1615 m drum).
Mechanical power at the drum is T l'; the machine's shaft power F_m l' becomes electrical power
eta_g F_m l' when generating and F_m l' / eta_m when motoring (Fechner et al. 2015, WinchModels.jl).
"""

import math

from .jit import inlined
from .layout import (CONTROL_GENERATOR, CONTROL_TENSION, P_FRICTION_COULOMB, P_FRICTION_VISCOUS,
                     P_GENERATOR_EFFICIENCY, P_MOTOR_EFFICIENCY, P_WINCH_ACCEL_LIMIT, P_WINCH_FORCE_LIMIT,
                     P_WINCH_GENERATOR_GAIN, P_WINCH_POWER_LIMIT, P_WINCH_SPEED_LIMIT, P_WINCH_TENSION_SETPOINT,
                     P_WINCH_TIME_CONSTANT)

SIGN_EPS = 0.15  # [m s-1], the smooth sign's width (see the module docstring)


@inlined
def smooth_sign(x, eps):
    """x / sqrt(x^2 + eps^2): the sign of x, smooth through 0 [-]."""
    return x / math.sqrt(x * x + eps * eps)


@inlined
def friction_force(reel_speed, p):
    """F_f = c_v l' + F_c s(l') [N], opposing the reel motion; F_f l' >= 0 is dissipated."""
    return p[P_FRICTION_VISCOUS] * reel_speed + p[P_FRICTION_COULOMB] * smooth_sign(reel_speed, SIGN_EPS)


@inlined
def commanded_speed(command, p):
    """The phase's reel speed command within the speed limit [m s⁻¹]."""
    v_max = p[P_WINCH_SPEED_LIMIT]
    return min(max(command, -v_max), v_max)


@inlined
def speed_control_acceleration(command, reel_speed, p):
    """Speed control: l'' = (command - l') / tau_w, within +- the acceleration limit [m s⁻²]."""
    a = (commanded_speed(command, p) - reel_speed) / p[P_WINCH_TIME_CONSTANT]
    a_max = p[P_WINCH_ACCEL_LIMIT]
    return min(max(a, -a_max), a_max)


@inlined
def speed_limit_acceleration(reel_speed, p):
    """Torque control's speed limiter: the speed loop allows at most l'' = (v_max - l') / tau_w in the direction of
    motion [m s⁻²] (inf without a speed limit). Taking the smaller of this and the torque law's acceleration keeps l''
    continuous as the drum approaches its limit (a switch at |l'| = v_max would chatter there)."""
    v_max = p[P_WINCH_SPEED_LIMIT]
    return (math.copysign(v_max, reel_speed) - reel_speed) / p[P_WINCH_TIME_CONSTANT]


@inlined
def force_limit(reel_speed, p):
    """The machine's largest braking or driving force at this speed: torque and power limits [N]."""
    v = abs(reel_speed)
    limit = p[P_WINCH_FORCE_LIMIT]
    if v > 0.0:
        limit = min(limit, p[P_WINCH_POWER_LIMIT] / v)
    return limit


@inlined
def torque_control_force(control, reel_speed, p):
    """Machine force of a torque-controlled phase [N]: the generator law k_w l' or the tension set-point."""
    if control == CONTROL_GENERATOR:
        return p[P_WINCH_GENERATOR_GAIN] * reel_speed
    if control == CONTROL_TENSION:
        return p[P_WINCH_TENSION_SETPOINT]
    return 0.0


@inlined
def electrical_power(shaft_power, p):
    """Electrical power at the machine [W]: eta_g P generating (P > 0), P / eta_m motoring."""
    if shaft_power >= 0.0:
        return p[P_GENERATOR_EFFICIENCY] * shaft_power
    return shaft_power / p[P_MOTOR_EFFICIENCY]
