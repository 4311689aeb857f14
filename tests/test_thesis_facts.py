"""The thesis's own qualitative facts.

Truth: statements in the thesis text (quoted). The regression values of this implementation
(every preset, compiled engine) are pinned in test_pinned_values.py.
"""


import tetherwing as tw


def boom(beta):
    return tw.run(tw.load_preset("boom-fixed").with_updates({"beta_deg": beta, "cycles": 2}), record=False)


def test_fixed_beta_scan_peaks_near_52_deg():
    """Section 2.3.1: 'A maximum power of 5.8 W was obtained at beta 52 deg' (coarse scan, Fig. 2.5)."""
    powers = {b: boom(b).average_power_W for b in (46, 50, 52, 54, 58, 64, 70)}
    done = {b: p for b, p in powers.items() if p is not None}
    assert 46 not in done  # below 48 deg nothing completes
    best = max(done, key=done.get)
    assert best in (50, 52, 54)
    assert done[52] > done[58] > done[64] > done[70]


def test_variable_beta_beats_fixed_beta():
    """Section 2.4 and chapter 5: the variable bridle system produces more than the fixed one."""
    fixed = tw.run(tw.load_preset("boom-fixed").with_updates({"cycles": 2}), record=False).average_power_W
    var = tw.run(tw.load_preset("boom-variable").with_updates({"cycles": 2}), record=False).average_power_W
    assert var > 1.1 * fixed


def test_rrs_consumes_on_reel_in_and_generates_on_reel_out(rrs_one_set):
    """Section 4.3.1 / Fig. 4.24: power is consumed while reeling in and generated while reeling out."""
    for ph in rrs_one_set.phases:
        if ph.reel_speed_m_s < 0:
            assert ph.energy_J < 0, ph.name
        else:
            assert ph.energy_J > 0, ph.name
    assert rrs_one_set.average_power_W > 0


def test_rrs_settles_into_steady_state():
    """Section 4.3.1: 'the transient properties of the system dies out leading the system to fall into steady state'."""
    res = tw.run(tw.load_preset("rrs"), record=False)
    p = [s.average_power_accurate_W for s in res.segments]
    assert abs(p[2] - p[1]) < 0.05 * abs(p[1] - p[0])


def test_retraction_uses_energy_but_the_thesis_sampling_counts_a_gain(rrs_one_set):
    """Figs. 4.9/4.23 show one large positive power spike at the start of the retraction."""
    retraction = rrs_one_set.phases[12]
    assert retraction.name == "phase 5 (retraction)"
    assert retraction.energy_J < 0 < retraction.energy_thesis_J
    assert rrs_one_set.tension.goes_negative
