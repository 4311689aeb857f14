"""The replay's tracking mode: pieces that end on their stroke (``schedule.resync: strokes``) and a length feedback
on the reel speed (``schedule.length_gain_per_s``).

Truth from construction: a stroke phase ends where theta reaches its value or where the stroke turns, and one
whose stroke is over at its start ends at once (``engines.rules.stroke_over``); on the ideal model the length
feedback with a constant reference is the linear ODE l' = v + k (L - l), whose solution is a closed form.
"""

import json
import math
from pathlib import Path

import numpy as np
import pytest

import tetherwing as tw
from tetherwing.control import FixedBridle, Phase, Schedule, StrokeReaches
from tetherwing.control.end_conditions import DurationElapses
from tetherwing.control.phases import LengthFeedback
from tetherwing.control.schedules import Segment
from tetherwing.engines.rules import reversal_outcome, start_check
from tetherwing.errors import InputError
from tetherwing.ocp.replay import TRACKING_MODE, replay_scenario, run_replay
from tetherwing.physics.layout import (END_STROKE_DOWN, END_STROKE_UP, END_THETA, OUTCOME_COMPLETED, OUTCOME_NOT_RUN,
                                       OUTCOME_REVERSED, STROKE_TURN, SYSTEM_TETHER)
from tetherwing.simulation import simulate

CASES = json.loads((Path(tw.__file__).parent / "data" / "ocp_results.json").read_text(encoding="utf-8"))["cases"]
ENGINES = ("compiled", "scipy")


def _start(kind, value, theta, theta_dot, theta_ddot):
    return start_check.py_func(SYSTEM_TETHER, kind, value, 0.0, theta, theta_dot, 200.0, theta_ddot, 1.0, 1e-6, 1e-6)


def test_a_stroke_phase_whose_stroke_is_over_at_its_start_ends_at_once():
    up = END_STROKE_UP
    assert _start(up, 0.5, 0.2, 1.0, 0.0) == (OUTCOME_NOT_RUN, 1.0)          # on its way
    assert _start(up, 0.5, 0.6, 1.0, 0.0)[0] == OUTCOME_COMPLETED            # ran past its value
    assert _start(up, 0.5, 0.2, -1.0, 0.0)[0] == OUTCOME_COMPLETED           # the stroke turned already
    assert _start(up, 0.5, 0.2, 0.0, -3.0)[0] == OUTCOME_COMPLETED           # at a turn, theta'' against it
    assert _start(up, 0.5, 0.2, 1e-12, -3.0)[0] == OUTCOME_COMPLETED         # a turn located to rounding
    assert _start(up, 0.5, 0.2, 0.0, 3.0) == (OUTCOME_NOT_RUN, 1.0)          # at a turn into this stroke
    assert _start(END_STROKE_DOWN, -0.5, 0.2, -1e-12, -3.0) == (OUTCOME_NOT_RUN, -1.0)
    assert _start(END_STROKE_DOWN, -STROKE_TURN, 0.2, -1.0, 0.0) == (OUTCOME_NOT_RUN, -1.0)  # until it turns
    assert reversal_outcome.py_func(up) == OUTCOME_COMPLETED  # a turn ends a stroke phase ...
    assert reversal_outcome.py_func(END_THETA) == OUTCOME_REVERSED  # ... and stalls a theta phase


@pytest.mark.parametrize("engine", ENGINES)
def test_a_stroke_that_turns_short_ends_there_and_passes_over_the_rest(engine):
    """The ideal RRS from rest at -55 deg swings up under a fixed bridle of 40 deg, reeling in at 5 m/s, and turns
    at 58.65 deg, short of +89 deg: the first phase ends at that turn (theta' = 0, completed, not ``reversed``),
    the second (+89.5 deg on the same stroke) ends at once, and the third (the stroke back at -65 deg, reeling
    out, until it turns) runs to its turn."""
    built = tw.load_preset("rrs").build()
    up, down = FixedBridle(math.radians(40.0)), FixedBridle(math.radians(-65.0))
    phases = (Phase("up to 89", up, StrokeReaches(math.radians(89.0), 1), -5.0, 60.0, cycle=1),
              Phase("up to 89.5", up, StrokeReaches(math.radians(89.5), 1), -5.0, 60.0, cycle=1),
              Phase("back", down, StrokeReaches(None, -1), 5.0, 60.0, cycle=1))
    schedule = Schedule("strokes", phases, (Segment("cycle", 1, 0, 2),))
    res = simulate(built.system, schedule, built.initial, engine=engine, record=False)
    a, b, c = res.phases
    assert [p.outcome for p in res.phases] == ["completed"] * 3, res.failure
    assert abs(a.theta_dot_end_rad_s) < 1e-8 and a.theta_end_deg < 89.0 and a.duration_s > 0.1
    assert b.duration_s == 0.0 and b.t_start_s == a.t_end_s
    assert abs(c.theta_dot_end_rad_s) < 1e-8 and c.theta_end_deg < a.theta_end_deg and c.duration_s > 0.1


