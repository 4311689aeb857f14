"""The tension extremes of a phase are where the tension has them, however close to a step's end.

Truth: issue 22 ("Correctness"): ``rrs`` reported 347.289 N at the default tolerance against 347.3885 N from a
tight reference: in the reel-out phases the maximum lay between a step's last sample and its end, below the end
value at no sample. A probe a hair inside each step end now sees the tension turn there (engines'
``tension_range``). Reference: the compiled engine at rtol = atol = 1e-13 with 20 samples a step (its steps many
and short, sampled densely: its search does not lean on the probes).
"""

import dataclasses
import re

import pytest

import tetherwing as tw


@pytest.fixture(scope="module")
def rrs():
    built = tw.load_preset("rrs").with_updates({"sets": 1}).build()
    tight = dataclasses.replace(built.solver, rtol=1e-13, atol=1e-13, tension_points=20)
    ref = tw.simulate(built.system, built.schedule, built.initial, solver=tight, engine="compiled", record=False)
    return built, ref


@pytest.mark.parametrize("engine", ["compiled", "scipy"])
def test_every_phases_tension_extremes_match_the_tight_reference(rrs, engine):
    built, ref = rrs
    res = tw.simulate(built.system, built.schedule, built.initial, solver=built.solver, engine=engine, record=False)
    for got, want in zip(res.phases, ref.phases):
        # the default rtol 1e-10 moves the trajectory itself by some 1e-9 of the tension's scale: the bound is that,
        # not the search's (which missed the maximum by up to 2e-4)
        scale = 5e-9 * max(abs(want.tension_max_N), abs(want.tension_min_N))
        assert got.tension_max_N == pytest.approx(want.tension_max_N, rel=0, abs=scale), got.index
        assert got.tension_min_N == pytest.approx(want.tension_min_N, rel=0, abs=scale), got.index


# Truth: the tension samples of the dense output. The compiled engine samples a step for an interior extremum only
# where the tension does not move one way at both of its ends (``measures.tension_range``); no sample of any preset,
# on a grid much finer than the steps (slack and snap included), may lie beyond a phase's reported extremes. (A
# search that never samples inside a step fails this for every tethered-wing preset.)
SAMPLE_DT_S = 2e-3


def _within_reported(res, engine_name):
    df = res.to_pandas()
    for ph in res.phases:
        rows = df[df["phase"] == ph.index]
        if rows.empty:
            continue
        scale = 1e-12 * max(1.0, abs(ph.tension_max_N), abs(ph.tension_min_N))
        assert rows["tension_N"].max() <= ph.tension_max_N + scale, (engine_name, ph.index)
        assert rows["tension_N"].min() >= ph.tension_min_N - scale, (engine_name, ph.index)


TETHERED = [n for n in tw.preset_names() if tw.load_preset(n).system == "tethered-wing"]
# where steps cross the polar's corners (split_kinks off), the shortcut is not taken: with it both cases had samples
# beyond their phases' extremes
LOOSE = [("rrs-vertical", {"solver.split_kinks": False, "solver.rtol": 1e-6, "solver.atol": 1e-6}),
         ("rrs", {"solver.split_kinks": False, "solver.rtol": 1e-4, "solver.atol": 1e-4})]
# RK45's steps, of a lower order, at a tolerance the shortcut is taken at (the bench's for rrs)
LOOSE += [(n, {"solver.method": "RK45", "solver.rtol": 1e-7, "solver.atol": 1e-7})
          for n in ("rrs", "rrs-realistic-tuned", "clrs-tuned-realistic-tuned", "rrs-vertical")]


@pytest.mark.parametrize("name, updates", [(n, {}) for n in TETHERED] + LOOSE,
                         ids=[*TETHERED, *(f"{n}-{'-'.join(f'{k}={v}' for k, v in u.items())}" for n, u in LOOSE)])
def test_no_dense_output_sample_lies_beyond_a_phases_tension_extremes(name, updates):
    sc = tw.load_preset(name).with_updates(updates)
    if sc.get("schedule.kind") == "set":
        sc = sc.with_updates({"schedule.sets": 1})
    res = tw.run(sc, engine="compiled", sample_dt=SAMPLE_DT_S)
    _within_reported(res, name)



def test_a_loose_tolerance_samples_every_step():
    """Above ``ONE_WAY_RTOL`` the steps are long against the tension's turns and every step is sampled. Regression
    value: phase 8's maximum at rtol 1e-3 from e27340e's engine (which sampled every step), 57.55287614893816 N; with
    the shortcut taken there it came out 38.02 N."""
    from tetherwing.engines.compiled.measures import ONE_WAY_RTOL
    assert 1e-3 > ONE_WAY_RTOL
    sc = tw.load_preset("clrs-tuned-realistic-tuned").with_updates({"solver.rtol": 1e-3, "solver.atol": 1e-3})
    res = tw.run(sc, engine="compiled", record=False)
    assert res.phases[8].tension_max_N == pytest.approx(57.55287614893816, rel=1e-12)


def test_the_solver_options_say_the_shortcuts_tolerance():
    """``SolverOptions``' docstring (the API docs) names the tolerance the engine uses, not a typed copy of it."""
    from tetherwing.engines import SolverOptions
    from tetherwing.engines.compiled.measures import ONE_WAY_RTOL
    said = re.search(r"at rtol up to ([0-9.e+-]+)", " ".join(SolverOptions.__doc__.split()))
    assert said is not None and float(said.group(1)) == ONE_WAY_RTOL
