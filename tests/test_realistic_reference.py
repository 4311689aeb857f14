"""tetherwing's realistic right-hand side and mode switch against an independent derivation.

``reference_realistic`` holds the derived formulas (scripts/derive_realistic.md, checked symbolically by
scripts/derive_realistic.py). The first part checks the reference itself by routes that do not share its
algebra: the line as N beads, the added-mass force as the numerical rate of the fluid's impulse, the snap as a
least-squares projection, the drag moment by quadrature. The second part compares tetherwing's compiled
right-hand side (``rhs_at``) and mode switch (``switch_mode``) with the reference at random states.
"""

import csv
import functools
import importlib.resources
import math

import numpy as np
import pytest
from scipy.integrate import quad

import reference_realistic as ref
import tetherwing as tw
from tetherwing.engines.plan import build_plan
from tetherwing.errors import InputError
from tetherwing.physics import layout
from tetherwing.physics.dynamics import rhs_at
from tetherwing.physics.modes import switch_mode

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


# ================================================================================================================
# Part 2: tetherwing against the reference
# ================================================================================================================

Y = {name: k for k, name in enumerate(layout.STATE_NAMES + layout.OPTIONAL_STATES)}
WATER = {"wind.density_kg_m3": 1000.0, "wind.speed_m_s": 1.5}
ACTUATOR = {"actuator.time_constant_s": 0.1}
MASSIVE_LINE = {"tether.diameter_m": 0.003, "tether.drag_coefficient": 0.0, "tether.density_kg_m3": 970.0}
DRAG_ONLY = {"tether.diameter_m": 0.002, "tether.drag_coefficient": 1.0, "tether.density_kg_m3": 0.0}
SPEED_DRUM = {"winch.inertia_kg_m2": 0.5, "winch.speed_time_constant_s": 0.25, "winch.coulomb_friction_N": 2.0,
              "winch.viscous_friction_N_s_m": 0.5, "winch.generator_efficiency": 0.9, "winch.motor_efficiency": 0.8}
TORQUE_DRUM = {**SPEED_DRUM, "winch.reel_out_control": "generator", "winch.generator_constant_N_m_s": 0.3}
RAMPS = {"wind.model": "ramps", "wind.times_s": [0.0, 100.0], "wind.speeds_m_s": [1.0, 2.0],
         "wind.directions_deg": [0.0, 30.0]}


def has_key(key):
    """Whether tetherwing's scenario schema knows the key (the corrected physics adds tether.drag_model)."""
    try:
        tw.load_preset("rrs").resolve_key(key)
    except InputError:
        return False
    return True


def drag_model(name):
    """{"tether.drag_model": name} where the schema has the key; {} on a schema without it, whose model is the
    lumped one (today's code): then a distributed-drag test fails there, as it should."""
    return {"tether.drag_model": name} if has_key("tether.drag_model") else {}


@functools.lru_cache(maxsize=None)
def polar_table():
    path = importlib.resources.files("tetherwing") / "data" / "naca0015_table_b1.csv"
    with path.open() as fh:
        rows = list(csv.DictReader(fh))
    return (np.array([float(r["alpha_deg"]) for r in rows]), np.array([float(r["cl"]) for r in rows]),
            np.array([float(r["cd"]) for r in rows]))


