"""Wind that varies in time, reeling factors and the alpha-tracking bridle law, as scenario options.

Where the truth comes from: the steady model itself (a wind that never changes must give the
thesis's numbers bit for bit), the IEC formulas of ``tetherwing.wind`` (evaluated independently of
the engines' wind table), an exact similarity of the model (no gravity in the plane: scaling every
speed by k scales time by 1/k and power by k^3), the law's definition (alpha = target where beta
follows its command at once) and the two engines' agreement.
"""

import math

import numpy as np
import pytest

import tetherwing as tw
from tetherwing.errors import InputError
from tetherwing.scenario.scenario import scenario_from_text
from tetherwing.wind import edc_direction, eog_speed

RRS = tw.load_preset("rrs")
SHORT = {"sets": 1, "cycles_per_set": 1}  # one cycle and a retraction: about 40 s of flight


def _floats(result):
    """Every number of a result that the steady model fixes: phase energies, times, ends, counts."""
    out = []
    for p in result.phases:
        out += [p.t_end_s, p.energy_J, p.energy_thesis_J, p.theta_end_deg, p.theta_dot_end_rad_s, p.length_end_m,
                p.tension_min_N, p.tension_max_N, p.alpha_max_deg, p.steps, p.rhs_evaluations]
    return out


@pytest.mark.parametrize("engine", ["compiled", "scipy"])
def test_a_wind_table_that_never_changes_is_the_steady_wind_bit_for_bit(engine):
    base = RRS.with_updates(SHORT)
    steady = tw.run(base, engine=engine, record=False)
    for model in ("steps", "ramps"):
        table = base.with_updates({"wind.model": model, "wind.times_s": [0.0, 7.0, 30.0],
                                   "wind.speeds_m_s": [10.0, 10.0, 10.0]})
        assert _floats(tw.run(table, engine=engine, record=False)) == _floats(steady)


def test_a_constant_wind_file_is_the_steady_wind(tmp_path):
    (tmp_path / "wind.csv").write_text("t_s,speed_m_s,direction_deg\n0,10,0\n50,10,0\n")
    base = RRS.with_updates(SHORT)
    text = base.with_updates({"wind.model": "file", "wind.file": str(tmp_path / "wind.csv")}).to_yaml()
    from_file = scenario_from_text(text, base_dir=tmp_path)
    assert _floats(tw.run(from_file, record=False)) == _floats(tw.run(base, record=False))


def test_the_engines_wind_is_the_iec_formula():
    """The compiled table's EOG and EDC at many instants against tetherwing.wind's own formulas."""
    eog = RRS.with_updates({"wind.model": "eog", "wind.event_start_s": 3.0}).build().system.wind
    t = np.linspace(0.0, 20.0, 2001)
    speed, direction = eog.history.at(t)
    gust = eog.history.gust_m_s
    assert gust > 0.0
    np.testing.assert_allclose(speed, eog_speed(t - 3.0, 10.0, gust), rtol=0, atol=1e-12)
    assert np.all(direction == 0.0)
    edc = RRS.with_updates({"wind.model": "edc", "wind.event_start_s": 2.0}).build().system.wind
    speed, direction = edc.history.at(t)
    np.testing.assert_allclose(direction, edc_direction(t - 2.0, edc.history.change_rad), rtol=0, atol=1e-12)
    assert np.all(speed == 10.0)


def test_turbulent_wind_has_its_mean_and_intensity_and_is_seeded():
    s = RRS.with_updates({"wind.model": "turbulence", "wind.turbulence_intensity": 0.1, "wind.seed": 7})
    w = s.build().system.wind
    v, _ = w.history.at(np.arange(0.0, 600.0, 0.1))
    assert abs(v.mean() - 10.0) < 1e-9          # fluctuations of zero mean over one period
    assert abs(v.std() - 1.0) < 1e-9            # sigma_u = I V, rescaled exactly
    again = s.build().system.wind.history.at(np.arange(0.0, 60.0, 0.1))[0]
    other = s.with_updates({"wind.seed": 8}).build().system.wind.history.at(np.arange(0.0, 60.0, 0.1))[0]
    assert np.array_equal(again, v[:600]) and not np.array_equal(other, v[:600])


def test_steps_end_on_the_knots_of_the_wind():
    s = RRS.with_updates({**SHORT, "wind.model": "ramps", "wind.times_s": [0.0, 3.3, 9.1, 17.0],
                          "wind.speeds_m_s": [10.0, 11.0, 9.0, 10.0]})
    t = tw.run(s).timeseries["t_s"]
    for knot in (3.3, 9.1, 17.0):
        assert knot in t            # a step ends exactly on each kink of the wind


