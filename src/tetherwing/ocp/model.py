"""The symbolic right-hand side: the terms of ``terms`` assembled into the tethered wing, the rigid boom and the winch.

``wing_flow`` is the aerodynamics of a wing at r = r u_r for a bridle angle (or an angle of attack), with the
lumped tether drag's share of C_D where the scenario takes that model; ``tether_motion`` and ``boom_motion``
the two systems' equations of motion: the thesis's (Appendix A: A.3.2 lines 52-57, A.1.2 lines 61-65) where
no effect beyond it acts on the line, else the corrected realistic ones (``physics.realistic.taut_motion``:
the wing's added mass with its force beyond the added inertia, the line's mass and angular momentum, the
moment of the line's distributed cross-flow drag); ``winch_power`` the drum's machine force, electrical
power and losses. The same branch as the simulator's ``taut_motion_of`` picks the formulas, so that a
neutral effect changes no bit.

``rhs_function`` packs them as a CasADi Function of (theta, theta', l, l', l'', beta, beta') with the
simulator's outputs, for the test against ``physics.dynamics.rhs_at``.
"""

from __future__ import annotations

from .backend import ca

from . import terms


def wing_flow(phys, section, theta, theta_dot, radius, radius_rate, beta=None, alpha=None):
    """Apparent wind, angles and aerodynamic force of the wing (``physics.aerodynamics.wing_force``).

    Give ``beta`` (the bridle angle sets alpha = beta - gamma) or ``alpha`` (then beta = alpha + gamma is the
    bridle angle that flies it, as ``physics.laws.alpha_tracking_law``). For the tethered wing with the lumped
    tether drag, C_D carries the tether's share C_D,t d l / (4 S) (``physics.tether_drag``), l = ``radius``.

    Returns
    -------
    dict
        vax, vay [m s⁻¹], speed [m s⁻¹], gamma, alpha, beta [rad], c_l, c_d (3D, with the lumped tether share)
        [-], fx, fy, q [N], f_r, f_theta [N], lift, drag [N].
    """
    vax, vay = terms.apparent_wind(theta, theta_dot, radius, radius_rate, phys.wind_speed_m_s)
    gamma = terms.inflow_angle(theta, vax, vay)
    if alpha is None:
        alpha = beta - gamma
    else:
        beta = alpha + gamma
    c_l, c_d = terms.wing_coefficients(alpha, section, phys.aspect_ratio, phys.span_efficiency, phys.lift_factor)
    if not phys.boom and phys.lumped_drag:
        c_d = c_d + terms.lumped_drag_share(radius, phys.tether_drag_coefficient, phys.tether_diameter_m,
                                            phys.area_m2)
    fx, fy, q = terms.aerodynamic_force(vax, vay, c_l, c_d, phys.density_kg_m3, phys.area_m2)
    f_r, f_theta = terms.polar_components(theta, fx, fy)
    return dict(vax=vax, vay=vay, speed=ca.sqrt(vax * vax + vay * vay), gamma=gamma, alpha=alpha, beta=beta,
                c_l=c_l, c_d=c_d, fx=fx, fy=fy, q=q, f_r=f_r, f_theta=f_theta, lift=q * c_l, drag=q * c_d)


def _forces_with_added_mass(phys, flow, theta, theta_dot, beta, beta_rate):
    """(F_r, F_theta, n_r, n_theta): the aerodynamic force in the polar frame plus the added-mass force beyond the
    added inertia (the chord turning at theta' - beta', a steady fluid), in ``realistic.general_rhs``'s order."""
    c = ca.cos(theta)
    s = ca.sin(theta)
    fx, fy, vax, vay = flow["fx"], flow["fy"], flow["vax"], flow["vay"]
    f_r = c * fx + s * fy
    f_theta = c * fy - s * fx
    if phys.added_mass_kg == 0.0:
        return f_r, f_theta, 0.0, 0.0
    n_r, n_theta = terms.chord_normal(beta)
    g_r, g_theta = terms.fluid_force(phys.added_mass_kg, n_r, n_theta, theta_dot - beta_rate, -(c * vax + s * vay),
                                     -(c * vay - s * vax), 0.0, 0.0)
    return f_r + g_r, f_theta + g_theta, n_r, n_theta


def tether_motion(phys, flow, theta, theta_dot, length, length_rate, length_accel, beta=None, beta_rate=0.0):
    """theta'' [rad s⁻²], the tension at the drum T_0 and at the wing T_l [N], and the drum power T_0 l' [W].

    ``length_accel`` is l'' [m s⁻²]: the reel acceleration (the control, or the speed loop's). Without an effect
    on the line the thesis's massless tether (T_0 = T_l = F . u_r + m l theta'^2 - m l''); else the corrected
    taut line (``terms.taut_motion``) with the added-mass force (``beta``, ``beta_rate``: the bridle angle and
    its rate [rad, rad s⁻¹]) and the tether's drag moment over l.
    """
    fx, fy = flow["fx"], flow["fy"]
    m = phys.wing_mass_kg
    if phys.thesis_line:
        theta_ddot = terms.tether_angular_acceleration(theta, theta_dot, length, length_rate, fx, fy, m)
        tension = terms.tether_tension(theta, theta_dot, length, fx, fy, m, length_accel)
        return dict(theta_ddot=theta_ddot, tension=tension, tension_wing=tension, drag_moment=ca.SX(0.0),
                    power=terms.drum_power(tension, length_rate))
    f_r, f_theta, n_r, n_theta = _forces_with_added_mass(phys, flow, theta, theta_dot, beta, beta_rate)
    if phys.distributed_drag:
        moment = terms.tether_drag_moment(ca.sin(theta), phys.wind_speed_m_s, theta_dot, length, phys.density_kg_m3,
                                          phys.tether_diameter_m, phys.tether_drag_coefficient)
        f_extra = moment / length
    else:
        moment = f_extra = 0.0
    theta_ddot, tension, tension_wing = terms.taut_motion(length, length_rate, theta_dot, f_r, f_theta + f_extra, m,
                                                          phys.added_mass_kg, n_r, n_theta, phys.line_density_kg_m,
                                                          length_accel)
    return dict(theta_ddot=theta_ddot, tension=tension, tension_wing=tension_wing, drag_moment=ca.SX(moment),
                power=terms.drum_power(tension, length_rate))


