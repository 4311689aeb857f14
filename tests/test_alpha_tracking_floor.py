"""The floor under the alpha-tracking error at a switch (docs/control.md, "The tracking error").

Truth: with a continuous bridle angle the errors just before and just after a switch differ by the jump
J = [alpha] - [alpha*] of the switch's two samples, so the larger of the two is at least |J| / 2.
"""

import math

import numpy as np
import pytest

import tetherwing as tw
from tetherwing.control.tracking import tracking_error
from tetherwing.reproduce.control_robustness import ACTUATOR, TRACKING_BASE


def test_the_floor_of_a_known_jump_is_half_of_it():
    # two phases meeting at t = 1: alpha jumps by +30 deg there while the target steps by +10 deg
    t = np.array([0.0, 0.5, 1.0, 1.0, 1.5, 2.0])
    phase = np.array([0, 0, 0, 1, 1, 1])
    a = np.radians([5.0, 5.0, 5.0, 35.0, 15.0, 15.0])
    targets = {0: math.radians(5.0), 1: math.radians(15.0)}
    got = tracking_error(t, phase, a, targets, continuous_beta=True)
    assert got["error_floor_deg"] == pytest.approx(10.0, rel=1e-12)
    assert got["error_max_deg"] == pytest.approx(20.0, rel=1e-12) and got["error_max_deg"] >= got["error_floor_deg"]
    # an angle folded across the half turn: a jump of 350 deg is one of -10 deg
    a2 = np.radians([5.0, 5.0, 5.0, 5.0 + 350.0, 5.0, 5.0])
    assert tracking_error(t, phase, a2, {0: targets[0], 1: targets[0]}, continuous_beta=True)[
        "error_floor_deg"] == pytest.approx(5.0, rel=1e-9)
    # no floor where the bridle may jump (the thesis's law, exact), or where the phases' samples do not meet
    assert tracking_error(t, phase, a, targets)["error_floor_deg"] is None
    t_gap = np.array([0.0, 0.5, 1.0, 1.1, 1.5, 2.0])
    assert tracking_error(t_gap, phase, a, targets, continuous_beta=True)["error_floor_deg"] is None


def test_behind_the_actuator_the_largest_error_is_above_its_floor_and_the_floor_above_1_deg():
    """The RRS holding alpha 10/8 deg behind a 0.1 s, 90 deg/s actuator, with and without the lead: the reel
    speed steps at every switch, and the floor there is far above the 1 deg an alpha law might aim for."""
    for updates in (ACTUATOR, {**ACTUATOR, "actuator.lead_time_constant_s": 0.01}):
        a = tw.run(tw.load_preset("rrs").with_updates({**TRACKING_BASE, **updates})).alpha_tracking
        assert a["error_floor_deg"] is not None
        assert a["error_max_deg"] >= a["error_floor_deg"] > 1.0
    exact = tw.run(tw.load_preset("rrs").with_updates(TRACKING_BASE)).alpha_tracking
    assert exact["error_floor_deg"] is None and exact["error_max_deg"] == 0.0
