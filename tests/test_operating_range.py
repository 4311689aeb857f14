"""The README's "Across the operating range" is what the code gives: its artifact's rows run again.

``scripts/wind_and_control.py`` stores its minutes of optimisation in ``tetherwing/data/operating_range.json``
and the README's section is rendered from it (tests/test_pages.py checks the rendering). Here a sample of the
stored numbers is run again on today's code: every unoptimised row, every optimised row at its stored
controls, the 10 m/s comparisons and two seeds of each turbulence row; and every optimised row is checked
against the other speeds' optima flown at its speed (the similarity the old "optimised" rows broke: −5.3 W at
4 m/s where the 10 m/s optimum scaled by (4/10)³ gives +49 W).
"""

import copy
import math

import pytest

import tetherwing as tw
from tetherwing.reproduce import operating_range as orng
from tetherwing.reproduce.pages import artifact

DATA = artifact("operating_range.json")
CURVES = {c["id"]: c for c in DATA["curves"]}
REL = 1e-9


def _curve_params():
    return [(cid, i) for cid in CURVES for i in range(len(CURVES[cid]["rows"]))]


def test_the_artifact_holds_every_case_and_speed():
    assert [c["id"] for c in DATA["curves"]] == [c[0] for c in orng.CURVES + orng.REAL_CURVES]
    for c in DATA["curves"]:
        assert [r["wind_speed_m_s"] for r in c["rows"]] == list(orng.SPEEDS_M_S)
    assert [(r["id"], r["turbulence_intensity"]) for r in DATA["turbulence"]] == [
        (k, ti) for k in ("fixed", "tracking") for ti in orng.TURBULENCE]


def test_the_factor_schedules_give_no_absolute_reel_speed():
    """The old script kept reel_speed3_m_s and reel_speed4_m_s absolute while the rest were factors."""
    for cid in ("factors", "factors-fixed", "factors-tracking", "realistic"):
        sched = orng.case_scenario({"id": cid}).data["schedule"]
        assert all(sched[f"reel_speed{k}_m_s"] is None for k in range(1, 6)), cid


@pytest.mark.parametrize("cid,i", _curve_params())
def test_each_stored_row_is_the_run_at_its_speed(cid, i):
    c = CURVES[cid]
    row = c["rows"][i]
    sc = orng.case_scenario(c)
    p = orng.checked_power(sc, row["wind_speed_m_s"], row["controls"], c["objective"], c["constraints"])
    if row["feasible"]:
        assert p == pytest.approx(row["power_W"], rel=REL)
    else:
        assert p is None


def test_the_factor_curve_follows_the_similarity():
    """Every phase as a factor: P(v) = P(10) (v/10)³ (367.5 W at 8 m/s, 2940 W at 16, 3657 kWh a year)."""
    rows = {r["wind_speed_m_s"]: r["power_W"] for r in CURVES["factors"]["rows"]}
    for v, p in rows.items():
        assert p == pytest.approx(rows[10.0] * (v / 10.0) ** 3, rel=1e-6)


@pytest.mark.parametrize("cid", ["factors-fixed", "factors-tracking", "realistic-opt"])
def test_no_optimised_row_is_beaten_by_a_known_point(cid):
    c = CURVES[cid]
    beats = orng.beaten_by(c["rows"], orng.case_scenario(c), c["objective"], c["constraints"])
    assert beats == [None] * len(c["rows"])
    assert not any("optimiser_failure" in r for r in c["rows"])


def test_an_optimiser_failure_is_found_and_never_printed_as_a_power():
    """The old README's 4 m/s row: −5.3 W, where the stored 10 m/s optimum flown at 4 m/s gives k³ of its power."""
    c = copy.deepcopy(CURVES["factors-fixed"])
    rows = c["rows"]
    rows[0]["power_W"] = -5.3
    beats = orng.beaten_by(rows, orng.case_scenario(c))
    assert beats[0] is not None and beats[0][0] > 45.0  # +49 W
    assert all(b is None for b in beats[1:])
    rows[0]["optimiser_failure"] = {"better_W": beats[0][0], "from_m_s": beats[0][1]}
    c["aep_Wh"] = None
    data = copy.deepcopy(DATA)
    data["curves"] = [c if x["id"] == c["id"] else x for x in data["curves"]]
    text = orng.markdown(data)
    line = next(ln for ln in text.splitlines() if ln.startswith("| reeling factors, fixed β |"))
    assert "optimiser failure" in line and "−5.3" not in line and line.rstrip().endswith("| – |")


def test_the_10_m_s_comparisons():
    t = DATA["tracking"]
    rrs = tw.load_preset("rrs")
    assert tw.run(rrs, record=False).average_power() == pytest.approx(t["fixed"]["power_W"], rel=REL)
    track = rrs.with_updates(orng.TRACKING)
    assert tw.run(track, record=False).average_power() == pytest.approx(t["tracking"]["power_W"], rel=REL)
    for key, sc in (("fixed_opt", rrs), ("tracking_opt", track)):
        assert t[key]["feasible"]
        p = tw.run(sc.with_updates(t[key]["parameters"]), record=False).average_power()
        assert p == pytest.approx(t[key]["power_W"], rel=REL)
        assert p >= t["fixed" if key == "fixed_opt" else "tracking"]["power_W"]  # never below its start
    real = tw.run(tw.load_preset("rrs-realistic-tuned"), record=False)
    assert real.average_power("electrical") == pytest.approx(t["realistic_fixed"]["power_W"], rel=REL)


@pytest.mark.parametrize("k", range(4))
def test_two_seeds_of_each_turbulence_row(k):
    row = DATA["turbulence"][k]
    sc = tw.load_preset("rrs") if row["id"] == "fixed" else tw.load_preset("rrs").with_updates(orng.TRACKING)
    res = tw.robustness(sc, turbulence_intensity=row["turbulence_intensity"], seeds=2)
    assert res.steady_power_W == pytest.approx(row["steady_W"], rel=REL)
    for seed, p in orng.seed_powers(res).items():
        stored = row["seed_powers_W"][seed]
        assert (p is None) == (stored is None)
        if p is not None:
            assert p == pytest.approx(stored, rel=REL)
    done = [p for p in row["seed_powers_W"].values() if p is not None]
    assert len(row["seed_powers_W"]) == row["seeds"]
    assert len(done) / row["seeds"] == pytest.approx(row["completed_fraction"])
    assert sum(done) / len(done) == pytest.approx(row["mean_W"], rel=1e-12)
    assert math.isclose(row["mean_over_steady"], row["mean_W"] / row["steady_W"], rel_tol=1e-12)
