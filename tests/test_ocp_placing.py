"""The schedules that place an optimum (tetherwing.ocp.placing): which presets they come from, the bounds the
simulator imposes on them, and which bounds they leave and by how much (no CasADi needed)."""

import math

import numpy as np
import pytest

import tetherwing as tw
from tetherwing.ocp.bounds import Bounds
from tetherwing.ocp.placing import bounded_scenario, outside_bounds, thesis_preset_of, tuned_preset_of


def bounds(**kw):
    base = dict(reel_speed_max_m_s=12.0, reel_accel_max_m_s2=math.inf, length_min_m=50.0, length_max_m=400.0,
                tension_min_N=0.0, tension_max_N=math.inf, beta_rate_max_rad_s=math.pi, alpha_max_rad=math.radians(15),
                theta_max_rad=math.inf, force_limit_N=math.inf, power_limit_W=math.inf, sources={})
    base.update(kw)
    return Bounds(**base)


def test_related_presets():
    assert thesis_preset_of("rrs-realistic-tuned") == "rrs" and thesis_preset_of("clrs-tuned-realistic-tuned") == "clrs"
    assert thesis_preset_of("rrs") == "rrs" and thesis_preset_of("my-own-scenario") is None
    assert tuned_preset_of("rrs-realistic") == "rrs-realistic-tuned" and tuned_preset_of("clrs") == "clrs-tuned"
    assert tuned_preset_of("rrs") is None and tuned_preset_of("rrs-realistic-tuned") is None


def test_bounded_scenario_holds_the_reel_speed_and_the_push():
    sc = tw.load_preset("rrs")
    held, applied = bounded_scenario(sc, bounds(), tension_free=False)
    assert held.get("winch.max_speed_m_s") == 12.0 and held.get("tether.slack") is True and len(applied) == 2
    held, applied = bounded_scenario(sc, bounds(), tension_free=True)
    assert held.get("tether.slack") is False and applied == ["|l'| <= 12 m/s (winch.max_speed_m_s)"]
    # a realistic preset's winch and tether already hold them: nothing to impose
    real = tw.load_preset("rrs-realistic-tuned")
    held, applied = bounded_scenario(real, bounds(), tension_free=False)
    assert held is real and applied == []


@pytest.fixture(scope="module")
def rrs_run():
    return tw.run(tw.load_preset("rrs"), record=True)


def test_outside_bounds_says_which_and_by_how_much(rrs_run):
    ts = rrs_run.timeseries
    seg = rrs_run.last_complete_segment()
    t = np.asarray(ts["t_s"])
    m = (t >= seg.t_start_s) & (t <= seg.t_end_s)
    reel = float(np.max(np.abs(np.asarray(ts["reel_speed_m_s"])[m])))
    low = float(np.min(np.asarray(ts["tension_N"])[m]))
    top = float(np.max(np.asarray(ts["length_m"])[m]))
    out = outside_bounds(rrs_run, bounds(length_max_m=top - 10.0, reel_accel_max_m_s2=10.0), tether=True)
    assert f"|l'| up to {reel:.4g} m/s, {reel - 12:.4g} m/s above 12" in out
    assert f"tension down to {low:.4g} N, {-low:.4g} N below 0" in out
    assert f"length up to {top:.4g} m, {10.0:.4g} m above {top - 10.0:g}" in out
    assert any(o.startswith("l' steps at once at phase switches") for o in out)
    assert any(o.startswith("beta steps at once") for o in out)
    # within loose enough bounds nothing is outside
    loose = bounds(reel_speed_max_m_s=1e3, tension_min_N=-1e6, length_min_m=1.0, length_max_m=1e4,
                   alpha_max_rad=math.pi * 0.999)
    assert outside_bounds(rrs_run, loose, tether=True, beta_rate_bounded=False) == []