@pytest.mark.parametrize("wind", [
    {"wind.model": "ramps", "wind.times_s": [0.0, 3.3, 9.1, 17.0], "wind.speeds_m_s": [10.0, 11.0, 9.0, 10.0],
     "wind.directions_deg": [0.0, 5.0, -5.0, 0.0]},
    {"wind.model": "steps", "wind.times_s": [0.0, 4.0, 12.0], "wind.speeds_m_s": [10.0, 10.5, 9.5]},
    {"wind.model": "eog", "wind.event_start_s": 4.0},
    {"wind.model": "edc", "wind.event_start_s": 4.0},
    {"wind.model": "turbulence", "wind.turbulence_intensity": 0.05, "wind.seed": 3, "wind.lateral": True},
])
def test_engines_agree_under_a_varying_wind(wind):
    s = RRS.with_updates({**SHORT, **wind, "solver.rtol": 1e-11, "solver.atol": 1e-11})
    a, b = (tw.run(s, engine=e, record=False) for e in ("compiled", "scipy"))
    assert [p.outcome for p in a.phases] == [p.outcome for p in b.phases]
    for p, q in zip(a.phases, b.phases):
        assert abs(p.t_end_s - q.t_end_s) < 1e-7
        assert abs(p.energy_J - q.energy_J) <= 1e-7 * max(1.0, abs(p.energy_J))


def test_a_steady_wind_varied_is_not_the_steady_result():
    """The wind reaches the forces: a gust changes the energy (a check that the option is not ignored)."""
    base = RRS.with_updates(SHORT)
    gusty = base.with_updates({"wind.model": "eog", "wind.event_start_s": 4.0})
    assert tw.run(gusty, record=False).phases[1].energy_J != tw.run(base, record=False).phases[1].energy_J


def test_reeling_factors_scale_the_schedule_with_the_wind():
    """l' = f V: with every speed times k, time runs 1/k as fast and power is k^3 (no gravity in the plane)."""
    factors = {f"reel_speed{k}_m_s": None for k in (1, 2, 3, 4, 5)}
    factors.update({"reeling_factor1": -1.2, "reeling_factor2": 0.5, "reeling_factor5": -2.0})
    base = RRS.with_updates({**SHORT, **factors, "solver.rtol": 1e-12, "solver.atol": 1e-12})
    at10 = tw.run(base, record=False)
    at10_speeds = [p.reel_speed_m_s for p in at10.phases]
    assert at10_speeds[:2] == [-12.0, 5.0]     # the thesis's speeds at 10 m/s
    k = 1.7
    fast = base.with_updates({"wind.speed_m_s": 10.0 * k, "start.theta_dot_rad_s": 0.0})
    # the initial length and angles are lengths and angles: unchanged by the similarity
    atk = tw.run(fast, record=False)
    assert at10.completed and atk.completed
    for p, q in zip(at10.phases, atk.phases):
        assert q.duration_s == pytest.approx(p.duration_s / k, rel=1e-8)
        assert q.energy_J == pytest.approx(p.energy_J * k * k, rel=1e-8)
    assert atk.average_power() == pytest.approx(at10.average_power() * k ** 3, rel=1e-8)


def test_reel_speed_and_reeling_factor_are_one_or_the_other():
    with pytest.raises(InputError, match="reel_speed1_m_s and schedule.reeling_factor1 are both set"):
        RRS.with_updates({"reeling_factor1": -1.2})
    with pytest.raises(InputError, match="reel_speed2_m_s or schedule.reeling_factor2: give one"):
        RRS.with_updates({"reel_speed2_m_s": None})


def _alpha_tracking(**extra):
    return RRS.with_updates({**SHORT, "bridle_law": "alpha-tracking", "alpha1_deg": 10.0, "alpha2_deg": 8.0,
                             **extra})


def test_alpha_tracking_holds_the_target_angle_of_attack():
    r = tw.run(_alpha_tracking())
    df = r.to_pandas()
    targets = {0: 10.0, 1: 8.0, 2: -10.0, 3: -8.0}
    for phase, target in targets.items():
        alpha = df.loc[df.phase == phase, "alpha_deg"].to_numpy()
        assert alpha.size > 10
        assert np.max(np.abs(alpha - target)) < 1e-9
    assert r.phases[0].bridle.startswith("alpha-tracking")


