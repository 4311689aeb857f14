"""Reference formulas of the tethered wing's realistic effects, from an independent derivation.

Plain Python and numpy on explicit floats; nothing here imports tetherwing. The derivation is
``scripts/derive_realistic.md`` (steps in words) and ``scripts/derive_realistic.py`` (sympy, which checks each
identity). ``tests/test_realistic_reference.py`` compares tetherwing's right-hand side and mode switch against
these functions.

Conventions (SI, radians). The wing is a point at r u_r, u_r = (cos theta, sin theta), u_theta = k x u_r; the
tether is straight from the ground station at the origin, of drum length l and reel speed l'. The wind is
V (cos phi, sin phi), uniform. Vectors are given by their polar components (along u_r, along u_theta) at the
wing's angle theta. The chord is c = cos(beta) u_r - sin(beta) u_theta, its normal n = k x c = sin(beta) u_r +
cos(beta) u_theta, which turns at omega = theta' - beta'. u = v_wing - V is the wing's velocity through the
fluid, U_n = n . u and U_c = c . u its components; the fluid's impulse is P = m_a n U_n, the added-mass force
-dP/dt.
"""

import math

SIGN_EPS = 0.15  # [m s-1] width of the smooth sign of the drum's Coulomb friction (the model's choice)


# --- frames and flow -------------------------------------------------------------------------------------------

def chord_normal(beta):
    """(n_r, n_theta) of the chord's normal n = k x c [-]."""
    return math.sin(beta), math.cos(beta)


def chord_direction(beta):
    """(c_r, c_theta) of the chord c, at the inertial angle theta - beta [-]."""
    return math.cos(beta), -math.sin(beta)


def relative_velocity(theta, r, r_dot, theta_dot, wind, phi):
    """(u_r, u_theta) of u = v_wing - V [m s-1], the wing at r u_r moving at (r', r theta')."""
    psi = theta - phi
    return r_dot - wind * math.cos(psi), r * theta_dot + wind * math.sin(psi)


def wind_rate(theta, wind, phi, wind_dot, phi_dot):
    """Polar components of dV/dt [m s-2] for V(t) (cos phi(t), sin phi(t))."""
    psi = phi - theta
    return (wind_dot * math.cos(psi) - wind * phi_dot * math.sin(psi),
            wind_dot * math.sin(psi) + wind * phi_dot * math.cos(psi))


def fold(angle):
    """angle folded into (-pi, pi] [rad]."""
    a = math.fmod(angle + math.pi, 2.0 * math.pi)
    if a <= 0.0:
        a += 2.0 * math.pi
    return a - math.pi


def inflow_angle(va_r, va_theta):
    """gamma [rad]: the signed angle from the apparent wind v_a to u_r (v_a lies at theta - gamma)."""
    return math.atan2(-va_theta, va_r)


def wing_force(va_r, va_theta, c_lift, c_drag, density, area):
    """(F_r, F_theta) [N] of F = q (C_D lambda_D + C_L k x lambda_D), q = rho S |v_a|^2 / 2."""
    speed = math.hypot(va_r, va_theta)
    q = 0.5 * density * area * speed * speed
    lr, lt = va_r / speed, va_theta / speed
    return q * (c_drag * lr - c_lift * lt), q * (c_drag * lt + c_lift * lr)


def added_mass(density, chord, span):
    """m_a = rho pi c^2 b / 4 [kg], the flat plate's added mass normal to its chord."""
    return density * math.pi * chord * chord * span / 4.0


def line_density(material_density, diameter):
    """mu = rho_t pi d^2 / 4 [kg m-1]."""
    return material_density * math.pi * diameter * diameter / 4.0


def munk_moment(m_a, u_n, u_c):
    """The fluid's couple on the wing about its own point, -(u x P) . k = -m_a U_n U_c [N m]."""
    return -m_a * u_n * u_c


def munk_power(m_a, omega, u_n, u_c):
    """Power [W] the bridle puts into wing and fluid holding the chord against the Munk moment: m_a omega U_n U_c."""
    return m_a * omega * u_n * u_c


# --- tether drag ------------------------------------------------------------------------------------------------

