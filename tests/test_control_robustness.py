"""The stored control measurements (tetherwing/data/control_robustness.json, scripts/control_robustness.py) are
what this code computes: every tracking row run again, and a sample of the turbulent seeds of each row."""

import pytest

from tetherwing.reproduce.control_robustness import (ENDS, TRACKING_CASES, replay_scenario_of, seed_row,
                                                     tracking_row)
from tetherwing.simulation import run_scenario
from tetherwing.reproduce.pages import artifact

DATA = artifact("control_robustness.json")


@pytest.mark.parametrize("k", range(len(TRACKING_CASES)))
def test_each_tracking_row_is_this_code(k):
    stored = DATA["tracking"][k]
    label, updates = TRACKING_CASES[k]
    assert stored["case"] == label and stored["updates"] == updates
    row = tracking_row(updates)
    for key, value in row.items():
        if isinstance(value, float):
            assert value == pytest.approx(stored[key], rel=1e-9, abs=1e-12), key
        else:
            assert value == stored[key], key


def test_the_lead_settles_sooner_than_the_plain_actuator():
    plain, lead = DATA["tracking"][1], DATA["tracking"][2]
    assert lead["settle_max_s"] < plain["settle_max_s"] and lead["within_fraction"] > plain["within_fraction"]


@pytest.mark.parametrize("end", ENDS)
@pytest.mark.parametrize("seed", [0, 4, 11])
def test_a_sample_of_the_turbulent_seeds(end, seed):
    row = next(r for r in DATA["turbulence"] if r["retraction_end"] == end and r["turbulence_intensity"] == 0.05)
    got = seed_row(end, 0.05, seed)
    stored = row["seed_power_W"][seed]
    assert got["completed"] == (stored is not None)
    if stored is not None:
        assert got["average_power_W"] == pytest.approx(stored, rel=1e-9)


def test_the_balance_completes_where_the_thesis_end_is_unreachable():
    rows = {(r["retraction_end"], r["turbulence_intensity"]): r for r in DATA["turbulence"]}
    for i in (0.05, 0.1):
        assert set(rows[("length", i)]["failures"]) <= {"unreachable"}
        assert rows[("balance", i)]["completed_fraction"] > rows[("length", i)]["completed_fraction"]
        assert "unreachable" not in rows[("balance", i)]["failures"]


@pytest.mark.parametrize("mode, periods", [("beta", 1), ("tracking", 10)])
@pytest.mark.parametrize("seed", [0, 1])
def test_a_sample_of_the_replayed_optimum_in_turbulence(mode, periods, seed):
    row = next(r for r in DATA["replay"] if r["case"] == "rrs-free" and r["mode"] == mode and r["periods"] == periods
               and r["turbulence_intensity"] == 0.05)
    sc = replay_scenario_of("rrs-free", mode, periods).with_updates(
        {"wind.model": "turbulence", "wind.turbulence_intensity": 0.05, "wind.seed": seed})
    res = run_scenario(sc, record=False)
    stored = row["seed_power_W"][seed]
    assert res.completed == (stored is not None)
    if stored is not None:
        assert res.average_power("electrical") == pytest.approx(stored, rel=1e-9)


def test_the_tracking_mode_completes_where_the_knots_replay_fails():
    """The stored rows: over 200 seeds at both intensities, the tracking mode completes at least 95 % of the seeds
    over ten periods, for both ideal optima, where the replays that wait for their knots complete at most 10 % of
    one; on the realistic sized optimum at least 95 % of one period."""
    rows = {(r["case"], r["mode"], r["periods"], r["turbulence_intensity"]): r for r in DATA["replay"]}
    for case in ("rrs-free", "rrs-slack"):
        for i in (0.05, 0.1):
            assert rows[(case, "tracking", 10, i)]["completed_fraction"] >= 0.95
            assert rows[(case, "tracking", 1, i)]["completed_fraction"] >= 0.95
            for mode in ("beta", "alpha-tracking"):
                assert rows[(case, mode, 1, i)]["completed_fraction"] <= 0.10
    # the realistic sized optimum: the open loop fails as there, the tracking mode completes most seeds over one
    # period (slack nearly throughout) and fewer over ten
    for i in (0.05, 0.1):
        tracking, beta = rows[("rrs-realistic", "tracking", 1, i)], rows[("rrs-realistic", "beta", 1, i)]
        assert tracking["completed_fraction"] >= 0.95 and beta["completed_fraction"] <= 0.10
        assert tracking["slack_fraction"] >= 0.9
        assert rows[("rrs-realistic", "tracking", 10, i)]["completed_fraction"] <= tracking["completed_fraction"]


