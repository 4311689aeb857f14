"""The retraction's end (schedule.retraction_end): by length (the thesis), by length balance, by duration.

Truth from construction: a balance brings every set back to its length from either side, so each set
starts at the same length; a duration ends the phase at that time exactly; the thesis's end is unchanged
and stays unreachable where the tether is already shorter (docs/control.md, "Where the retraction ends").
"""

import math

import pytest

import tetherwing as tw
from tetherwing.engines.rules import limit_outcome, start_check, time_limit
from tetherwing.errors import InputError
from tetherwing.physics.layout import (END_DURATION, END_LENGTH, END_LENGTH_OR_PASSED, OUTCOME_COMPLETED,
                                       OUTCOME_NOT_RUN, OUTCOME_TIME_LIMIT, OUTCOME_UNREACHABLE, SYSTEM_TETHER)

# the alpha-tracking RRS in a turbulent wind whose sets reel in more than out (seed 0: the thesis's end fails)
TRACKING = {"schedule.bridle_law": "alpha-tracking", "schedule.alpha1_deg": 10.0, "schedule.alpha2_deg": 8.0,
            "wind.model": "turbulence", "wind.turbulence_intensity": 0.05, "wind.seed": 0}


def run(updates, engine=None):
    sc = tw.load_preset("rrs").with_updates(updates)
    return tw.run(sc) if engine is None else tw.run(sc, engine=engine)


def test_the_thesis_end_is_unreachable_where_the_set_reeled_in_more_than_out():
    res = run(TRACKING)
    assert res.failure is not None and res.failure.reason == "unreachable"
    assert "retraction" in res.failure.message


@pytest.mark.parametrize("engine", ["compiled", "scipy"])
def test_a_balance_brings_every_set_back_to_its_length(engine):
    res = run({**TRACKING, "schedule.retraction_end": "balance"}, engine)
    assert res.completed, res.failure
    l0 = 200.0
    starts = [p for p in res.phases if p.name.startswith("phase 1") and p.cycle == 1]
    assert len(starts) == 3
    ts = res.to_pandas()
    for p in starts:  # each set starts where the first did
        first = ts[ts.t_s == p.t_start_s].length_m.iloc[0]
        assert abs(first - l0) < 1e-8
    for s in (1, 2, 3):
        halves = [p for p in res.phases if "retraction" in p.name and p.set == s]
        assert [h.name for h in halves] == ["phase 5 (retraction, reel-in)", "phase 5 (retraction, reel-out)"]
        assert all(h.outcome == "completed" for h in halves)
        assert sum((h.t_end_s - h.t_start_s) > 1e-6 for h in halves) == 1  # exactly one of them reels
        assert abs(halves[-1].length_end_m - l0) < 1e-8
    # the tether the set left short is reeled out at phase 2's speed, 5 m/s (seed 0: set 1 ends at 199.94 m)
    out = [p for p in res.phases if p.name == "phase 5 (retraction, reel-out)" and p.t_end_s > p.t_start_s + 1e-6]
    assert out
    for p in out:
        start = ts[(ts.t_s == p.t_start_s)].length_m.iloc[0]
        assert (p.length_end_m - start) / (p.t_end_s - p.t_start_s) == pytest.approx(5.0, rel=1e-9)


def test_where_the_sets_end_long_a_balance_is_the_thesis_end():
    """Steady wind: every set ends longer than it began, so the balance's reel-out half never reels and its
    reel-in half is the thesis's retraction: the same sets, to the integrator's tolerance."""
    steady = {k: v for k, v in TRACKING.items() if not k.startswith("wind.")}
    a, b = run(steady), run({**steady, "schedule.retraction_end": "balance"})
    assert a.completed and b.completed
    assert [s.average_power_accurate_W for s in b.segments] == pytest.approx(
        [s.average_power_accurate_W for s in a.segments], rel=1e-9)


@pytest.mark.parametrize("engine", ["compiled", "scipy"])
def test_a_retraction_by_duration_lasts_exactly_that(engine):
    res = run({"schedule.retraction_end": "duration", "schedule.retraction_duration_s": 0.07}, engine)
    assert res.completed, res.failure
    rets = [p for p in res.phases if "retraction" in p.name]
    assert len(rets) == 3
    for p in rets:
        assert p.outcome == "completed"
        assert p.t_end_s - p.t_start_s == pytest.approx(0.07, abs=1e-12)


def test_a_duration_longer_than_the_phase_limit_is_a_time_limit():
    res = run({"schedule.retraction_end": "duration", "schedule.retraction_duration_s": 50.0,
               "solver.max_phase_duration_s": 1.0})
    assert res.failure is not None and res.failure.reason == "time_limit"


def test_the_rules():
    args = dict(theta=0.0, theta_dot=1.0, theta_ddot=0.0, min_length=0.01, rest_theta_dot=1e-3, rest_theta_ddot=1e-3)
    # reeling in towards a length above the tether: unreachable, or nothing to do where that is allowed
    assert start_check(SYSTEM_TETHER, END_LENGTH, 200.0, -10.0, length=150.0, **args)[0] == OUTCOME_UNREACHABLE
    assert start_check(SYSTEM_TETHER, END_LENGTH_OR_PASSED, 200.0, -10.0, length=150.0, **args)[0] == \
        OUTCOME_COMPLETED
    assert start_check(SYSTEM_TETHER, END_LENGTH_OR_PASSED, 200.0, 5.0, length=150.0, **args)[0] == OUTCOME_NOT_RUN
    assert start_check(SYSTEM_TETHER, END_DURATION, 2.0, -10.0, length=150.0, **args)[0] == OUTCOME_NOT_RUN
    assert time_limit(3.0, END_DURATION, 2.0, 60.0) == 5.0
    assert time_limit(3.0, END_DURATION, 200.0, 60.0) == 63.0
    assert time_limit(3.0, END_LENGTH, 2.0, 60.0) == 63.0
    assert limit_outcome(END_DURATION, 2.0, 60.0) == OUTCOME_COMPLETED
    assert limit_outcome(END_DURATION, 200.0, 60.0) == OUTCOME_TIME_LIMIT
    assert limit_outcome(END_LENGTH, 2.0, 60.0) == OUTCOME_TIME_LIMIT


@pytest.mark.parametrize("updates, message", [
    ({"schedule.retraction_end": "duration"}, "schedule.retraction_duration_s: required for retraction_end: duration"),
    ({"schedule.retraction_duration_s": 1.0}, "schedule.retraction_duration_s is read by retraction_end: duration"),
    ({"schedule.retraction_end": "duration", "schedule.retraction_duration_s": 1.0,
      "schedule.retraction_length_m": 150.0}, "schedule.retraction_length_m is read by retraction_end: length or"),
    ({"schedule.retraction_end": "later"}, "schedule.retraction_end"),
    ({"schedule.retraction_end": "duration", "schedule.retraction_duration_s": 0.0}, "retraction_duration_s"),
])
def test_bad_retraction_ends_are_one_line(updates, message):
    with pytest.raises(InputError) as err:
        tw.run(tw.load_preset("rrs").with_updates(updates))
    text = str(err.value)
    assert message in text and "\n" not in text


def test_the_cli_runs_a_balance(capsys):
    import json

    from tetherwing.cli.main import main
    code = main(["run", "rrs", "--set", "schedule.retraction_end=balance", "--json"])
    assert code == 0
    data = json.loads(capsys.readouterr().out)
    assert any(p["name"] == "phase 5 (retraction, reel-out)" for p in data["phases"])
    assert math.isfinite(data["average_power_W"])
