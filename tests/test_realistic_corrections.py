"""The six corrections of the realistic physics (issue 18), each against a truth that does not come from the code.

1. slack where the LEAST tension along a massive line reaches 0: the wing's radial balance alone gives the
   tension at the wing (the thesis's formula at the same state), and the line adds mu l^2 theta'^2 / 2 towards
   the drum, so the wing end is the least;
2. the snap with added mass: the wing's effective radial inertia m (m + m_a) / (m + m_a n_theta^2) (the inverse
   of the rr entry of (m I + m_a n n^T)^-1) sets the kinetic energy lost; the impulse along the line changes the
   tangential velocity too, and conserves the angular momentum about the ground station;
3. the line's mass across slack and snap: the total energy (wing, line, drum, losses, the drum's work) and the
   angular momentum of wing and line balance across every mode change;
4. the tether's drag is perpendicular to the line: no radial force (the tension is that of the same state
   without drag), and its moment is the numerical quadrature of the distributed cross-flow drag;
5. the added-mass force -d/dt[m_a n (n.u)]: in still fluid without circulation force the wing's and the fluid's
   kinetic energy change only by the work of the Munk moment the bridle holds, -m_a (n.u)(n'.u);
6. the snap's impulse on a prescribed drum is converted by the machine: the books close with losses.
"""

import math

import numpy as np
import pytest

import tetherwing as tw
from tetherwing.control import FixedBridle, Phase, Schedule, Segment, ThetaReaches
from tetherwing.engines import build_plan
from tetherwing.models import AddedMass, BridleActuator, Polar, TetherLine, Winch
from tetherwing.physics import rhs_tuples
from tetherwing.physics.layout import (A_TAUT_TENSION, A_TENSION, M_SNAP, S_BETA, S_RADIUS, S_RADIUS_RATE, S_SLACK,
                                       S_SNAP_LOSS, Y_LENGTH, Y_THETA, Y_THETA_DOT)
from tetherwing.physics.modes import switch_mode

TIGHT = tw.SolverOptions(rtol=1e-12, atol=1e-12)


def plan_of(scenario):
    b = scenario.build()
    return build_plan(b.system, b.schedule, b.initial, b.solver)


def rhs(plan, y, i=0, t=0.0):
    dydt, aux = np.empty(plan.n_state), np.empty(plan.n_aux)
    rhs_tuples(t, y, tuple(plan.model), tuple(plan.phase(i, t)), -1, dydt, aux)
    return dydt, aux


def zero_polar():
    """No lift and no drag to 1e-300 at any angle of attack: no circulation force, no induced drag."""
    alpha = np.radians(np.arange(-180.0, 181.0, 10.0))
    return Polar(alpha, np.zeros_like(alpha), np.full_like(alpha, 1e-300))  # a polar needs c_d > 0


def still_fluid_system(density=1000.0, **kw):
    """The thesis's wing in still water without any aerodynamic force: only the added mass acts."""
    wing = tw.Wing(mass_kg=1.0, span_m=1.0, chord_m=1 / 6, polar=zero_polar())
    added = AddedMass(kw.pop("added", False))
    return tw.TetheredWing(wing, tw.Wind(0.0, density_kg_m3=density), 0.01, added_mass=added, **kw)


# -- 1. the least tension along the line ------------------------------------------------------------------

MASSIVE = {"tether.diameter_m": 0.004, "tether.density_kg_m3": 970.0, "tether.drag_coefficient": 0.0}


@pytest.mark.parametrize("theta_dot", [0.05, 0.2, -0.3])
def test_the_least_tension_of_a_massive_line_is_at_the_wing(theta_dot):
    """At constant reel speed the wing's radial balance gives T_l = F_r + m l theta'^2, the thesis's tension of the
    same state; the line adds mu l^2 theta'^2 / 2 towards the drum, so the wing end is the least."""
    massive = plan_of(tw.load_preset("rrs").with_updates({**MASSIVE, "tether.slack": True}))
    thesis = plan_of(tw.load_preset("rrs"))
    mu = 970.0 * math.pi * 0.004 ** 2 / 4
    y = massive.y0.copy()
    y[Y_THETA_DOT] = theta_dot
    y_thesis = thesis.y0.copy()
    y_thesis[Y_THETA_DOT] = theta_dot
    _, aux = rhs(massive, y)
    _, ref = rhs(thesis, y_thesis)
    length = y[Y_LENGTH]
    assert aux[A_TAUT_TENSION] == pytest.approx(ref[A_TENSION], rel=1e-13)
    assert aux[A_TENSION] == pytest.approx(ref[A_TENSION] + mu * length ** 2 * theta_dot ** 2 / 2, rel=1e-13)


