"""Cross-engine agreement: the compiled engine against the scipy reference.

Truth: scipy's DOP853 at rtol = atol = 1e-12 (the reference engine) on every preset and on
random valid scenarios. Targets: average power within 1e-6 relative, the same verdicts
(completed, failure phase and reason), end-condition times within 1e-6 s.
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


def assert_agree(ref, fast, dt=1e-6, dp=1e-6):
    assert fast.completed == ref.completed
    assert (fast.failure is None) == (ref.failure is None)
    if ref.failure is not None:
        assert (fast.failure.phase_index, fast.failure.reason, fast.failure.stall) == \
               (ref.failure.phase_index, ref.failure.reason, ref.failure.stall)
    assert len(fast.phases) == len(ref.phases)
    for a, b in zip(fast.phases, ref.phases):
        assert a.outcome == b.outcome
        # where a stroke stalls, theta' crosses 0 with theta'' near 0 too, so that instant is
        # ill-conditioned (scipy alone moves it by 3e-5 s from rtol 1e-12 to 1e-13): 1e-3 s there
        tol = dt if a.outcome == "completed" else 1e-3
        assert a.t_end_s == pytest.approx(b.t_end_s, abs=tol), a.name
    for metric in ("accurate", "thesis"):
        pa, pb = fast.average_power(metric), ref.average_power(metric)
        assert (pa is None) == (pb is None)
        if pb is not None:
            assert pa == pytest.approx(pb, rel=dp), metric


@pytest.mark.parametrize("preset", ["boom-fixed", "boom-variable", "half-cycle", "clrs", "rrs"])
def test_every_preset_agrees(preset):
    assert_agree(*both(tw.load_preset(preset)))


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