def tether_drag_moment(theta, theta_dot, length, wind, phi, density, diameter, drag_coefficient):
    """Moment [N m] about the ground station of the straight line's cross-flow drag.

    v_perp(s) = -V sin(theta - phi) - s theta' = a + b s (the fluid's velocity across the line at s; the reel
    speed runs along the line and adds none); drag per length 1/2 rho d C |v_perp| v_perp along u_theta, so
    M = 1/2 rho d C int_0^l s |v_perp| v_perp ds = 1/2 rho d C sum over the pieces of constant sign of
    sign x [G], G(s) = a^2 s^2/2 + 2 a b s^3/3 + b^2 s^4/4, split where v_perp = 0 inside (0, l).
    """
    a = -wind * math.sin(theta - phi)
    b = -theta_dot

    def g(s):
        return a * a * s * s / 2.0 + 2.0 * a * b * s ** 3 / 3.0 + b * b * s ** 4 / 4.0

    edges = [0.0, length]
    if b != 0.0 and 0.0 < -a / b < length:
        edges = [0.0, -a / b, length]
    total = 0.0
    for s0, s1 in zip(edges[:-1], edges[1:]):
        mid = a + b * 0.5 * (s0 + s1)
        total += math.copysign(1.0, mid) * (g(s1) - g(s0)) if mid != 0.0 else 0.0
    return 0.5 * density * diameter * drag_coefficient * total


def lumped_tether_drag(va_r, va_theta, length, density, diameter, drag_coefficient):
    """(F_r, F_theta) [N] of the quarter rule: a drag 1/2 rho |v_a|^2 C d l / 4 at the wing along its apparent wind."""
    speed = math.hypot(va_r, va_theta)
    force = 0.5 * density * speed * drag_coefficient * diameter * length / 4.0
    return force * va_r, force * va_theta


# --- the drum ---------------------------------------------------------------------------------------------------

def friction(reel_speed, viscous, coulomb):
    """F_f = c_v l' + F_c l' / sqrt(l'^2 + eps^2) [N]."""
    return viscous * reel_speed + coulomb * reel_speed / math.sqrt(reel_speed * reel_speed + SIGN_EPS * SIGN_EPS)


def electrical(shaft_power, eta_generator, eta_motor):
    """Electrical power [W] (or energy [J]) of a mechanical one at the machine: eta_g P generating, P / eta_m
    motoring."""
    return eta_generator * shaft_power if shaft_power >= 0.0 else shaft_power / eta_motor


def speed_control(command, reel_speed, time_constant, speed_limit=math.inf, accel_limit=math.inf):
    """l'' [m s-2] of speed control: (command within the speed limit - l') / tau, within the acceleration limit."""
    target = min(max(command, -speed_limit), speed_limit)
    return min(max((target - reel_speed) / time_constant, -accel_limit), accel_limit)


def actuator_rate(beta_command, beta, time_constant, rate_limit=math.inf):
    """beta' [rad s-1] of the bridle actuator: fold(beta_cmd - beta) / tau within the rate limit."""
    return min(max(fold(beta_command - beta) / time_constant, -rate_limit), rate_limit)


# --- taut line --------------------------------------------------------------------------------------------------

def _added_mass_terms(m_a, beta, beta_dot, theta_dot, u, wind_dot):
    """n, c, U_n, U_c, n . V', omega: the pieces of the added-mass force."""
    n_r, n_t = chord_normal(beta)
    c_r, c_t = chord_direction(beta)
    u_n = n_r * u[0] + n_t * u[1]
    u_c = c_r * u[0] + c_t * u[1]
    n_vd = n_r * wind_dot[0] + n_t * wind_dot[1]
    return n_r, n_t, u_n, u_c, n_vd, theta_dot - beta_dot


def added_mass_force(m_a, beta, beta_dot, theta_dot, u, wind_dot, acc):
    """(F_r, F_theta) [N] of F_am = -m_a n (n . (a - V')) + m_a omega (c U_n + n U_c), a the wing's acceleration."""
    n_r, n_t, u_n, u_c, n_vd, om = _added_mass_terms(m_a, beta, beta_dot, theta_dot, u, wind_dot)
    c_r, c_t = chord_direction(beta)
    na = n_r * acc[0] + n_t * acc[1] - n_vd
    return (-m_a * n_r * na + m_a * om * (c_r * u_n + n_r * u_c),
            -m_a * n_t * na + m_a * om * (c_t * u_n + n_t * u_c))


