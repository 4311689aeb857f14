"""Solving the periodic problem: a known answer, periodicity and bounds of every solution, the collocation against an
independent integration, warm starts, determinism, and named verdicts for problems that cannot be solved.

Small N keeps the solves short; every assertion holds at any N (the known answer's tolerances come from the
polar's deviation and the simulator's tolerance, not from N).
"""

import json
import math

import numpy as np
import pytest
from conftest import require_ocp

import tetherwing as tw
from tetherwing.errors import InputError

BOUNDS = dict(reel_speed_max_m_s=12.0, length_min_m=50.0, length_max_m=400.0)
WINCH = {"winch.inertia_kg_m2": 1.1737, "winch.max_torque_N_m": 60.0, "winch.max_speed_m_s": 12.0,
         "winch.max_power_W": 4500.0, "winch.speed_time_constant_s": 0.25, "winch.max_acceleration_m_s2": 20.0,
         "winch.generator_efficiency": 0.9, "winch.motor_efficiency": 0.85, "winch.viscous_friction_N_s_m": 4.59,
         "winch.coulomb_friction_N": 18.3}


@pytest.fixture(scope="module")
def ocp():
    require_ocp()
    from tetherwing.ocp import solve

    return solve


@pytest.fixture(scope="module")
def rrs():
    sc = tw.load_preset("rrs")
    return sc, tw.run(sc)


@pytest.fixture(scope="module")
def rrs_free(ocp, rrs):
    from tetherwing.ocp.settings import OcpSettings

    sc, thesis = rrs
    return ocp.solve_periodic(sc, OcpSettings(intervals=40, starts=1, tension_min_N="free", **BOUNDS), thesis=thesis)


def check_solution(result, tol=1e-6):
    """Every state periodic (mirrored for the half period) and every bound met at every point, to IPOPT's tolerance:
    at each interval's start with its control, and at its collocation points (the last one its end) with its control.
    """
    problem = result.problem
    form, trans, b = problem.form, problem.trans, problem.bounds
    assert result.best is not None and result.best_start.verdict == "optimal"
    assert result.best_start.max_violation < tol
    grid = result.grid()
    x0, x_end = grid.x[:, 0], grid.x[:, -1]
    for k, mirror in form.periodic_states():
        sign = mirror if trans.half else 1.0
        scale = form.states[k].scale
        assert abs(x_end[k] - sign * x0[k]) <= tol * scale, form.states[k].name
    assert grid.x[0, 0] == trans.theta0
    rel = 1e-7  # IPOPT relaxes bounds by bound_relax_factor = 1e-8 (of the scaled variable)
    for out in (trans.outputs(grid), trans.collocation_outputs(grid)):
        if not problem.phys.boom:
            assert np.all(out["length"] >= b.length_min_m * (1 - rel))
            assert np.all(out["length"] <= b.length_max_m * (1 + rel))
            assert np.all(np.abs(out["reel_speed"]) <= b.reel_speed_max_m_s * (1 + rel))
            force = 3.0 * problem.power_scale_W / problem.phys.wind_speed_m_s
            if math.isfinite(b.tension_min_N):
                assert np.min(out["tension"]) >= b.tension_min_N - tol * force
                if "tension_wing" in out:  # a massive line: both ends, so the least tension along it
                    assert np.min(out["tension_wing"]) >= b.tension_min_N - tol * force
            if math.isfinite(b.reel_accel_max_m_s2):
                assert np.all(np.abs(out["reel_accel"]) <= b.reel_accel_max_m_s2 * (1 + tol))
            if math.isfinite(b.force_limit_N):
                assert np.all(np.abs(out["machine_force"]) <= b.force_limit_N * (1 + tol))
            if math.isfinite(b.power_limit_W):
                assert np.all(np.abs(out["shaft_power"]) <= b.power_limit_W * (1 + tol))
        assert np.all(np.abs(out["alpha"]) <= b.alpha_max_rad * (1 + tol))
        if "beta_rate" in out:
            assert np.all(np.abs(out["beta_rate"]) <= b.beta_rate_max_rad_s * (1 + rel))
    return trans.outputs(grid)


