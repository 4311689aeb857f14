"""The effects beyond the thesis: neutral values, energy books, the tether's drag factor, events, engines.

Truth: (1) the thesis's equations, which every effect reduces to at its neutral value; (2) energy
balances that hold exactly for the equations of docs/realistic.md (free flight without force keeps
its kinetic energy, a snap destroys what the states say, the drum's books close, a massive tether
reeled without aerodynamics follows dKE/dt = -T_0 l' + mu l'^3 / 2); (3) the distributed drag of a
straight tether integrated numerically; (4) a reference bisection on the same trajectory for the
slack and snap instants; (5) the scipy engine, for agreement with every effect on.
"""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import tetherwing as tw
from tetherwing.control import FixedBridle, Phase, Schedule, Segment, ThetaReaches
from tetherwing.engines import build_plan
from tetherwing.models import TetherLine, Winch
from tetherwing.physics import rhs_tuples
from tetherwing.physics.layout import A_TAUT_TENSION, P_EFFECTS, S_RADIUS

REALISTIC_WINCH = {f"winch.{k}": v for k, v in tw.load_preset("rrs-realistic").data["winch"].items()}


def powers(result):
    return [s.average_power_accurate_W for s in result.segments]


def assert_same(a, b, rel):
    assert a.completed == b.completed
    for pa, pb in zip(a.phases, b.phases):
        assert pa.energy_J == pytest.approx(pb.energy_J, rel=rel, abs=1e-9), pa.name
        assert pa.t_end_s == pytest.approx(pb.t_end_s, rel=rel, abs=1e-9), pa.name
    for x, y in zip(powers(a), powers(b)):
        assert x == pytest.approx(y, rel=rel)


# -- neutral values --------------------------------------------------------------------------------------

@pytest.mark.parametrize("updates", [
    {"winch.max_speed_m_s": 1000.0},                                          # a limit never reached
    {"tether.diameter_m": 0.002, "tether.drag_coefficient": 0.0, "tether.density_kg_m3": 0.0},  # no drag, no mass
    {"tether.slack": True},                                                    # on a run whose tether never pushes
])
def test_the_general_equations_at_neutral_values_are_the_thesis(updates):
    """With the general right-hand side (any effect on) at neutral values, every number is the thesis's to 1e-12."""
    sc = tw.load_preset("clrs-tuned").with_updates({"sets": 1, "reel_speed5_m_s": -20.0, "beta5_deg": 90.0})
    ref = tw.run(sc, record=False)
    assert ref.tension.min_N > 0  # the tether never pushes here, so slack is neutral too
    general = sc.with_updates(updates)
    built = general.build()
    assert build_plan(built.system, built.schedule, built.initial, built.solver).model.params[P_EFFECTS] == 1.0
    assert_same(tw.run(general, record=False), ref, rel=1e-12)


def test_neutral_values_keep_the_thesis_bit_for_bit():
    """The defaults of every new section are neutral: the thesis's plan, its four states, its numbers exactly."""
    sc = tw.load_preset("rrs")
    built = sc.build()
    plan = build_plan(built.system, built.schedule, built.initial, built.solver)
    assert plan.n_state == 4 and plan.model.params[11] == 0.0  # P_EFFECTS
    explicit = sc.with_updates({"tether.slack": False, "tether.diameter_m": 0.0, "winch.speed_time_constant_s": 0.0,
                                "winch.generator_efficiency": 1.0, "actuator.time_constant_s": 0.0,
                                "wing.added_mass": False})
    assert tw.run(explicit, record=False).average_power_W == tw.run(sc, record=False).average_power_W


# -- the tether's drag factor ----------------------------------------------------------------------------

def distributed_drag_moment(theta, theta_dot, length, reel, wind, d=0.002, cd=1.0, rho=1.23, n=20001):
    """Moment about the ground station of the cross-flow drag of a straight tether, integrated numerically."""
    s = np.linspace(0.0, length, n)
    ur = np.array([math.cos(theta), math.sin(theta)])
    ut = np.array([-math.sin(theta), math.cos(theta)])
    v = np.array([wind, 0.0])[:, None] - (reel * ur[:, None] + theta_dot * s[None, :] * ut[:, None])
    v_perp = ut @ v  # the component across the tether
    force = 0.5 * rho * d * cd * np.abs(v_perp) * v_perp  # along u_theta, per metre
    return np.trapezoid(s * force, s)


