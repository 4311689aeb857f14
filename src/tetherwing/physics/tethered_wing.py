"""The tethered wing (chapters 3-4 and beyond): its right-hand side, the thesis's and with the effects.

``thesis_rhs``: the point-mass wing on a massless straight tether, reel speed prescribed per phase
(Appendix A.3.2), exactly the thesis's operations. ``general_rhs``: with the effects beyond it on
(``P_EFFECTS``): a tether that cannot push (``modes``), a winch with inertia, limits and
efficiencies (``winch``), the tether's distributed drag (``tether_drag``) and mass, a bridle
actuator (``actuator``), the added mass of the wing (``added_mass``) and gravity in a vertical
plane (``gravity``); the loads on the wing come from ``loads.wing_loads``.

Equations (docs/realistic.md derives them). The wing (mass m, added mass m_a along the chord
normal n = (n_r, n_theta)) sits at r = l u_r while the tether is taut; the tether is straight, of
line density mu, rotating with theta, its material paid out at the drum speed l'. With
a_r = l'' - l theta'^2 and a_theta = l theta'' + 2 l' theta':

- angular momentum of wing and tether about the ground station (material leaves the drum with
  none):  m a_theta + m_a n_theta (n . a) + mu l l' theta' + mu l^2 theta'' / 3 = F_theta + M_t / l,
  M_t the moment of the tether's drag and of its weight (-mu g l^2 cos theta / 2 in a vertical plane);
- the wing's radial balance gives the tension at the wing, T_l = F_r - m a_r - m_a n_r (n . a), and
  the tether's, element by element, the tension at the drum
  T_0 = T_l + mu l^2 theta'^2 / 2 - mu l l'' - mu g l sin theta (F includes the wing's weight);
- the drum (winch): (J / r_d^2) l'' = T_0 - F_m - F_f, or l'' = 0 with the reel speed prescribed.

Where l'' is known (prescribed reel speed, or speed control within the machine's limits) the
first equation gives theta''; where the machine force is (torque control, or a limit reached) the
first and the drum's are solved together for theta'' and l''. While slack, the wing flies free:
(m + m_a n n^T) a = F, with a = (r'' - r theta'^2, r theta'' + 2 r' theta').
"""

import math

from .actuator import lead_rate
from .aerodynamics import wing_force
from .jit import inlined
from .laws import bridle_command
from .layout import (CONTROL_SPEED, P_ADDED_MASS, P_AREA, P_ASPECT_RATIO, P_DENSITY, P_DRUM_MASS,
                     P_LIFT_FACTOR, P_REEL_OUT_CONTROL, P_SLACK, P_SPAN_EFFICIENCY, P_TETHER_LINE_DENSITY,
                     P_WINCH_SPEED_LIMIT, P_WING_MASS, S_BETA, S_ELECTRICAL, S_LEAD, S_LIMIT_TIME, S_LINE_LOSS,
                     S_RADIUS, S_RADIUS_RATE, S_REEL_SPEED, S_SLACK, S_SLACK_TIME, S_SNAPS, S_SNAP_LOSS, S_WINCH_LOSS,
                     Y_ENERGY, Y_LENGTH, Y_THETA, Y_THETA_DOT)
from .loads import wing_loads
from .outputs import write_outputs
from .tether import drum_power, tether_angular_acceleration, tether_tension
from .terms import line_terms, state_rates
from .reel import reel_acceleration, reel_command
from .wind import free_stream
from .winch import (electrical_power, force_limit, friction_force, speed_control_acceleration,
                    speed_limit_acceleration, torque_control_force)


@inlined
def thesis_rhs(t, y, model, phase, piece, dydt, aux):
    """dy/dt and the auxiliary outputs of the thesis's tethered wing (A.3.2): the reel speed is the phase's."""
    p = model.params
    beta = bridle_command(t, y, model, phase)
    r_dot = reel_command(y, phase)
    theta_dot = y[Y_THETA_DOT]
    wind, direction = free_stream(t, model, phase)
    # the forces in the wind's frame (physics.wind); theta - 0.0 is theta: a steady wind changes no bit
    theta = y[Y_THETA] - direction
    fx, fy, alpha, speed, c_l, c_d, q = wing_force(theta, theta_dot, y[Y_LENGTH], r_dot, beta, wind, p[P_DENSITY],
                                                   p[P_AREA], p[P_ASPECT_RATIO], p[P_SPAN_EFFICIENCY],
                                                   p[P_LIFT_FACTOR], model.nodes, model.cl, model.cd, piece)
    mass = p[P_WING_MASS]
    acc = tether_angular_acceleration(theta, theta_dot, y[Y_LENGTH], r_dot, fx, fy, mass)
    tension = tether_tension(theta, theta_dot, y[Y_LENGTH], fx, fy, mass, reel_acceleration(y, phase, r_dot))
    power = drum_power(tension, r_dot)
    dydt[Y_THETA] = theta_dot
    dydt[Y_THETA_DOT] = acc
    dydt[Y_LENGTH] = r_dot
    dydt[Y_ENERGY] = power
    write_outputs(aux, tension, alpha, speed, beta, power, c_l, c_d, q * c_l, q * c_d, power, tension, r_dot, beta,
                  tension, 0.0, wind, direction)