class Case:
    """A scenario's plan and its parameters read from the scenario's own keys (not from tetherwing's vectors)."""

    def __init__(self, updates, preset="rrs", zero_polar=None):
        updates = dict(updates)
        if zero_polar is not None:
            updates["polar.table"] = str(zero_polar)
        self.sc = tw.load_preset(preset).with_updates(updates)
        b = self.sc.build()
        self.plan = build_plan(b.system, b.schedule, b.initial, b.solver)
        self.names = self.plan.state_names
        g = self.sc.get
        self.m = g("wing.mass_kg")
        span, chord = g("wing.span_m"), g("wing.chord_m")
        self.area, self.ar, self.e = span * chord, span / chord, g("wing.span_efficiency")
        self.rho = g("wind.density_kg_m3")
        self.m_a = ref.added_mass(self.rho, chord, span) if g("wing.added_mass") else 0.0
        self.d, self.cdt = g("tether.diameter_m"), g("tether.drag_coefficient")
        self.mu = ref.line_density(g("tether.density_kg_m3"), self.d)
        self.lumped = self.d > 0 and (g("tether.drag_model") == "lumped" if has_key("tether.drag_model") else True)
        self.drum_mass = g("winch.inertia_kg_m2") / g("winch.drum_radius_m") ** 2
        self.r_d = g("winch.drum_radius_m")
        self.tau_w = g("winch.speed_time_constant_s")
        self.c_v, self.f_c = g("winch.viscous_friction_N_s_m"), g("winch.coulomb_friction_N")
        self.eta_g, self.eta_m = g("winch.generator_efficiency"), g("winch.motor_efficiency")
        self.control = g("winch.reel_out_control")
        self.k_w = g("winch.generator_constant_N_m_s")
        self.tau_b = g("actuator.time_constant_s")
        self.zero_polar = zero_polar is not None

    def slot(self, name):
        return self.names.index(name) if name in self.names else -1

    def wind(self, t):
        """(V, phi, V', phi') at t, from the scenario's wind keys."""
        g = self.sc.get
        if g("wind.model") == "steady":
            return g("wind.speed_m_s"), 0.0, 0.0, 0.0
        assert g("wind.model") == "ramps"
        times, speeds, dirs = g("wind.times_s"), g("wind.speeds_m_s"), np.radians(g("wind.directions_deg"))
        k = int(np.searchsorted(times, t, side="right")) - 1
        assert 0 <= k < len(times) - 1, "the tests sample the wind inside the ramp"
        dt = times[k + 1] - times[k]
        sv, sp_ = (speeds[k + 1] - speeds[k]) / dt, (dirs[k + 1] - dirs[k]) / dt
        return speeds[k] + sv * (t - times[k]), dirs[k] + sp_ * (t - times[k]), sv, sp_

    def phase_index(self, reel_out):
        speeds = self.plan.phases.reel_speed
        return int(np.flatnonzero(speeds > 0 if reel_out else speeds < 0)[0])

    def evaluate(self, t, y, i):
        dydt = np.empty(self.plan.n_state)
        aux = np.empty(self.plan.n_aux)
        rhs_at(t, y, self.plan.model, self.plan.phase(i, t), -1, dydt, aux)
        return dydt, dict(zip(self.plan.aux_names, aux))

    def aero(self, theta, r, r_dot, theta_dot, beta, wind, phi, with_lumped):
        """(F_r, F_theta, alpha) of the wing (and the lumped tether drag where asked), from the polar's CSV."""
        va_r = wind * math.cos(theta - phi) - r_dot
        va_t = -wind * math.sin(theta - phi) - r * theta_dot
        alpha = ref.fold(beta - ref.inflow_angle(va_r, va_t))
        if self.zero_polar:
            return 0.0, 0.0, alpha
        nodes, cl, cd = polar_table()
        a_deg = math.degrees(alpha) % 360.0
        c_l = float(np.interp(a_deg, nodes, cl))
        c_d = float(np.interp(a_deg, nodes, cd)) + c_l ** 2 / (math.pi * self.e * self.ar)
        f_r, f_t = ref.wing_force(va_r, va_t, c_l, c_d, self.rho, self.area)
        if with_lumped:
            dr, dt = ref.lumped_tether_drag(va_r, va_t, r, self.rho, self.d, self.cdt)
            f_r, f_t = f_r + dr, f_t + dt
        return f_r, f_t, alpha