def lumped_drag_moment(theta, theta_dot, length, reel, wind, d=0.002, cd=1.0, rho=1.23):
    """The lumped model: a drag C_D,t d l / 4 at the wing, along its apparent wind."""
    ur = np.array([math.cos(theta), math.sin(theta)])
    ut = np.array([-math.sin(theta), math.cos(theta)])
    va = np.array([wind, 0.0]) - (reel * ur + length * theta_dot * ut)
    drag = 0.5 * rho * np.linalg.norm(va) * va * cd * d * length / 4.0
    return length * float(drag @ ut)


@pytest.mark.parametrize("theta", [-0.8, 0.0, 0.6])
def test_a_quarter_of_the_tether_drag_at_the_wing_where_crosswind_motion_dominates(theta):
    """theta' l = 30 m/s: in still air the lumped quarter is exact (to the quadrature's 1e-8); its error grows with
    the wind, about in proportion (measured: 0.16 % at 0.1 m/s, 1.7 % at 1 m/s, 28 % at 10 m/s for theta = -0.8)."""
    assert lumped_drag_moment(theta, 0.15, 200.0, 0.0, 0.0) == pytest.approx(
        distributed_drag_moment(theta, 0.15, 200.0, 0.0, 0.0), rel=1e-8)
    errors = [abs(lumped_drag_moment(theta, 0.15, 200.0, 0.0, w) / distributed_drag_moment(theta, 0.15, 200.0, 0.0, w)
                  - 1.0) for w in (0.1, 1.0, 10.0)]
    assert errors[0] < 2e-3 and errors[0] < errors[1] < errors[2]
    if theta == -0.8:  # docs/realistic.md's figures for theta = -46 deg
        assert (round(100 * errors[0], 2), round(100 * errors[1], 1), round(100 * errors[2])) == (0.16, 1.7, 28)


def test_the_snap_page_figures():
    """docs/realistic.md, "The snap": a 1.5 mm Dyneema line (E = 55 GPa) of 200 m has EA/l = 486 N/m, and a 1 kg
    wing on it oscillates with a period of 0.285 s."""
    stiffness = 55e9 * math.pi * 0.0015 ** 2 / 4.0 / 200.0
    assert round(stiffness) == 486
    assert round(2.0 * math.pi * math.sqrt(1.0 / stiffness), 3) == 0.285


@pytest.mark.parametrize("theta", [0.2, 0.5, 1.0, 1.4])
def test_where_the_wind_dominates_the_lumped_quarter_does_not_hold(theta):
    """Wing at rest in the wind V: the tether's cross-flow V sin(theta) is uniform along it, so its drag's moment
    is 1/2 rho d C_D,t (V sin theta)^2 l^2 / 2; the lumped model gives V^2 sin(theta) l^2 / 4 for that: a ratio of
    1 / (2 |sin theta|), right only at theta = 30 deg."""
    exact = distributed_drag_moment(theta, 0.0, 200.0, 0.0, 10.0)
    lumped = lumped_drag_moment(theta, 0.0, 200.0, 0.0, 10.0)
    assert lumped / exact == pytest.approx(1.0 / (2.0 * abs(math.sin(theta))), rel=1e-6)


def test_the_lumped_tether_drag_goes_into_the_wing_drag_coefficient():
    sc = tw.load_preset("rrs").with_updates({"sets": 1, "tether.diameter_m": 0.0015, "tether.drag_coefficient": 0.958,
                                             "tether.density_kg_m3": 0.0, "tether.drag_model": "lumped"})
    ts = tw.run(sc.with_updates({"max_phase_duration_s": 30.0})).timeseries
    base = tw.run(tw.load_preset("rrs").with_updates({"sets": 1})).timeseries
    extra = ts["drag_coefficient"][0] - base["drag_coefficient"][0]
    assert extra == pytest.approx(0.958 * 0.0015 * 200.0 / (4 * 1 / 6), rel=1e-12)
    distributed = tw.run(sc.with_updates({"tether.drag_model": "distributed", "max_phase_duration_s": 30.0}))
    assert distributed.timeseries["drag_coefficient"][0] == base["drag_coefficient"][0]  # a moment, not the wing's