def test_tension_free_optimum_is_periodic_bounded_and_placed(rrs_free, rrs):
    from tetherwing.ocp.solution import crosswind_bound_W

    out = check_solution(rrs_free)
    p = rrs_free.average_power_W
    # no periodic motion of the ideal model beats the pointwise crosswind bound; the schedule is beaten
    assert p < crosswind_bound_W(rrs_free)
    assert p > rrs[1].average_power_W
    # the optimum uses its freedom: it reels at the speed bound somewhere
    assert np.max(np.abs(out["reel_speed"])) == pytest.approx(BOUNDS["reel_speed_max_m_s"], rel=1e-6)


def test_collocation_agrees_with_an_independent_integration(rrs_free):
    """The optimal controls integrated over each interval from its start (scipy DOP853, tight tolerances) on the same
    model land on the collocation's end state: the transcription is right, not just feasible. The local errors are
    tiny where the spline polar is smooth and largest across its nodes (its third derivative jumps there)."""
    from scipy.integrate import solve_ivp

    problem = rrs_free.problem
    form, trans = problem.form, problem.trans
    grid = rrs_free.grid()
    h = grid.horizon_s / trans.N
    floor = 1e-3 * np.abs(grid.x).max(axis=1)
    errors = []
    for k in range(trans.N):
        u = grid.u[:, k]

        def rhs(t, y, u=u):
            return np.array(form.f(y, u, np.zeros(0), grid.p)).ravel()

        y = solve_ivp(rhs, (0.0, h), grid.x[:, k * trans.d], method="DOP853", rtol=1e-11, atol=1e-11).y[:, -1]
        ref = grid.x[:, (k + 1) * trans.d]
        errors.append(np.max(np.abs(y - ref) / np.maximum(np.abs(ref), floor)))
    assert np.max(errors) < 5e-3 and np.median(errors) < 1e-5


def test_deterministic(ocp, rrs, rrs_free):
    from tetherwing.ocp.settings import OcpSettings

    sc, thesis = rrs
    again = ocp.solve_periodic(sc, OcpSettings(intervals=40, starts=1, tension_min_N="free", **BOUNDS), thesis=thesis)
    assert np.array_equal(again.best_start.w, rrs_free.best_start.w)


def test_warm_start_from_the_written_solution(ocp, rrs, rrs_free):
    from tetherwing.ocp.settings import OcpSettings
    from tetherwing.ocp.solution import to_json

    data = json.loads(to_json(rrs_free))
    sc, thesis = rrs
    warm = ocp.solve_periodic(sc, OcpSettings(intervals=40, starts=1, tension_min_N="free", **BOUNDS),
                              init=(data, "test"), thesis=thesis)
    first = warm.starts[0]
    assert first.label == "previous solution" and first.verdict == "optimal"
    assert first.iterations < rrs_free.best_start.iterations
    assert warm.average_power_W == pytest.approx(rrs_free.average_power_W, rel=1e-7)
    assert warm.period_s == pytest.approx(rrs_free.period_s, rel=1e-7)


def test_tension_bound_holds_at_points_and_interval_starts(ocp, rrs):
    from tetherwing.ocp.settings import OcpSettings

    sc, thesis = rrs
    res = ocp.solve_periodic(sc, OcpSettings(intervals=30, starts=1, tension_min_N=0.0, reel_accel_max_m_s2=10.0,
                                             **BOUNDS), thesis=thesis)
    out = check_solution(res)
    assert np.min(out["tension"]) > -1e-3  # [N]: the note's -2.8 N between interval starts does not slip through
    # the bound binds: somewhere the tether is (nearly) slack
    assert np.min(out["tension"]) < 1.0