def tension_along(s, tension_wing, length, length_ddot, theta_dot, mu):
    """T(s) [N] = T_l - mu [l'' (l - s) - theta'^2 (l^2 - s^2) / 2]: concave in s, least at an end."""
    return tension_wing - mu * (length_ddot * (length - s) - theta_dot ** 2 * (length ** 2 - s ** 2) / 2.0)


def _tensions(f_r, f_am_r, m, length, length_ddot, theta_dot, mu):
    a_r = length_ddot - length * theta_dot ** 2
    t_l = f_r + f_am_r - m * a_r
    t_0 = t_l + mu * length ** 2 * theta_dot ** 2 / 2.0 - mu * length * length_ddot
    return t_l, t_0


def taut_prescribed(length, length_dot, length_ddot, theta_dot, f_r, f_theta, drag_moment, m, m_a, beta, beta_dot,
                    u, wind_dot, mu):
    """The taut line with l'' given (drum case a).

    Parameters: l [m], l' [m s-1], l'' [m s-2], theta' [rad s-1]; the aerodynamic force (F_r, F_theta) [N] at
    the wing; the line's drag moment [N m]; wing mass and added mass [kg]; beta [rad], beta' [rad s-1];
    u = (u_r, u_theta) [m s-1] and V' (polar) [m s-2]; line density mu [kg m-1].

    Returns a dict: theta_ddot [rad s-2], tension_wing T_l, tension_drum T_0 and tension_least
    min(T_0, T_l) [N].

    [(m + m_a n_t^2) l + mu l^2 / 3] theta'' = F_theta + M_d / l - (2 m + 2 m_a n_t^2 + mu l) l' theta'
        - m_a n_r n_t (l'' - l theta'^2) + m_a n_t (n . V') + m_a omega (n_t U_c - n_r U_n).
    """
    n_r, n_t, u_n, u_c, n_vd, om = _added_mass_terms(m_a, beta, beta_dot, theta_dot, u, wind_dot)
    num = (f_theta + drag_moment / length - (2.0 * m + 2.0 * m_a * n_t ** 2 + mu * length) * length_dot * theta_dot
           - m_a * n_r * n_t * (length_ddot - length * theta_dot ** 2) + m_a * n_t * n_vd
           + m_a * om * (n_t * u_c - n_r * u_n))
    theta_ddot = num / ((m + m_a * n_t ** 2) * length + mu * length ** 2 / 3.0)
    acc = (length_ddot - length * theta_dot ** 2, length * theta_ddot + 2.0 * length_dot * theta_dot)
    f_am_r = added_mass_force(m_a, beta, beta_dot, theta_dot, u, wind_dot, acc)[0]
    t_l, t_0 = _tensions(f_r, f_am_r, m, length, length_ddot, theta_dot, mu)
    return {"theta_ddot": theta_ddot, "tension_wing": t_l, "tension_drum": t_0, "tension_least": min(t_0, t_l)}


def taut_mass_matrix(length, m, m_a, beta, mu, drum_mass):
    """The kinetic energy's matrix in (theta', l') of wing (with added mass), line and drum [kg m2, kg m, kg]."""
    n_r, n_t = chord_normal(beta)
    return ((m + m_a * n_t ** 2) * length ** 2 + mu * length ** 3 / 3.0, m_a * n_r * n_t * length,
            drum_mass + m + m_a * n_r ** 2 + mu * length)