# -- energy books ----------------------------------------------------------------------------------------

def still_air_system(**kw):
    """The thesis's wing in air of no density: no aerodynamic force at all."""
    wing = tw.Wing(mass_kg=1.0, span_m=1.0, chord_m=1 / 6, polar=tw.builtin_polar())
    return tw.TetheredWing(wing, tw.Wind(10.0, density_kg_m3=0.0), 0.01, **kw)


def one_phase(reel, theta_end=1.2, limit=30.0):
    ph = Phase("p", FixedBridle(0.3), ThetaReaches(theta_end), reel, limit, cycle=1)
    return Schedule("t", (ph,), (Segment("cycle", 1, 0, 0),))


def test_a_massive_tether_reeled_without_aerodynamics_keeps_the_energy_books():
    """dKE/dt = -T_0 l' + mu l'^3 / 2: the drum takes T_0 l', and feeds the kinetic energy of the paid-out line."""
    tether = TetherLine(diameter_m=0.004, drag_coefficient=0.0, density_kg_m3=970.0)
    system = still_air_system(tether=tether)
    mu = tether.line_density_kg_m
    for reel in (0.0, 3.0, -2.0):
        res = tw.simulate(system, one_phase(reel, limit=20.0), tw.InitialState(0.0, 0.1, 100.0),
                          solver=tw.SolverOptions(rtol=1e-12, atol=1e-12))
        ts = res.timeseries
        l, w, e, t = ts["length_m"], ts["theta_dot_rad_s"], ts["energy_J"], ts["t_s"]
        ke = 0.5 * (1.0 * (reel ** 2 + l ** 2 * w ** 2)) + 0.5 * mu * l * reel ** 2 + mu * l ** 3 * w ** 2 / 6.0
        balance = (ke - ke[0]) + e - 0.5 * mu * reel ** 3 * (t - t[0])
        assert np.max(np.abs(balance)) <= 1e-9 * max(1.0, np.max(np.abs(ke))), reel
        if reel == 0.0:
            assert np.max(np.abs(ke - ke[0])) <= 1e-10 * ke[0]  # at constant length, energy is conserved


def test_free_flight_keeps_its_energy_and_the_snap_destroys_what_it_says():
    """No aerodynamic force; the drum pays out faster than the wing flies out: the tether goes slack, the wing flies
    straight on at constant kinetic energy, and snaps taut where it reaches the tether length again."""
    winch = Winch(inertia_kg_m2=0.3, speed_time_constant_s=0.2, max_acceleration_m_s2=40.0)
    system = still_air_system(tether=TetherLine(slack=True), winch=winch)
    # the drum runs at 0.2 m/s, then accelerates to 5 m/s (faster than the centripetal pull allows: the tether
    # goes slack), then stops: the wing, flying straight on, reaches the tether length and snaps it taut
    sched = Schedule("t", (Phase("slow", FixedBridle(0.3), ThetaReaches(0.05), 0.2, 200.0, cycle=1),
                           Phase("fast", FixedBridle(0.3), ThetaReaches(0.3), 5.0, 200.0, cycle=1),
                           Phase("stop", FixedBridle(0.3), ThetaReaches(1.3), 0.0, 200.0, cycle=1)),
                     (Segment("cycle", 1, 0, 2),))
    res = tw.simulate(system, sched, tw.InitialState(0.0, 0.05, 20.0), solver=tw.SolverOptions(rtol=1e-12, atol=1e-12))
    assert res.completed, res.failure
    ts = res.timeseries
    assert res.slack["snaps"] >= 1 and res.slack["slack_s"] > 0
    m, drum = 1.0, winch.drum_mass_kg
    ke_wing = 0.5 * m * (ts["radius_rate_m_s"] ** 2 + ts["radius_m"] ** 2 * ts["theta_dot_rad_s"] ** 2)
    slack = ts["slack"] > 0.5
    runs = np.split(np.flatnonzero(slack), np.flatnonzero(np.diff(np.flatnonzero(slack)) > 1) + 1)
    for run in runs:
        assert np.ptp(ke_wing[run]) <= 1e-9 * ke_wing[run].max()
    # at a snap the record holds the state before and after, at one instant
    ke = ke_wing + 0.5 * drum * ts["reel_speed_m_s"] ** 2
    snaps = np.flatnonzero((ts["t_s"][1:] == ts["t_s"][:-1]) & (ts["snaps"][1:] > ts["snaps"][:-1]))
    assert snaps.size == res.slack["snaps"]
    destroyed = sum(ke[k] - ke[k + 1] for k in snaps)
    assert destroyed == pytest.approx(res.slack["snap_loss_J"], rel=1e-10)
    assert np.min(ts["tension_N"]) >= 0.0