def test_winch_problem_is_electrical_and_within_the_machine(ocp):
    from tetherwing.ocp.settings import OcpSettings
    from tetherwing.ocp.solution import to_data

    sc = tw.load_preset("rrs").with_updates(WINCH)
    res = ocp.solve_periodic(sc, OcpSettings(intervals=20, starts=1, tension_min_N="free", length_min_m=50.0,
                                             length_max_m=400.0))
    problem = res.problem
    assert problem.form.electrical and problem.form.reel == "command"
    check_solution(res)
    # the generated part of the shaft power sits at max(P, 0): the NLP's electrical energy is the simulator's
    grid = res.grid()
    trans = problem.trans
    out = trans.collocation_outputs(grid)
    np.testing.assert_allclose(grid.z[0], np.maximum(out["shaft_power"], 0.0), atol=1e-6 * problem.power_scale_W)
    weights = np.tile(trans.col.B[1:], trans.N) / trans.N  # Radau quadrature over the horizon, per unit time
    exact = float(weights @ out["electrical_power"])
    assert res.average_power_W == pytest.approx(exact, rel=1e-5)
    # the losses cost: the electrical average is below the mechanical one
    assert res.average_power_W < to_data(res)["average_mechanical_power_W"]


def test_realistic_sized_system(ocp):
    """rrs-realistic-tuned with every effect: periodic, within every bound (the least tension along the massive line
    >= 0 at both ends, the winch's limits, the actuator's rate), the electrical objective exact at the optimum; the
    slack constraint binds, and the placing runs the scenario's schedule (already within what the simulator
    imposes) and alpha-tracking."""
    from tetherwing.ocp.settings import OcpSettings

    res = ocp.solve_periodic(tw.load_preset("rrs-realistic-tuned"), OcpSettings(intervals=30, starts=1))
    problem = res.problem
    b = problem.bounds
    assert problem.form.electrical and problem.form.reel == "command"
    assert b.sources["reel_accel_max_m_s2"] == "winch" and b.sources["beta_rate_max_rad_s"] == "actuator"
    assert [c.name for c in problem.form.path_constraints][:2] == ["tension", "tension_wing"]
    out = check_solution(res)
    assert np.min(out["least_tension"]) < 0.5  # [N]: the tether would go slack without the bound
    trans = problem.trans
    col = trans.collocation_outputs(res.grid())
    weights = np.tile(trans.col.B[1:], trans.N) / trans.N
    assert res.average_power_W == pytest.approx(float(weights @ col["electrical_power"]), rel=1e-5)
    labels = [r.label for r in res.comparisons]
    assert labels[0] == "scenario's schedule, as given" and res.comparisons[0].bounded
    assert any(x.startswith("alpha-tracking") for x in labels) and any(x.startswith("thesis schedule") for x in labels)


def test_boom_known_answer_one_beta_per_stroke(ocp, tmp_path):
    """The rigid boom with its generator constant, one constant beta per stroke: the OCP's optimal beta and power
    are the peak of a scan of fixed-beta simulations (a smooth analytic polar, tabulated every 0.25 deg, so that
    the simulator's linear table and the NLP's spline agree to 1e-5)."""
    from tetherwing.ocp.settings import OcpSettings

    a = np.arange(0.0, 360.0001, 0.25)
    r = np.radians(a)
    cl, cd = 1.1 * np.sin(2 * r), 0.02 + 1.8 * np.sin(r) ** 2
    cl[-1], cd[-1] = cl[0], cd[0]
    path = tmp_path / "smooth_polar.csv"
    path.write_text("alpha_deg,cl,cd\n" + "".join(f"{x:.2f},{y:.15f},{z:.15f}\n" for x, y, z in zip(a, cl, cd)))
    sc = tw.load_preset("boom-fixed").with_updates({"polar.table": str(path)})
    res = ocp.solve_periodic(sc, OcpSettings(beta_control="stroke", alpha_max_rad=math.radians(179.0), intervals=30,
                                             starts=1))
    check_solution(res)
    beta_opt = math.degrees(res.grid().p[0])
    betas = np.arange(52.5, 55.51, 0.5)
    powers = [tw.run(sc.with_updates({"bridle.beta_deg": float(b)}), record=False).average_power_W for b in betas]
    c2, c1, c0 = np.polyfit(betas, powers, 2)
    beta_peak = -c1 / (2 * c2)
    p_peak = c0 - c1 * c1 / (4 * c2)
    assert beta_opt == pytest.approx(beta_peak, abs=0.05)
    assert res.average_power_W == pytest.approx(p_peak, rel=2e-5)
    assert res.average_power_W >= max(powers) * (1 - 1e-5)
    # its period is the simulated cycle's at that beta
    sim = tw.run(sc.with_updates({"bridle.beta_deg": beta_opt}), record=False)
    assert res.period_s == pytest.approx(sim.segments[-1].duration_s, rel=1e-4)