def random_state(case, rng, i, t, slack=False):
    y = case.plan.y0.copy()
    y[Y["theta_rad"]] = rng.uniform(-1.2, 1.2)
    y[Y["theta_dot_rad_s"]] = rng.uniform(-0.3, 0.3)
    y[Y["length_m"]] = rng.uniform(20.0, 250.0)
    if case.slot("reel_speed_m_s") >= 0:
        y[case.slot("reel_speed_m_s")] = case.plan.phases.reel_speed[i] + rng.uniform(-2.0, 2.0)
    if case.slot("beta_actuator_rad") >= 0:
        y[case.slot("beta_actuator_rad")] = case.plan.phases.law_params[i][0] + rng.uniform(-0.5, 0.5)
    if case.slot("slack") >= 0:
        y[case.slot("slack")] = 1.0 if slack else 0.0
        y[case.slot("radius_m")] = y[Y["length_m"]] * (rng.uniform(0.5, 0.99) if slack else 1.0)
        y[case.slot("radius_rate_m_s")] = rng.uniform(-5.0, 5.0)
    return y


def reference_at(case, t, y, i, dydt, aux):
    """The reference's accelerations and tensions at (t, y), with beta' the actuator's rate (checked against the
    right-hand side's), and the quantities the tests compare."""
    theta, w, length = y[Y["theta_rad"]], y[Y["theta_dot_rad_s"]], y[Y["length_m"]]
    reel = case.plan.phases.reel_speed[i]
    dynamic = case.slot("reel_speed_m_s") >= 0
    l_dot = y[case.slot("reel_speed_m_s")] if dynamic else reel
    if case.slot("beta_actuator_rad") >= 0:
        beta = y[case.slot("beta_actuator_rad")]
        beta_dot = ref.actuator_rate(aux["beta_command_rad"], beta, case.tau_b)
        assert dydt[case.slot("beta_actuator_rad")] == pytest.approx(beta_dot, rel=1e-12, abs=1e-12)
    else:
        beta, beta_dot = aux["beta_command_rad"], 0.0
    assert aux["beta_rad"] == beta
    wind, phi, wind_dot, phi_dot = case.wind(t)
    assert aux["wind_speed_m_s"] == pytest.approx(wind, rel=1e-12)
    assert aux["wind_direction_rad"] == pytest.approx(phi, abs=1e-12)
    slack = case.slot("slack") >= 0 and y[case.slot("slack")] > 0.5
    r, r_dot = (y[case.slot("radius_m")], y[case.slot("radius_rate_m_s")]) if slack else (length, l_dot)
    f_r, f_t, alpha = case.aero(theta, r, r_dot, w, beta, wind, phi, case.lumped and not slack)
    assert math.cos(aux["alpha_rad"] - alpha) == pytest.approx(1.0, abs=1e-12)
    u = ref.relative_velocity(theta, r, r_dot, w, wind, phi)
    vd = ref.wind_rate(theta, wind, phi, wind_dot, phi_dot)
    out = {"f_r": f_r, "f_theta": f_t, "beta": beta, "beta_dot": beta_dot, "u": u, "wind_dot": vd, "l_dot": l_dot,
           "r": r, "r_dot": r_dot, "wind": wind, "phi": phi}
    if slack:
        out["r_ddot"], out["theta_ddot"] = ref.free_flight(r, r_dot, w, f_r, f_t, case.m, case.m_a, beta, beta_dot,
                                                           u, vd)
        return out
    m_d = 0.0 if case.lumped or case.d == 0 else ref.tether_drag_moment(theta, w, length, wind, phi, case.rho,
                                                                        case.d, case.cdt)
    out["drag_moment"] = m_d
    args = (w, f_r, f_t, m_d, case.m, case.m_a, beta, beta_dot, u, vd, case.mu)
    fric = ref.friction(l_dot, case.c_v, case.f_c)
    out["friction"] = fric
    if dynamic and (reel <= 0 or case.control == "speed"):
        l_ddot = ref.speed_control(reel, l_dot, case.tau_w)
        out.update(ref.taut_prescribed(length, l_dot, l_ddot, *args))
        out["length_ddot"] = l_ddot
        out["machine"] = out["tension_drum"] - case.drum_mass * l_ddot - fric
    elif dynamic:
        assert case.control == "generator"
        machine = case.k_w * l_dot / case.r_d ** 2
        out.update(ref.taut_free_drum(length, l_dot, *args, case.drum_mass, machine, fric))
        out["machine"] = machine
    else:
        out.update(ref.taut_prescribed(length, l_dot, 0.0, *args))
        out["length_ddot"] = 0.0
    return out