@inlined
def taut_motion(l, l_dot, theta_dot, f_r, f_theta, m, m_a, n_r, n_theta, mu, l_ddot, w_line):
    """(theta'' [rad s⁻²], T_0 [N], T_l [N]) of the taut tether for a given l'': the tension at the drum and at the
    wing. ``f_theta`` is the tangential force of the angular-momentum equation (the tether's drag and weight moments
    included, over l); ``f_r`` the radial force on the wing; ``w_line`` the line's weight along it, towards the
    station [N] (``gravity.line_weight_along``)."""
    m_theta = m + m_a * n_theta * n_theta
    w2 = theta_dot * theta_dot
    b = (f_theta - 2.0 * m_theta * l_dot * theta_dot + m_a * n_theta * n_r * (l * w2 - l_ddot)
         - mu * l * l_dot * theta_dot)
    theta_ddot = b / (m_theta * l + mu * l * l / 3.0)
    a_r = l_ddot - l * w2
    a_theta = l * theta_ddot + 2.0 * l_dot * theta_dot
    tension_wing = f_r - m * a_r - m_a * n_r * (n_r * a_r + n_theta * a_theta)
    return theta_ddot, tension_wing + mu * l * l * w2 / 2.0 - mu * l * l_ddot - w_line, tension_wing


@inlined
def taut_motion_of(theta, l, l_dot, theta_dot, fx, fy, f_r, f_theta, m, m_a, n_r, n_theta, mu, l_ddot, f_extra,
                   w_line):
    """``taut_motion``, by the thesis's own formulas where the extra terms vanish (no added mass, no tether mass, no
    tether drag or weight moment ``f_extra`` [N]), so that a neutral effect leaves every number as the thesis's, bit
    for bit (``fx``, ``fy``: the force on the wing, its weight included)."""
    if m_a == 0.0 and mu == 0.0 and f_extra == 0.0:
        tension = tether_tension(theta, theta_dot, l, fx, fy, m, l_ddot)
        return tether_angular_acceleration(theta, theta_dot, l, l_dot, fx, fy, m), tension, tension
    return taut_motion(l, l_dot, theta_dot, f_r, f_theta + f_extra, m, m_a, n_r, n_theta, mu, l_ddot, w_line)


@inlined
def taut_motion_free_drum(l, l_dot, theta_dot, f_r, f_theta, m, m_a, n_r, n_theta, mu, drum_mass, machine_force,
                          friction, w_line):
    """(theta'' [rad s⁻²], l'' [m s⁻²], T_0 [N], T_l [N]) of the taut tether where the machine force is given
    (``f_theta`` with the tether's drag and weight moments over l, ``w_line`` as for ``taut_motion``)."""
    m_theta = m + m_a * n_theta * n_theta
    w2 = theta_dot * theta_dot
    m11 = m_theta * l + mu * l * l / 3.0
    m12 = m_a * n_theta * n_r
    c1 = f_theta - 2.0 * m_theta * l_dot * theta_dot + m_a * n_theta * n_r * l * w2 - mu * l * l_dot * theta_dot
    m21 = m_a * n_r * n_theta * l
    m22 = drum_mass + m + m_a * n_r * n_r + mu * l
    c2 = (f_r + (m + m_a * n_r * n_r) * l * w2 - 2.0 * m_a * n_r * n_theta * l_dot * theta_dot + mu * l * l * w2 / 2.0
          - machine_force - friction - w_line)
    det = m11 * m22 - m12 * m21
    theta_ddot = (c1 * m22 - m12 * c2) / det
    l_ddot = (m11 * c2 - m21 * c1) / det
    tension = drum_mass * l_ddot + machine_force + friction
    return theta_ddot, l_ddot, tension, tension - mu * l * l * w2 / 2.0 + mu * l * l_ddot + w_line