@pytest.mark.parametrize("engine", ENGINES)
def test_the_length_feedback_is_its_closed_form(engine):
    """l' = v + k (L - l) on the ideal model: l(t) = l* + (l0 - l*) exp(-k t), l* = L + v / k."""
    built = tw.load_preset("rrs").build()
    k, v, ref, l0, dur = 0.8, 1.5, 180.0, built.initial.length_m, 2.5
    fb = LengthFeedback(k, -1.0, 1.0, ref, ref)
    phases = (Phase("fb", FixedBridle(math.radians(65.0)), DurationElapses(dur), v, 60.0, cycle=1, reel_feedback=fb),)
    res = simulate(built.system, Schedule("fb", phases, (Segment("cycle", 1, 0, 0),)), built.initial, engine=engine)
    star = ref + v / k
    ts = res.to_pandas()
    expect = star + (l0 - star) * np.exp(-k * (ts.t_s.to_numpy() - ts.t_s.iloc[0]))
    assert res.phases[0].outcome == "completed"
    assert np.max(np.abs(ts.length_m.to_numpy() - expect)) < 1e-6 * l0
    assert ts.reel_speed_m_s.to_numpy() == pytest.approx(v + k * (ref - ts.length_m.to_numpy()), rel=1e-12)


@pytest.mark.parametrize("updates", [{}, {"tether.diameter_m": 0.004, "tether.density_kg_m3": 970.0}])
def test_the_fed_back_reel_loads_the_tension_with_its_acceleration(updates):
    """At one state, a phase whose reel speed v + k (L - l) comes from the feedback and a phase that prescribes
    that speed see the same forces; the tension differs by the reel's acceleration, l'' = -k l' (constant
    reference): T_fb - T = -(m + m_line) l'' where the line's mass moves with it (the thesis's model: m)."""
    from tetherwing.engines.plan import build_plan
    from tetherwing.physics import PhaseSpec, rhs_at
    from tetherwing.physics.layout import A_TENSION, LAW_FIXED, N_AUX, N_REEL_PARAMS
    built = tw.load_preset("rrs").with_updates(updates).build()
    plan = build_plan(built.system, built.schedule, built.initial, built.solver)
    y = plan.y0.copy()
    k, ref, v = 0.7, 190.0, 2.0
    speed = v + k * (ref - y[2])
    law = (math.radians(65.0), 0.0)
    fb = PhaseSpec(LAW_FIXED, law, v, -1, False, (k, -1.0, 1.0, ref, ref))
    plain = PhaseSpec(LAW_FIXED, law, speed, -1, False, (0.0,) * N_REEL_PARAMS)
    out = {}
    for name, ph in (("fb", fb), ("plain", plain)):
        dydt, aux = np.zeros_like(y), np.zeros(N_AUX)
        rhs_at(0.0, y, plan.model, ph, -1, dydt, aux)
        out[name] = (dydt.copy(), aux[A_TENSION])
    assert out["fb"][0][2] == pytest.approx(speed, rel=1e-15)  # l' is the fed-back command
    mass = built.system.wing.mass_kg
    line = 0.0 if not updates else math.pi / 4 * 0.004 ** 2 * 970.0 * y[2]
    l_ddot = -k * speed
    assert out["fb"][1] - out["plain"][1] == pytest.approx(-(mass + line) * l_ddot, rel=1e-9)


def _replay(case, **updates):
    return replay_scenario(tw.load_preset(CASES[case]["scenario"]["name"]), CASES[case]).with_updates(updates)


@pytest.mark.parametrize("engine", ENGINES)
def test_the_tracking_mode_is_within_1_percent_of_the_optimum_in_a_steady_wind(engine):
    for case in ("rrs-free", "rrs-slack"):
        fig = run_replay(_replay(case, **TRACKING_MODE), CASES[case], engine=engine)
        assert fig["completed"] and abs(fig["ratio"] - 1.0) < 0.01, (case, fig)


