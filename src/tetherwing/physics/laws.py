"""Bridle-angle laws as compiled functions of (t, state, model, phase); their parameters are ``phase.law_params``.

Each law is a small object in ``tetherwing.control.bridle`` that names its parameters and its
code; its compiled function is here, and ``bridle_command`` dispatches on the code. A new law
is one function below, one branch in ``bridle_command`` and ``known_law``, and its declaration in
``control.bridle`` (docs/architecture.md, "Add a bridle law").
"""

import math

from .aerodynamics import apparent_wind, inflow_angle
from .bridle import table_beta
from .jit import inlined, kernel
from .kinematics import wing_motion
from .layout import LAW_ALPHA, LAW_FIXED, LAW_TABLE, LAW_THETA_LINEAR, Y_THETA, Y_THETA_DOT
from .polar import fold_angle
from .terms import wind_at_wing


@inlined
def fixed_law(t, y, model, phase):
    """beta = law_params[0] [rad], held through the phase."""
    return phase.law_params[0]


@inlined
def theta_linear_law(t, y, model, phase):
    """beta = beta_0 + k theta [rad]: ``law_params[0]`` = beta_0 [rad] (beta at theta = 0), ``law_params[1]`` = k
    [-] (rad per rad); theta is the state's (the ground frame's), so the schedule does not turn with the wind."""
    return phase.law_params[0] + phase.law_params[1] * y[Y_THETA]


@inlined
def torque_table_law(t, y, model, phase):
    """beta*(theta, theta') of section 2.4 from bridle table ``law_params[0]`` of the model [rad]."""
    return table_beta(int(phase.law_params[0]), y[Y_THETA], y[Y_THETA_DOT], model.table_spec, model.table_cos,
                      model.table_sin)


@kernel
def alpha_tracking_law(t, y, model, phase):
    """beta = alpha_target + gamma [rad], alpha_target = ``law_params[0]``: the bridle angle at which the wing
    meets its apparent wind at the target angle of attack.

    alpha = beta - gamma (``aerodynamics.angle_of_attack``), and the inflow angle gamma between the
    tether and the apparent wind does not depend on beta, so the law is exact: a wing that measures
    its inflow angle (a vane on the bridle) sets beta at once. Through a bridle actuator the command
    is followed with its lag and rate limit. Compiled once and called, not inlined (compile time).
    """
    _, _, r, r_dot = wing_motion(y, model, phase)
    wind, direction = wind_at_wing(t, y[Y_THETA], r, model, phase)
    theta = y[Y_THETA] - direction
    vax, vay = apparent_wind(theta, y[Y_THETA_DOT], r, r_dot, wind)
    return fold_angle(phase.law_params[0] + inflow_angle(theta, vax, vay))


@inlined
def bridle_command(t, y, model, phase):
    """Bridle angle [rad] the phase's law commands at (t, y); NaN for a code no branch knows (never another law's
    angle: the phase fails ``unknown_law`` at its start, ``known_law``)."""
    if phase.law == LAW_FIXED:
        return fixed_law(t, y, model, phase)
    if phase.law == LAW_ALPHA:
        return alpha_tracking_law(t, y, model, phase)
    if phase.law == LAW_TABLE:
        return torque_table_law(t, y, model, phase)
    if phase.law == LAW_THETA_LINEAR:
        return theta_linear_law(t, y, model, phase)
    return math.nan


@inlined
def known_law(code):
    """Whether ``bridle_command`` has a branch for this law code."""
    return code == LAW_FIXED or code == LAW_ALPHA or code == LAW_TABLE or code == LAW_THETA_LINEAR


# checked against bridle_command by a test
LAW_FUNCTIONS = {LAW_FIXED: fixed_law, LAW_TABLE: torque_table_law, LAW_ALPHA: alpha_tracking_law,
                 LAW_THETA_LINEAR: theta_linear_law}
