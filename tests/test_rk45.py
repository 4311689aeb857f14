"""RK45 in the compiled engine (``engines.compiled.rk45``), against its sources and against scipy's RK45.

Truth, in turn: the tableau's order conditions in exact arithmetic (Dormand and Prince's 5(4) pair, Shampine's
4th-order dense output: analytic facts of the method, independent of any code); scipy's floats of the same
tableau and scipy's dense output (``RkDenseOutput``) on random stages; and the scipy engine, which runs scipy's own
``RK45``, on the thesis's presets, both engines against the tight DOP853 reference.
"""

from fractions import Fraction as Fr

import numpy as np
import pytest

import tetherwing as tw
from tetherwing.engines import SolverOptions, build_plan, get_engine
from tetherwing.engines import rk45_tableau as tab
from tetherwing.engines.methods import METHODS
from tetherwing.errors import InputError

# the FSAL row: the 7th stage is the new state, c = 1, its weights B
C7 = tab.C_EXACT + (Fr(1),)
A7 = tab.A_EXACT + (tab.B_EXACT,)


def _a(i, j):
    row = A7[i]
    return row[j] if j < len(row) else Fr(0)


def _Av(v):
    return [sum((_a(i, j) * v[j] for j in range(len(C7))), Fr(0)) for i in range(len(C7))]


def _dot(b, v):
    return sum((bi * vi for bi, vi in zip(b, v)), Fr(0))


def _conditions(b):
    """(sum over the stages, its value for a method of order 5) for the 17 rooted trees up to order 5."""
    c = list(C7)
    c2, c3, c4 = ([x ** k for x in c] for k in (2, 3, 4))
    ac, ac2, ac3 = _Av(c), _Av(c2), _Av(c3)
    aac, aac2 = _Av(ac), _Av(ac2)
    aaac = _Av(aac)
    cac = [x * y for x, y in zip(c, ac)]
    return [
        (_dot(b, [Fr(1)] * len(c)), Fr(1)),
        (_dot(b, c), Fr(1, 2)),
        (_dot(b, c2), Fr(1, 3)), (_dot(b, ac), Fr(1, 6)),
        (_dot(b, c3), Fr(1, 4)), (_dot(b, cac), Fr(1, 8)), (_dot(b, ac2), Fr(1, 12)), (_dot(b, aac), Fr(1, 24)),
        (_dot(b, c4), Fr(1, 5)), (_dot(b, [x * y for x, y in zip(c2, ac)]), Fr(1, 10)),
        (_dot(b, [x * y for x, y in zip(c, ac2)]), Fr(1, 15)), (_dot(b, [x * y for x, y in zip(c, aac)]), Fr(1, 30)),
        (_dot(b, [x * x for x in ac]), Fr(1, 20)), (_dot(b, ac3), Fr(1, 20)), (_dot(b, _Av(cac)), Fr(1, 40)),
        (_dot(b, aac2), Fr(1, 60)), (_dot(b, aaac), Fr(1, 120)),
    ]


ORDER_OF_TREE = [1, 2, 3, 3, 4, 4, 4, 4] + [5] * 9


def test_rows_sum_to_the_nodes():
    for i, row in enumerate(A7):
        assert sum(row, Fr(0)) == C7[i]


def test_the_step_is_of_order_5_and_not_6():
    b = list(tab.B_EXACT) + [Fr(0)]
    for (got, want), order in zip(_conditions(b), ORDER_OF_TREE):
        assert got == want, order
    c = list(C7)
    assert _dot(b, [x ** 5 for x in c]) != Fr(1, 6)  # the bushy tree of order 6 fails: the order is 5


def test_the_error_estimate_is_the_difference_to_an_order_4_solution():
    b5 = list(tab.B_EXACT) + [Fr(0)]
    b4 = [x - e for x, e in zip(b5, tab.E_EXACT)]
    results = _conditions(b4)
    for (got, want), order in zip(results, ORDER_OF_TREE):
        if order <= 4:
            assert got == want, order
    assert any(got != want for (got, want), order in zip(results, ORDER_OF_TREE) if order == 5)


def test_the_dense_output_is_of_order_4_at_every_fraction_and_ends_on_the_step():
    # b(x) = sum_k P[:, k] x^(k+1); each condition is a polynomial identity in x: sum b(x) phi = x^order / gamma
    for x in (Fr(1, 7), Fr(1, 2), Fr(5, 6), Fr(1)):
        b = [sum((p * x ** (k + 1) for k, p in enumerate(row)), Fr(0)) for row in tab.P_EXACT]
        for (got, want), order in zip(_conditions(b), ORDER_OF_TREE):
            if order <= 4:
                assert got == want * x ** order, (x, order)
    ends = [sum(row, Fr(0)) for row in tab.P_EXACT]
    assert ends == list(tab.B_EXACT) + [Fr(0)]


