"""The lead compensator between a bridle law and its actuator (actuator.lead_time_constant_s).

Truth from the closed form: below the rate limit the bridle follows the compensator's state exactly,
and a fixed law's command (constant within a phase) is followed by beta(t) = u + (beta_0 - u) exp(-t / tau_c)
with tau_c in place of the actuator's tau_beta (physics.actuator; docs/control.md, "Behind the actuator").
"""

import math

import numpy as np
import pytest

import tetherwing as tw
from tetherwing.control.tracking import tracking_error
from tetherwing.errors import InputError

ACTUATOR = {"sets": 1, "cycles_per_set": 1, "reel_speed5_m_s": -12.0, "actuator.time_constant_s": 0.1}
ALPHA = {"schedule.bridle_law": "alpha-tracking", "schedule.alpha1_deg": 10.0, "schedule.alpha2_deg": 8.0,
         "sets": 1, "cycles_per_set": 1, "actuator.time_constant_s": 0.1, "actuator.max_rate_deg_s": 90.0,
         "schedule.retraction_end": "balance"}  # behind the actuator the cycle reels in more than out


def series(updates, engine=None):
    sc = tw.load_preset("rrs").with_updates(updates)
    res = tw.run(sc) if engine is None else tw.run(sc, engine=engine)
    assert res.completed, res.failure
    return res, res.to_pandas()


def fold(a):
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def exponential_error(ts, tau):
    """The largest |beta - closed form| [rad] over phases 2-4, whose fixed command is a step at their start."""
    worst = 0.0
    for k in (1, 2, 3):
        part = ts[ts.phase == k]
        t = part.t_s.to_numpy() - part.t_s.iloc[0]
        u = part.beta_command_rad.to_numpy()
        assert np.ptp(u) == 0.0  # the fixed law holds its angle through the phase
        beta = part.beta_actuator_rad.to_numpy()
        closed = u[0] + fold(beta[0] - u[0]) * np.exp(-t / tau)  # angles as the actuator sees them: folded
        worst = max(worst, float(np.max(np.abs(fold(beta - closed)))))
    return worst


@pytest.mark.parametrize("engine", ["compiled", "scipy"])
def test_behind_a_lead_beta_follows_a_step_with_tau_c(engine):
    _, ts = series({**ACTUATOR, "actuator.lead_time_constant_s": 0.02}, engine)
    assert exponential_error(ts, 0.02) < 2e-5  # the integrator's error over a step of the command of ~0.5 rad
    assert exponential_error(ts, 0.1) > 0.05  # and not with the actuator's own lag
    # the bridle is the compensator's state throughout (both start at the law's command)
    assert np.max(np.abs(fold(ts.beta_actuator_rad - ts.beta_lead_rad))) < 1e-6


def test_without_a_lead_beta_follows_a_step_with_tau_beta():
    _, ts = series(ACTUATOR)
    assert exponential_error(ts, 0.1) < 2e-5
    assert "beta_lead_rad" not in ts


def test_the_rate_limit_still_holds():
    _, ts = series({**ACTUATOR, "actuator.max_rate_deg_s": 90.0, "actuator.lead_time_constant_s": 0.01})
    beta = np.unwrap(ts.beta_actuator_rad.to_numpy())
    t = ts.t_s.to_numpy()
    ok = np.diff(t) > 1e-9
    rate = np.abs(np.diff(beta)[ok] / np.diff(t)[ok])
    assert rate.max() <= math.radians(90.0) * (1 + 1e-4)  # secants of the integrated angle
    assert rate.max() > math.radians(90.0) * 0.99  # it runs at the limit at the switches


def test_the_lead_holds_alpha_closer_behind_the_actuator():
    """The alpha-tracking RRS behind a 0.1 s, 90 deg/s actuator: with the lead its angle of attack settles
    within 1 deg sooner and stays there longer, and its RMS error is smaller."""
    plain, _ = series(ALPHA)
    lead, _ = series({**ALPHA, "actuator.lead_time_constant_s": 0.01})
    a, b = plain.alpha_tracking, lead.alpha_tracking
    assert a["phases"] == b["phases"] == 4
    assert b["settle_max_s"] < 0.75 * a["settle_max_s"]
    assert b["within_fraction"] > a["within_fraction"] + 0.1
    assert b["error_rms_deg"] < a["error_rms_deg"]
    assert lead.to_dict()["alpha_tracking"] == b