def taut_free_drum(length, length_dot, theta_dot, f_r, f_theta, drag_moment, m, m_a, beta, beta_dot, u, wind_dot,
                   mu, drum_mass, machine_force, friction_force):
    """The taut line with a drum of mass M (drum case b): M l'' = T_0 - F_m - F_f.

    Returns a dict: theta_ddot, length_ddot and the tensions as ``taut_prescribed``.

    | (m + m_a n_t^2) l^2 + mu l^3/3   m_a n_r n_t l      | |theta''|   | l R_theta |
    | m_a n_r n_t l                    M + m + m_a n_r^2 + mu l | |l''| = | R_l |
    R_theta = F_theta + M_d/l - (2m + 2 m_a n_t^2 + mu l) l' theta' + m_a n_r n_t l theta'^2 + m_a n_t (n.V')
              + m_a omega (n_t U_c - n_r U_n)
    R_l = F_r + (m + m_a n_r^2) l theta'^2 + mu l^2 theta'^2 / 2 - 2 m_a n_r n_t l' theta' + m_a n_r (n.V')
          + m_a omega (n_t U_n + n_r U_c) - F_m - F_f
    """
    n_r, n_t, u_n, u_c, n_vd, om = _added_mass_terms(m_a, beta, beta_dot, theta_dot, u, wind_dot)
    l, ld, w = length, length_dot, theta_dot
    r_th = (f_theta + drag_moment / l - (2.0 * m + 2.0 * m_a * n_t ** 2 + mu * l) * ld * w + m_a * n_r * n_t * l * w * w
            + m_a * n_t * n_vd + m_a * om * (n_t * u_c - n_r * u_n))
    r_l = (f_r + (m + m_a * n_r ** 2) * l * w * w + mu * l * l * w * w / 2.0 - 2.0 * m_a * n_r * n_t * ld * w
           + m_a * n_r * n_vd + m_a * om * (n_t * u_n + n_r * u_c) - machine_force - friction_force)
    a11, a12, a22 = taut_mass_matrix(l, m, m_a, beta, mu, drum_mass)
    det = a11 * a22 - a12 * a12
    theta_ddot = (a22 * l * r_th - a12 * r_l) / det
    length_ddot = (a11 * r_l - a12 * l * r_th) / det
    acc = (length_ddot - l * w * w, l * theta_ddot + 2.0 * ld * w)
    f_am_r = added_mass_force(m_a, beta, beta_dot, theta_dot, u, wind_dot, acc)[0]
    t_l, t_0 = _tensions(f_r, f_am_r, m, l, length_ddot, w, mu)
    return {"theta_ddot": theta_ddot, "length_ddot": length_ddot, "tension_wing": t_l, "tension_drum": t_0,
            "tension_least": min(t_0, t_l)}


# --- free flight ------------------------------------------------------------------------------------------------

def free_flight(radius, radius_dot, theta_dot, f_r, f_theta, m, m_a, beta, beta_dot, u, wind_dot):
    """(r'' [m s-2], theta'' [rad s-2]) of the wing on a slack line: (m I + m_a n n^T) a = b,
    b = F + m_a n (n . V') + m_a omega (c U_n + n U_c), solved as a = (b - m_a/(m + m_a) n (n . b)) / m."""
    n_r, n_t, u_n, u_c, n_vd, om = _added_mass_terms(m_a, beta, beta_dot, theta_dot, u, wind_dot)
    c_r, c_t = chord_direction(beta)
    b_r = f_r + m_a * n_r * n_vd + m_a * om * (c_r * u_n + n_r * u_c)
    b_t = f_theta + m_a * n_t * n_vd + m_a * om * (c_t * u_n + n_t * u_c)
    nb = n_r * b_r + n_t * b_t
    k = m_a / (m + m_a)
    a_r = (b_r - k * n_r * nb) / m
    a_t = (b_t - k * n_t * nb) / m
    return a_r + radius * theta_dot ** 2, (a_t - 2.0 * radius_dot * theta_dot) / radius


# --- the snap and the slack line --------------------------------------------------------------------------------

def wing_matrix(m, m_a, beta):
    """(A_rr, A_rt, A_tt) of A = m I + m_a n n^T [kg]."""
    n_r, n_t = chord_normal(beta)
    return m + m_a * n_r ** 2, m_a * n_r * n_t, m + m_a * n_t ** 2


def _jump_energy(length, m, m_a, beta, mu, r_dot, theta_dot, l_dot_post, theta_dot_post, line_speed=0.0):
    a_rr, a_rt, a_tt = wing_matrix(m, m_a, beta)
    dr = l_dot_post - r_dot
    dt = length * (theta_dot_post - theta_dot)
    return (0.5 * (a_rr * dr * dr + 2.0 * a_rt * dr * dt + a_tt * dt * dt)
            + line_kinetic_energy(length, l_dot_post - line_speed, theta_dot_post, mu))