def test_alpha_tracking_through_a_quick_actuator_stays_near_the_target():
    """A 10 ms lag without a rate limit: alpha leaves the target by the lag times its rate of change only."""
    r = tw.run(_alpha_tracking(**{"actuator.time_constant_s": 0.01}))
    df = r.to_pandas()
    reel_out = df[(df.phase == 1) & (df.t_s > df.loc[df.phase == 1, "t_s"].min() + 0.1)]
    assert np.max(np.abs(reel_out.alpha_deg - 8.0)) < 0.5
    assert np.max(np.abs(reel_out.alpha_deg - 8.0)) > 1e-6   # the lag is there


def test_alpha_tracking_engines_agree():
    s = _alpha_tracking(**{"solver.rtol": 1e-11, "solver.atol": 1e-11})
    a, b = (tw.run(s, engine=e, record=False) for e in ("compiled", "scipy"))
    for p, q in zip(a.phases, b.phases):
        assert abs(p.t_end_s - q.t_end_s) < 1e-7
        assert abs(p.energy_J - q.energy_J) <= 1e-7 * max(1.0, abs(p.energy_J))


def test_the_alpha_tracking_boom_holds_its_target():
    boom = tw.load_preset("boom-fixed").with_updates({"bridle.law": "alpha-tracking", "bridle.beta_deg": None,
                                               "bridle.return_beta_deg": None, "bridle.alpha_deg": 8.0,
                                               "schedule.cycles": 1})
    df = tw.run(boom).to_pandas()
    deploy = df.loc[df.phase == 0, "alpha_deg"].to_numpy()
    assert np.max(np.abs(deploy - 8.0)) < 1e-9


def test_bad_wind_keys_are_one_line_errors():
    with pytest.raises(InputError, match="wind.times_s: required for wind.model: steps"):
        RRS.with_updates({"wind.model": "steps"})
    with pytest.raises(InputError, match=r"wind.speeds_m_s has 2 entries; expected 3"):
        RRS.with_updates({"wind.model": "ramps", "wind.times_s": [0, 1, 2], "wind.speeds_m_s": [1, 2]})
    with pytest.raises(InputError, match=r"wind.times_s\[2\] = 1 is not after"):
        RRS.with_updates({"wind.model": "ramps", "wind.times_s": [0, 1, 1], "wind.speeds_m_s": [1, 2, 3]})
    with pytest.raises(InputError, match=r"wind.speeds_m_s\[1\]: .*out of range"):
        RRS.with_updates({"wind.model": "ramps", "wind.times_s": [0, 1], "wind.speeds_m_s": [1, 500]})
    with pytest.raises(InputError, match="wind.times_s is read by wind.model steps and ramps only"):
        RRS.with_updates({"wind.times_s": [0, 1]})
    with pytest.raises(InputError, match="wind.file: required"):
        RRS.with_updates({"wind.model": "file"})
    with pytest.raises(InputError, match="alpha1_deg is read by the alpha-tracking law only"):
        RRS.with_updates({"alpha1_deg": 5.0})
    with pytest.raises(InputError, match="alpha1_deg: required for the alpha-tracking law"):
        RRS.with_updates({"bridle_law": "alpha-tracking"})


def test_loyd_limit_uses_the_mean_wind_and_says_so():
    s = RRS.with_updates({**SHORT, "wind.model": "steps", "wind.times_s": [0.0, 10.0],
                          "wind.speeds_m_s": [10.0, 12.0]})
    r = tw.run(s, record=False)
    t_end = r.phases[-1].t_end_s
    mean = (10.0 * 10.0 + 12.0 * (t_end - 10.0)) / t_end
    assert r.loyd_wind_m_s == pytest.approx(mean, rel=1e-12)
    steady = tw.run(RRS.with_updates(SHORT), record=False)
    assert r.loyd_limit_W == pytest.approx(steady.loyd_limit_W * (mean / 10.0) ** 3, rel=1e-12)
    assert math.isfinite(r.loyd_limit_W)


def test_list_keys_round_trip_through_the_scenario_file_and_set():
    s = RRS.with_updates({"wind.model": "steps", "wind.times_s": [0.0, 5.5], "wind.speeds_m_s": [10.0, 11.25]})
    again = scenario_from_text(s.to_yaml())
    assert again.data == s.data
    from tetherwing.cli.common import load_with_overrides
    via_cli = load_with_overrides("rrs", ["wind.model=steps", "wind.times_s=[0, 5.5]", "wind.speeds_m_s=[10, 11.25]"])
    assert via_cli.data["wind"] == s.data["wind"]
    with pytest.raises(InputError, match="nested list"):
        load_with_overrides("rrs", ["wind.times_s=[[0, 1]]"])
