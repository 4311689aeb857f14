"""An independent derivation of the realistic effects, checked by routes that do not share its algebra.

``reference_realistic`` holds the derived formulas (scripts/derive_realistic.md, checked symbolically by
scripts/derive_realistic.py). The first part checks the reference itself by routes that do not share its
algebra: the line as N beads, the added-mass force as the numerical rate of the fluid's impulse, the snap as a
least-squares projection, the drag moment by quadrature.
"""

import math

import numpy as np
import pytest
from scipy.integrate import quad

import reference_realistic as ref

# ================================================================================================================
# Part 1: the reference against routes that do not share its algebra
# ================================================================================================================


def beads(n, length, l_dot, theta, theta_dot, f_r, f_theta, m, mu, wind, phi, rho, d, cdt,
          l_ddot=None, drum_mass=None, machine=0.0, friction=0.0):
    """The line as n beads of mass mu l / n at the midpoints of n equal links, on the straight rotating line,
    each moving radially at l' with the line; cross-flow drag on each bead over its link. Newton bead by bead:
    the radial chain gives the link tensions from the wing's end, the angular momentum of wing and beads the
    rotation. Returns theta'', l'', the link tensions (drum end first) and the drag moment."""
    ds = length / n
    s = (np.arange(n) + 0.5) * ds
    mi = mu * ds
    v_perp = -wind * math.sin(theta - phi) - s * theta_dot
    drag = 0.5 * rho * d * cdt * np.abs(v_perp) * v_perp * ds
    m_d = float(np.sum(s * drag))
    inertia = m * length ** 2 + mi * np.sum(s ** 2)
    coriolis = (2.0 * m * length + 2.0 * mi * np.sum(s)) * l_dot * theta_dot
    theta_ddot = (length * f_theta + m_d - coriolis) / inertia
    if l_ddot is None:  # the drum: M l'' = T_0 - F_m - F_f, T_0 = F_r - m a_r(wing) - sum mi a_r(bead)
        l_ddot = ((f_r + m * length * theta_dot ** 2 + mi * np.sum(s) * theta_dot ** 2 - machine - friction)
                  / (drum_mass + m + mi * n))
    t_wing = f_r - m * (l_ddot - length * theta_dot ** 2)
    links = t_wing - np.concatenate((np.cumsum((mi * (l_ddot - s * theta_dot ** 2))[::-1])[::-1], [0.0]))
    return theta_ddot, l_ddot, links, m_d


def random_line_state(rng):
    return dict(length=rng.uniform(20.0, 300.0), l_dot=rng.uniform(-8.0, 8.0), theta=rng.uniform(-1.4, 1.4),
                theta_dot=rng.uniform(-0.4, 0.4) or 0.1, f_r=rng.uniform(-50.0, 300.0), f_theta=rng.uniform(-80.0, 80.0),
                m=rng.uniform(0.5, 3.0), mu=rng.uniform(1e-4, 2e-2), wind=rng.uniform(0.0, 15.0),
                phi=rng.uniform(-0.5, 0.5), rho=1.23, d=rng.uniform(5e-4, 5e-3), cdt=rng.uniform(0.5, 1.2))


def closed_line(st, l_ddot=None, drum_mass=None, machine=0.0, friction=0.0):
    m_d = ref.tether_drag_moment(st["theta"], st["theta_dot"], st["length"], st["wind"], st["phi"], st["rho"],
                                 st["d"], st["cdt"])
    common = dict(theta_dot=st["theta_dot"], f_r=st["f_r"], f_theta=st["f_theta"], drag_moment=m_d, m=st["m"],
                  m_a=0.0, beta=0.3, beta_dot=0.0, u=(0.0, 0.0), wind_dot=(0.0, 0.0), mu=st["mu"])
    if l_ddot is not None:
        out = ref.taut_prescribed(st["length"], st["l_dot"], l_ddot, **common)
        out["length_ddot"] = l_ddot
    else:
        out = ref.taut_free_drum(st["length"], st["l_dot"], drum_mass=drum_mass, machine_force=machine,
                                 friction_force=friction, **common)
    return out, m_d


