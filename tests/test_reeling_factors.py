"""A schedule switched to reeling factors scales with the wind, and the return stroke follows the deploy stroke.

Truth: the model's similarity without gravity in the plane (every speed times k: time k times faster, power
k³ times larger), the thesis's mirrored return stroke (Tables 4.2/4.4 give β3 = −β1, β4 = −β2 and the same
reel speeds), and the CLI's contract (one line, exit 2, for a scenario that has no reel speed).
"""

import json

import pytest

import tetherwing as tw
from tetherwing.cli.main import main
from tetherwing.errors import InputError


def _phase_speeds(scenario):
    return [p.reel_speed_m_s for p in scenario.build().schedule.phases[:5]]


def test_every_phase_becomes_a_factor_and_the_run_is_the_same_at_the_scenario_wind():
    rrs = tw.load_preset("rrs")
    sc = rrs.with_reeling_factors()
    sched = sc.data["schedule"]
    assert all(sched[f"reel_speed{k}_m_s"] is None for k in range(1, 6))
    assert [sched[f"reeling_factor{k}"] for k in (1, 2, 5)] == [-1.2, 0.5, -20.0]
    assert _phase_speeds(sc) == pytest.approx(_phase_speeds(rrs), rel=1e-15)


@pytest.mark.parametrize("speed", [8.0, 16.0])
def test_the_whole_schedule_scales_as_the_similarity_says(speed):
    """With half the schedule absolute (the old scripts/wind_and_control.py) 8 m/s gave 314 W; all factors: k³."""
    sc = tw.load_preset("rrs").with_reeling_factors()
    at_10 = tw.run(sc, record=False).average_power()
    at_v = tw.run(sc.with_updates({"wind.speed_m_s": speed}), record=False).average_power()
    assert _phase_speeds(sc.with_updates({"wind.speed_m_s": speed})) == pytest.approx(
        [s * speed / 10.0 for s in _phase_speeds(sc)], rel=1e-14)
    assert at_v == pytest.approx(at_10 * (speed / 10.0) ** 3, rel=1e-6)


@pytest.mark.parametrize("preset,deploy,ret", [("rrs", "beta1_deg", 2), ("clrs-tuned", "beta2_deg", 3),
                                               ("rrs-realistic", "beta1_deg", 2)])
def test_varying_the_deploy_stroke_moves_the_return_stroke(preset, deploy, ret):
    """The presets leave the return stroke derived (it is the mirror the thesis publishes), so that a sweep, an
    optimisation or a power curve over β1 or β2 changes both strokes; the preset's own run is unchanged."""
    base = tw.load_preset(preset)
    sc = base.with_updates({deploy: 60.0})
    phases = sc.build().schedule.phases
    assert phases[ret].bridle.fixed_beta_rad == pytest.approx(-phases[ret - 2].bridle.fixed_beta_rad)
    assert phases[ret - 2].bridle.fixed_beta_rad == pytest.approx(60.0 * 3.141592653589793 / 180.0)
    b = base.build().schedule.phases
    assert b[ret].bridle.fixed_beta_rad == -b[ret - 2].bridle.fixed_beta_rad  # the published mirror, exactly


def test_reeling_factor_out_of_range_is_one_line():
    with pytest.raises(InputError, match=r"reeling_factor5.*\[-100, 100\]"):
        tw.load_preset("rrs").with_updates({"wind.speed_m_s": 1.0}).with_reeling_factors()


def test_cli_option_converts_before_set(capsys):
    assert main(["run", "rrs", "--reeling-factors", "--set", "wind.speed_m_s=8", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    plain = tw.run("rrs", record=False).average_power()
    assert d["average_power_W"] == pytest.approx(plain * 0.512, rel=1e-6)


def test_cli_option_on_a_boom_is_one_line(capsys):
    assert main(["run", "boom-fixed", "--reeling-factors"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--reeling-factors" in err[0] and "no reel speeds" in err[0]