def test_the_drums_books_close():
    """Mechanical energy at the drum = electrical energy + friction and conversion losses + the drum's kinetic
    energy change, to the integrator's tolerance."""
    sc = tw.load_preset("rrs").with_updates({"sets": 1, "reel_speed5_m_s": -12.0, **REALISTIC_WINCH})
    res = tw.run(sc.with_updates({"rtol": 1e-12, "atol": 1e-12}))
    ts = res.timeseries
    drum = tw.load_preset("rrs-realistic").build().system.winch.drum_mass_kg
    ke = 0.5 * drum * ts["reel_speed_m_s"] ** 2
    books = ts["energy_J"] - ts["electrical_energy_J"] - ts["winch_loss_J"] - (ke - ke[0])
    assert np.max(np.abs(books)) <= 1e-8 * np.max(np.abs(ts["energy_J"]))
    assert res.winch["loss_J"] > 0  # friction and efficiency cost something


# -- events ----------------------------------------------------------------------------------------------

def test_slackening_and_snap_instants_against_a_reference_bisection():
    """The instants the engine locates agree within 1e-9 s with a bisection on an independent integration
    (scipy solve_ivp at 1e-13 with the same right-hand side, in the same mode) from a sample before each event."""
    from scipy.integrate import solve_ivp
    from scipy.optimize import brentq

    # a retraction at -30 m/s: the tether goes slack inside it, and snaps taut again before its end
    sc = tw.load_preset("rrs").with_updates({"sets": 1, "tether.slack": True, "reel_speed5_m_s": -30.0,
                                             "rtol": 1e-12, "atol": 1e-12})
    res = tw.run(sc)
    built = sc.build()
    plan = build_plan(built.system, built.schedule, built.initial, built.solver)
    ts = res.timeseries
    flags, t = ts["slack"], ts["t_s"]
    events = np.flatnonzero((flags[1:] != flags[:-1]) & (t[1:] == t[:-1]))  # pre- and post-switch samples
    assert sorted(flags[events]) == [0.0, 1.0]  # a slackening and a snap, both inside the retraction
    for k in events:
        j = k - 3
        assert flags[j] == flags[k] and ts["phase"][j] == ts["phase"][k]
        i = int(ts["phase"][j])
        y = np.array([ts[name][j] for name in plan.state_names])
        mt, pt = tuple(plan.model), tuple(plan.phase(i))

        def f(tt, yy):
            d, a = np.empty(plan.n_state), np.empty(plan.n_aux)
            rhs_tuples(tt, yy, mt, pt, -1, d, a)
            return d

        def residual(tt):
            yy = sol.sol(tt)
            if flags[k] > 0.5:  # slack: the snap's residual l - r
                return yy[2] - yy[plan.model.slots[S_RADIUS]]
            a = np.empty(plan.n_aux)
            rhs_tuples(tt, yy, mt, pt, -1, np.empty(plan.n_state), a)
            return a[A_TAUT_TENSION]

        t_event = t[k]
        sol = solve_ivp(f, (t[j], t_event + 1e-3), y, method="DOP853", rtol=1e-13, atol=1e-13, dense_output=True)
        reference = brentq(residual, t[j], t_event + 1e-3, xtol=1e-15)
        assert abs(reference - t_event) <= 1e-9, (k, reference, t_event)