@inlined
def free_motion(r, r_dot, theta_dot, f_r, f_theta, m, m_a, n_r, n_theta):
    """(r'' [m s⁻²], theta'' [rad s⁻²]) of the wing in free flight under its aerodynamic force."""
    a11 = m + m_a * n_r * n_r
    a12 = m_a * n_r * n_theta
    a22 = m + m_a * n_theta * n_theta
    det = a11 * a22 - a12 * a12
    a_r = (a22 * f_r - a12 * f_theta) / det
    a_theta = (a11 * f_theta - a12 * f_r) / det
    return a_r + r * theta_dot * theta_dot, (a_theta - 2.0 * r_dot * theta_dot) / r


@inlined
def reel_control(phase, p):
    """The winch control of this phase: reel-out phases as ``P_REEL_OUT_CONTROL`` says, the others speed control."""
    if phase.reel_speed > 0.0:
        return int(p[P_REEL_OUT_CONTROL])
    return CONTROL_SPEED


@inlined
def _drum_without_load(control, command, l_dot, p, drum_mass, friction):
    """Machine force [N], l'' [m s⁻²] and whether a limit acts, for a drum whose tether carries no load from the
    wing (slack); ``drum_mass``: the drum's with the slack line's it hauls [kg]."""
    limited = False
    if control == CONTROL_SPEED:
        a = speed_control_acceleration(command, l_dot, p)
        force = -drum_mass * a - friction
    else:
        force = torque_control_force(control, l_dot, p)
        a = (-force - friction) / drum_mass
        a_limit = speed_limit_acceleration(l_dot, p)
        if (a - a_limit) * (1.0 if l_dot >= 0.0 else -1.0) > 0.0:
            a = a_limit
            force = -drum_mass * a - friction
            limited = True
    limit = force_limit(l_dot, p)
    if abs(force) > limit:
        force = math.copysign(limit, force)
        return force, (-force - friction) / drum_mass, True
    return force, a, limited


@inlined
def _kinematic_accel(y, phase, command, l_dot, p):
    """l'' [m s⁻²] of a reel without dynamics: the command's rate (``reel.reel_acceleration``), 0 where the speed
    limit holds it."""
    if abs(command) >= p[P_WINCH_SPEED_LIMIT]:
        return 0.0
    return reel_acceleration(y, phase, l_dot)


