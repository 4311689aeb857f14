"""Gravity in a vertical plane, the ground, and wind shear (issue 21's proof effects), against truths of their own.

Truth: docs/realistic.md, "Gravity in a vertical plane" and "Wind shear": without aerodynamics the kinetic plus
potential energy is conserved in free flight and on a taut line at constant length, whose small oscillations are
a (compound) pendulum's, 2 pi sqrt(l / g) for a massless line; the wing reaching the ground ends the run by name on
both engines; the wing sees the profile's V(z) at its height z = h + r sin theta; a power law of exponent 0 is no
shear bit for bit; the tether's drag moment with shear is the integral of the cross-flow drag at each element's
wind; Loyd's limit is taken at the mean wind the wing sees.
"""

import math

import numpy as np
import pytest
from scipy.integrate import quad

import tetherwing as tw
from tetherwing.components import Environment, Shear
from tetherwing.control import FixedBridle, Phase, Schedule, Segment, ThetaDotReaches
from tetherwing.engines import build_plan
from tetherwing.models import Polar, TetherLine
from tetherwing.physics import rhs_tuples
from tetherwing.physics.layout import A_WIND_SPEED, P_TETHER_DIAMETER, Y_LENGTH, Y_THETA, Y_THETA_DOT
from tetherwing.physics.tether_drag import line_drag_moment

G = 9.81
TIGHT = tw.SolverOptions(rtol=1e-12, atol=1e-12)
VERTICAL = {"environment.plane": "vertical"}


def zero_polar():
    """No lift and no drag to 1e-300 at any angle of attack (a polar needs c_d > 0)."""
    alpha = np.radians(np.arange(-180.0, 181.0, 10.0))
    return Polar(alpha, np.zeros_like(alpha), np.full_like(alpha, 1e-300))


def coasting(duration_s):
    """One phase at constant length that only its time limit ends (theta' never reaches 50 rad/s)."""
    return Schedule("coast", (Phase("coast", FixedBridle(0.0), ThetaDotReaches(50.0), 0.0, duration_s, cycle=1),),
                    (Segment("cycle", 1, 0, 0),))


def still_air_wing(mass=1.0, station_height=300.0, **effects):
    wing = tw.Wing(mass_kg=mass, span_m=1.0, chord_m=1 / 6, polar=zero_polar())
    return tw.TetheredWing(wing, tw.Wind(0.0), 0.01, environment=Environment("vertical", G, station_height), **effects)


def run(system, theta_deg, theta_dot, length, duration, engine="compiled", sample_dt=None):
    res = tw.simulate(system, coasting(duration), tw.InitialState(math.radians(theta_deg), theta_dot, length),
                      solver=TIGHT, engine=engine, sample_dt=sample_dt)
    assert res.failure.reason == "time_limit"  # it coasted the whole time: nothing else ended it
    return res.timeseries


# -- energy without aerodynamics ------------------------------------------------------------------------------

def test_free_flight_conserves_kinetic_plus_potential_energy():
    """A slack tether: the wing flies free, thrown up and falling back; m (r'^2 + r^2 theta'^2) / 2 + m g z is
    constant until the tether snaps taut, and across the snap with the kinetic energy it destroys."""
    h, m = 300.0, 1.0
    ts = run(still_air_wing(m, h, tether=TetherLine(slack=True)), 30.0, 0.05, 100.0, 8.0)
    slack = ts["slack"] > 0.5
    assert slack.sum() > 50 and ts["snaps"][-1] >= 1  # it flew free, then snapped taut
    r, rdot, th, w = ts["radius_m"], ts["radius_rate_m_s"], ts["theta_rad"], ts["theta_dot_rad_s"]
    energy = 0.5 * m * (rdot ** 2 + (r * w) ** 2) + m * G * (h + r * np.sin(th))
    e0 = energy[0]
    scale = m * G * 100.0
    assert np.max(np.abs(energy[slack] - e0)) <= 1e-9 * scale
    assert np.max(np.abs(energy + ts["snap_loss_J"] - e0)) <= 1e-9 * scale
    assert ts["snap_loss_J"][-1] > 1e-3 * scale  # the snap destroyed energy: the books needed it


