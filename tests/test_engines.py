"""Cross-engine agreement and accuracy: the compiled engine against the scipy reference.

Truth: scipy's DOP853 (the reference engine) on every preset and on random valid scenarios.
At rtol = atol = 1e-12 both engines: the same verdicts (completed, failure phase and reason),
average power within 1e-9 relative and end-condition times within 5e-8 s (measured: at most
1.3e-10 and 7e-9 s over the presets and 20 random scenarios); the torque-maximising table law,
whose right-hand side is only continuous inside every table cell, within 1e-8 and 2e-6 s
(measured 3.5e-9 and 6.5e-7 s). At the default tolerance (1e-10) against scipy at 1e-13: every
set and cycle within 1e-8 (``scripts/accuracy_sample.py`` for a larger sample), also where
alpha crosses a polar node and comes back inside one step.
"""

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import tetherwing as tw

TIGHT = {"rtol": 1e-12, "atol": 1e-12}


def both(scenario):
    ref = tw.run(scenario.with_updates(TIGHT), engine="scipy", record=False)
    fast = tw.run(scenario.with_updates(TIGHT), engine="compiled", record=False)
    return ref, fast


def assert_agree(ref, fast, dt=5e-8, dp=1e-9):
    assert fast.completed == ref.completed
    assert (fast.failure is None) == (ref.failure is None)
    if ref.failure is not None:
        assert (fast.failure.phase_index, fast.failure.reason, fast.failure.stall) == \
               (ref.failure.phase_index, ref.failure.reason, ref.failure.stall)
    assert len(fast.phases) == len(ref.phases)
    for a, b in zip(fast.phases, ref.phases):
        assert a.outcome == b.outcome
        # where a stroke stalls, theta' crosses 0 (or comes to rest) with theta'' near 0 too, so that
        # instant is ill-conditioned: scipy alone moves it by 3e-5 s from rtol 1e-12 to 1e-13 in a 170 s
        # phase, where the engines differ by 7e-5 s; 1e-6 of the phase's duration (and 1e-5 s) there
        tol = dt if a.outcome == "completed" else max(1e-5, 1e-6 * b.duration_s)
        assert a.t_end_s == pytest.approx(b.t_end_s, abs=tol), a.name
    for metric in ("accurate", "thesis"):
        pa, pb = fast.average_power(metric), ref.average_power(metric)
        assert (pa is None) == (pb is None)
        if pb is not None:
            assert pa == pytest.approx(pb, rel=dp), metric


@pytest.mark.parametrize("preset", ["boom-fixed", "boom-variable", "half-cycle", "clrs", "clrs-tuned", "rrs"])
def test_every_preset_agrees(preset):
    # the thesis's presets; the realistic ones are tests/test_realistic.py's, the vertical one test_vertical_plane.py's
    assert {p for p in tw.preset_names() if "realistic" not in p and "vertical" not in p} == \
        {"boom-fixed", "boom-variable", "half-cycle", "clrs", "clrs-tuned", "rrs"}
    table_law = preset == "boom-variable"
    assert_agree(*both(tw.load_preset(preset)), dt=2e-6 if table_law else 5e-8, dp=1e-8 if table_law else 1e-9)


def test_default_engine_is_compiled():
    assert tw.run(tw.load_preset("half-cycle"), record=False).engine == "compiled"


def test_phase_energies_and_tension_agree():
    ref, fast = both(tw.load_preset("rrs").with_updates({"sets": 1}))
    for a, b in zip(fast.phases, ref.phases):
        assert a.energy_J == pytest.approx(b.energy_J, rel=1e-7, abs=1e-4)
        assert a.energy_thesis_J == pytest.approx(b.energy_thesis_J, rel=1e-7, abs=1e-4)
        assert a.negative_tension_s == pytest.approx(b.negative_tension_s, abs=1e-9)
    # extremes are taken at each engine's own step ends, so they agree only to the sampling
    assert fast.tension.min_N == pytest.approx(ref.tension.min_N, rel=1e-9)
    assert fast.tension.max_N == pytest.approx(ref.tension.max_N, rel=1e-3)