@pytest.mark.parametrize("case", ["prescribed", "drum"])
def test_the_line_as_beads_converges_to_the_closed_forms(case):
    """theta'', l'', the drag moment: the bead sums converge to the closed forms as 1/n^2 (midpoint rule); the
    link tensions are the closed T(s) at the links' ends, least at one end of the line."""
    rng = np.random.default_rng(11)
    for _ in range(20):
        st = random_line_state(rng)
        kw = dict(l_ddot=rng.uniform(-3.0, 3.0)) if case == "prescribed" else \
            dict(drum_mass=rng.uniform(1.0, 50.0), machine=rng.uniform(0.0, 100.0), friction=rng.uniform(-5.0, 5.0))
        exact, m_d = closed_line(st, **kw)
        bead_kw = {k: v for k, v in st.items()}
        errors = []
        for n in (100, 200, 400):
            th_dd, l_dd, links, m_d_n = beads(n, **bead_kw, **kw)
            errors.append(abs(th_dd - exact["theta_ddot"]) / (abs(exact["theta_ddot"]) + 1e-3))
            drag_scale = 0.5 * st["rho"] * st["d"] * st["cdt"] * st["length"] ** 2 * (
                st["wind"] + abs(st["theta_dot"]) * st["length"]) ** 2
            assert m_d_n == pytest.approx(m_d, rel=1e-3, abs=10.0 / n ** 2 * drag_scale)
            assert l_dd == pytest.approx(exact["length_ddot"], rel=1e-12, abs=1e-12)
            s_links = np.arange(n + 1) * st["length"] / n
            t_closed = ref.tension_along(s_links, exact["tension_wing"], st["length"], exact["length_ddot"],
                                         st["theta_dot"], st["mu"])
            assert np.allclose(links, t_closed, rtol=1e-10, atol=1e-9 * np.max(np.abs(t_closed)))
            assert links[0] == pytest.approx(exact["tension_drum"], rel=1e-10, abs=1e-9)
            assert np.min(links) == pytest.approx(exact["tension_least"], rel=1e-10, abs=1e-9)
        assert errors[2] < 2e-5
        if errors[2] > 1e-11:  # quadratic convergence where the bead error is above rounding
            assert 3.0 < errors[0] / errors[1] < 5.0 and 3.0 < errors[1] / errors[2] < 5.0


def test_the_drag_moment_against_quadrature_with_and_without_a_sign_change():
    rng = np.random.default_rng(5)
    flips = 0
    for _ in range(200):
        st = random_line_state(rng)
        a, b = -st["wind"] * math.sin(st["theta"] - st["phi"]), -st["theta_dot"]
        root = -a / b
        inside = 0.0 < root < st["length"]
        flips += inside
        f = lambda s: 0.5 * st["rho"] * st["d"] * st["cdt"] * s * abs(a + b * s) * (a + b * s)  # noqa: E731
        num, _ = quad(f, 0.0, st["length"], points=[root] if inside else None, epsabs=0.0, epsrel=1e-12, limit=200)
        m_d = ref.tether_drag_moment(st["theta"], st["theta_dot"], st["length"], st["wind"], st["phi"], st["rho"],
                                     st["d"], st["cdt"])
        assert m_d == pytest.approx(num, rel=1e-10, abs=1e-12 * abs(f(st["length"])) * st["length"])
    assert flips > 20  # the piecewise branch was exercised


def test_the_quarter_rule_holds_in_still_air_at_constant_length_and_errs_elsewhere_as_derived():
    rng = np.random.default_rng(3)
    rho, d, cdt = 1.23, 0.002, 1.0
    for _ in range(50):
        length, theta, w = rng.uniform(10, 300), rng.uniform(-1.5, 1.5), rng.uniform(0.05, 0.5)
        exact = ref.tether_drag_moment(theta, w, length, 0.0, 0.0, rho, d, cdt)
        va = (0.0, -length * w)  # still air, l' = 0: the apparent wind is the wing's own motion
        f_r, f_t = ref.lumped_tether_drag(*va, length, rho, d, cdt)
        assert length * f_t == pytest.approx(exact, rel=1e-12)
        assert f_r == 0.0
        # reeling in still air: the lumped magnitude grows as sqrt(1 + q^2), q = l'/(l theta'); a radial force appears
        q = rng.uniform(-1.0, 1.0)
        f_r, f_t = ref.lumped_tether_drag(-q * length * w, -length * w, length, rho, d, cdt)
        assert length * f_t == pytest.approx(exact * math.sqrt(1.0 + q * q), rel=1e-12)
        assert abs(f_r) > 0.0
        # wind: lumped / exact = 1 - (2/3) (V/(l theta')) sin(theta - phi) + O(p^2)
        for p in (1e-3, 1e-2):
            wind = p * length * w
            exact = ref.tether_drag_moment(theta, w, length, wind, 0.0, rho, d, cdt)
            va = (wind * math.cos(theta), -wind * math.sin(theta) - length * w)
            lumped = length * ref.lumped_tether_drag(*va, length, rho, d, cdt)[1]
            assert lumped / exact == pytest.approx(1.0 - 2.0 / 3.0 * p * math.sin(theta), abs=3.0 * p * p)