@pytest.mark.parametrize("diameter", [0.0, 0.004])
def test_a_taut_line_at_constant_length_is_a_pendulum(diameter):
    """Hanging below a station 300 m up (theta = -90 deg + 3 deg): energy (1/2)(m l^2 + mu l^3 / 3) theta'^2 +
    g (m l + mu l^2 / 2) sin theta conserved, and the period of the compound pendulum,
    2 pi sqrt((m l^2 + mu l^3 / 3) / (g (m l + mu l^2 / 2))) (1 + a^2 / 16 + 11 a^4 / 3072) for the amplitude a:
    2 pi sqrt(l / g) for the massless line."""
    m, length, a = 1.0, 100.0, math.radians(3.0)
    line = TetherLine(diameter_m=diameter, drag_coefficient=0.0, density_kg_m3=970.0)
    mu = line.line_density_kg_m
    ts = run(still_air_wing(m, 300.0, tether=line), -90.0 + math.degrees(a), 0.0, length, 45.0, sample_dt=0.01)
    th, w = ts["theta_rad"], ts["theta_dot_rad_s"]
    assert np.max(np.abs(ts["length_m"] - length)) <= 1e-9  # the dense output, interpolated
    inertia = m * length ** 2 + mu * length ** 3 / 3
    moment = G * (m * length + mu * length ** 2 / 2)
    energy = 0.5 * inertia * w ** 2 + moment * np.sin(th)
    assert np.max(np.abs(energy - energy[0])) <= 1e-10 * moment
    # upward crossings of the bottom, theta = -pi/2 (theta is nearly linear there: linear interpolation)
    x = th + math.pi / 2
    k = np.flatnonzero((x[:-1] < 0.0) & (x[1:] >= 0.0))
    t = ts["t_s"]
    crossings = t[k] - x[k] * (t[k + 1] - t[k]) / (x[k + 1] - x[k])
    assert crossings.size >= 2
    period = np.mean(np.diff(crossings))
    expected = 2 * math.pi * math.sqrt(inertia / moment) * (1 + a ** 2 / 16 + 11 * a ** 4 / 3072)
    assert period == pytest.approx(expected, rel=1e-6)
    if diameter == 0.0:
        assert period == pytest.approx(2 * math.pi * math.sqrt(length / G), rel=2e-4)  # small oscillations


def test_a_boom_swinging_without_aerodynamics_conserves_its_energy():
    """The boom (a uniform rod, I = m_b l_b^2 / 3 + m l_b^2) without generator: I theta'^2 / 2 +
    (m + m_b / 2) g l_b sin theta constant."""
    m, mb, lb = 1.0, 2.0, 5.0
    wing = tw.Wing(mass_kg=m, span_m=1.0, chord_m=1 / 6, polar=zero_polar())
    boom = tw.RigidBoom(wing, tw.Wind(0.0), lb, mb, 0.0, environment=Environment("vertical", G, 10.0))
    res = tw.simulate(boom, coasting(6.0), tw.InitialState(math.radians(40.0), 0.0, lb), solver=TIGHT)
    ts = res.timeseries
    inertia = mb * lb ** 2 / 3 + m * lb ** 2
    energy = 0.5 * inertia * ts["theta_dot_rad_s"] ** 2 + (m + mb / 2) * G * lb * np.sin(ts["theta_rad"])
    assert np.ptp(ts["theta_rad"]) > 1.0  # it swung
    assert np.max(np.abs(energy - energy[0])) <= 1e-10 * (m + mb) * G * lb


def test_the_engines_agree_on_a_free_flight():
    system = still_air_wing(1.0, 300.0, tether=TetherLine(slack=True, diameter_m=0.002, drag_coefficient=0.0))
    ts = {e: run(system, 30.0, 0.05, 100.0, 8.0, engine=e) for e in ("compiled", "scipy")}
    for name in ("theta_rad", "theta_dot_rad_s", "radius_m"):
        assert ts["scipy"][name][-1] == pytest.approx(ts["compiled"][name][-1], rel=1e-8, abs=1e-9)
    assert ts["scipy"]["snaps"][-1] == ts["compiled"]["snaps"][-1]


# -- the vertical preset and the ground ----------------------------------------------------------------------

def test_the_vertical_preset_stays_above_the_ground_and_both_engines_agree():
    sc = tw.load_preset("rrs-vertical").with_updates({"sets": 1, "cycles_per_set": 1, "rtol": 1e-12,
                                                      "atol": 1e-12})
    a = tw.run(sc, engine="scipy", record=False)
    b = tw.run(sc, engine="compiled")
    assert a.completed and b.completed
    for x, y in zip(a.phases, b.phases):
        assert y.energy_J == pytest.approx(x.energy_J, rel=1e-7, abs=1e-6)
    ts = b.timeseries
    z = ts["radius_m"] * np.sin(ts["theta_rad"]) if "radius_m" in ts else ts["length_m"] * np.sin(ts["theta_rad"])
    assert np.min(z) > 10.0
    assert b.effects["vertical_plane"] and b.effects["gravity"]


