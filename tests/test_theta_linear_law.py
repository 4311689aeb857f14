"""The theta-linear bridle law, beta = beta_0 + k theta: the law added by the recipe of docs/architecture.md.

Truth: its definition (control.bridle.ThetaLinearBridle): with k = 0 it is the fixed law, bit for bit; the
mirrored strokes take -beta_0 and the same k; the compiled command is beta_0 + k theta at every state; both
engines fly it alike.
"""

import math

import numpy as np
import pytest

import tetherwing as tw
from tetherwing.control import BRIDLE_LAWS
from tetherwing.engines import build_plan
from tetherwing.physics.dynamics import bridle_command_at

LAW = {"bridle_law": "theta-linear", "beta_zero1_deg": 65.0, "beta_zero2_deg": 96.0}


def test_a_zero_slope_is_the_fixed_law_bit_for_bit():
    base = tw.load_preset("rrs").with_updates({"sets": 1, "cycles_per_set": 1})
    fixed = tw.run(base, record=False)
    linear = tw.run(base.with_updates({**LAW, "beta_slope1": 0.0, "beta_slope2": 0.0}), record=False)
    assert fixed.completed and linear.completed
    assert [p.energy_J for p in linear.phases] == [p.energy_J for p in fixed.phases]
    assert [p.t_end_s for p in linear.phases] == [p.t_end_s for p in fixed.phases]


def test_the_command_is_beta0_plus_k_theta_and_the_return_strokes_mirror():
    sc = tw.load_preset("rrs").with_updates({**LAW, "beta_slope1": 0.1, "beta_slope2": -0.2, "sets": 1,
                                             "cycles_per_set": 1})
    built = sc.build()
    plan = build_plan(built.system, built.schedule, built.initial, built.solver)
    expected = [(65.0, 0.1), (96.0, -0.2), (-65.0, 0.1), (-96.0, -0.2)]  # phases 1-4: beta_0 mirrored, k kept
    rng = np.random.default_rng(5)
    for i, (beta0_deg, k) in enumerate(expected):
        law = built.schedule.phases[i].bridle
        assert isinstance(law, BRIDLE_LAWS["theta-linear"])
        for theta in rng.uniform(-1.5, 1.5, 5):
            y = plan.y0.copy()
            y[0] = theta
            beta = bridle_command_at(0.0, y, plan.model, plan.phase(i))
            assert beta == pytest.approx(math.radians(beta0_deg) + k * theta, abs=1e-15)
    assert isinstance(built.schedule.phases[4].bridle, BRIDLE_LAWS["fixed"])  # no phase-5 values: beta5 held


def test_its_keys_are_required_and_refused_under_another_law():
    sc = tw.load_preset("rrs")
    with pytest.raises(tw.InputError, match=r"schedule.beta_slope1: required for the theta-linear law"):
        sc.with_updates(LAW)
    with pytest.raises(tw.InputError, match="schedule.beta_slope2 is read by the theta-linear law only"):
        sc.with_updates({"beta_slope2": 0.1})


def test_both_engines_fly_it_alike():
    sc = tw.load_preset("rrs").with_updates({**LAW, "beta_slope1": 0.1, "beta_slope2": 0.1, "sets": 1,
                                             "cycles_per_set": 1, "rtol": 1e-12, "atol": 1e-12})
    a = tw.run(sc, engine="scipy", record=False)
    b = tw.run(sc, engine="compiled", record=False)
    assert a.completed and b.completed
    for x, y in zip(a.phases, b.phases):
        assert y.energy_J == pytest.approx(x.energy_J, rel=1e-7, abs=1e-6)
        assert y.t_end_s == pytest.approx(x.t_end_s, rel=1e-9)
