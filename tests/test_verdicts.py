"""Verdicts: every way a phase can fail ends the run with a precise failure record, never a hang.

Truth: constructed cases whose failure is certain (a time limit shorter than the
phase, a reel-out that cannot start, a tether reeled in past its length, a wind
of NaN) and the thesis's own statement that beta = 48 deg cannot complete a cycle.
"""

import math

import pytest

import tetherwing as tw
from tetherwing.control import FixedBridle, Phase, Schedule, Segment


def test_time_limit():
    res = tw.run(tw.load_preset("rrs").with_updates({"max_phase_duration_s": 1.0}), record=False)
    assert not res.completed
    f = res.failure
    assert (f.reason, f.phase_index, f.set, f.cycle) == ("time_limit", 0, 1, 1)
    assert f.t_s == pytest.approx(1.0, abs=1e-12)
    assert res.average_power_W is None and res.loyd_ratio() is None


def test_clrs_published_parameters_stall_in_the_first_reel_out():
    """Regression of this implementation (scipy DOP853, rtol 1e-10): Tables 4.1/4.2 do not complete here."""
    res = tw.run(tw.load_preset("clrs"), record=False)
    f = res.failure
    assert (f.reason, f.stall, f.phase_index, f.phase_name) == ("stalled", "reversed", 1, "phase 2 (reel-out)")
    # recognised when theta' reverses, long before the 2000 s limit
    assert f.t_s < 100.0
    assert abs(f.theta_dot_rad_s) < 1e-9
    assert -34.0 < f.theta_deg < 55.0  # inside the stroke: past theta_switch, short of theta_end


def test_boom_beta_48_fails_to_complete_a_cycle():
    """Section 2.3.1: 'At beta <= 48 the system failed to complete one cycle.'"""
    res = tw.run(tw.load_preset("boom-fixed").with_updates({"beta_deg": 48.0}), record=False)
    assert not res.completed
    assert res.failure.reason == "stalled"
    assert res.failure.cycle == 1
    assert not any(s.completed for s in res.segments)


def test_at_rest_recognised_before_the_limit():
    res = tw.run(tw.load_preset("boom-fixed").with_updates({"beta_deg": 90.0}), record=False)
    f = res.failure
    assert (f.reason, f.stall) == ("stalled", "at_rest")
    assert f.t_s < 2000.0
    assert abs(f.theta_dot_rad_s) <= 1e-6 * (1 + 1e-9)


def test_tether_length_floor(polar):
    wing = tw.Wing(mass_kg=1.0, span_m=1.0, chord_m=1 / 6, polar=polar)
    # still air: l^2 theta' is conserved, so theta' grows and never reaches -1 rad/s while the tether shortens
    system = tw.TetheredWing(wing, tw.Wind(5.0, 0.0), min_length_m=0.01)
    sched = tw.half_cycle(math.radians(20), -3.0, -1.0, math.radians(90), 1.0)
    res = tw.simulate(system, sched, tw.InitialState(math.radians(-70), 0.01, 5.0), record=False)
    f = res.failure
    assert f.reason == "tether_length"
    assert f.length_m == pytest.approx(0.01, abs=1e-9)
    assert f.t_s == pytest.approx((5.0 - 0.01) / 3.0, rel=1e-9)


def test_unreachable_retraction():
    res = tw.run(tw.load_preset("rrs").with_updates({"sets": 1, "reel_speed5_m_s": 200.0}), record=False)
    f = res.failure
    assert (f.reason, f.phase_index) == ("unreachable", 12)
    assert f.t_s == res.phases[-1].t_start_s


@pytest.mark.parametrize("engine", ["compiled", "scipy"])
def test_non_finite_state(polar, engine):
    """A NaN wind makes theta'' NaN at once: the run fails as non_finite, not as a stall."""
    wing = tw.Wing(mass_kg=1.0, span_m=1.0, chord_m=1 / 6, polar=polar)
    system = tw.TetheredWing(wing, tw.Wind(float("nan")))
    sched = Schedule("t", (Phase("p", FixedBridle(1.0), tw.ThetaReaches(0.5), 1.0),), (Segment("cycle", 1, 0, 0),))
    res = tw.simulate(system, sched, tw.InitialState(0.0, 0.0, 100.0), engine=engine, record=False)
    assert res.failure.reason == "non_finite"
    assert not res.completed


@pytest.mark.parametrize("engine", ["compiled", "scipy"])
def test_state_that_overflows_inside_a_phase_is_non_finite(polar, engine):
    """Finite at the start, then overflowing: a run that fails by name, never a ZeroDivisionError."""
    wing = tw.Wing(mass_kg=1e-300, span_m=1.0, chord_m=1 / 6, polar=polar)
    system = tw.TetheredWing(wing, tw.Wind(10.0))
    sched = Schedule("t", (Phase("p", FixedBridle(1.0), tw.ThetaReaches(0.5), 1.0),), (Segment("cycle", 1, 0, 0),))
    res = tw.simulate(system, sched, tw.InitialState(0.0, 0.0, 100.0), engine=engine, record=False)
    assert not res.completed
    assert res.failure.reason in ("non_finite", "solver_failed", "step_budget")


def test_failure_record_is_json_ready():
    res = tw.run(tw.load_preset("clrs"), record=False)
    d = res.to_dict()
    assert d["completed"] is False
    assert set(d["failure"]) >= {"phase_index", "phase_name", "reason", "message", "t_s", "theta_deg",
                                 "theta_dot_rad_s", "length_m"}
    assert d["average_power_W"] is None


@pytest.mark.slow
@pytest.mark.parametrize("length, reel", [(2.0, -50.0), (5.0, -12.0), (20.0, -30.0)])
def test_both_engines_reach_the_tether_floor_near_l_0(length, reel):
    """Reeling in to the smallest floor the schema accepts (1e-6 m): the same verdict from both engines."""
    sc = tw.load_preset("rrs").with_updates({"sets": 1, "tether.min_length_m": 1e-6, "initial_length_m": length,
                                             "reel_speed1_m_s": reel, "reel_speed3_m_s": reel,
                                             "theta_switch_deg": -20.0})
    verdicts = [(r.failure.phase_index, r.failure.reason) for r in
                (tw.run(sc, engine=e, record=False) for e in ("compiled", "scipy"))]
    assert verdicts[0] == verdicts[1] == (2, "tether_length")