def test_with_slack_on_no_part_of_the_line_pushes():
    """A massive slack line: the wing end's tension (the least) never falls below 0 while taut, and the line goes
    slack where it reaches 0 while the drum end still pulls."""
    sc = tw.load_preset("rrs").with_updates({**MASSIVE, "tether.diameter_m": 0.003, "tether.slack": True, "sets": 1,
                                             "reel_speed5_m_s": -30.0, "rtol": 1e-11, "atol": 1e-11})
    res = tw.run(sc)
    ts = res.timeseries
    assert res.slack["snaps"] >= 1 and res.slack["slack_s"] > 0
    taut = ts["slack"] < 0.5
    assert np.min(ts["taut_tension_N"][taut]) >= -1e-6
    assert np.min(ts["tension_N"]) >= 0.0
    # where the line went slack, the wing end was at 0 and the drum end was still pulling
    switch = np.flatnonzero((ts["slack"][1:] > ts["slack"][:-1]) & (ts["t_s"][1:] == ts["t_s"][:-1]))
    assert switch.size >= 1
    mu = 970.0 * math.pi * 0.003 ** 2 / 4
    for k in switch:
        assert abs(ts["taut_tension_N"][k]) <= 1e-6
        pull = mu * ts["length_m"][k] ** 2 * ts["theta_dot_rad_s"][k] ** 2 / 2  # T_0 = T_l + mu l^2 theta'^2 / 2
        assert pull > 0.0 and ts["tension_N"][k] == pytest.approx(pull, rel=1e-6)


# -- 2. the snap with added mass -------------------------------------------------------------------------

def _slack_state(plan, r_dot, theta_dot, beta):
    y = plan.y0.copy()
    slots = plan.model.slots
    y[slots[S_SLACK]] = 1.0
    y[slots[S_RADIUS]] = y[Y_LENGTH]
    y[slots[S_RADIUS_RATE]] = r_dot
    y[Y_THETA_DOT] = theta_dot
    y[slots[S_BETA]] = beta
    return y


@pytest.mark.parametrize("beta_deg", [77.0, 30.0, -60.0])
def test_the_snap_with_added_mass_uses_the_effective_radial_inertia(beta_deg):
    """In water at beta = 77 deg the effective radial inertia m (m + m_a) / (m + m_a n_theta^2) is about half of
    m + m_a n_r^2 (10.8 against 21.7 kg); the snap destroys 1/2 m_eff (r' - l')^2, and the impulse along the
    line leaves the angular momentum of the wing and its fluid about the ground station unchanged."""
    system = still_fluid_system(added=True, tether=TetherLine(slack=True), actuator=BridleActuator(0.1, math.inf))
    sched = Schedule("t", (Phase("p", FixedBridle(math.radians(beta_deg)), ThetaReaches(1.0), 2.0, 10.0, cycle=1),),
                     (Segment("cycle", 1, 0, 0),))
    plan = build_plan(system, sched, tw.InitialState(0.0, 0.1, 20.0), tw.SolverOptions())
    m, m_a = 1.0, 1000.0 * math.pi / 36 / 4
    beta = math.radians(beta_deg)
    n_r, n_t = math.sin(beta), math.cos(beta)
    m_eff = m * (m + m_a) / (m + m_a * n_t ** 2)
    if beta_deg == 77.0:
        assert m_eff == pytest.approx(10.8, abs=0.05) and m + m_a * n_r ** 2 == pytest.approx(21.7, abs=0.05)
    y = _slack_state(plan, 5.0, 0.1, beta)
    before = y.copy()
    switch_mode(M_SNAP, 0.0, y, plan.model, plan.phase(0))
    slots = plan.model.slots
    l_dot = 2.0
    assert y[slots[S_RADIUS_RATE]] == pytest.approx(l_dot, rel=1e-15)
    lost = y[slots[S_SNAP_LOSS]] - before[slots[S_SNAP_LOSS]]
    assert lost == pytest.approx(0.5 * m_eff * (5.0 - l_dot) ** 2, rel=1e-12)
    # angular momentum l [(m I + m_a n n^T) v]_theta about the ground station (the fluid's impulse included)
    length = y[Y_LENGTH]

    def h(r_dot, w):
        return length * (m_a * n_t * n_r * r_dot + (m + m_a * n_t ** 2) * w)

    assert h(y[slots[S_RADIUS_RATE]], length * y[Y_THETA_DOT]) == pytest.approx(h(5.0, length * 0.1), rel=1e-13)
    if abs(n_r * n_t) > 0.1:
        assert abs(y[Y_THETA_DOT] - 0.1) > 1e-3  # the tangential velocity changes


# -- 3. the line's mass across slack and snap ------------------------------------------------------------

