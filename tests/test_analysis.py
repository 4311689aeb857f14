"""Periodic orbits: Newton shooting, Floquet multipliers, stability verdicts against plain simulation.

Truth: a map with a known fixed point and Jacobian; the plain simulation's own convergence.
"""

import numpy as np
import pytest

import tetherwing as tw
from tetherwing.analysis import ReturnMap, analyze, jacobian, newton_fixed_point


def test_newton_on_a_known_map():
    c = np.array([0.4, -1.0])
    a = np.array([[0.5, 0.2], [-0.1, 0.3]])

    def fmap(x):
        d = x - c
        return c + a @ d + 0.2 * np.array([d[0] ** 2, d[0] * d[1]])

    fp = newton_fixed_point(fmap, np.array([1.0, 0.0]), np.ones(2))
    assert fp.converged and np.allclose(fp.x, c, atol=1e-10)
    assert np.allclose(sorted(abs(fp.multipliers)), sorted(abs(np.linalg.eigvals(a))), atol=1e-6)


@pytest.mark.parametrize("preset", ["boom-fixed", "rrs", "clrs-tuned"])
def test_verdict_agrees_with_simulated_convergence(preset):
    a = analyze(tw.load_preset(preset), with_basin=False)
    assert a.verdict == "asymptotically stable"
    assert a.contraction_observed < 1.0
    # the largest multiplier is the contraction a plain simulation shows
    assert a.contraction_observed == pytest.approx(a.spectral_radius, rel=0.1)


@pytest.mark.parametrize("preset", ["boom-fixed", "rrs"])
def test_multipliers_agree_with_other_finite_difference_steps(preset):
    a = analyze(tw.load_preset(preset), with_basin=False)
    rmap = ReturnMap(tw.load_preset(preset))
    x = np.array(a.fixed_point)
    for fd in (1e-5, 1e-7):
        mu = np.linalg.eigvals(jacobian(rmap, x, fd * rmap.scales))
        assert np.max(np.abs(mu)) == pytest.approx(a.spectral_radius, rel=0.05, abs=1e-6)


def test_fixed_point_is_where_the_plain_run_settles():
    a = analyze(tw.load_preset("rrs"), with_basin=False)
    plain = tw.run(tw.load_preset("rrs").with_updates({"sets": 8}), record=False)
    end = plain.phases[-1]
    assert np.radians(end.theta_end_deg) == pytest.approx(a.fixed_point[0], abs=1e-7)
    assert end.theta_dot_end_rad_s == pytest.approx(a.fixed_point[1], abs=1e-8)
    assert a.average_power_W == pytest.approx(plain.average_power_W, rel=1e-6)
    assert a.steady_state_segments is not None and a.steady_state_segments <= 8


def test_not_periodic_cases():
    assert analyze(tw.load_preset("half-cycle")).verdict == "not periodic"
    assert analyze(tw.load_preset("clrs"), with_basin=False).verdict == "not periodic"


def test_basin_is_reported():
    a = analyze(tw.load_preset("rrs"))
    assert a.basin["theta_dot_up_rad_s"] > 0 and a.basin["length_up_m"] > 0