@inlined
def general_rhs(t, y, model, phase, piece, dydt, aux):
    """dy/dt and the auxiliary outputs of the tethered wing with the effects of the model's parameters."""
    p = model.params
    slots = model.slots
    theta_dot = y[Y_THETA_DOT]
    length = y[Y_LENGTH]
    (beta, beta_command, beta_rate, l_dot, slack, r, r_dot, theta, c, s, vax, vay, alpha, c_l, c_d, q, fx, fy, f_r,
     f_theta, n_r, n_theta, wind, direction) = wing_loads(t, y, model, phase, piece)
    m = p[P_WING_MASS]
    m_a = p[P_ADDED_MASS]
    mu = p[P_TETHER_LINE_DENSITY]
    drum_mass = p[P_DRUM_MASS]
    friction = friction_force(l_dot, p)
    dynamic = slots[S_REEL_SPEED] >= 0
    control = reel_control(phase, p)
    command = reel_command(y, phase)
    limited = abs(command) > p[P_WINCH_SPEED_LIMIT]
    demand = abs(command) / p[P_WINCH_SPEED_LIMIT]
    if slack:
        r_ddot, theta_ddot = free_motion(r, r_dot, theta_dot, f_r, f_theta, m, m_a, n_r, n_theta)
        # the slack line is still hauled along its length with the drum (physics.modes): its inertia loads the drum
        line = mu * length
        if dynamic:
            machine, l_ddot, hit = _drum_without_load(control, command, l_dot, p, drum_mass + line, friction)
            limited = limited or hit
        else:
            machine, l_ddot = -friction, _kinematic_accel(y, phase, command, l_dot, p)
        tension = -line * l_ddot
        least = 0.0
    else:
        # the line's own loads (its distributed drag, its weight): their moment about the ground station, carried
        # as f_extra = M / l, and their component along it, which lightens the drum end
        f_extra, w_line = line_terms(t, y, model, phase, s, wind, theta_dot, length)
        if dynamic:
            if control == CONTROL_SPEED:
                l_ddot = speed_control_acceleration(command, l_dot, p)
                theta_ddot, tension, tension_wing = taut_motion_of(theta, length, l_dot, theta_dot, fx, fy, f_r,
                                                                   f_theta, m, m_a, n_r, n_theta, mu, l_ddot, f_extra,
                                                                   w_line)
                machine = tension - drum_mass * l_ddot - friction
                limited = limited or abs(l_dot) > p[P_WINCH_SPEED_LIMIT]
            else:
                machine = torque_control_force(control, l_dot, p)
                theta_ddot, l_ddot, tension, tension_wing = taut_motion_free_drum(
                    length, l_dot, theta_dot, f_r, f_theta + f_extra, m, m_a, n_r, n_theta, mu, drum_mass, machine,
                    friction, w_line)
                a = speed_limit_acceleration(l_dot, p)
                if (l_ddot - a) * (1.0 if l_dot >= 0.0 else -1.0) > 0.0:
                    # the speed loop holds the drum below its limit: the acceleration it allows, continuously
                    l_ddot = a
                    theta_ddot, tension, tension_wing = taut_motion_of(theta, length, l_dot, theta_dot, fx, fy, f_r,
                                                                       f_theta, m, m_a, n_r, n_theta, mu, a, f_extra,
                                                                       w_line)
                    machine = tension - drum_mass * a - friction
                    limited = True
            limit = force_limit(l_dot, p)
            demand = max(demand, abs(machine) / limit)
            if abs(machine) > limit:
                machine = math.copysign(limit, machine)
                limited = True
                theta_ddot, l_ddot, tension, tension_wing = taut_motion_free_drum(
                    length, l_dot, theta_dot, f_r, f_theta + f_extra, m, m_a, n_r, n_theta, mu, drum_mass, machine,
                    friction, w_line)
        else:
            l_ddot = _kinematic_accel(y, phase, command, l_dot, p)
            theta_ddot, tension, tension_wing = taut_motion_of(theta, length, l_dot, theta_dot, fx, fy, f_r, f_theta,
                                                               m, m_a, n_r, n_theta, mu, l_ddot, f_extra, w_line)
            machine = tension - friction
        r_ddot = l_ddot
        # T(s) is concave along the line (d2T/ds2 = -mu theta'^2): its least value is at an end
        least = min(tension, tension_wing)
    mechanical = tension * l_dot
    shaft = machine * l_dot
    electrical = electrical_power(shaft, p)
    dydt[Y_THETA] = theta_dot
    dydt[Y_THETA_DOT] = theta_ddot
    dydt[Y_LENGTH] = l_dot
    dydt[Y_ENERGY] = mechanical
    if dynamic:
        dydt[slots[S_REEL_SPEED]] = l_ddot
    if slots[S_ELECTRICAL] >= 0:
        dydt[slots[S_ELECTRICAL]] = electrical
        dydt[slots[S_WINCH_LOSS]] = friction * l_dot + shaft - electrical
    if slots[S_LIMIT_TIME] >= 0:
        dydt[slots[S_LIMIT_TIME]] = 1.0 if limited else 0.0
    if slots[S_BETA] >= 0:
        dydt[slots[S_BETA]] = beta_rate
    if slots[S_LEAD] >= 0:
        dydt[slots[S_LEAD]] = lead_rate(beta_command, y, slots, p)
    if slots[S_SLACK] >= 0:
        dydt[slots[S_RADIUS]] = r_dot
        dydt[slots[S_RADIUS_RATE]] = r_ddot
        dydt[slots[S_SLACK]] = 0.0
        dydt[slots[S_SLACK_TIME]] = 1.0 if slack else 0.0
        dydt[slots[S_SNAPS]] = 0.0
        dydt[slots[S_SNAP_LOSS]] = 0.0
        if slots[S_LINE_LOSS] >= 0:
            dydt[slots[S_LINE_LOSS]] = 0.0
    state_rates(t, y, model, phase, wind, dydt)
    write_outputs(aux, max(tension, 0.0) if p[P_SLACK] > 0.0 else tension, alpha, math.sqrt(vax * vax + vay * vay),
                  beta, mechanical, c_l, c_d, q * c_l, q * c_d, electrical, machine, l_dot, beta_command, least, demand,
                  wind, direction)