def quarter_ratio(p, psi, q):
    """lumped / exact drag moment of scripts/derive_realistic.md, theta' > 0: p = V/(l theta'), psi = theta - phi,
    q = l'/(l theta'); x = p sin(psi), I(x) = int_0^1 s |x + s| (x + s) ds piecewise."""
    x = p * math.sin(psi)
    i = x * x / 2 + 2 * x / 3 + 0.25
    if -1.0 < x < 0.0:
        i -= x ** 4 / 6
    elif x <= -1.0:
        i = -i
    return (1 + x) * math.sqrt((1 + x) ** 2 + (p * math.cos(psi) - q) ** 2) / 4 / i


def test_the_quarter_rules_error_in_closed_form():
    """The normalised ratio (p, theta - phi, l'/(l theta')) against the reference's moments at random states."""
    rng = np.random.default_rng(4)
    for _ in range(200):
        length, w, theta, phi = rng.uniform(10, 300), rng.uniform(0.02, 0.5), rng.uniform(-1.5, 1.5), rng.uniform(-.3, .3)
        p, q = rng.uniform(0.0, 3.0), rng.uniform(-1.0, 1.0)
        wind, l_dot = p * length * w, q * length * w
        exact = ref.tether_drag_moment(theta, w, length, wind, phi, 1.23, 0.002, 1.0)
        va = (wind * math.cos(theta - phi) - l_dot, -wind * math.sin(theta - phi) - length * w)
        lumped = length * ref.lumped_tether_drag(*va, length, 1.23, 0.002, 1.0)[1]
        assert lumped / exact == pytest.approx(quarter_ratio(p, theta - phi, q), rel=1e-9)


def _cart(theta, polar_vec):
    c, s = math.cos(theta), math.sin(theta)
    return np.array([c * polar_vec[0] - s * polar_vec[1], s * polar_vec[0] + c * polar_vec[1]])


def _fluid_impulse(theta, beta, v_cart, wind, phi, m_a):
    """P = m_a n (n . (v - V)) as an inertial vector; n at the inertial angle theta - beta + pi/2."""
    n = np.array([-math.sin(theta - beta), math.cos(theta - beta)])
    return m_a * n * float(n @ (v_cart - wind * np.array([math.cos(phi), math.sin(phi)])))


def random_fluid_state(rng):
    return dict(theta=rng.uniform(-1.4, 1.4), theta_dot=rng.uniform(-0.5, 0.5), beta=rng.uniform(-2.0, 2.0),
                beta_dot=rng.uniform(-1.0, 1.0), wind=rng.uniform(0.0, 3.0), phi=rng.uniform(-0.5, 0.5),
                wind_dot=rng.uniform(-0.5, 0.5), phi_dot=rng.uniform(-0.2, 0.2), m=rng.uniform(0.5, 2.0),
                m_a=rng.uniform(0.0, 30.0), f_r=rng.uniform(-50, 50), f_theta=rng.uniform(-50, 50))