def test_boom_with_a_bridle_state(ocp):
    from tetherwing.ocp.settings import OcpSettings

    sc = tw.load_preset("boom-fixed")
    res = ocp.solve_periodic(sc, OcpSettings(intervals=40, starts=1))
    check_solution(res)
    from tetherwing.ocp.solution import crosswind_bound_W

    assert 0.0 < res.average_power_W < crosswind_bound_W(res)


def test_alpha_as_the_control(ocp, rrs):
    from tetherwing.ocp.settings import OcpSettings

    sc, thesis = rrs
    res = ocp.solve_periodic(sc, OcpSettings(intervals=40, starts=1, beta_control="alpha", tension_min_N="free",
                                             **BOUNDS), thesis=thesis)
    check_solution(res)
    assert np.max(np.abs(res.grid().u[0])) <= res.problem.bounds.alpha_max_rad * (1 + 1e-12)


def test_infeasible_tension_bound_is_a_verdict(ocp, rrs):
    from tetherwing.ocp.settings import OcpSettings

    sc, thesis = rrs
    # 10 kN at all times: several times the largest aerodynamic force the wing can make under these bounds
    res = ocp.solve_periodic(sc, OcpSettings(intervals=30, starts=1, tension_min_N=1e4, reel_accel_max_m_s2=10.0),
                             thesis=thesis)
    assert res.best is None and res.verdict == "infeasible"
    assert res.starts[0].verdict == "infeasible"


def test_iteration_limit_is_a_verdict(ocp, rrs):
    from tetherwing.ocp.settings import OcpSettings

    sc, thesis = rrs
    res = ocp.solve_periodic(sc, OcpSettings(intervals=20, starts=2, max_iterations=2, tension_min_N="free",
                                             **BOUNDS), thesis=thesis)
    assert res.best is None and res.verdict == "max_iterations"
    assert [s.verdict for s in res.starts] == ["max_iterations", "max_iterations"]


@pytest.mark.parametrize("settings, words", [
    (dict(length_min_m=300.0, length_max_m=100.0), "length_min"),
    (dict(tension_min_N=500.0, tension_max_N=100.0), "tension_min"),
    (dict(intervals=2), "intervals"),
    (dict(horizon="full", beta_control="stroke"), "stroke"),
    (dict(alpha_max_rad=4.0), "alpha_max"),
    (dict(reel_speed_max_m_s=-1.0), "reel_speed_max"),
])
def test_contradictory_or_out_of_range_settings_are_one_line(ocp, rrs, settings, words):
    from tetherwing.ocp.settings import OcpSettings

    sc, thesis = rrs
    with pytest.raises(InputError) as exc:
        ocp.solve_periodic(sc, OcpSettings(**settings), thesis=thesis)
    assert "\n" not in str(exc.value) and words in str(exc.value)