# -- engines ---------------------------------------------------------------------------------------------

def agree(sc, rel=1e-7):
    a = tw.run(sc.with_updates({"rtol": 1e-12, "atol": 1e-12}), engine="scipy", record=False)
    b = tw.run(sc.with_updates({"rtol": 1e-12, "atol": 1e-12}), engine="compiled", record=False)
    assert (a.completed, a.failure and a.failure.reason, a.failure and a.failure.phase_index) == \
           (b.completed, b.failure and b.failure.reason, b.failure and b.failure.phase_index)
    for x, y in zip(a.segments, b.segments):
        if x.completed:
            assert y.average_power_accurate_W == pytest.approx(x.average_power_accurate_W, rel=rel)
            assert y.average_power_electrical_W == pytest.approx(x.average_power_electrical_W, rel=rel)
    for x, y in zip(a.phases, b.phases):
        if x.outcome == "step_budget":  # cut after a number of steps: where is each engine's own, not the physics'
            break
        assert y.snaps == x.snaps
        # a phase's net mechanical energy can be a small difference of the flows it is made of (a stalled reel-out
        # behind a winch: -15 J net beside 257 J electrical and 47 J lost), and an integral's error scales with
        # its flows: the net is compared at the size of the largest flow of the phase's books
        flows = max(abs(x.energy_J), abs(x.electrical_energy_J or 0.0), abs(x.winch_loss_J or 0.0))
        assert y.energy_J == pytest.approx(x.energy_J, rel=0, abs=rel * flows + 1e-6)
    return b


@pytest.mark.parametrize("preset", [p for p in tw.preset_names() if "realistic" in p])
def test_engines_agree_on_the_realistic_presets(preset):
    agree(tw.load_preset(preset).with_updates({"sets": 1}))


@pytest.mark.slow
@settings(max_examples=10, deadline=None)
@given(diameter=st.floats(0.0, 0.001), slack=st.booleans(), tau=st.floats(0.05, 0.5), rate=st.floats(30.0, 300.0),
       time_constant=st.floats(0.1, 0.5), added=st.booleans(), control=st.sampled_from(["speed", "generator"]),
       drag=st.sampled_from(["distributed", "lumped"]))
def test_engines_agree_with_every_effect_on(diameter, slack, tau, rate, time_constant, added, control, drag):
    sc = tw.load_preset("rrs").with_updates({
        "sets": 1, "reel_speed5_m_s": -12.0, **REALISTIC_WINCH, "winch.speed_time_constant_s": time_constant,
        "winch.reel_out_control": control, "winch.generator_constant_N_m_s": 2.0, "tether.diameter_m": diameter,
        "tether.drag_model": drag, "tether.slack": slack, "actuator.time_constant_s": tau,
        "actuator.max_rate_deg_s": rate, "wing.added_mass": added})
    agree(sc)


@pytest.mark.parametrize("updates", [
    {"tether.diameter_m": 0.003, "tether.density_kg_m3": 970.0, "tether.drag_coefficient": 0.0, "tether.slack": True,
     "reel_speed5_m_s": -30.0},                                       # snaps into pushes and a massive slack line
    {"wind.density_kg_m3": 1000.0, "wind.speed_m_s": 1.0, "wing.added_mass": True, "actuator.time_constant_s": 0.5,
     "tether.slack": True, "tether.initial_length_m": 20.0, "reel_speed1_m_s": -0.6, "reel_speed2_m_s": 0.2,
     "reel_speed3_m_s": -0.6, "reel_speed4_m_s": 0.2, "reel_speed5_m_s": -1.0,
     "retraction_length_m": 10.0},                                    # added mass in water, slack
    {"wind.model": "eog", "wing.added_mass": True, "actuator.time_constant_s": 0.1},   # the fluid accelerates
])
def test_engines_agree_on_the_corrected_physics(updates):
    result = agree(tw.load_preset("rrs").with_updates({"sets": 1, **updates}))
    assert result.completed, result.failure