def test_the_free_flight_acceleration_makes_the_momentum_with_the_fluid_impulse_change_by_the_force():
    """d/dt (m v + P) = F, P = m_a n (n . (v - V)) differentiated numerically along the motion: an independent
    check of the expanded added-mass force (omega = theta' - beta', the n (n . V') term)."""
    rng = np.random.default_rng(7)
    h = 1e-5
    for _ in range(50):
        st = random_fluid_state(rng)
        r, r_dot = rng.uniform(5.0, 100.0), rng.uniform(-5.0, 5.0)
        u = ref.relative_velocity(st["theta"], r, r_dot, st["theta_dot"], st["wind"], st["phi"])
        vd = ref.wind_rate(st["theta"], st["wind"], st["phi"], st["wind_dot"], st["phi_dot"])
        r_dd, th_dd = ref.free_flight(r, r_dot, st["theta_dot"], st["f_r"], st["f_theta"], st["m"], st["m_a"],
                                      st["beta"], st["beta_dot"], u, vd)

        def total_momentum(sign):
            e = sign * h
            theta = st["theta"] + e * st["theta_dot"]
            v = _cart(theta, (r_dot + e * r_dd, (r + e * r_dot) * (st["theta_dot"] + e * th_dd)))
            return st["m"] * v + _fluid_impulse(theta, st["beta"] + e * st["beta_dot"], v,
                                                st["wind"] + e * st["wind_dot"], st["phi"] + e * st["phi_dot"],
                                                st["m_a"])

        rate = (total_momentum(1) - total_momentum(-1)) / (2 * h)
        force = _cart(st["theta"], (st["f_r"], st["f_theta"]))
        assert np.allclose(rate, force, rtol=0, atol=1e-6 * (1 + np.abs(force).max() + st["m_a"]))


def test_the_taut_equations_balance_the_numerical_rate_of_the_fluid_impulse():
    """Taut, l'' given: the angular momentum of wing and line about the origin changes by l (F + F_am)_theta + M_d,
    and the wing's radial balance gives T_l, with F_am = -dP/dt taken numerically along the motion."""
    rng = np.random.default_rng(8)
    h = 1e-5
    for _ in range(50):
        st = random_fluid_state(rng)
        length, l_dot, l_ddot, mu = rng.uniform(5.0, 200.0), rng.uniform(-5, 5), rng.uniform(-3, 3), rng.uniform(0, .02)
        m_d = rng.uniform(-100, 100)
        u = ref.relative_velocity(st["theta"], length, l_dot, st["theta_dot"], st["wind"], st["phi"])
        vd = ref.wind_rate(st["theta"], st["wind"], st["phi"], st["wind_dot"], st["phi_dot"])
        out = ref.taut_prescribed(length, l_dot, l_ddot, st["theta_dot"], st["f_r"], st["f_theta"], m_d, st["m"],
                                  st["m_a"], st["beta"], st["beta_dot"], u, vd, mu)
        th_dd = out["theta_ddot"]

        def impulse(sign):
            e = sign * h
            theta = st["theta"] + e * st["theta_dot"]
            v = _cart(theta, (l_dot + e * l_ddot, (length + e * l_dot) * (st["theta_dot"] + e * th_dd)))
            return _fluid_impulse(theta, st["beta"] + e * st["beta_dot"], v, st["wind"] + e * st["wind_dot"],
                                  st["phi"] + e * st["phi_dot"], st["m_a"])

        f_am = -(impulse(1) - impulse(-1)) / (2 * h)
        c, s = math.cos(st["theta"]), math.sin(st["theta"])
        f_am_r, f_am_t = c * f_am[0] + s * f_am[1], -s * f_am[0] + c * f_am[1]
        w = st["theta_dot"]
        h_rate = (st["m"] * (2 * length * l_dot * w + length ** 2 * th_dd)
                  + mu * (length ** 2 * l_dot * w + length ** 3 * th_dd / 3))
        scale = 1 + abs(st["f_theta"]) * length + abs(m_d) + st["m_a"] * length * 10
        assert h_rate == pytest.approx(length * (st["f_theta"] + f_am_t) + m_d, abs=1e-6 * scale)
        t_l = st["f_r"] + f_am_r - st["m"] * (l_ddot - length * w * w)
        assert out["tension_wing"] == pytest.approx(t_l, abs=1e-6 * (1 + abs(t_l) + st["m_a"] * 10))