def test_the_floats_are_scipys():
    from scipy.integrate._ivp.rk import RK45

    for name in ("C", "A", "B", "E", "P"):
        assert np.array_equal(getattr(tab, name), getattr(RK45, name)), name
    assert (RK45.order, RK45.error_estimator_order, RK45.n_stages) == \
        (METHODS["RK45"].order, METHODS["RK45"].estimator_order, tab.N_STAGES)


def test_the_dense_output_is_scipys_on_random_stages():
    from scipy.integrate._ivp.rk import RkDenseOutput

    from tetherwing.engines.compiled.dop853 import dense_eval
    from tetherwing.engines.compiled.rk45 import rk45_dense
    from tetherwing.engines.compiled.work import allocate

    rng = np.random.default_rng(5)
    n, h, t0 = 5, 0.37, 2.0
    for _ in range(20):
        work = allocate(n, 3)
        y = rng.normal(size=n)
        work.K[:7] = rng.normal(size=(7, n))
        work.y1[:] = y + h * (tab.B @ work.K[:6])
        rk45_dense(None, t0, h, y, None, None, -1, work)
        scipy_dense = RkDenseOutput(t0, t0 + h, y, work.K[:7].T @ tab.P)
        out = np.empty(n)
        for x in (0.0, 1e-9, 0.25, 0.5, 0.9, 1.0):
            dense_eval(x, y, work.F, out)
            assert out == pytest.approx(scipy_dense(t0 + x * h), rel=1e-13, abs=1e-13)


def _plan(preset, method, tol, updates=None):
    built = tw.load_preset(preset).with_updates(updates or {}).build()
    return built, build_plan(built.system, built.schedule, built.initial,
                             SolverOptions(method=method, rtol=tol, atol=tol, split_kinks=built.solver.split_kinks))


def _power(built, out):
    seg = [s for s in built.schedule.segments if np.all(out.outcome[s.first:s.last + 1] == 0)][-1]
    return float(np.sum(out.energy[seg.first:seg.last + 1]) / (out.t_end[seg.last] - out.t_start[seg.first]))


CASES = [("rrs", {"sets": 1}), ("clrs-tuned", {}), ("boom-fixed", {"cycles": 2}), ("boom-variable", {"cycles": 2})]


@pytest.mark.parametrize("preset,updates", CASES)
def test_both_engines_rk45_meet_the_reference(preset, updates):
    built, tight = _plan(preset, "DOP853", 1e-12, updates)
    ref_out = get_engine("scipy").run(tight, record=False)
    ref = _power(built, ref_out)
    _, plan = _plan(preset, "RK45", 1e-9, updates)
    fast = get_engine("compiled").run(plan, record=False)
    slow = get_engine("scipy").run(plan, record=False)
    assert np.array_equal(fast.outcome, slow.outcome) and np.all(fast.outcome == 0)
    # measured at rtol 1e-9 (compiled, scipy): |dP/P| at most 2.6e-8, 7.7e-8 and the phases' end times within
    # 3.5e-8, 1.5e-7 of their own (clrs-tuned); the table law, whose right-hand side is only continuous in each
    # cell, 5.4e-7, 3.6e-7 and 5.4e-7, 9.8e-7 (compiled DOP853 at 1e-9 there: 5.9e-7 and 1.6e-7)
    table_law = preset == "boom-variable"
    dp, dt = (2e-6, 3e-6) if table_law else (2e-7, 5e-7)
    for out in (fast, slow):
        assert abs(_power(built, out) / ref - 1) < dp
        assert np.max(np.abs(out.t_end / ref_out.t_end - 1)) < dt