def force_scale(case, out, length, w):
    """A force [N] the equations' terms are of the order of: for tolerances of differences near 0."""
    u = math.hypot(*out["u"])
    return (1.0 + math.hypot(out["f_r"], out["f_theta"]) + (case.m + case.m_a + case.mu * length) *
            (length * w * w + abs(out["l_dot"] * w) + u * u / 0.1) + abs(out.get("drag_moment", 0.0)) / length)


def compare_taut(case, n=25, seed=0, t=30.0, reel_out=False, check_least=False):
    """theta'', l'', T_0 (tension_N), the drum's power and books, at n random taut states."""
    rng = np.random.default_rng(seed)
    i = case.phase_index(reel_out)
    for _ in range(n):
        y = random_state(case, rng, i, t)
        dydt, aux = case.evaluate(t, y, i)
        out = reference_at(case, t, y, i, dydt, aux)
        length, w = y[Y["length_m"]], y[Y["theta_dot_rad_s"]]
        fs = force_scale(case, out, length, w)
        mass = case.m + case.m_a + case.mu * length
        assert dydt[Y["theta_dot_rad_s"]] == pytest.approx(out["theta_ddot"], rel=1e-9, abs=1e-11 * fs / (mass * length))
        t_0 = out["tension_drum"]
        slack_on = case.slot("slack") >= 0
        assert aux["tension_N"] == pytest.approx(max(t_0, 0.0) if slack_on else t_0, rel=1e-9, abs=1e-11 * fs)
        assert dydt[Y["energy_J"]] == pytest.approx(t_0 * out["l_dot"], rel=1e-9,
                                                    abs=1e-11 * fs * abs(out["l_dot"]))
        if case.slot("reel_speed_m_s") >= 0:
            assert dydt[case.slot("reel_speed_m_s")] == pytest.approx(out["length_ddot"], rel=1e-9, abs=1e-11 * fs / mass)
            assert aux["machine_force_N"] == pytest.approx(out["machine"], rel=1e-9, abs=1e-11 * fs)
            shaft = out["machine"] * out["l_dot"]
            el = ref.electrical(shaft, case.eta_g, case.eta_m)
            assert dydt[case.slot("electrical_energy_J")] == pytest.approx(el, rel=1e-9, abs=1e-11 * fs)
            assert dydt[case.slot("winch_loss_J")] == pytest.approx(out["friction"] * out["l_dot"] + shaft - el,
                                                                    rel=1e-9, abs=1e-11 * fs)
        if check_least:
            assert aux["taut_tension_N"] == pytest.approx(out["tension_least"], rel=1e-9, abs=1e-11 * fs)


def test_rhs_tether_mass_with_the_drum_speed_prescribed():
    """Line mass only: theta'', T_0 and the drum's power (today's code agrees)."""
    compare_taut(Case(MASSIVE_LINE), seed=1)
    compare_taut(Case(MASSIVE_LINE), seed=2, reel_out=True)


def test_rhs_tether_mass_with_a_speed_controlled_drum():
    """l'' from the speed loop (drum case a with l'' != 0): theta'', l'', T_0, machine force, electrical power and
    losses (today's code agrees)."""
    compare_taut(Case({**MASSIVE_LINE, **SPEED_DRUM}), seed=3)


def test_rhs_tether_mass_with_a_torque_controlled_drum():
    """Generator torque control on reel-out (drum case b): theta'' and l'' solved together (today's code agrees)."""
    compare_taut(Case({**MASSIVE_LINE, **TORQUE_DRUM}), seed=4, reel_out=True)


def test_rhs_slackening_watches_the_least_tension_along_the_line():
    """T(s) is concave: the least tension is min(T_0, T_l). With l'' = 0 that is T_l, below the drum's T_0 by
    mu l^2 theta'^2 / 2, so the line can push the wing while the drum end still pulls. Fails today:
    taut_tension_N is the drum end's tension."""
    case = Case({**MASSIVE_LINE, "tether.slack": True})
    compare_taut(case, seed=5, check_least=True)
    compare_taut(Case({**MASSIVE_LINE, **SPEED_DRUM, "tether.slack": True}), seed=6, check_least=True)