def boom_motion(phys, flow, theta, theta_dot, beta=None, beta_rate=0.0):
    """theta'' [rad s⁻²], generator power k_gen theta'^2 [W] and the wing's radial pull on the boom tip [N] (with the
    added mass, ``realistic._boom_rhs`` and the pull of its radial balance)."""
    fx, fy = flow["fx"], flow["fy"]
    m, arm = phys.wing_mass_kg, phys.boom_length_m
    power = terms.generator_power(theta_dot, phys.generator_constant_N_m_s)
    if phys.added_mass_kg == 0.0:
        tau = terms.torque_of_force(theta, fx, fy, arm)
        theta_ddot = terms.boom_angular_acceleration(tau, theta_dot, phys.generator_constant_N_m_s,
                                                     phys.inertia_kg_m2)
        pull = terms.tether_tension(theta, theta_dot, arm, fx, fy, m, 0.0)
        return dict(theta_ddot=theta_ddot, tension=pull, power=power)
    f_r, f_theta, n_r, n_theta = _forces_with_added_mass(phys, flow, theta, theta_dot, beta, beta_rate)
    m_a = phys.added_mass_kg
    theta_ddot = terms.boom_angular_acceleration_added_mass(theta_dot, f_theta, arm, m_a, n_r, n_theta,
                                                            phys.generator_constant_N_m_s, phys.inertia_kg_m2)
    a_r = -arm * theta_dot * theta_dot
    pull = f_r - m * a_r - m_a * n_r * (n_r * a_r + n_theta * arm * theta_ddot)
    return dict(theta_ddot=theta_ddot, tension=pull, power=power)


def winch_power(winch, tension, reel_speed, reel_accel, generated):
    """The machine's force [N], shaft and electrical power [W] and the losses [W] (``physics.winch``).

    ``generated`` is the generated part of the shaft power (``terms.electrical_power``): max(P, 0) gives
    the simulator's electrical power.
    """
    friction = terms.friction_force(reel_speed, winch.viscous_N_s_m, winch.coulomb_N)
    force = terms.machine_force(tension, winch.drum_mass_kg, reel_accel, friction)
    shaft = force * reel_speed
    electrical = terms.electrical_power(shaft, generated, winch.generator_efficiency, winch.motor_efficiency)
    return dict(friction=friction, machine_force=force, shaft_power=shaft, electrical_power=electrical,
                loss=terms.winch_loss(friction, reel_speed, shaft, electrical))


RHS_INPUTS = ("theta", "theta_dot", "l", "l_dot", "l_ddot", "beta", "beta_rate")
RHS_OUTPUTS = ("theta_ddot", "power", "tension", "alpha", "speed", "c_l", "c_d", "lift", "drag", "electrical_power",
               "machine_force", "winch_loss", "tension_wing", "least_tension")


def rhs_function(phys, section, name="rhs"):
    """CasADi Function (theta, theta', l, l', l'', beta, beta') -> the right-hand side and the simulator's outputs.

    Outputs (``RHS_OUTPUTS``): theta'' [rad s⁻²], power [W] (drum or generator), tension [N] (at the drum; the
    boom: radial pull), alpha [rad], |v_a| [m s⁻¹], C_L, C_D [-], L, D [N], electrical power [W], machine force
    [N], winch loss [W], the tension at the wing [N] and the least tension along the line min(T_0, T_l) [N]. For
    the boom l, l', l'' are ignored (r = l_b); the electrical terms are the mechanical ones where no winch is
    modelled (generated = max(P, 0) exactly, as the simulator's branch).
    """
    theta, theta_dot, length, l_dot, l_ddot, beta, beta_rate = (ca.SX.sym(n) for n in RHS_INPUTS)
    if phys.boom:
        flow = wing_flow(phys, section, theta, theta_dot, phys.boom_length_m, 0.0, beta=beta)
        motion = boom_motion(phys, flow, theta, theta_dot, beta, beta_rate)
        electrical, machine, loss = motion["power"], ca.SX(0.0), ca.SX(0.0)
        tension_wing = motion["tension"]
    else:
        flow = wing_flow(phys, section, theta, theta_dot, length, l_dot, beta=beta)
        motion = tether_motion(phys, flow, theta, theta_dot, length, l_dot, l_ddot, beta, beta_rate)
        w = winch_power(phys.winch, motion["tension"], l_dot, l_ddot, ca.SX(0.0))
        generated = ca.fmax(w["shaft_power"], 0.0)
        w = winch_power(phys.winch, motion["tension"], l_dot, l_ddot, generated)
        electrical, machine, loss = w["electrical_power"], w["machine_force"], w["loss"]
        tension_wing = motion["tension_wing"]
    outputs = [motion["theta_ddot"], motion["power"], motion["tension"], flow["alpha"], flow["speed"], flow["c_l"],
               flow["c_d"], flow["lift"], flow["drag"], electrical, machine, loss, tension_wing,
               ca.fmin(motion["tension"], tension_wing)]
    return ca.Function(name, [theta, theta_dot, length, l_dot, l_ddot, beta, beta_rate], outputs, list(RHS_INPUTS),
                       list(RHS_OUTPUTS))