NO_WIND = {"wind.speed_m_s": 0.01, "sets": 1, "wind.shear": "none", "wind.shear_exponent": None,
           "theta_end_deg": -10.0}


@pytest.mark.parametrize("engine", ["compiled", "scipy"])
def test_ground_contact_is_a_named_failure_on_both_engines(engine):
    """Without wind the wing on a tether that may push swings down to the ground, z = l sin theta = 0, before its
    down-stroke's end (set below the ground)."""
    sc = tw.load_preset("rrs-vertical").with_updates(NO_WIND)
    res = tw.run(sc, engine=engine, record=False)
    f = res.failure
    assert f.reason == "ground" and f.phase_index == 1 and "reached the ground" in f.message
    assert f.theta_deg == pytest.approx(0.0, abs=1e-9)
    start = tw.run(sc.with_updates({"start.theta_deg": -5.0, "theta_switch_deg": -7.0}), engine=engine,
                   record=False).failure
    assert start.reason == "ground" and start.t_s == 0.0  # under the ground at the start: at once


def test_the_ground_is_at_the_station_height():
    sc = tw.load_preset("rrs-vertical").with_updates({**NO_WIND, "environment.station_height_m": 50.0,
                                                      "theta_end_deg": -30.0})
    f = tw.run(sc, record=False).failure
    assert f.reason == "ground"
    assert 50.0 + f.length_m * math.sin(math.radians(f.theta_deg)) == pytest.approx(0.0, abs=1e-7)


# -- shear -------------------------------------------------------------------------------------------------

def _plan(sc):
    b = sc.build()
    return build_plan(b.system, b.schedule, b.initial, b.solver)


def _aux_at(plan, theta, length, theta_dot=0.3):
    y = plan.y0.copy()
    y[Y_THETA], y[Y_THETA_DOT], y[Y_LENGTH] = theta, theta_dot, length
    dydt, aux = np.empty(plan.n_state), np.empty(plan.n_aux)
    rhs_tuples(0.0, y, tuple(plan.model), tuple(plan.phase(0)), -1, dydt, aux)
    return aux


@pytest.mark.parametrize("profile", [{"wind.shear": "power", "wind.shear_exponent": 0.2},
                                     {"wind.shear": "log", "wind.shear_exponent": None,
                                      "wind.roughness_length_m": 0.03}])
def test_the_wing_sees_the_profile_at_its_height(profile):
    h, z_ref, v_ref = 20.0, 80.0, 10.0
    sc = tw.load_preset("rrs-vertical").with_updates({"environment.station_height_m": h, **profile,
                                                      "wind.reference_height_m": z_ref})
    plan = _plan(sc)
    for theta_deg, length in [(30.0, 200.0), (10.0, 150.0), (75.0, 60.0), (-5.0, 100.0)]:
        z = h + length * math.sin(math.radians(theta_deg))
        if profile["wind.shear"] == "power":
            expected = v_ref * (z / z_ref) ** 0.2
        else:
            expected = v_ref * math.log(z / 0.03) / math.log(z_ref / 0.03)
        aux = _aux_at(plan, math.radians(theta_deg), length)
        assert aux[A_WIND_SPEED] == pytest.approx(expected, rel=1e-14)


def test_a_power_law_of_exponent_zero_is_no_shear_bit_for_bit():
    sc = tw.load_preset("rrs-vertical").with_updates({"sets": 1, "cycles_per_set": 1, "tether.diameter_m": 0.001,
                                                      "wind.shear": "none", "wind.shear_exponent": None})
    flat = tw.run(sc)
    zero = tw.run(sc.with_updates({"wind.shear": "power", "wind.shear_exponent": 0.0}))
    assert len(flat.phases) >= 3  # (without shear this schedule stalls after a few phases: the same in both)
    assert [p.energy_J for p in zero.phases] == [p.energy_J for p in flat.phases]
    for name in ("t_s", "theta_rad", "theta_dot_rad_s", "tension_N", "wind_speed_m_s"):
        assert np.array_equal(zero.timeseries[name], flat.timeseries[name])
    assert zero.loyd_wind_m_s == pytest.approx(flat.loyd_wind_m_s, rel=1e-13)  # the mean of a constant 10 m/s