def test_engines_agree_behind_the_lead():
    a, _ = series({**ALPHA, "actuator.lead_time_constant_s": 0.01}, "compiled")
    b, _ = series({**ALPHA, "actuator.lead_time_constant_s": 0.01}, "scipy")
    assert b.average_power_W == pytest.approx(a.average_power_W, rel=1e-6)


def test_a_fixed_law_has_no_tracking_error_to_report():
    res, _ = series(ACTUATOR)
    assert res.alpha_tracking is None
    ideal = tw.run(tw.load_preset("rrs").with_updates({k: v for k, v in ALPHA.items() if "actuator" not in k}))
    assert ideal.alpha_tracking["error_max_deg"] < 1e-9  # without an actuator the law is exact


def test_the_tracking_error_of_a_known_profile():
    t = np.linspace(0.0, 1.0, 1001)
    phase = np.zeros_like(t, dtype=np.int64)
    alpha = np.radians(np.where(t < 0.5, 12.0, 10.5))  # 2 deg off, then 0.5 deg off, around a 10 deg target
    out = tracking_error(t, phase, alpha, {0: math.radians(10.0)})
    assert out["error_max_deg"] == pytest.approx(2.0)
    assert out["settle_max_s"] == pytest.approx(0.5, abs=1e-3)
    assert out["within_fraction"] == pytest.approx(0.5, abs=2e-3)
    assert out["error_rms_deg"] == pytest.approx(math.sqrt(0.5 * 4 + 0.5 * 0.25), rel=1e-3)
    assert out["unsettled_phases"] == 0
    late = tracking_error(t, phase, np.radians(np.where(t < 0.9, 10.0, 13.0)), {0: math.radians(10.0)})
    assert late["unsettled_phases"] == 1 and late["settle_max_s"] == pytest.approx(1.0)
    assert tracking_error(t, phase, alpha, {3: 0.0}) is None


def test_a_lead_without_an_actuator_is_one_line():
    with pytest.raises(InputError) as err:
        tw.run(tw.load_preset("rrs").with_updates({"actuator.lead_time_constant_s": 0.01}))
    assert "actuator.lead_time_constant_s needs actuator.time_constant_s > 0" in str(err.value)
    assert "\n" not in str(err.value)


def test_a_lead_too_short_to_integrate_is_one_line():
    with pytest.raises(InputError) as err:
        tw.run(tw.load_preset("rrs").with_updates({"actuator.time_constant_s": 0.1,
                                                   "actuator.lead_time_constant_s": 1e-9}))
    assert str(err.value) == "actuator.lead_time_constant_s: 0 (no compensator) or in [0.0001, 100] [s]"


def test_the_boom_behind_a_lead():
    sc = tw.load_preset("boom-fixed").with_updates({"actuator.time_constant_s": 0.1,
                                                    "actuator.lead_time_constant_s": 0.02})
    res = tw.run(sc)
    assert res.completed, res.failure
    ts = res.to_pandas()
    assert np.max(np.abs(fold(ts.beta_actuator_rad - ts.beta_lead_rad))) < 1e-6


def test_the_run_report_says_how_closely_alpha_is_held(capsys):
    from tetherwing.cli.main import main
    args = ["run", "rrs"] + [a for k, v in ALPHA.items() for a in ("--set", f"{k}={v}")]
    assert main(args + ["--set", "actuator.lead_time_constant_s=0.01"]) == 0
    line = next(x for x in capsys.readouterr().out.splitlines() if x.startswith("alpha tracking"))
    res, _ = series({**ALPHA, "actuator.lead_time_constant_s": 0.01})
    a = res.alpha_tracking
    assert f"largest error {a['error_max_deg']:.3g} deg" in line
    assert f"settled within 1 deg after at most {a['settle_max_s']:.3g} s" in line
    assert main(["run", "rrs"]) == 0  # a fixed law has no such line
    assert "alpha tracking" not in capsys.readouterr().out
