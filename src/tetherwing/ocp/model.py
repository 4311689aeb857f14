"""The symbolic right-hand side: the terms of ``terms`` assembled into the tethered wing, the rigid boom and the winch.

``wing_flow`` is the aerodynamics of a wing at r = r u_r for a bridle angle (or an angle of attack),
``tether_motion`` and ``boom_motion`` the two systems' equations of motion (Appendix A: A.3.2 lines 52-57,
A.1.2 lines 61-65), ``winch_power`` the drum's machine force, electrical power and losses. Where the
realistic effects enter when they come: the tether's drag adds to the forces of ``wing_flow`` (a force or
a moment of its own), its mass and the added mass to the inertia of ``tether_motion``; each is one term
of ``terms`` and one line here.

``rhs_function`` packs them as a CasADi Function of (theta, theta', l, l', l'', beta) with the
simulator's outputs, for the test against ``physics.dynamics.rhs_at``.
"""

from __future__ import annotations

from .backend import ca

from . import terms


def wing_flow(phys, section, theta, theta_dot, radius, radius_rate, beta=None, alpha=None):
    """Apparent wind, angles and aerodynamic force of the wing (``physics.aerodynamics.wing_force``).

    Give ``beta`` (the bridle angle sets alpha = beta - gamma) or ``alpha`` (then beta = alpha + gamma is the
    bridle angle that flies it, as ``physics.laws.alpha_tracking_law``).

    Returns
    -------
    dict
        vax, vay [m s⁻¹], speed [m s⁻¹], gamma, alpha, beta [rad], c_l, c_d (3D) [-], fx, fy, q [N],
        f_r, f_theta [N], lift, drag [N].
    """
    vax, vay = terms.apparent_wind(theta, theta_dot, radius, radius_rate, phys.wind_speed_m_s)
    gamma = terms.inflow_angle(theta, vax, vay)
    if alpha is None:
        alpha = beta - gamma
    else:
        beta = alpha + gamma
    c_l, c_d = terms.wing_coefficients(alpha, section, phys.aspect_ratio, phys.span_efficiency, phys.lift_factor)
    fx, fy, q = terms.aerodynamic_force(vax, vay, c_l, c_d, phys.density_kg_m3, phys.area_m2)
    f_r, f_theta = terms.polar_components(theta, fx, fy)
    return dict(vax=vax, vay=vay, speed=ca.sqrt(vax * vax + vay * vay), gamma=gamma, alpha=alpha, beta=beta,
                c_l=c_l, c_d=c_d, fx=fx, fy=fy, q=q, f_r=f_r, f_theta=f_theta, lift=q * c_l, drag=q * c_d)


def tether_motion(phys, flow, theta, theta_dot, length, length_rate, length_accel):
    """theta'' [rad s⁻²], tension T [N] and drum power T l' [W] of the wing on a massless straight tether.

    ``length_accel`` is l'' [m s⁻²]: 0 in the thesis (the reel speed is constant inside a phase), the
    speed loop's where a winch is modelled; the tension carries its -m l'' (``physics.tether.tether_tension``).
    """
    fx, fy = flow["fx"], flow["fy"]
    m = phys.wing_mass_kg
    theta_ddot = terms.tether_angular_acceleration(theta, theta_dot, length, length_rate, fx, fy, m)
    tension = terms.tether_tension(theta, theta_dot, length, fx, fy, m, length_accel)
    return dict(theta_ddot=theta_ddot, tension=tension, power=terms.drum_power(tension, length_rate))


def boom_motion(phys, flow, theta, theta_dot):
    """theta'' [rad s⁻²], generator power k_gen theta'^2 [W] and the wing's radial pull on the boom tip [N]."""
    fx, fy = flow["fx"], flow["fy"]
    tau = terms.torque_of_force(theta, fx, fy, phys.boom_length_m)
    theta_ddot = terms.boom_angular_acceleration(tau, theta_dot, phys.generator_constant_N_m_s, phys.inertia_kg_m2)
    pull = terms.tether_tension(theta, theta_dot, phys.boom_length_m, fx, fy, phys.wing_mass_kg, 0.0)
    return dict(theta_ddot=theta_ddot, tension=pull,
                power=terms.generator_power(theta_dot, phys.generator_constant_N_m_s))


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


def rhs_function(phys, section, name="rhs"):
    """CasADi Function (theta, theta', l, l', l'', beta) -> the right-hand side and the simulator's outputs.

    Outputs, in order: theta'' [rad s⁻²], power [W] (drum or generator), tension [N] (the boom: radial
    pull), alpha [rad], |v_a| [m s⁻¹], C_L, C_D [-], L, D [N], electrical power [W], machine force [N],
    winch loss [W]. For the boom l, l', l'' are ignored (r = l_b); the electrical terms are the
    mechanical ones where no winch is modelled (generated = max(P, 0) exactly, as the simulator's branch).
    """
    theta, theta_dot, length, l_dot, l_ddot, beta = (ca.SX.sym(n) for n in ("theta", "theta_dot", "l", "l_dot",
                                                                             "l_ddot", "beta"))
    if phys.boom:
        flow = wing_flow(phys, section, theta, theta_dot, phys.boom_length_m, 0.0, beta=beta)
        motion = boom_motion(phys, flow, theta, theta_dot)
        electrical, machine, loss = motion["power"], ca.SX(0.0), ca.SX(0.0)
    else:
        flow = wing_flow(phys, section, theta, theta_dot, length, l_dot, beta=beta)
        motion = tether_motion(phys, flow, theta, theta_dot, length, l_dot, l_ddot)
        w = winch_power(phys.winch, motion["tension"], l_dot, l_ddot, ca.SX(0.0))
        shaft = w["shaft_power"]
        generated = ca.fmax(shaft, 0.0)
        w = winch_power(phys.winch, motion["tension"], l_dot, l_ddot, generated)
        electrical, machine, loss = w["electrical_power"], w["machine_force"], w["loss"]
    outputs = [motion["theta_ddot"], motion["power"], motion["tension"], flow["alpha"], flow["speed"], flow["c_l"],
               flow["c_d"], flow["lift"], flow["drag"], electrical, machine, loss]
    return ca.Function(name, [theta, theta_dot, length, l_dot, l_ddot, beta], outputs,
                       ["theta", "theta_dot", "l", "l_dot", "l_ddot", "beta"],
                       ["theta_ddot", "power", "tension", "alpha", "speed", "c_l", "c_d", "lift", "drag",
                        "electrical_power", "machine_force", "winch_loss"])