def _line_energy_rate(case, rng):
    """(dE/dt numerically, the power the identity says) along the reference's taut motion."""
    st = random_fluid_state(rng)
    length, l_dot, mu = rng.uniform(5.0, 200.0), rng.uniform(-5, 5), rng.uniform(0, 0.02)
    m_d = rng.uniform(-100, 100)
    drum = rng.uniform(1.0, 40.0)
    machine, fric = rng.uniform(0, 60), rng.uniform(-3, 3)
    l_ddot_given = rng.uniform(-3, 3)

    def solve(theta, w, l, ld, beta, wind, phi):
        u = ref.relative_velocity(theta, l, ld, w, wind, phi)
        vd = ref.wind_rate(theta, wind, phi, st["wind_dot"], st["phi_dot"])
        args = (w, st["f_r"], st["f_theta"], m_d, st["m"], st["m_a"], beta, st["beta_dot"], u, vd, mu)
        if case == "prescribed":
            out = ref.taut_prescribed(l, ld, l_ddot_given, *args)
            out["length_ddot"] = l_ddot_given
        else:
            out = ref.taut_free_drum(l, ld, *args, drum, machine, fric)
        return out, u, vd

    def energy(theta, w, l, ld, beta, wind, phi):
        u = ref.relative_velocity(theta, l, ld, w, wind, phi)
        p = ref.wing_momentum(l, ld, w, 0.0, st["m_a"], beta, u)  # the fluid's impulse, polar
        v_p = wind * math.cos(phi - theta) * p[0] + wind * math.sin(phi - theta) * p[1]
        e = ref.wing_fluid_energy(l, ld, w, st["m"], st["m_a"], beta, u) + ref.line_kinetic_energy(l, ld, w, mu) + v_p
        return e + (0.5 * drum * ld * ld if case == "drum" else 0.0)

    x0 = (st["theta"], st["theta_dot"], length, l_dot, st["beta"], st["wind"], st["phi"])
    out, u, vd = solve(*x0)
    rate = (st["theta_dot"], out["theta_ddot"], l_dot, out["length_ddot"], st["beta_dot"], st["wind_dot"],
            st["phi_dot"])
    h = 1e-5
    de = (energy(*(x + h * r for x, r in zip(x0, rate))) - energy(*(x - h * r for x, r in zip(x0, rate)))) / (2 * h)
    n_r, n_t = ref.chord_normal(st["beta"])
    c_r, c_t = ref.chord_direction(st["beta"])
    u_n, u_c = n_r * u[0] + n_t * u[1], c_r * u[0] + c_t * u[1]
    p = ref.wing_momentum(length, l_dot, st["theta_dot"], 0.0, st["m_a"], st["beta"], u)
    drum_power = -(machine + fric) * l_dot if case == "drum" else -out["tension_drum"] * l_dot
    power = (st["f_r"] * l_dot + st["f_theta"] * length * st["theta_dot"] + st["theta_dot"] * m_d + drum_power
             + 0.5 * mu * l_dot ** 3 + ref.munk_power(st["m_a"], st["theta_dot"] - st["beta_dot"], u_n, u_c)
             + vd[0] * p[0] + vd[1] * p[1])
    return de, power


@pytest.mark.parametrize("case", ["prescribed", "drum"])
def test_the_reference_keeps_the_energy_books(case):
    """d/dt[K_wing + T_f + K_line (+ K_drum) + V.P] = F.v + theta' M_d - T_0 l' (or -(F_m + F_f) l')
    + mu l'^3/2 + m_a omega U_n U_c + V'.P, by finite differences along the reference's motion."""
    rng = np.random.default_rng(9 if case == "prescribed" else 10)
    for _ in range(50):
        de, power = _line_energy_rate(case, rng)
        assert de == pytest.approx(power, rel=1e-6, abs=1e-5)


