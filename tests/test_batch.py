"""The batch path: many runs in stages (every plan, then every compiled run, then every result) give what each run
gives alone.

Truth: issue 22 ("every many-run command uses the batch path and gives the same rows as the per-point path").
``simulation.run_many`` is the one path of ``run_scenario`` (a batch of one), so these tests check that the runs
of a batch do not reach one another (an engine keeps no state between runs; the turbulent series' repeats and the
per-engine stages keep each scenario's own), and that the commands hand it their chunks.
"""

import math

import pytest

import tetherwing as tw
from tetherwing import simulation
from tetherwing.optimize.evaluation import score_problem
from tetherwing.sweep.rows import evaluate_chunk, result_row

RRS = tw.load_preset("rrs")
TURBULENT = {"wind.model": "turbulence", "wind.turbulence_intensity": 0.1, "wind.duration_s": 60.0}


def _same(a, b):
    """Rows equal value for value, NaN equal to NaN (a row's floats are the run's, bit for bit)."""
    assert a.keys() == b.keys()
    for k in a:
        x, y = a[k], b[k]
        if isinstance(x, float) and math.isnan(x):
            assert isinstance(y, float) and math.isnan(y), k
        elif isinstance(x, list):
            assert len(x) == len(y) and all((u == v) or (math.isnan(u) and math.isnan(v)) for u, v in zip(x, y)), k
        else:
            assert x == y, k


def _mixed():
    """Scenarios of different systems, schedules, engines and outcomes, and one whose turbulent series is repeated."""
    return [
        RRS.with_updates({"beta1_deg": 61.0}),
        tw.load_preset("half-cycle"),
        RRS.with_updates(TURBULENT),  # a 60 s series under a longer run: repeated, the run made again
        tw.load_preset("boom-fixed"),
        RRS.with_updates({"beta1_deg": 30.0}),  # does not complete
        tw.load_preset("half-cycle").with_updates({"solver.engine": "scipy"}),
        RRS.with_updates({"beta1_deg": 68.0}),
    ]


def test_a_batch_gives_each_run_s_own_result():
    batch = simulation.run_many(_mixed())
    alone = [tw.run(sc, record=False) for sc in _mixed()]
    assert [r.completed for r in batch] == [r.completed for r in alone]
    assert not all(r.completed for r in batch)  # the batch holds a failed run among completed ones
    for b, a in zip(batch, alone):
        _same(result_row(b), result_row(a))
        assert (b.engine, b.wind, b.name, b.failure) == (a.engine, a.wind, a.name, a.failure)
        assert b.effects == a.effects and b.upper_bound == a.upper_bound
    assert "repeated" in batch[2].wind
    assert batch[5].engine == "scipy" and batch[1].engine == "compiled"


def test_a_batch_runs_in_stages(monkeypatch):
    """Every plan is built before the first run, and every run is made before the first result is assembled."""
    calls = []
    for name in ("build_plan", "assemble"):
        real = getattr(simulation, name)
        monkeypatch.setattr(simulation, name, lambda *a, _r=real, _n=name, **k: calls.append(_n) or _r(*a, **k))
    engine = simulation.get_engine("compiled")
    real_run = type(engine).run
    monkeypatch.setattr(type(engine), "run", lambda self, *a, **k: calls.append("run") or real_run(self, *a, **k))
    simulation.run_many([RRS.with_updates({"beta1_deg": b}) for b in (60.0, 65.0, 70.0)])
    assert calls == ["build_plan"] * 3 + ["run"] * 3 + ["assemble"] * 3


def test_a_sweep_chunk_gives_the_rows_of_its_points_one_by_one():
    chunk = [(0, {"beta1_deg": 60.0}), (1, {"beta1_deg": 400.0}), (2, {"beta1_deg": 30.0}), (3, {"beta1_deg": 66.0})]
    together = evaluate_chunk(RRS.data, None, "compiled", chunk)
    one_by_one = [evaluate_chunk(RRS.data, None, "compiled", [point])[0] for point in chunk]
    assert [r["failure_reason"] for r in together][:2] == ["", "invalid"]
    assert not together[2]["completed"] and together[3]["completed"]
    for a, b in zip(together, one_by_one):
        _same(a, b)


@pytest.mark.parametrize("constraints", [(), ("tension_max_N<=400",)])
def test_an_optimiser_s_batch_scores_each_point_as_alone(constraints):
    from tetherwing.optimize.quantities import parse_constraint
    args = (RRS.data, None, ("beta1_deg", "beta2_deg"), "average_power_W", "max",
            tuple(parse_constraint(c) for c in constraints), "compiled")
    xs = [[62.0, 96.0], [500.0, 96.0], [66.0, 94.0], [30.0, 96.0]]  # feasible, invalid, T_max 414 N, stalls
    together = score_problem(args, xs)
    alone = [score_problem(args, [x])[0] for x in xs]
    assert together == alone
    assert together[0]["feasible"] and together[1]["score"] == 3e18 and not together[3]["completed"]
    assert together[2]["feasible"] == (not constraints)


def test_an_engine_that_cannot_be_hashed_runs_as_before():
    """A custom engine of one's own written as a dataclass (no hash) runs a batch; an engine name that is not a
    name is the one-line InputError of a single run."""
    import dataclasses

    from tetherwing.engines import CompiledEngine

    @dataclasses.dataclass
    class Mine(CompiledEngine):
        label: str = "mine"

    runs = simulation.run_many(["half-cycle", "half-cycle"], engine=Mine())
    assert [r.average_power_W for r in runs] == [tw.run("half-cycle", record=False).average_power_W] * 2
    for bad in (["compiled"], "euler"):
        with pytest.raises(tw.InputError, match="engine: unknown engine"):
            simulation.run_many(["half-cycle"], engine=bad)


@pytest.mark.parametrize("options, message", [
    ({"metric": "best"}, "metric: must be one of"), ({"sample_dt": -1.0}, "sample_dt"),
    ({"engine": "euler"}, "engine: unknown engine")])
def test_an_empty_batch_refuses_bad_options_too(options, message):
    with pytest.raises(tw.InputError, match=message):
        simulation.run_many([], **options)


@pytest.mark.parametrize("one", ["rrs", RRS, {"system": "tethered-wing"}])
def test_one_scenario_is_not_a_batch(one):
    with pytest.raises(tw.InputError, match=r"run_many: expected a sequence of scenarios \(a list\)"):
        simulation.run_many(one)