def snap_prescribed(length, length_dot, radius_dot, theta_dot, m, m_a, beta, mu, line_speed=0.0):
    """The snap with the drum's speed prescribed (case a), the slack line not turning before it and moving along
    itself at ``line_speed`` [m s-1] (0: at rest; tetherwing's model hauls the slack line with the drum, l'-).

    Returns a dict: theta_dot (after), radius_dot (= l'), impulse_wing Pi_l and impulse_drum Pi_0 [N s] (the
    tension's impulses at the wing and at the drum), lost [J] (Carnot: the kinetic energy of the jump in the
    mass metric of wing, added mass and line) and drum_work = Pi_0 l' [J] (what the drum takes).
    """
    a_rr, a_rt, a_tt = wing_matrix(m, m_a, beta)
    l, ld = length, length_dot
    theta_dot_post = (a_tt * l * theta_dot + a_rt * (radius_dot - ld)) / (a_tt * l + mu * l * l / 3.0)
    pi_l = a_rr * (radius_dot - ld) - a_rt * l * (theta_dot_post - theta_dot)
    pi_0 = pi_l - mu * l * (ld - line_speed)
    lost = _jump_energy(l, m, m_a, beta, mu, radius_dot, theta_dot, ld, theta_dot_post, line_speed)
    return {"theta_dot": theta_dot_post, "radius_dot": ld, "impulse_wing": pi_l, "impulse_drum": pi_0,
            "lost": lost, "drum_work": pi_0 * ld}


def snap_drum(length, length_dot, radius_dot, theta_dot, m, m_a, beta, mu, drum_mass, line_speed=0.0):
    """The snap with a drum of mass M (case b): mass . (theta'+, l'+) = the generalised momenta before (the slack
    line's radial momentum mu l ``line_speed`` among them, as for ``snap_prescribed``).

    Returns a dict: theta_dot, length_dot (= r' after), impulse_wing, impulse_drum = M (l'+ - l'-), lost [J]
    and drum_energy = M (l'+^2 - l'-^2) / 2 [J] (the impulse's work on the drum).
    """
    a_rr, a_rt, a_tt = wing_matrix(m, m_a, beta)
    l = length
    k11, k12, k22 = taut_mass_matrix(l, m, m_a, beta, mu, drum_mass)
    p1 = a_tt * l * l * theta_dot + a_rt * l * radius_dot
    p2 = a_rt * l * theta_dot + a_rr * radius_dot + drum_mass * length_dot + mu * l * line_speed
    det = k11 * k22 - k12 * k12
    theta_dot_post = (k22 * p1 - k12 * p2) / det
    l_dot_post = (k11 * p2 - k12 * p1) / det
    pi_l = a_rr * (radius_dot - l_dot_post) - a_rt * l * (theta_dot_post - theta_dot)
    lost = (_jump_energy(l, m, m_a, beta, mu, radius_dot, theta_dot, l_dot_post, theta_dot_post, line_speed)
            + 0.5 * drum_mass * (l_dot_post - length_dot) ** 2)
    return {"theta_dot": theta_dot_post, "length_dot": l_dot_post, "impulse_wing": pi_l,
            "impulse_drum": drum_mass * (l_dot_post - length_dot), "lost": lost,
            "drum_energy": 0.5 * drum_mass * (l_dot_post ** 2 - length_dot ** 2)}


# --- energies and momenta ---------------------------------------------------------------------------------------

def line_kinetic_energy(length, length_dot, theta_dot, mu):
    """The straight line's kinetic energy mu l l'^2 / 2 + mu l^3 theta'^2 / 6 [J] (booked as lost at slackening)."""
    return mu * length * length_dot ** 2 / 2.0 + mu * length ** 3 * theta_dot ** 2 / 6.0


def line_angular_momentum(length, theta_dot, mu):
    """mu l^3 theta' / 3 [kg m2 s-1] about the ground station."""
    return mu * length ** 3 * theta_dot / 3.0


def wing_momentum(radius, radius_dot, theta_dot, m, m_a, beta, u):
    """(p_r, p_theta) [kg m s-1] of the wing's momentum with the fluid's impulse, m v + m_a n U_n."""
    n_r, n_t = chord_normal(beta)
    u_n = n_r * u[0] + n_t * u[1]
    return m * radius_dot + m_a * n_r * u_n, m * radius * theta_dot + m_a * n_t * u_n


def wing_fluid_energy(radius, radius_dot, theta_dot, m, m_a, beta, u):
    """m |v|^2 / 2 + m_a U_n^2 / 2 [J]: the wing's kinetic energy and the fluid's."""
    n_r, n_t = chord_normal(beta)
    u_n = n_r * u[0] + n_t * u[1]
    return 0.5 * m * (radius_dot ** 2 + (radius * theta_dot) ** 2) + 0.5 * m_a * u_n ** 2