def test_with_a_winch_the_electrical_energy_decides_the_verdict():
    """rrs-realistic-tuned behind a poor machine (efficiencies 0.3): the wing makes mechanical power, the drum's
    losses take more than all of it, and the verdict says it consumes."""
    sc = tw.load_preset("rrs-realistic-tuned").with_updates({"sets": 1, "winch.generator_efficiency": 0.3,
                                                             "winch.motor_efficiency": 0.3})
    result = tw.run(sc, record=False)
    assert result.average_power("accurate") > 0 > result.average_power("electrical")
    assert result.net_power_metric == "electrical" and result.net_power == "consumes"
    assert tw.run(tw.load_preset("rrs-realistic-tuned").with_updates({"sets": 1}), record=False).net_power == "produces"
    assert tw.run(tw.load_preset("rrs").with_updates({"sets": 1}), record=False).net_power_metric == "accurate"


def test_actuator_lags_its_command():
    """beta follows its law's command at the actuator's rate: never faster, and within the lag of it."""
    sc = tw.load_preset("rrs").with_updates({"sets": 1, "reel_speed5_m_s": -12.0, "actuator.time_constant_s": 0.1,
                                             "actuator.max_rate_deg_s": 90.0})
    ts = tw.run(sc.with_updates({"rtol": 1e-12, "atol": 1e-12})).timeseries
    beta = np.unwrap(ts["beta_actuator_rad"])
    dt = np.diff(ts["t_s"])
    rate = np.diff(beta)[dt > 1e-6] / dt[dt > 1e-6]
    # sampled rates: at the limit to the dense output's interpolation (measured 4.5e-6 relative above it)
    assert np.max(np.abs(rate)) <= math.radians(90.0) * (1 + 1e-4)
    assert np.max(np.abs(rate)) >= math.radians(90.0) * (1 - 1e-4)  # the limit is reached
    assert np.max(np.abs(np.degrees(ts["beta_actuator_rad"] - ts["beta_command_rad"]))) > 20  # the switches take time


def test_added_mass_in_water():
    """The thesis's wing in water: m_a = rho pi c^2 b / 4 = 21.8 kg, and it changes the motion."""
    from tetherwing.physics.added_mass import added_mass
    assert added_mass(1000.0, 1 / 6, 1.0) == pytest.approx(1000 * math.pi / 36 / 4, rel=1e-15)
    water = tw.load_preset("half-cycle").with_updates({"wind.density_kg_m3": 1000.0, "wind.speed_m_s": 1.5,
                                                       "actuator.time_constant_s": 0.05})
    a, b = tw.run(water, record=False), tw.run(water.with_updates({"wing.added_mass": True}), record=False)
    assert a.phases[0].duration_s != pytest.approx(b.phases[0].duration_s, rel=1e-3)


def test_bad_winch_and_actuator_combinations_are_refused():
    base = tw.load_preset("rrs")
    for updates, needle in (
        ({"wing.added_mass": True}, "wing.added_mass needs the bridle actuator"),
        ({"wing.added_mass": True, "actuator.time_constant_s": 0.1, "wind.model": "steps", "wind.times_s": [0.0],
          "wind.speeds_m_s": [10.0]}, "wing.added_mass cannot fly in wind.model steps"),
        ({"winch.max_torque_N_m": 50.0}, "winch.max_torque_N_m needs winch.speed_time_constant_s > 0"),
        ({"winch.speed_time_constant_s": 0.2}, "winch.inertia_kg_m2 must be > 0"),
        ({"winch.reel_out_control": "generator", "winch.speed_time_constant_s": 0.2, "winch.inertia_kg_m2": 1.0},
         "winch.generator_constant_N_m_s: required"),
        ({"actuator.max_rate_deg_s": 90.0}, "actuator.max_rate_deg_s needs actuator.time_constant_s > 0"),
    ):
        with pytest.raises(tw.InputError, match=needle.replace(".", r"\.")):
            base.with_updates(updates)