def test_rhs_distributed_tether_drag():
    """The line's cross-flow drag as the exact piecewise moment about the ground station and no radial force:
    fails today (the lumped quarter rule adds a drag along the wing's apparent wind)."""
    case = Case({**DRAG_ONLY, **drag_model("distributed")})
    assert not case.lumped or not has_key("tether.drag_model")
    case.lumped = False  # the reference: the distributed moment, whatever the code does
    compare_taut(case, seed=7)
    compare_taut(case, seed=8, reel_out=True)


def test_rhs_lumped_tether_drag_option():
    """The quarter rule, kept as an option for comparison (today's only model)."""
    case = Case({**DRAG_ONLY, **drag_model("lumped")})
    assert case.lumped
    compare_taut(case, seed=9)


@pytest.mark.parametrize("wind", ["steady", "ramps"])
def test_rhs_added_mass_on_the_taut_line(wind):
    """The full added-mass force -d/dt[m_a n (n . u)] with n turning at theta' - beta' (the actuator's rate) and,
    in a varying wind, the n (n . V') term; with a massive line and a speed-controlled drum. Fails today (only
    -m_a n (n . a) is kept)."""
    updates = {**WATER, **ACTUATOR, **MASSIVE_LINE, "wing.added_mass": True, **(RAMPS if wind == "ramps" else {})}
    compare_taut(Case(updates), seed=10)
    compare_taut(Case({**updates, **SPEED_DRUM}), seed=11)


def test_rhs_added_mass_with_a_torque_controlled_drum():
    """Drum case b with the full added-mass force: fails today."""
    compare_taut(Case({**WATER, **ACTUATOR, **MASSIVE_LINE, **TORQUE_DRUM, "wing.added_mass": True}), seed=12,
                 reel_out=True)


@pytest.mark.parametrize("added", [False, True])
def test_rhs_free_flight(added):
    """The slack line carries no load: (m I + m_a n n^T) a = F + the added mass's velocity terms. Without added
    mass today's code agrees; with it, fails today (the velocity terms are missing)."""
    updates = {**ACTUATOR, "tether.slack": True, **SPEED_DRUM}
    if added:
        updates.update({**WATER, "wing.added_mass": True, **RAMPS})
    case = Case(updates)
    rng = np.random.default_rng(13)
    t = 30.0
    i = case.phase_index(False)
    for _ in range(25):
        y = random_state(case, rng, i, t, slack=True)
        dydt, aux = case.evaluate(t, y, i)
        out = reference_at(case, t, y, i, dydt, aux)
        fs = force_scale(case, out, out["r"], y[Y["theta_dot_rad_s"]])
        assert dydt[case.slot("radius_m")] == out["r_dot"]
        assert dydt[case.slot("radius_rate_m_s")] == pytest.approx(out["r_ddot"], rel=1e-9, abs=1e-11 * fs / case.m)
        assert dydt[Y["theta_dot_rad_s"]] == pytest.approx(out["theta_ddot"], rel=1e-9,
                                                           abs=1e-11 * fs / (case.m * out["r"]))
        assert aux["tension_N"] == 0.0


@pytest.fixture(scope="module")
def zero_polar(tmp_path_factory):
    """A polar with no lift and a drag coefficient of 1e-30 at every angle (the schema refuses 0): the wing's
    aerodynamic force is below 1e-25 N, nothing against the terms the identity weighs."""
    path = tmp_path_factory.mktemp("polar") / "zero.csv"
    path.write_text("alpha_deg,cl,cd\n" + "".join(f"{a},0,1e-30\n" for a in range(0, 361, 10)))
    return path