def test_a_gust_that_fails_the_knots_replay_is_ridden_out_by_the_tracking_mode():
    """Turbulence seed 0 at I = 0.1: the replay that waits for every knot fails (a knot missed), the tracking mode
    completes ten periods, passing over pieces a stroke did not reach."""
    gust = {"wind.model": "turbulence", "wind.turbulence_intensity": 0.1, "wind.seed": 0}
    knots = tw.run(_replay("rrs-slack", **gust, **{"schedule.bridle": "alpha-tracking"}), record=False)
    assert not knots.completed and knots.failure.reason in ("stalled", "time_limit")
    tracked = tw.run(_replay("rrs-slack", **gust, **TRACKING_MODE, **{"schedule.periods": 10}), record=False)
    assert tracked.completed, tracked.failure
    assert sum(s.completed for s in tracked.segments) == 10
    skipped = [p for p in tracked.phases if p.duration_s == 0.0]
    assert skipped and all(p.outcome == "completed" for p in tracked.phases)


def test_without_the_feedback_the_tethers_length_runs_away_over_periods():
    """The same mode without its length feedback (k = 0) over ten periods at I = 0.1, seed 1: the strokes reel out
    more than in, and the wing ends at rest far out (the feedback is what holds it)."""
    gust = {"wind.model": "turbulence", "wind.turbulence_intensity": 0.1, "wind.seed": 1, "schedule.periods": 10}
    free = tw.run(_replay("rrs-slack", **gust, **{**TRACKING_MODE, "schedule.length_gain_per_s": 0.0}), record=False)
    held = tw.run(_replay("rrs-slack", **gust, **TRACKING_MODE), record=False)
    assert not free.completed and free.failure.length_m > 2.0 * CASES["rrs-slack"]["trajectory"]["length_m"][0]
    assert held.completed, held.failure
    lengths = [p.length_end_m for p in held.phases]
    top = max(CASES["rrs-slack"]["trajectory"]["length_m"])
    assert max(lengths) < 1.2 * top


@pytest.mark.parametrize("edit, words", [
    ({"length_gain_per_s": 1.0, "length_m": None}, "schedule.length_m: required for schedule.length_gain_per_s"),
    ({"length_m": [200.0, 201.0]}, "schedule.length_m has 2 entries; expected"),
    ({"resync": "waves"}, "schedule.resync"),
    ({"length_gain_per_s": -1.0}, "schedule.length_gain_per_s"),
])
def test_a_bad_tracking_setting_is_one_line(edit, words):
    data = _replay("rrs-free").data
    data = dict(data, schedule=dict(data["schedule"], **edit))
    with pytest.raises(InputError) as exc:
        tw.Scenario(data)
    assert words in str(exc.value) and "\n" not in str(exc.value)


def test_an_open_length_table_and_a_feedback_a_generator_would_ignore_are_refused():
    data = _replay("rrs-free").data
    lengths = data["schedule"]["length_m"]
    with pytest.raises(InputError) as exc:
        tw.Scenario(dict(data, schedule=dict(data["schedule"], length_m=lengths[:-1] + [lengths[0] + 1.0])))
    assert "schedule.length_m: the last knot's length must be the first's" in str(exc.value)
    real = _replay("rrs-realistic").data  # a winch with dynamics, which a generator law needs
    with pytest.raises(InputError) as exc:
        tw.Scenario(dict(real, schedule=dict(real["schedule"], length_gain_per_s=0.1),
                         winch=dict(real["winch"], reel_out_control="generator", generator_constant_N_m_s=100.0)))
    assert "winch.reel_out_control: speed" in str(exc.value) and "\n" not in str(exc.value)


def test_a_stroke_replay_that_starts_at_rest_fails_at_rest_on_both_engines():
    """theta' = theta'' = 0 at the start: no stroke is over, the rest rule fails the first phase (not a run of
    phases that each end at once)."""
    base = tw.load_preset("boom-fixed")  # at theta = 0 with beta = 0 the symmetric wing meets the wind at alpha = 0
    sched = {"kind": "replay", "periods": 1, "time_s": [0.0, 1.0, 2.0, 3.0, 4.0],
             "theta_deg": [0.0, 30.0, 0.0, -30.0, 0.0], "theta_dot_rad_s": [0.5, 0.0, -0.5, 0.0, 0.5],
             "beta_deg": [0.0, 0.0, 0.0, 0.0], "resync": "strokes"}
    data = dict(base.data, schedule=sched, start={"theta_deg": 0.0, "theta_dot_rad_s": 0.0})
    for engine in ENGINES:
        res = tw.run(tw.Scenario(data).with_updates({"solver.engine": engine}), record=False)
        assert not res.completed and res.failure.reason == "stalled" and res.failure.phase_index == 0, res.failure


def test_a_replay_has_no_reeling_factors_to_give():
    with pytest.raises(InputError) as exc:
        _replay("rrs-free").with_reeling_factors()
    assert "--reeling-factors" in str(exc.value) and "\n" not in str(exc.value)