def test_the_books_of_a_massive_line_balance_across_slack_and_snap():
    """No aerodynamic force; a massive slack line; a lossless drum with inertia ramps to a fast payout (faster than
    the centripetal pull allows: the line goes slack), then stops (the wing snaps it taut). The wing's, the line's
    (the slack line moves along itself with the drum and does not turn) and the drum's kinetic energy, the
    machine's energy, the line's rotation lost at slackening and the snaps' losses balance the kinetic energy the
    drum gave the paid-out line (1/2 mu l'^3); the angular momentum of wing and line about the ground station is
    the same on both sides of each snap."""
    tether = TetherLine(diameter_m=0.004, drag_coefficient=0.0, density_kg_m3=970.0, slack=True)
    mu = tether.line_density_kg_m
    winch = Winch(inertia_kg_m2=0.3, speed_time_constant_s=0.2, max_acceleration_m_s2=40.0)
    system = still_fluid_system(density=1.23, tether=tether, winch=winch)
    law = FixedBridle(0.3)
    sched = Schedule("t", (Phase("slow", law, ThetaReaches(0.05), 0.2, 200.0, cycle=1),
                           Phase("fast", law, ThetaReaches(0.3), 5.0, 200.0, cycle=1),
                           Phase("stop", law, ThetaReaches(1.3), 0.0, 200.0, cycle=1)), (Segment("cycle", 1, 0, 2),))
    res = tw.simulate(system, sched, tw.InitialState(0.0, 0.05, 20.0), solver=TIGHT, sample_dt=0.001)
    assert res.completed, res.failure
    assert res.slack["snaps"] >= 1 and res.slack["slack_s"] > 0
    ts = res.timeseries
    m, drum = 1.0, winch.drum_mass_kg
    slack = ts["slack"] > 0.5
    l, w, r, rd = ts["length_m"], ts["theta_dot_rad_s"], ts["radius_m"], ts["radius_rate_m_s"]
    reel = ts["reel_speed_m_s"]
    ke = (0.5 * m * (rd ** 2 + (r * w) ** 2) + 0.5 * (mu * l + drum) * reel ** 2
          + np.where(slack, 0.0, mu * l ** 3 * w ** 2 / 6))
    t = ts["t_s"]
    fed = np.concatenate([[0.0], np.cumsum(0.25 * mu * (reel[1:] ** 3 + reel[:-1] ** 3) * np.diff(t))])
    books = ke + ts["electrical_energy_J"] + ts["snap_loss_J"] + ts["line_loss_J"] - fed
    # the trapezoid of the fed energy on 1 ms samples errs by O(dt^2) (measured 6.3e-9 of the kinetic energy, and
    # 1.4e-7 on the solver's own instants); the rest is exact to the integrator's tolerance
    assert np.ptp(books) <= 2e-8 * np.max(ke)
    assert ts["line_loss_J"][-1] > 0
    # the solver's own instants hold the state before and after each snap (same run, same numbers)
    ts = tw.simulate(system, sched, tw.InitialState(0.0, 0.05, 20.0), solver=TIGHT).timeseries
    t, l, w, r = ts["t_s"], ts["length_m"], ts["theta_dot_rad_s"], ts["radius_m"]
    snaps = np.flatnonzero((t[1:] == t[:-1]) & (ts["snaps"][1:] > ts["snaps"][:-1]))
    assert snaps.size == res.slack["snaps"]
    for k in snaps:
        h_before = m * r[k] ** 2 * w[k]
        h_after = m * l[k + 1] ** 2 * w[k + 1] + mu * l[k + 1] ** 3 * w[k + 1] / 3
        assert h_after == pytest.approx(h_before, rel=1e-12)


# -- 4. the tether's drag -------------------------------------------------------------------------------

def distributed_moment(theta, theta_dot, length, wind, d, cd, rho, n=200001):
    """Moment about the ground station of the cross-flow drag of the straight line, by the trapezoidal rule."""
    s = np.linspace(0.0, length, n)
    v = -wind * math.sin(theta) - s * theta_dot
    return np.trapezoid(s * 0.5 * rho * d * cd * np.abs(v) * v, s)


