"""Accuracy of the reference engine: energy bookkeeping, end conditions, convergence, symmetry.

Truth: an independent integration in this file (solve_ivp without the energy
state, then adaptive quadrature of T l' on its dense output), the end values
the phases must land on, and the mirror symmetry of the model.
"""

import math

import numpy as np
import pytest
from scipy.integrate import quad, solve_ivp

import tetherwing as tw
from tetherwing.physics import evaluate
from tetherwing.physics.layout import SYSTEM_TETHER


TIGHT = {"rtol": 1e-12, "atol": 1e-12}


@pytest.mark.slow
def test_energy_state_equals_integral_of_tension_times_reel_speed():
    sc = tw.load_preset("rrs").with_updates({"sets": 1, **TIGHT})
    res = tw.run(sc, record=False)
    built = sc.build()
    system, polar = built.system, built.system.wing.polar
    p = system.parameter_vector()
    y = np.array([math.radians(-55.0), 0.0, 200.0])
    t = 0.0
    for ph, spec in zip(res.phases, built.schedule.phases):
        ldot, beta = spec.reel_speed_m_s, spec.bridle.beta_rad

        def f(_t, s):
            acc = evaluate(SYSTEM_TETHER, s[0], s[1], s[2], ldot, beta, p, polar.alpha_rad, polar.cl, polar.cd)[0]
            return [s[1], acc, ldot]

        sol = solve_ivp(f, (t, ph.t_end_s), y, method="DOP853", rtol=1e-13, atol=1e-13, dense_output=True)

        def power(tt):
            s = sol.sol(tt)
            return evaluate(SYSTEM_TETHER, s[0], s[1], s[2], ldot, beta, p, polar.alpha_rad, polar.cl, polar.cd)[1]

        energy = sum(quad(power, a, b, epsabs=1e-10, epsrel=1e-12, limit=200)[0] for a, b in zip(sol.t[:-1], sol.t[1:]))
        # 2e-8: the engine's own error at rtol 1e-12 measures 2e-9 to 7e-9 on these phases
        assert ph.energy_J == pytest.approx(energy, rel=2e-8, abs=1e-6), ph.name
        # the next phase starts from the engine's own end state, so each phase is checked on its own
        y, t = np.array([math.radians(ph.theta_end_deg), ph.theta_dot_end_rad_s, ph.length_end_m]), ph.t_end_s


def test_end_conditions_located_on_the_dense_output(rrs_one_set):
    targets = {"phase 1 (reel-in)": -45.0, "phase 2 (reel-out)": 55.0, "phase 3 (reel-in)": 45.0,
               "phase 4 (reel-out)": -55.0}
    for ph in rrs_one_set.phases:
        if ph.name in targets:
            assert ph.theta_end_deg == pytest.approx(targets[ph.name], abs=1e-9)
        else:
            assert ph.length_end_m == pytest.approx(200.0, abs=1e-9)


def test_end_times_converge_as_tolerance_tightens():
    sc = tw.load_preset("rrs").with_updates({"sets": 1})
    ref = tw.run(sc.with_updates({"rtol": 1e-13, "atol": 1e-13}), record=False)
    errors = []
    for tol in (1e-6, 1e-8, 1e-10):
        r = tw.run(sc.with_updates({"rtol": tol, "atol": tol}), record=False)
        errors.append(max(abs(a.t_end_s - b.t_end_s) for a, b in zip(r.phases, ref.phases)))
    assert errors[0] > errors[1] > errors[2]
    assert errors[2] < 1e-6


def test_average_power_converges_as_tolerance_tightens():
    sc = tw.load_preset("boom-fixed").with_updates({"cycles": 2})
    ref = tw.run(sc.with_updates({"rtol": 1e-13, "atol": 1e-13}), record=False).average_power_W
    err = [abs(tw.run(sc.with_updates({"rtol": t, "atol": t}), record=False).average_power_W - ref) / ref
           for t in (1e-6, 1e-8, 1e-10)]
    assert all(a > b for a, b in zip(err, err[1:]))
    assert err[-1] < 1e-9


def test_mirror_symmetry():
    """Negating theta and beta mirrors the motion about the wind axis: same energies and times."""
    base = tw.load_preset("rrs").with_updates({"sets": 1, **TIGHT})
    mirror = base.with_updates({"start.theta_deg": 55.0, "theta_switch_deg": 45.0, "theta_end_deg": -55.0,
                                "beta1_deg": -65.0, "beta2_deg": -96.0, "beta3_deg": 65.0, "beta4_deg": 96.0})
    a, b = tw.run(base), tw.run(mirror)
    assert b.completed
    for pa, pb in zip(a.phases, b.phases):
        assert pb.t_end_s == pytest.approx(pa.t_end_s, rel=1e-7)
        assert pb.energy_J == pytest.approx(pa.energy_J, rel=1e-7, abs=1e-6)
        assert pb.theta_end_deg == pytest.approx(-pa.theta_end_deg, abs=1e-7)
        assert pb.theta_dot_end_rad_s == pytest.approx(-pa.theta_dot_end_rad_s, rel=1e-6, abs=1e-10)
    assert b.average_power_W == pytest.approx(a.average_power_W, rel=1e-8)


@pytest.mark.parametrize("preset", ["rrs", "boom-fixed"])
def test_splitting_at_kinks_agrees_with_integrating_across_them(preset):
    sc = tw.load_preset(preset).with_updates({"sets": 1} if preset == "rrs" else {"cycles": 2})
    a = tw.run(sc.with_updates({**TIGHT, "split_kinks": False}), record=False)
    b = tw.run(sc.with_updates({**TIGHT, "split_kinks": True}), record=False)
    assert b.completed and a.completed
    assert b.average_power_W == pytest.approx(a.average_power_W, rel=1e-8)
    for pa, pb in zip(a.phases, b.phases):
        assert pb.t_end_s == pytest.approx(pa.t_end_s, abs=1e-6)
    assert b.solver["steps"] < a.solver["steps"]  # smooth pieces take longer steps


def test_splitting_is_more_accurate_at_equal_tolerance():
    sc = tw.load_preset("rrs").with_updates({"sets": 1})
    ref = tw.run(sc.with_updates({"rtol": 1e-13, "atol": 1e-13}), record=False).average_power_W
    err = {s: abs(tw.run(sc.with_updates({"rtol": 1e-10, "atol": 1e-10, "split_kinks": s}),
                         record=False).average_power_W / ref - 1) for s in (True, False)}
    assert err[True] < err[False] / 10  # measured: 7e-10 against 1e-7


def test_torque_max_phases_are_not_split():
    """The torque-max law parks alpha on a polar node: there are no smooth pieces to split into."""
    sc = tw.load_preset("boom-variable").with_updates({"cycles": 1})
    a = tw.run(sc.with_updates({"split_kinks": False}), record=False)
    b = tw.run(sc.with_updates({"split_kinks": True}), record=False)
    assert a.average_power_W == b.average_power_W and a.solver == b.solver


def test_sampling_does_not_change_the_accurate_metric():
    sc = tw.load_preset("boom-fixed").with_updates({"cycles": 2})
    a = tw.run(sc, record=False).average_power("accurate")
    b = tw.run(sc.with_updates({"thesis_samples": 300}), record=False)
    assert b.average_power("accurate") == a
    assert b.average_power("thesis") != pytest.approx(a, rel=1e-6)
