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


@pytest.mark.parametrize("seed", [0, 1])
def test_a_sample_of_the_replayed_optimum_in_turbulence(seed):
    row = next(r for r in DATA["replay"] if r["case"] == "rrs-free" and r["bridle"] == "beta"
               and r["turbulence_intensity"] == 0.05)
    sc = replay_scenario_of("rrs-free", "beta").with_updates({"wind.model": "turbulence",
                                                               "wind.turbulence_intensity": 0.05, "wind.seed": seed})
    res = run_scenario(sc, record=False)
    stored = row["seed_power_W"][seed]
    assert res.completed == (stored is not None)
    if stored is not None:
        assert res.average_power("electrical") == pytest.approx(stored, rel=1e-9)