def _bead_snap(n, length, l_dot, r_dot, theta_dot, m, m_a, beta, mu, drum_mass=None):
    """The snap as the projection of the velocities before it (wing, n beads at rest, drum) onto the taut motions
    q = (theta', l') in the kinetic-energy metric K: impulse-momentum with the constraint, numerically.
    Velocities are stacked as (wing r, wing theta, bead 1 r, bead 1 theta, ..., drum); K is the wing's A, the
    beads' masses mu l / n and the drum's M."""
    ds = length / n
    s = (np.arange(n) + 0.5) * ds
    a_rr, a_rt, a_tt = ref.wing_matrix(m, m_a, beta)
    drum = drum_mass if drum_mass is not None else 0.0
    size = 2 + 2 * n + 1

    def metric(v):  # K v
        out = np.empty_like(v)
        out[0] = a_rr * v[0] + a_rt * v[1]
        out[1] = a_rt * v[0] + a_tt * v[1]
        out[2:-1] = mu * ds * v[2:-1]
        out[-1] = drum * v[-1]
        return out

    g = np.zeros((size, 2))  # columns: d(velocities)/d(theta'), d(velocities)/d(l')
    g[0] = [0.0, 1.0]
    g[1] = [length, 0.0]
    g[2:2 + 2 * n:2, 1] = 1.0  # each bead: radial l', tangential s theta'
    g[3:3 + 2 * n:2, 0] = s
    g[-1] = [0.0, 1.0]
    kg = np.column_stack([metric(g[:, 0]), metric(g[:, 1])])
    v_pre = np.zeros(size)
    v_pre[0], v_pre[1], v_pre[-1] = r_dot, length * theta_dot, l_dot
    if drum_mass is None:  # the drum's speed is prescribed: only theta' is free
        th = (kg[:, 0] @ (v_pre - g[:, 1] * l_dot)) / (kg[:, 0] @ g[:, 0])
        q = np.array([th, l_dot])
    else:
        q = np.linalg.solve(g.T @ kg, kg.T @ v_pre)
    jump = g @ q - v_pre
    kj = metric(jump)
    lost = 0.5 * jump @ kj
    # the generalised impulse on l received by wing and beads: -Pi_0 (the drum holds the line back)
    impulse_l = g[:-1, 1] @ kj[:-1]
    return q, lost, -impulse_l


@pytest.mark.parametrize("case", ["prescribed", "drum"])
def test_the_snap_is_the_projection_with_beads_and_keeps_angular_momentum_and_energy(case):
    rng = np.random.default_rng(12)
    for _ in range(30):
        length, l_dot = rng.uniform(5, 200), rng.uniform(-6, 6)
        r_dot = l_dot + rng.uniform(0.0, 6.0)  # the wing reaches the line's length from inside
        w, m, m_a, beta, mu = rng.uniform(-.5, .5), rng.uniform(.5, 2), rng.uniform(0, 30), rng.uniform(-2, 2), \
            rng.uniform(0, .02)
        drum = rng.uniform(1, 50) if case == "drum" else None
        if case == "drum":
            out = ref.snap_drum(length, l_dot, r_dot, w, m, m_a, beta, mu, drum)
            l_post = out["length_dot"]
        else:
            out = ref.snap_prescribed(length, l_dot, r_dot, w, m, m_a, beta, mu)
            l_post = l_dot
        q, lost, pi_0 = _bead_snap(2000, length, l_dot, r_dot, w, m, m_a, beta, mu, drum)
        scale = abs(w) + abs(r_dot) / length + 1e-3
        assert q[0] == pytest.approx(out["theta_dot"], abs=1e-6 * scale)
        assert q[1] == pytest.approx(l_post, abs=1e-6 * (abs(l_dot) + abs(r_dot)))
        assert lost == pytest.approx(out["lost"], rel=1e-5, abs=1e-9)
        assert pi_0 == pytest.approx(out["impulse_drum"], rel=1e-5, abs=1e-9)
        # angular momentum of wing with its fluid impulse, and line (at rest before): conserved
        a_rr, a_rt, a_tt = ref.wing_matrix(m, m_a, beta)
        h_pre = length * (a_rt * r_dot + a_tt * length * w)
        h_post = length * (a_rt * l_post + a_tt * length * out["theta_dot"]) + ref.line_angular_momentum(
            length, out["theta_dot"], mu)
        assert h_post == pytest.approx(h_pre, rel=1e-12, abs=1e-12 * (abs(h_pre) + 1))
        # energy: before - after = lost (+ the drum's share)
        e_pre = 0.5 * (a_rr * r_dot ** 2 + 2 * a_rt * r_dot * length * w + a_tt * (length * w) ** 2)
        e_post = (0.5 * (a_rr * l_post ** 2 + 2 * a_rt * l_post * length * out["theta_dot"]
                         + a_tt * (length * out["theta_dot"]) ** 2)
                  + ref.line_kinetic_energy(length, l_post, out["theta_dot"], mu))
        if case == "drum":
            assert e_pre - e_post == pytest.approx(out["lost"] + out["drum_energy"], rel=1e-10, abs=1e-10)
            assert out["drum_energy"] == pytest.approx(out["impulse_drum"] * (l_post + l_dot) / 2, rel=1e-10,
                                                       abs=1e-12)
        else:
            assert e_pre - e_post == pytest.approx(out["lost"] + out["drum_work"], rel=1e-10, abs=1e-10)
        assert out["lost"] >= 0.0