@pytest.mark.parametrize("theta, theta_dot", [(-0.8, 0.15), (0.3, -0.05), (0.9, 0.02), (0.0, 0.1)])
def test_the_tether_drag_is_a_moment_about_the_ground_station(theta, theta_dot):
    """Same state with and without the line's drag: the tension is the same (no radial force) and theta''
    differs by the distributed drag's moment over the wing's inertia m l^2."""
    drag = {"tether.diameter_m": 0.0015, "tether.drag_coefficient": 0.958, "tether.density_kg_m3": 0.0}
    with_drag, without = plan_of(tw.load_preset("rrs").with_updates(drag)), plan_of(tw.load_preset("rrs"))
    y = without.y0.copy()
    y[Y_THETA], y[Y_THETA_DOT] = theta, theta_dot
    fa, aa = rhs(with_drag, y)
    fb, ab = rhs(without, y)
    assert aa[A_TENSION] == pytest.approx(ab[A_TENSION], rel=1e-14)
    moment = distributed_moment(theta, theta_dot, 200.0, 10.0, 0.0015, 0.958, 1.23)
    assert moment != 0.0 and (fa[Y_THETA_DOT] - fb[Y_THETA_DOT]) * 1.0 * 200.0 ** 2 == pytest.approx(moment, rel=1e-8)


def test_the_lumped_quarter_rule_stays_an_option():
    lumped = {"tether.diameter_m": 0.0015, "tether.drag_coefficient": 0.958, "tether.density_kg_m3": 0.0,
              "tether.drag_model": "lumped"}
    plan = plan_of(tw.load_preset("rrs").with_updates(lumped))
    _, aux = rhs(plan, plan.y0)
    _, ref = rhs(plan_of(tw.load_preset("rrs")), plan.y0)
    assert aux[6] - ref[6] == pytest.approx(0.958 * 0.0015 * 200.0 / (4 * 1 / 6), rel=1e-12)  # A_DRAG_COEFFICIENT


# -- 5. the added-mass force ----------------------------------------------------------------------------

def test_added_mass_energy_changes_only_by_the_munk_moments_work():
    """Still water, no circulation force, a taut tether of constant length, the bridle on its actuator (beta' from
    its lag): d/dt [1/2 m |u|^2 + 1/2 m_a (n.u)^2] = -m_a (n.u)(n'.u), the work the bridle does against the Munk
    moment, n' = (theta' - beta') k x n. Checked at random states from the right-hand side's accelerations."""
    system = still_fluid_system(added=True, actuator=BridleActuator(0.2, math.inf))
    rng = np.random.default_rng(3)
    m, m_a = 1.0, 1000.0 * math.pi / 36 / 4
    for _ in range(20):
        beta_cmd, length = rng.uniform(-2, 2), rng.uniform(5, 50)
        sched = Schedule("t", (Phase("p", FixedBridle(beta_cmd), ThetaReaches(3.0), 0.0, 10.0, cycle=1),),
                         (Segment("cycle", 1, 0, 0),))
        plan = build_plan(system, sched, tw.InitialState(0.0, 0.0, length), tw.SolverOptions())
        y = plan.y0.copy()
        y[Y_THETA], y[Y_THETA_DOT] = rng.uniform(-1, 1), rng.uniform(-2, 2)
        beta = rng.uniform(-2, 2)
        y[plan.model.slots[S_BETA]] = beta
        dydt, _ = rhs(plan, y)
        w, acc = y[Y_THETA_DOT], dydt[Y_THETA_DOT]
        beta_rate = dydt[plan.model.slots[S_BETA]]
        n = np.array([math.sin(beta), math.cos(beta)])        # polar frame (u_r, u_theta)
        u = np.array([0.0, length * w])                        # still fluid: u is the wing's velocity
        a = np.array([-length * w * w, length * acc])          # the wing's acceleration in the polar frame
        omega = w - beta_rate
        n_dot = omega * np.array([-n[1], n[0]])                # omega k x n
        # the polar frame turns at theta': d/dt of a vector's components adds theta' k x (.); n . u is frame-free
        d_ke_wing = m * u @ a
        d_ke_fluid = m_a * (n @ u) * (n_dot @ u + n @ a)
        assert d_ke_wing + d_ke_fluid == pytest.approx(-m_a * (n @ u) * (n_dot @ u), rel=1e-9, abs=1e-9)


# -- 6. a prescribed drum converts the snap's impulse ---------------------------------------------------

def test_the_books_close_with_a_lossy_prescribed_drum_across_snaps():
    """No drum dynamics (the reel speed is the command at once), a lossy machine: mechanical energy at the drum =
    electrical energy + losses exactly, snaps included (their impulse's work is the machine's too)."""
    sc = tw.load_preset("rrs").with_updates({"sets": 1, "tether.slack": True, "reel_speed5_m_s": -30.0,
                                             "winch.generator_efficiency": 0.9, "winch.motor_efficiency": 0.85,
                                             "rtol": 1e-12, "atol": 1e-12})
    res = tw.run(sc)
    assert res.slack["snaps"] >= 1
    ts = res.timeseries
    books = ts["energy_J"] - ts["electrical_energy_J"] - ts["winch_loss_J"]
    assert np.max(np.abs(books)) <= 1e-9 * np.max(np.abs(ts["energy_J"]))