def test_time_series_agree():
    sc = tw.load_preset("boom-fixed").with_updates({"cycles": 1, **TIGHT})
    a = tw.run(sc, engine="compiled").to_pandas()
    b = tw.run(sc, engine="scipy").to_pandas()
    import numpy as np
    for col in ("theta_rad", "theta_dot_rad_s", "energy_J"):
        ib = np.interp(a.t_s, b.t_s, b[col])
        assert np.max(np.abs(a[col] - ib)) <= 1e-4 * max(1.0, np.max(np.abs(b[col])))


@settings(max_examples=12, deadline=None)
@given(beta1=st.floats(40.0, 80.0), beta2=st.floats(85.0, 100.0), reel_in=st.floats(-15.0, -2.0),
       reel_out=st.floats(2.0, 7.0), switch=st.floats(-52.0, -35.0))
def test_random_rrs_scenarios_agree(beta1, beta2, reel_in, reel_out, switch):
    sc = tw.load_preset("rrs").with_updates({"sets": 1, "cycles_per_set": 1, "beta1_deg": beta1,
                                             "beta2_deg": beta2, "beta3_deg": -beta1, "beta4_deg": -beta2,
                                             "reel_speed1_m_s": reel_in, "reel_speed3_m_s": reel_in,
                                             "reel_speed2_m_s": reel_out, "reel_speed4_m_s": reel_out,
                                             "theta_switch_deg": switch})
    assert_agree(*both(sc))


@settings(max_examples=10, deadline=None)
@given(beta=st.floats(45.0, 90.0), k_gen=st.floats(1000.0, 9000.0))
def test_random_boom_scenarios_agree(beta, k_gen):
    sc = tw.load_preset("boom-fixed").with_updates({"cycles": 1, "beta_deg": beta,
                                                    "generator_constant_N_m_s": k_gen})
    assert_agree(*both(sc))


DEFAULT = {"rtol": 1e-10, "atol": 1e-10}
REFERENCE = {"rtol": 1e-13, "atol": 1e-13}


def assert_accurate(scenario):
    """Every set's or cycle's power at the default tolerance within 1e-8 of scipy at 1e-13 (the default engine;
    the scipy engine, whose steps differ, within 1e-7: over 120 random scenarios the compiled engine measured at
    most 9.7e-9, the scipy engine 5.2e-8, where a boom stroke ends with theta' near 0 and the end time is
    sensitive to the state's error)."""
    ref = tw.run(scenario.with_updates(REFERENCE), engine="scipy", record=False)
    for engine, rel in (("compiled", 1e-8), ("scipy", 1e-7)):
        res = tw.run(scenario.with_updates(DEFAULT), engine=engine, record=False)
        assert res.completed == ref.completed, engine
        for a, b in zip(res.segments, ref.segments):
            assert a.completed == b.completed
            if b.completed:
                assert a.average_power_accurate_W == pytest.approx(b.average_power_accurate_W, rel=rel), engine
    return ref


@settings(max_examples=10, deadline=None)
@given(beta1=st.floats(50.0, 80.0), beta2=st.floats(88.0, 98.0), reel_in=st.floats(-22.0, -5.0),
       reel_out=st.floats(3.0, 7.0), end=st.floats(45.0, 58.0), gap=st.floats(3.0, 15.0),
       length=st.floats(150.0, 260.0))