def _state_energy(case, t, y, i, slack=False):
    """K_wing + T_f + K_line + V.P at (t, y) (slack off, taut)."""
    theta, w, length = y[Y["theta_rad"]], y[Y["theta_dot_rad_s"]], y[Y["length_m"]]
    l_dot = y[case.slot("reel_speed_m_s")] if case.slot("reel_speed_m_s") >= 0 else case.plan.phases.reel_speed[i]
    beta = y[case.slot("beta_actuator_rad")]
    wind, phi, _, _ = case.wind(t)
    u = ref.relative_velocity(theta, length, l_dot, w, wind, phi)
    p = ref.wing_momentum(length, l_dot, w, 0.0, case.m_a, beta, u)
    v_p = wind * math.cos(phi - theta) * p[0] + wind * math.sin(phi - theta) * p[1]
    return (ref.wing_fluid_energy(length, l_dot, w, case.m, case.m_a, beta, u)
            + ref.line_kinetic_energy(length, l_dot, w, case.mu) + v_p)


@pytest.mark.parametrize("added", [False, True])
def test_rhs_energy_identity_without_aerodynamic_force(added, zero_polar):
    """No aerodynamic force, no tether drag: d/dt[K_wing + T_f + K_line + V.P] = -T_0 l' + mu l'^3 / 2
    + m_a omega U_n U_c (the bridle's work against the Munk moment), tetherwing's state rate and tension in,
    derivative by central differences. Without added mass today's code keeps it; with it, fails today."""
    updates = {**ACTUATOR, **MASSIVE_LINE, **SPEED_DRUM}
    if added:
        updates.update({**WATER, "wing.added_mass": True})
    case = Case(updates, zero_polar=zero_polar)
    rng = np.random.default_rng(14)
    t = 30.0
    for reel_out in (False, True):
        i = case.phase_index(reel_out)
        for _ in range(15):
            y = random_state(case, rng, i, t)
            dydt, aux = case.evaluate(t, y, i)
            h = 1e-6
            de = (_state_energy(case, t + h, y + h * dydt, i) - _state_energy(case, t - h, y - h * dydt, i)) / (2 * h)
            theta, w, length = y[Y["theta_rad"]], y[Y["theta_dot_rad_s"]], y[Y["length_m"]]
            l_dot = y[case.slot("reel_speed_m_s")]
            beta = y[case.slot("beta_actuator_rad")]
            beta_dot = dydt[case.slot("beta_actuator_rad")]
            wind, phi, _, _ = case.wind(t)
            u = ref.relative_velocity(theta, length, l_dot, w, wind, phi)
            n_r, n_t = ref.chord_normal(beta)
            c_r, c_t = ref.chord_direction(beta)
            munk = ref.munk_power(case.m_a, w - beta_dot, n_r * u[0] + n_t * u[1], c_r * u[0] + c_t * u[1])
            power = -aux["tension_N"] * l_dot + 0.5 * case.mu * l_dot ** 3 + munk
            scale = abs(aux["tension_N"] * l_dot) + abs(munk) + case.m * (length * w) ** 2 + 1.0
            assert de == pytest.approx(power, abs=1e-6 * scale)


def test_rhs_angular_momentum_changes_by_the_aerodynamic_and_drag_moments():
    """d/dt[m l^2 theta' + mu l^3 theta' / 3] = l (F + F_am)_theta + M_d, F_am from tetherwing's own accelerations
    (the full expansion), F from the polar, M_d the distributed moment: fails today (lumped drag, partial added
    mass)."""
    updates = {**WATER, **ACTUATOR, "wing.added_mass": True, "tether.diameter_m": 0.003, "tether.drag_coefficient": 1.0,
               **SPEED_DRUM, **drag_model("distributed")}
    case = Case(updates)
    case.lumped = False
    rng = np.random.default_rng(15)
    t = 30.0
    for reel_out in (False, True):
        i = case.phase_index(reel_out)
        for _ in range(15):
            y = random_state(case, rng, i, t)
            dydt, aux = case.evaluate(t, y, i)
            out = reference_at(case, t, y, i, dydt, aux)
            length, w, l_dot = y[Y["length_m"]], y[Y["theta_dot_rad_s"]], out["l_dot"]
            th_dd, l_dd = dydt[Y["theta_dot_rad_s"]], dydt[case.slot("reel_speed_m_s")]
            acc = (l_dd - length * w * w, length * th_dd + 2 * l_dot * w)
            f_am_t = ref.added_mass_force(case.m_a, out["beta"], out["beta_dot"], w, out["u"], out["wind_dot"], acc)[1]
            h_rate = case.m * length * acc[1] + case.mu * (length ** 2 * l_dot * w + length ** 3 * th_dd / 3)
            moment = length * (out["f_theta"] + f_am_t) + out["drag_moment"]
            fs = force_scale(case, out, length, w)
            assert h_rate == pytest.approx(moment, rel=1e-9, abs=1e-10 * fs * length)