@pytest.mark.parametrize("preset", ["rrs", "boom-fixed", "rrs-realistic-tuned"])
def test_one_step_and_the_first_step_size_are_scipys(preset):
    """The compiled step, its error norm and its first step size against scipy's own functions, on the plan's
    right-hand side at its start (a state of 4 slots for the thesis's models, every one controlled; with the effects
    on more, some of them bookkeeping outside the norm)."""
    from scipy.integrate._ivp.common import select_initial_step
    from scipy.integrate._ivp.rk import RK45, rk_step

    from tetherwing.engines.compiled.rk45 import rk45_step
    from tetherwing.engines.compiled.stepper import first_step, step_exponent
    from tetherwing.engines.compiled.work import allocate
    from numba import njit

    from tetherwing.engines.scipy_engine import _first_step
    from tetherwing.physics import controlled_states, rhs_at

    built, plan = _plan(preset, "RK45", 1e-8)
    model, phase, y0, run = plan.model, plan.phase(0), plan.y0.astype(float), plan.run
    n = y0.size
    work = allocate(n, plan.n_aux)

    def fun(t, y):
        f = np.empty(n)
        rhs_at(t, np.ascontiguousarray(y, dtype=float), model, phase, np.int64(-1), f, np.empty(plan.n_aux))
        return f

    n_ctrl = int(controlled_states(y0, model, run.n_controlled, run.n_controlled_taut))
    f0 = fun(0.0, y0)
    @njit
    def first(o, t, y, f, m, p, piece, span, n, w):  # the stepper's functions are compiled code only
        return first_step(o, t, y, f, m, p, piece, span, n, w)

    @njit
    def exponent(o):
        return step_exponent(o)

    h_compiled = first(run, 0.0, y0, f0, model, phase, np.int64(-1), 1e3, n_ctrl, work)
    # the scipy engine's, over the controlled states; scipy's own where every state is controlled
    h_scipy = _first_step(fun, 0.0, y0, 1e3, RK45, run.rtol, run.atol, n_ctrl) or \
        select_initial_step(fun, 0.0, y0, 1e3, np.inf, f0, 1.0, RK45.error_estimator_order, run.rtol, run.atol)
    assert h_compiled == pytest.approx(h_scipy, rel=1e-12)
    assert exponent(run) == -1.0 / (RK45.error_estimator_order + 1)
    assert type(run).__name__ == "RunOptionsRK45"  # the record's class chooses the pair at compile time
    for h in (h_scipy, 10 * h_scipy):
        err = rk45_step(run, 0.0, y0, f0, h, model, phase, np.int64(-1), run.rtol, run.atol, n_ctrl, work)
        K = np.empty((RK45.n_stages + 1, n))
        y_new, f_new = rk_step(fun, 0.0, y0, f0, h, RK45.A, RK45.B, RK45.C, K)
        scale = run.atol + np.maximum(np.abs(y0), np.abs(y_new)) * run.rtol
        norm = np.linalg.norm((K.T @ RK45.E * h / scale)[:n_ctrl]) / np.sqrt(n_ctrl)
        assert work.y1 == pytest.approx(y_new, rel=1e-14, abs=1e-14)
        assert work.f1 == pytest.approx(f_new, rel=1e-12, abs=1e-12)
        assert err == pytest.approx(norm, rel=1e-8)


def test_the_readme_s_account_of_the_pairs_is_the_registry_s():
    """README ("Engines, accuracy and speed"): an RK45 step costs half DOP853's evaluations, its dense output none
    where DOP853's needs extra stages."""
    rk, dop = METHODS["RK45"], METHODS["DOP853"]
    assert 2 * rk.step_evaluations == dop.step_evaluations
    assert rk.dense_evaluations == 0 < dop.dense_evaluations


def test_every_registered_pair_is_scipys_and_compiled():
    import scipy.integrate

    from tetherwing.engines.compiled.stepper import COMPILED

    for name, method in METHODS.items():
        cls = getattr(scipy.integrate, name)
        assert (cls.order, cls.error_estimator_order) == (method.order, method.estimator_order), name
        assert method.code in COMPILED, name
    assert len({m.code for m in METHODS.values()}) == len(METHODS)
    # a recorded step's samples are nodes enough to give back each pair's dense output (tetherwing.sampling)
    from tetherwing.sampling import DENSE_POINTS
    assert DENSE_POINTS + 1 >= max(m.dense_degree for m in METHODS.values())


def test_rk45_takes_fewer_evaluations_than_dop853_at_a_loose_tolerance():
    built, rk = _plan("rrs", "RK45", 1e-7, {"sets": 1})
    _, dop = _plan("rrs", "DOP853", 1e-7, {"sets": 1})
    a = get_engine("compiled").run(rk, record=False)
    b = get_engine("compiled").run(dop, record=False)
    assert a.n_rhs.sum() < 0.8 * b.n_rhs.sum()


def test_every_method_runs_on_both_engines_with_a_recorded_series():
    sc = tw.load_preset("half-cycle")
    for name in METHODS:
        runs = [tw.run(sc.with_updates({"solver.method": name, "rtol": 1e-9, "atol": 1e-9}), engine=e)
                for e in ("compiled", "scipy")]
        assert all(r.completed for r in runs), name
        assert runs[0].average_power() == pytest.approx(runs[1].average_power(), rel=1e-6), name
        assert runs[0].to_pandas()["theta_deg"].notna().all(), name


def test_an_unknown_method_is_refused_naming_the_key():
    import dataclasses

    built = tw.load_preset("half-cycle").build()
    with pytest.raises(InputError, match=r"^solver\.method: expected one of DOP853, RK45"):
        build_plan(built.system, built.schedule, built.initial, SolverOptions(method="RK23"))
    plan = dataclasses.replace(build_plan(built.system, built.schedule, built.initial, SolverOptions()), method="RK23")
    for engine in ("compiled", "scipy"):  # a plan made by hand
        with pytest.raises(InputError, match=r"^solver\.method: .*DOP853, RK45"):
            get_engine(engine).run(plan, record=False)
