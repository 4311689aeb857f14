"""The right-hand side: the one function both engines integrate, and its entry points.

``rhs(t, y, model, phase, piece, dydt, aux)`` writes dy/dt for the state slots of ``layout``
and the auxiliary outputs (tension, angle of attack, ...) at time t: the system's own right-hand
side, ``tethered_wing`` or ``rigid_boom``. ``model`` and ``phase`` are the records of ``bundles``;
``piece`` is the polar segment of the smooth piece being integrated (-1: look it up at each call).
``evaluate`` is the thesis's model at a state, for callers outside the engines.
"""

from numba.extending import overload

from . import rigid_boom, tethered_wing
from .aerodynamics import flow, wing_force
from .boom import boom_angular_acceleration, generator_power, torque_of_force
from .bundles import GeneralModel, Model, PhaseSpec
from .jit import inlined, kernel
from .laws import bridle_command
from .layout import P_BOOM_LENGTH, P_DENSITY, P_AREA, P_ASPECT_RATIO, P_EFFECTS, P_GENERATOR_CONSTANT, P_INERTIA, \
    P_LIFT_FACTOR, P_SPAN_EFFICIENCY, P_WIND_SPEED, P_WING_MASS, SYSTEM_BOOM, Y_LENGTH, Y_THETA, Y_THETA_DOT
from .loads import general_kinematics
from .terms import wind_at_wing
from .tether import drum_power, tether_angular_acceleration, tether_tension
from .reel import reel_command
from .wind import free_stream


@inlined
def wing_radius(system, length, reel_speed, p):
    """(r [m], r' [m s⁻¹]) of the wing: the boom's length and 0, or the tether's length and reel speed."""
    if system == SYSTEM_BOOM:
        return p[P_BOOM_LENGTH], 0.0
    return length, reel_speed


@inlined
def derivatives_at(system, theta, theta_dot, radius, radius_rate, beta, wind_speed, p, nodes, cl_nodes, cd_nodes,
                   seg):
    """Accelerations and outputs of a wing at r = radius u_r, for a given bridle angle and wind.

    Returns
    -------
    tuple of float
        (theta'' [rad s⁻²], power [W], tension [N], alpha [rad], |v_a| [m s⁻¹], C_L [-], C_D [-],
        L [N], D [N]). For the boom, power is the generator's and "tension" is the radial pull
        of the wing on the boom tip.
    """
    fx, fy, alpha, speed, c_l, c_d, q = wing_force(theta, theta_dot, radius, radius_rate, beta, wind_speed,
                                                   p[P_DENSITY], p[P_AREA], p[P_ASPECT_RATIO], p[P_SPAN_EFFICIENCY],
                                                   p[P_LIFT_FACTOR], nodes, cl_nodes, cd_nodes, seg)
    mass = p[P_WING_MASS]
    if system == SYSTEM_BOOM:
        k_gen = p[P_GENERATOR_CONSTANT]
        acc = boom_angular_acceleration(torque_of_force(theta, fx, fy, radius), theta_dot, k_gen, p[P_INERTIA])
        tension = tether_tension(theta, theta_dot, radius, fx, fy, mass, 0.0)
        power = generator_power(theta_dot, k_gen)
    else:
        acc = tether_angular_acceleration(theta, theta_dot, radius, radius_rate, fx, fy, mass)
        tension = tether_tension(theta, theta_dot, radius, fx, fy, mass, 0.0)
        power = drum_power(tension, radius_rate)
    return acc, power, tension, alpha, speed, c_l, c_d, q * c_l, q * c_d


@inlined
def evaluate(system, theta, theta_dot, length, length_rate, beta, p, nodes, cl_nodes, cd_nodes, seg=-1):
    """``derivatives_at`` for a state (theta, theta', l) at reel speed l' in the steady wind of ``p``.

    Parameters
    ----------
    system : int
        ``SYSTEM_BOOM`` or ``SYSTEM_TETHER``.
    theta, theta_dot, length, length_rate, beta : float
        State [rad, rad s⁻¹, m], reel speed [m s⁻¹] (ignored for the boom) and bridle angle [rad].
    p : ndarray
        Parameter vector, slots named in ``layout``.
    seg : int
        Polar segment to evaluate on (-1: look it up); see ``wing_force``.
    """
    r, r_dot = wing_radius(system, length, length_rate, p)
    return derivatives_at(system, theta, theta_dot, r, r_dot, beta, p[P_WIND_SPEED], p, nodes, cl_nodes, cd_nodes,
                          seg)


