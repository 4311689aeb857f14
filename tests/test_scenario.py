"""Scenario files: strict validation with one-line messages naming the key and the accepted range.

Truth: the scenario format (docs/parameters.md) and the reachability rules.
"""

import math

import pytest
import yaml

import tetherwing as tw
from tetherwing.scenario import scenario_from_text


def rrs_text(**changes):
    data = yaml.safe_load(tw.load_preset("rrs").to_yaml())
    for key, value in changes.items():
        sec, _, leaf = key.partition(".")
        if value is DELETE:
            del data[sec][leaf]
        else:
            data.setdefault(sec, {})[leaf] = value
    return yaml.safe_dump(data)


DELETE = object()


@pytest.mark.parametrize("changes,needle", [
    ({"schedule.beta_1_deg": 60}, "schedule.(10 characters): unknown key; did you mean 'beta1_deg'"),
    ({"wing.mass_kg": -1.0}, "wing.mass_kg: -1.0 is out of range; expected a finite number in [0.0001, 1e+06] [kg]"),
    ({"wing.span_m": 0.0}, "wing.span_m: 0.0 is out of range"),
    ({"wing.chord_m": "wide"}, "wing.chord_m: expected a finite number"),
    ({"wind.speed_m_s": float("nan")}, "wind.speed_m_s: expected a finite number"),
    ({"wind.speed_m_s": float("inf")}, "wind.speed_m_s: expected a finite number"),
    ({"tether.initial_length_m": -5.0}, "tether.initial_length_m: -5.0 is out of range"),
    ({"schedule.sets": 2.5}, "schedule.sets: expected an integer"),
    ({"schedule.sets": 0}, "schedule.sets: 0 is out of range; expected an integer in [1, 100000]"),
    ({"polar.lift_slope_correction": "yes"}, "polar.lift_slope_correction: expected true or false"),
    ({"solver.engine": "rk4"}, "solver.engine: expected one of"),
    ({"schedule.beta1_deg": DELETE}, "schedule.beta1_deg: required"),
    ({"schedule.theta_switch_deg": -60.0}, "schedule.theta_switch_deg = -60 cannot be reached by construction"),
    ({"schedule.theta_switch_deg": 55.0}, "schedule.theta_switch_deg = 55 cannot be reached by construction"),
    ({"schedule.theta_switch2_deg": 60.0}, "schedule.theta_switch2_deg = 60 cannot be reached by construction"),
    ({"schedule.reel_speed5_m_s": 0.0}, "schedule.reel_speed5_m_s: the retraction phase needs a non-zero"),
    ({"tether.min_length_m": 300.0}, "tether.min_length_m = 300 must be smaller than"),
    ({"polar.table": "nonexistent.csv"}, "polar.table nonexistent.csv: cannot read"),
    ({"polar.lift_column": "CLx"}, "no column of the name polar.lift_column gives"),
])
def test_bad_values_give_one_line_naming_the_key(changes, needle):
    with pytest.raises(tw.InputError) as err:
        scenario_from_text(rrs_text(**changes))
    message = str(err.value)
    assert needle in message
    assert "\n" not in message


def test_unknown_section():
    with pytest.raises(tw.InputError, match="boom: unknown section or key for a tethered-wing scenario"):
        scenario_from_text(rrs_text(**{"boom.length_m": 3.0}))


def test_yaml_syntax_error_is_one_line():
    with pytest.raises(tw.InputError, match=r"not valid YAML \(line 2"):
        scenario_from_text("system: rigid-boom\n  bad: [indent\n")


def test_duplicate_key_refused():
    with pytest.raises(tw.InputError, match="appears twice"):
        scenario_from_text("system: rigid-boom\nsystem: rigid-boom\n")


def test_exponent_floats_read_as_numbers():
    sc = scenario_from_text(rrs_text(**{"solver.rtol": "1e-8"}).replace("'1e-8'", "1e-8"))
    assert sc.get("rtol") == 1e-8


def test_boom_start_must_precede_zero():
    text = tw.load_preset("boom-fixed").to_yaml().replace("theta_deg: null", "theta_deg: 10.0")
    with pytest.raises(tw.InputError, match="start.theta_deg = 10 cannot be reached by construction"):
        scenario_from_text(text)


def test_fixed_law_needs_beta():
    with pytest.raises(tw.InputError, match="bridle.beta_deg: required for the fixed law"):
        tw.load_preset("boom-fixed").with_updates({"beta_deg": None})


def test_with_updates_resolves_unique_names_and_rejects_ambiguous_ones():
    sc = tw.load_preset("rrs")
    assert sc.with_updates({"beta1_deg": 60}).get("schedule.beta1_deg") == 60.0
    with pytest.raises(tw.InputError, match="mass_kg: ambiguous; write one of wing.mass_kg, boom.mass_kg"):
        tw.load_preset("boom-fixed").with_updates({"mass_kg": 1.0})
    with pytest.raises(tw.InputError, match="did you mean 'beta2_deg'"):
        sc.with_updates({"beta2_dg": 1.0})


def test_mirror_defaults():
    built = tw.load_preset("rrs").with_updates({"beta3_deg": None, "beta4_deg": None, "reel_speed3_m_s": None,
                                                "reel_speed4_m_s": None}).build()
    p = built.schedule.phases
    assert p[2].bridle.beta_rad == -p[0].bridle.beta_rad
    assert p[3].bridle.beta_rad == -p[1].bridle.beta_rad
    assert p[2].end.theta_rad == -p[0].end.theta_rad
    assert p[2].reel_speed_m_s == p[0].reel_speed_m_s
    assert [q.name for q in p[:5]] == ["phase 1 (reel-in)", "phase 2 (reel-out)", "phase 3 (reel-in)",
                                      "phase 4 (reel-out)", "phase 1 (reel-in)"]
    assert len(p) == 3 * 13


def test_every_phase_individually_settable():
    built = tw.load_preset("rrs").with_updates({"beta3_deg": -50, "theta_switch2_deg": 40, "reel_speed4_m_s": 6,
                                                "theta_end2_deg": -50, "beta5_deg": 3}).build()
    p = built.schedule.phases
    assert math.degrees(p[2].bridle.beta_rad) == pytest.approx(-50)
    assert math.degrees(p[2].end.theta_rad) == pytest.approx(40)
    assert p[3].reel_speed_m_s == 6
    assert math.degrees(p[3].end.theta_rad) == pytest.approx(-50)
    assert math.degrees(p[12].bridle.beta_rad) == pytest.approx(3)


def test_show_round_trip_is_exact():
    for name in tw.preset_names():
        sc = tw.load_preset(name)
        again = scenario_from_text(sc.to_yaml())
        assert again.data == sc.data


def test_presets_cite_their_tables():
    for name in tw.preset_names():
        src = tw.load_preset(name).data["source"]
        assert "Table" in src, name