def test_random_rrs_scenarios_are_accurate_at_the_default_tolerance(beta1, beta2, reel_in, reel_out, end, gap,
                                                                   length):
    sc = tw.load_preset("rrs").with_updates({
        "sets": 1, "cycles_per_set": 1, "beta1_deg": beta1, "beta2_deg": beta2, "beta3_deg": None,
        "beta4_deg": None, "reel_speed1_m_s": reel_in, "reel_speed2_m_s": reel_out, "reel_speed3_m_s": None,
        "reel_speed4_m_s": None, "theta_switch_deg": -end + gap, "theta_end_deg": end, "initial_length_m": length,
        "start.theta_deg": -end})
    assert_accurate(sc)


@settings(max_examples=8, deadline=None)
@given(beta=st.floats(40.0, 90.0), k_gen=st.floats(1000.0, 9000.0), end=st.floats(30.0, 80.0))
def test_random_boom_scenarios_are_accurate_at_the_default_tolerance(beta, k_gen, end):
    sc = tw.load_preset("boom-fixed").with_updates({"cycles": 1, "beta_deg": beta, "generator_constant_N_m_s": k_gen,
                                                    "theta_end_deg": end})
    assert_accurate(sc)


# issue 9's example: alpha passes the 8-10 deg nodes in a reel-out phase and comes back inside one step
RECROSSING = {"beta1_deg": 74.072, "beta2_deg": 93.819, "beta3_deg": None, "beta4_deg": None,
              "reel_speed1_m_s": -20.708, "reel_speed2_m_s": 5.173, "reel_speed3_m_s": None, "reel_speed4_m_s": None,
              "theta_switch_deg": -47.552, "theta_end_deg": 53.207, "initial_length_m": 239.755,
              "start.theta_deg": -53.207}


@pytest.mark.slow
def test_a_node_crossed_and_recrossed_inside_a_step_is_not_missed():
    sc = tw.load_preset("rrs").with_updates(RECROSSING)
    ref = assert_accurate(sc)
    # and against a reference that does not split into pieces at all (scipy across the kinks at 1e-13)
    across = tw.run(sc.with_updates({**REFERENCE, "split_kinks": False}), engine="scipy", record=False)
    fast = tw.run(sc, record=False)
    for a, b, c in zip(fast.segments, ref.segments, across.segments):
        assert a.average_power_accurate_W == pytest.approx(b.average_power_accurate_W, rel=1e-8)
        assert a.average_power_accurate_W == pytest.approx(c.average_power_accurate_W, rel=1e-8)
    # before the fix set 3 was 429.493796 W at every tolerance; the reference is 429.492700 W
    assert fast.segments[2].average_power_accurate_W == pytest.approx(429.4927, abs=2e-6)


def test_a_touched_node_adds_no_zero_length_pieces():
    """Where alpha only touches a node, no piece of zero length is taken: the record has no repeated instant."""
    for name, updates in (("rrs", {"sets": 1}), ("rrs", RECROSSING), ("boom-fixed", {"cycles": 2})):
        t = tw.run(tw.load_preset(name).with_updates(updates)).timeseries["t_s"]
        phase = tw.run(tw.load_preset(name).with_updates(updates)).timeseries["phase"]
        same = (t[1:] == t[:-1]) & (phase[1:] == phase[:-1])
        assert not same.any(), f"{name}: {int(same.sum())} repeated instants"


def test_compiled_tableau_is_scipys():
    """The compiled engine's DOP853 coefficients (a shipped data file) equal scipy's, number for number."""
    import numpy as np
    from scipy.integrate._ivp import dop853_coefficients as scipy_tableau

    from tetherwing.engines import dop853_tableau as ours

    for name in ("A", "B", "C", "E3", "E5", "D"):
        assert np.array_equal(getattr(ours, name), getattr(scipy_tableau, name)), name


def test_importing_the_package_leaves_out_the_heavy_libraries():
    """A plain run starts fast: scipy.integrate, pandas and matplotlib are imported where they are used."""
    import subprocess
    import sys

    code = ("import sys, tetherwing.cli.main; "
            "print(','.join(m for m in ('scipy.integrate', 'pandas', 'matplotlib') if m in sys.modules))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == ""