def _snap_state(case, rng, i, t):
    """A slack state at the snap: r = l, the wing flying out faster than the drum pays out."""
    y = random_state(case, rng, i, t, slack=True)
    l_dot = y[case.slot("reel_speed_m_s")] if case.slot("reel_speed_m_s") >= 0 else case.plan.phases.reel_speed[i]
    y[case.slot("radius_m")] = y[Y["length_m"]]
    y[case.slot("radius_rate_m_s")] = l_dot + rng.uniform(0.2, 6.0)
    return y, l_dot


SNAP_CASES = {
    "prescribed": {"winch.generator_efficiency": 0.9, "winch.motor_efficiency": 0.8},
    "drum": SPEED_DRUM,
}


@pytest.mark.parametrize("drum", ["prescribed", "drum"])
@pytest.mark.parametrize("effects", ["plain", "line", "added", "both"])
def test_snap(drum, effects):
    """The snap as an inelastic constrained impact with the slack line at rest: the reference's post velocities,
    the kinetic energy lost, the drum's share of the impulse's work in the mechanical energy and, for a
    prescribed drum, its conversion into electrical energy and losses. Plain (no line mass, no added mass):
    today's code agrees with a drum of mass M; with a prescribed drum it does not book the impulse's work into
    the electrical energy (fails today). With line mass or added mass: fails today (tangential velocity kept,
    radial inertia m + m_a n_r^2, the line's angular momentum not conserved)."""
    updates = {"tether.slack": True, **SNAP_CASES[drum], **ACTUATOR}
    if effects in ("line", "both"):
        updates.update(MASSIVE_LINE)
    if effects in ("added", "both"):
        updates.update({**WATER, "wing.added_mass": True})
    case = Case(updates)
    rng = np.random.default_rng(16)
    t = 30.0
    for reel_out in (False, True):
        i = case.phase_index(reel_out)
        for _ in range(10):
            y, l_dot = _snap_state(case, rng, i, t)
            pre = y.copy()
            switch_mode(layout.M_SNAP, t, y, case.plan.model, case.plan.phase(i, t))
            length, w, r_dot = pre[Y["length_m"]], pre[Y["theta_dot_rad_s"]], pre[case.slot("radius_rate_m_s")]
            beta = pre[case.slot("beta_actuator_rad")]
            # tetherwing's slack line moves along itself with the drum (docs/realistic.md): line_speed = l'-
            if drum == "drum":
                out = ref.snap_drum(length, l_dot, r_dot, w, case.m, case.m_a, beta, case.mu, case.drum_mass,
                                    line_speed=l_dot)
                l_post = out["length_dot"]
                work = out["drum_energy"]
                assert y[case.slot("reel_speed_m_s")] == pytest.approx(l_post, rel=1e-10, abs=1e-12)
            else:
                out = ref.snap_prescribed(length, l_dot, r_dot, w, case.m, case.m_a, beta, case.mu, line_speed=l_dot)
                l_post = l_dot
                work = out["drum_work"]
            assert y[case.slot("slack")] == 0.0
            assert y[case.slot("snaps")] == pre[case.slot("snaps")] + 1
            assert y[case.slot("radius_m")] == length
            assert y[case.slot("radius_rate_m_s")] == pytest.approx(l_post, rel=1e-10, abs=1e-12)
            assert y[Y["theta_dot_rad_s"]] == pytest.approx(out["theta_dot"], rel=1e-10, abs=1e-14)
            scale = 1e-10 * (case.m + case.m_a + case.mu * length + case.drum_mass) * (r_dot ** 2 + l_dot ** 2 + 1)
            assert y[case.slot("snap_loss_J")] - pre[case.slot("snap_loss_J")] == pytest.approx(out["lost"], abs=scale)
            assert y[Y["energy_J"]] - pre[Y["energy_J"]] == pytest.approx(work, abs=scale)
            if drum == "prescribed":  # the machine converts the impulse's work as it converts any other
                el = ref.electrical(work, case.eta_g, case.eta_m)
                assert y[case.slot("electrical_energy_J")] - pre[case.slot("electrical_energy_J")] == \
                    pytest.approx(el, abs=scale)
                assert y[case.slot("winch_loss_J")] - pre[case.slot("winch_loss_J")] == \
                    pytest.approx(work - el, abs=scale)
            else:  # the drum's kinetic energy takes it: nothing passes through the machine in no time
                assert y[case.slot("electrical_energy_J")] == pre[case.slot("electrical_energy_J")]