def test_the_measurement_scripts_refuse_their_ranges_in_one_line_and_write_atomically(tmp_path, capsys):
    import json
    import time

    from tetherwing.reproduce import artifacts
    assert artifacts.out_of_range("s", {"--seeds": (0, 1, 10), "--workers": (2, 1, 64)})
    err = capsys.readouterr().err
    assert err == "s: --seeds in [1, 10]\n"
    assert not artifacts.out_of_range("s", {"--seeds": (1, 1, 10)})
    out = tmp_path / "a.json"
    artifacts.write(out, {"x": 1}, time.perf_counter())
    data = json.loads(out.read_text(encoding="utf-8"))
    assert data["x"] == 1 and data["elapsed_s"] >= 0.0


def test_the_rate_demand_is_this_code():
    from tetherwing.reproduce.control_robustness import rate_demand
    stored, got = DATA["rate_demand"], rate_demand()
    assert [r["phase"] for r in got["phases"]] == [r["phase"] for r in stored["phases"]]
    for a, b in zip(got["phases"], stored["phases"]):
        for key in ("rate_max_deg_s", "deficit_deg", "above_s"):
            assert a[key] == pytest.approx(b[key], rel=1e-9, abs=1e-12), key
    # the exact law asks more than the actuator's 90 deg/s in the reel-in strokes: 1 deg is out of reach there
    assert max(r["deficit_deg"] for r in got["phases"]) / 2 > 1.0


def test_a_ramp_faster_than_the_limit_has_the_deficit_of_its_excess():
    import numpy as np
    from tetherwing.control.tracking import rate_deficit
    t = np.linspace(0.0, 3.0, 3001)
    # still, then 2 rad/s for 1 s, then still: against 0.5 rad/s the excess is 1.5 rad over 1 s
    beta = np.clip(t - 1.0, 0.0, 1.0) * 2.0
    rate, deficit, above = rate_deficit(t, beta, 0.5)
    assert rate == pytest.approx(2.0, rel=1e-9)
    assert deficit == pytest.approx(1.5, rel=1e-9)
    assert above == pytest.approx(1.0, abs=2e-3)
    assert rate_deficit(t, -beta, 0.5)[1] == pytest.approx(1.5, rel=1e-9)  # either sense
    assert rate_deficit(t, beta, 2.5)[1] == 0.0


@pytest.mark.parametrize("seed", range(20))
def test_no_rate_limited_follower_beats_half_the_deficit(seed):
    """The floor D/2 holds for any bridle held to the rate: here a greedy follower that starts anywhere, with
    a lead, on random commands."""
    import numpy as np
    from tetherwing.control.tracking import rate_deficit
    rng = np.random.default_rng(seed)
    t = np.linspace(0.0, 4.0, 801)
    dt = t[1] - t[0]
    command = np.cumsum(rng.normal(0.0, 3.0, t.size)) * dt + np.sin(rng.uniform(1, 4) * t) * rng.uniform(0, 2)
    limit = rng.uniform(0.5, 3.0)
    _, deficit, _ = rate_deficit(t, command, limit)
    lead = rng.uniform(0.0, 0.5)
    ahead = np.interp(t + lead, t, command)
    b = np.empty_like(t)
    b[0] = command[0] + rng.uniform(-0.5, 0.5) * deficit
    for k in range(1, t.size):
        b[k] = b[k - 1] + np.clip(ahead[k] - b[k - 1], -limit * dt, limit * dt)
    assert deficit > 0.0  # the commands outrun the limit somewhere
    assert np.max(np.abs(b - command)) >= deficit / 2 - 1e-12


def test_the_rate_deficit_refuses_times_that_do_not_increase():
    import numpy as np
    from tetherwing.control.tracking import rate_deficit
    with pytest.raises(ValueError, match="increase strictly"):
        rate_deficit(np.array([0.0, 1.0, 1.0, 2.0]), np.array([0.0, 0.0, 1.0, 1.0]), 0.5)