def test_length_bound_below_the_run_is_one_line(ocp, rrs):
    """A lower length bound above the default upper one (the run's longest length) contradicts after resolution."""
    from tetherwing.ocp.settings import OcpSettings

    sc, thesis = rrs
    with pytest.raises(InputError) as exc:
        ocp.solve_periodic(sc, OcpSettings(length_min_m=5000.0), thesis=thesis)
    assert "\n" not in str(exc.value) and "length_min" in str(exc.value)


def test_full_period_from_the_unfolded_half_period(ocp):
    """The full period: every state periodic (no mirror), and the half-period optimum unfolded is a start of it."""
    from tetherwing.ocp.settings import OcpSettings

    res = ocp.solve_periodic(tw.load_preset("boom-fixed"), OcpSettings(horizon="full", intervals=40, starts=2))
    assert [s.label for s in res.starts] == ["guess", "the half-period optimum, unfolded"]
    assert res.starts[1].verdict == "optimal" and res.starts[1].solves == 2
    check_solution(res)


@pytest.mark.parametrize("settings, reel", [
    (dict(tension_min_N="free"), "speed"),
    (dict(tension_min_N=0.0, reel_accel_max_m_s2=10.0), "acceleration"),
    (dict(tension_min_N="free", reel_accel_max_m_s2=5.0), "acceleration"),
    (dict(tension_min_N="free", reel_control="acceleration"), "acceleration"),
])
def test_reel_control_auto(ocp, rrs, settings, reel):
    """l' is a state (l'' the control) where the tension is bounded below or l'' is: a jump of l' would be an
    impulse of tension the bound cannot see."""
    from tetherwing.ocp.settings import OcpSettings

    sc, thesis = rrs
    problem = ocp.prepare(sc, OcpSettings(intervals=10, **dict(BOUNDS, **settings)), thesis=thesis)
    assert problem.form.reel == reel
    names = [v.name for v in problem.form.states]
    assert ("reel_speed" in names) == (reel == "acceleration")


@pytest.mark.parametrize("settings, words", [
    (dict(tension_min_N=0.0), "reel_accel_max: required where the tension is bounded below"),
    (dict(tension_min_N=50.0), "reel_accel_max: required where the tension is bounded below"),
    (dict(tension_min_N=0.0, reel_control="speed", reel_accel_max_m_s2=10.0), "reel_control speed"),
    (dict(tension_min_N="free", reel_control="speed", reel_accel_max_m_s2=10.0), "has no l'' to bound"),
])
def test_tension_bound_needs_a_reel_acceleration_bound(ocp, rrs, settings, words):
    """With T >= T_min and l'' free the problem has no optimum (l' chatters, the power rises with N): one line naming
    the option, before any solve; the speed model cannot take either bound."""
    from tetherwing.ocp.settings import OcpSettings

    sc, thesis = rrs
    with pytest.raises(InputError) as exc:
        ocp.prepare(sc, OcpSettings(intervals=10, **dict(BOUNDS, **settings)), thesis=thesis)
    assert "\n" not in str(exc.value) and words in str(exc.value)


def test_winch_acceleration_limit_bounds_the_reel_with_a_tension_bound(ocp):
    """The scenario's winch gives the acceleration limit: T >= 0 needs no option, and the bound says where it comes
    from; a speed loop without a limit bounds l'' by its own dynamics."""
    from tetherwing.ocp.settings import OcpSettings

    sc = tw.load_preset("rrs").with_updates(WINCH)
    problem = ocp.prepare(sc, OcpSettings(intervals=10, length_min_m=50.0, length_max_m=400.0))
    assert problem.bounds.reel_accel_max_m_s2 == 20.0 and problem.bounds.sources["reel_accel_max_m_s2"] == "winch"
    assert problem.form.reel == "command"
    loop = sc.with_updates({"winch.max_acceleration_m_s2": None})
    problem = ocp.prepare(loop, OcpSettings(intervals=10, length_min_m=50.0, length_max_m=400.0))
    assert math.isinf(problem.bounds.reel_accel_max_m_s2)
    assert problem.bounds.sources["reel_accel_max_m_s2"].startswith("speed loop")