def test_the_tethers_drag_with_shear_is_the_integral_at_each_elements_wind():
    """``line_drag_moment`` against an adaptive quadrature of 1/2 rho d C_D,t s |v(s)| v(s),
    v(s) = -V f(h + s sin theta) sin(theta - phi) - s theta', at random states (some where v changes sign)."""
    sc = tw.load_preset("rrs-vertical").with_updates({"wind.reference_height_m": 100.0, "tether.diameter_m": 0.003})
    plan = _plan(sc)
    p = plan.model.params
    k = 0.5 * 1.23 * p[P_TETHER_DIAMETER] * 1.0
    rng = np.random.default_rng(21)
    worst_smooth = worst_kink = 0.0
    for _ in range(40):
        theta, w, length = rng.uniform(0.05, 1.5), rng.uniform(-0.4, 0.4), rng.uniform(20.0, 400.0)

        def v(s):
            return -10.0 * (s * math.sin(theta) / 100.0) ** 0.2 * math.sin(theta) - s * w
        roots = [s for s in np.linspace(0, length, 2001)[1:-1] if v(s) * v(s + length / 2000) < 0]
        exact = k * quad(lambda s: s * abs(v(s)) * v(s), 0.0, length, points=roots[:1] or None, epsabs=0.0,
                         epsrel=1e-13, limit=200)[0]
        got = line_drag_moment(0.0, plan.model, plan.phase(0), math.sin(theta), 0.0, theta, w, length)
        err = abs(got - exact) / max(abs(exact), 1e-300)
        if roots:
            worst_kink = max(worst_kink, err)
        else:
            worst_smooth = max(worst_smooth, err)
    # the quadrature's accuracy (docs/realistic.md): measured 4.1e-6 and 2.1e-5 with this seed (22 states of 40
    # with a sign change along the line)
    assert worst_kink > 0.0 and worst_smooth > 0.0  # both kinds of state were drawn
    assert worst_smooth < 2e-5
    assert worst_kink < 1e-4


def test_loyds_limit_is_taken_at_the_mean_wind_the_wing_sees():
    sc = tw.load_preset("rrs-vertical").with_updates({"sets": 1, "cycles_per_set": 1})
    res = tw.run(sc)
    ts = res.timeseries  # its last sample is the run's end
    assert res.loyd_wind_m_s == pytest.approx(ts["wind_seen_m"][-1] / ts["t_s"][-1], rel=1e-12)
    # the integral the run carries (a state) against an independent trapezoid of V at the wing on 0.01 s samples
    fine = tw.run(sc, sample_dt=0.01).timeseries
    t, v = fine["t_s"], fine["wind_speed_m_s"]
    assert fine["wind_seen_m"][-1] / t[-1] == pytest.approx(np.sum(0.5 * np.diff(t) * (v[1:] + v[:-1])) / t[-1],
                                                           rel=1e-4)
    assert abs(res.loyd_wind_m_s - 10.0) > 0.1  # not the reference height's 10 m/s
    system = res.scenario.build().system
    assert res.loyd_limit_W == pytest.approx(system.loyd_limit_W(res.loyd_wind_m_s), rel=1e-15)
    assert res.effects["shear"]


# -- input ---------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("updates,message", [
    ({"wind.shear": "power", "wind.shear_exponent": 0.2}, "wind.shear needs environment.plane: vertical"),
    ({"environment.gravity_m_s2": 9.81}, "environment.gravity_m_s2 needs environment.plane: vertical"),
    ({"environment.station_height_m": 10.0}, "environment.station_height_m needs environment.plane: vertical"),
    ({**VERTICAL, "wind.shear": "power"}, "wind.shear_exponent: required for wind.shear power"),
    ({**VERTICAL, "wind.shear": "log", "wind.shear_exponent": 0.2}, "wind.shear_exponent is read by wind.shear power"),
    ({**VERTICAL, "wind.model": "edc"}, "wind.model edc"),
    ({**VERTICAL, "wind.shear": "power", "wind.shear_exponent": 0.2, "wing.added_mass": True,
      "actuator.time_constant_s": 0.1}, "wing.added_mass cannot fly in wind.shear"),
])
def test_a_proof_effect_out_of_its_plane_is_a_one_line_error(updates, message):
    with pytest.raises(tw.InputError, match=message) as err:
        tw.load_preset("rrs").with_updates(updates)
    assert "\n" not in str(err.value)


def test_python_built_systems_follow_the_same_rules():
    wing = tw.Wing(mass_kg=1.0, span_m=1.0, chord_m=1 / 6, polar=zero_polar())
    with pytest.raises(tw.InputError, match="wind.shear needs environment.plane: vertical"):
        tw.TetheredWing(wing, tw.Wind(10.0), shear=Shear("power", 0.2))
    with pytest.raises(tw.InputError, match="need environment.plane: vertical"):
        Environment("horizontal", 9.81)
