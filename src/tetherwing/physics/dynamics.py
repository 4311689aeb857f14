"""Right-hand side of either system, dispatched on plain integer codes.

This is the one function both engines integrate: it takes and returns floats
and arrays only, so compiled code can call it without Python objects.
"""


from .aerodynamics import wing_force
from .boom import boom_angular_acceleration, generator_power, torque_of_force
from .bridle import table_beta
from .jit import inlined, kernel
from .layout import (LAW_FIXED, P_AREA, P_ASPECT_RATIO, P_BOOM_LENGTH, P_DENSITY, P_GENERATOR_CONSTANT,
                     P_INERTIA, P_LIFT_FACTOR, P_SPAN_EFFICIENCY, P_WIND_SPEED, P_WING_MASS, SYSTEM_BOOM)
from .tether import drum_power, tether_angular_acceleration, tether_tension


@inlined
def bridle_angle(law, beta_fixed, table_index, theta, theta_dot, grid_spec, cos_tables, sin_tables):
    """Bridle angle beta [rad] of a phase's law at the current state."""
    if law == LAW_FIXED:
        return beta_fixed
    return table_beta(table_index, theta, theta_dot, grid_spec, cos_tables, sin_tables)


@inlined
def evaluate(system, theta, theta_dot, length, length_rate, beta, p, nodes, cl_nodes, cd_nodes, seg=-1):
    """Accelerations and outputs at one state.

    Parameters
    ----------
    system : int
        ``SYSTEM_BOOM`` or ``SYSTEM_TETHER``.
    theta, theta_dot, length, length_rate, beta : float
        State [rad, rad s⁻¹, m], reel speed [m s⁻¹] (0 for the boom) and bridle angle [rad].
    p : ndarray
        Parameter vector, slots named in ``layout``.
    seg : int
        Polar segment to evaluate on (-1: look it up); see ``wing_force``.

    Returns
    -------
    tuple of float
        (theta'' [rad s⁻²], power [W], tension [N], alpha [rad], |v_a| [m s⁻¹]).
        For the boom, power is the generator's and "tension" is the radial pull of
        the wing on the boom tip.
    """
    if system == SYSTEM_BOOM:
        arm = p[P_BOOM_LENGTH]
        fx, fy, alpha, speed, _, _ = wing_force(theta, theta_dot, arm, 0.0, beta, p[P_WIND_SPEED], p[P_DENSITY],
                                                p[P_AREA], p[P_ASPECT_RATIO], p[P_SPAN_EFFICIENCY],
                                                p[P_LIFT_FACTOR], nodes, cl_nodes, cd_nodes, seg)
        tau = torque_of_force(theta, fx, fy, arm)
        k_gen = p[P_GENERATOR_CONSTANT]
        acc = boom_angular_acceleration(tau, theta_dot, k_gen, p[P_INERTIA])
        pull = tether_tension(theta, theta_dot, arm, fx, fy, p[P_WING_MASS], 0.0)
        return acc, generator_power(theta_dot, k_gen), pull, alpha, speed
    fx, fy, alpha, speed, _, _ = wing_force(theta, theta_dot, length, length_rate, beta, p[P_WIND_SPEED],
                                            p[P_DENSITY], p[P_AREA], p[P_ASPECT_RATIO], p[P_SPAN_EFFICIENCY],
                                            p[P_LIFT_FACTOR], nodes, cl_nodes, cd_nodes, seg)
    acc = tether_angular_acceleration(theta, theta_dot, length, length_rate, fx, fy, p[P_WING_MASS])
    tension = tether_tension(theta, theta_dot, length, fx, fy, p[P_WING_MASS], 0.0)
    return acc, drum_power(tension, length_rate), tension, alpha, speed


@kernel
def phase_derivatives(system, law, beta_fixed, table_index, theta, theta_dot, length, length_rate, p,
                      nodes, cl_nodes, cd_nodes, grid_spec, cos_tables, sin_tables, seg=-1):
    """``evaluate`` with the phase's bridle law applied first.

    ``seg`` >= 0 pins the polar segment to evaluate on (the smooth piece an engine is
    integrating); -1 looks it up.

    Returns
    -------
    tuple of float
        (theta'' [rad s⁻²], power [W], tension [N], alpha [rad], |v_a| [m s⁻¹], beta [rad]).
    """
    beta = bridle_angle(law, beta_fixed, table_index, theta, theta_dot, grid_spec, cos_tables, sin_tables)
    acc, power, tension, alpha, speed = evaluate(system, theta, theta_dot, length, length_rate, beta, p,
                                                 nodes, cl_nodes, cd_nodes, seg)
    return acc, power, tension, alpha, speed, beta