@inlined
def rhs(t, y, model, phase, piece, dydt, aux):
    """dy/dt into ``dydt`` and the auxiliary outputs into ``aux`` (slots of ``layout``) at (t, y).

    The system's right-hand side (``tethered_wing``, ``rigid_boom``): the thesis's, or with any effect
    beyond it on (``P_EFFECTS``) the system's general one, compiled once (``general_rhs_at``: inlined at
    every stage, it made a cold start take minutes). Inlined where the integrator evaluates its stages;
    ``rhs_at`` is the same function compiled once for every other caller.
    """
    if model.params[P_EFFECTS] > 0.0:
        general_part(t, y, model, phase, piece, dydt, aux)
        return
    if model.kind == SYSTEM_BOOM:
        rigid_boom.thesis_rhs(t, y, model, phase, piece, dydt, aux)
    else:
        tethered_wing.thesis_rhs(t, y, model, phase, piece, dydt, aux)


@kernel
def general_rhs_at(t, y, model, phase, piece, dydt, aux):
    """The general right-hand side of the model's system, compiled once and called (see ``rhs``)."""
    if model.kind == SYSTEM_BOOM:
        rigid_boom.general_rhs(t, y, model, phase, piece, dydt, aux)
    else:
        tethered_wing.general_rhs(t, y, model, phase, piece, dydt, aux)


def general_part(t, y, model, phase, piece, dydt, aux):
    """``general_rhs_at`` for a ``GeneralModel``, nothing for a ``Model`` (compiled code only, see ``bundles``)."""
    raise TypeError("general_part is compiled code only")


@overload(general_part, jit_options={"_nrt": False, "error_model": "numpy"})
def _general_part(t, y, model, phase, piece, dydt, aux):
    if getattr(model, "instance_class", None) is GeneralModel:
        return lambda t, y, model, phase, piece, dydt, aux: general_rhs_at(t, y, model, phase, piece, dydt, aux)
    return lambda t, y, model, phase, piece, dydt, aux: None  # a Model never has P_EFFECTS > 0 (model_record)


@kernel
def rhs_at(t, y, model, phase, piece, dydt, aux):
    """``rhs`` compiled once (see ``rhs``)."""
    rhs(t, y, model, phase, piece, dydt, aux)


@kernel
def angle_of_attack_at(t, y, model, phase):
    """alpha [rad] at (t, y): the same flow as ``rhs`` sees, without the forces."""
    if model.params[P_EFFECTS] > 0.0:
        beta, _, _, _, r, r_dot = general_kinematics(t, y, model, phase)
        wind, direction = wind_at_wing(t, y[Y_THETA], r, model, phase)
    else:
        beta = bridle_command(t, y, model, phase)
        r, r_dot = wing_radius(model.kind, y[Y_LENGTH], reel_command(y, phase), model.params)
        wind, direction = free_stream(t, model, phase)
    return flow(y[Y_THETA] - direction, y[Y_THETA_DOT], r, r_dot, beta, wind)[2]


# Entry points for Python callers that cross into compiled code many times (the scipy engine):
# numba types plain tuples much faster than named ones, so the records travel as tuple(record).

@kernel
def rhs_tuples(t, y, model_tuple, phase_tuple, piece, dydt, aux):
    """``rhs`` with ``tuple(model)`` and ``tuple(phase)``."""
    if model_tuple[1][P_EFFECTS] > 0.0:
        rhs(t, y, GeneralModel(*model_tuple), PhaseSpec(*phase_tuple), piece, dydt, aux)
    else:
        rhs(t, y, Model(*model_tuple), PhaseSpec(*phase_tuple), piece, dydt, aux)


@kernel
def angle_of_attack_tuples(t, y, model_tuple, phase_tuple):
    """``angle_of_attack_at`` with ``tuple(model)`` and ``tuple(phase)``."""
    return angle_of_attack_at(t, y, Model(*model_tuple), PhaseSpec(*phase_tuple))


@kernel
def bridle_command_at(t, y, model, phase):
    """The bridle angle the phase's law commands at (t, y) [rad] (``laws.bridle_command`` compiled once)."""
    return bridle_command(t, y, model, phase)