@pytest.mark.parametrize("drum", ["prescribed", "drum"])
def test_snap_conserves_the_angular_momentum_of_wing_and_line(drum):
    """l (A v)_theta of the wing with its fluid impulse before = after + the line's mu l^3 theta' / 3 (the slack
    line was at rest): read off tetherwing's post-snap state. Fails today (theta' is kept)."""
    updates = {"tether.slack": True, **SNAP_CASES[drum], **ACTUATOR, **MASSIVE_LINE, **WATER, "wing.added_mass": True}
    case = Case(updates)
    rng = np.random.default_rng(17)
    t = 30.0
    i = case.phase_index(False)
    for _ in range(10):
        y, l_dot = _snap_state(case, rng, i, t)
        pre = y.copy()
        switch_mode(layout.M_SNAP, t, y, case.plan.model, case.plan.phase(i, t))
        length = pre[Y["length_m"]]
        beta = pre[case.slot("beta_actuator_rad")]
        a_rr, a_rt, a_tt = ref.wing_matrix(case.m, case.m_a, beta)
        h_pre = length * (a_rt * pre[case.slot("radius_rate_m_s")] + a_tt * length * pre[Y["theta_dot_rad_s"]])
        w_post = y[Y["theta_dot_rad_s"]]
        h_post = (length * (a_rt * y[case.slot("radius_rate_m_s")] + a_tt * length * w_post)
                  + ref.line_angular_momentum(length, w_post, case.mu))
        assert h_post == pytest.approx(h_pre, rel=1e-10, abs=1e-12)


def test_slackening_keeps_the_wing_where_and_as_fast_as_it_was():
    """At slackening nothing impulsive happens to the wing: r = l, r' = l', theta' unchanged; the line, which goes
    on moving along itself with the drum, stops turning: its rotational kinetic energy mu l^3 theta'^2 / 6 (that
    part of ref.line_kinetic_energy) passes to the fluid, booked as line_loss_J."""
    case = Case({**MASSIVE_LINE, **SPEED_DRUM, "tether.slack": True})
    rng = np.random.default_rng(18)
    t = 30.0
    i = case.phase_index(False)
    for _ in range(10):
        y = random_state(case, rng, i, t)
        pre = y.copy()
        switch_mode(layout.M_SLACKEN, t, y, case.plan.model, case.plan.phase(i, t))
        assert y[case.slot("slack")] == 1.0
        assert y[case.slot("radius_m")] == pre[Y["length_m"]]
        assert y[case.slot("radius_rate_m_s")] == pre[case.slot("reel_speed_m_s")]
        assert y[Y["theta_dot_rad_s"]] == pre[Y["theta_dot_rad_s"]]
        assert y[case.slot("reel_speed_m_s")] == pre[case.slot("reel_speed_m_s")]
        length, w = pre[Y["length_m"]], pre[Y["theta_dot_rad_s"]]
        rotation = ref.line_kinetic_energy(length, 0.0, w, case.mu)
        assert y[case.slot("line_loss_J")] - pre[case.slot("line_loss_J")] == pytest.approx(rotation, rel=1e-12)
