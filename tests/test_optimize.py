"""The optimiser: known optima of synthetic objectives, constraints, the thesis's boom optimum, resume.

Truth: closed-form optima; the thesis's section 2.3.1 (beta near 52 deg, k_gen near 4800 N m s).
"""

import json

import numpy as np
import pytest

import tetherwing as tw
from tetherwing.cli.main import main
from tetherwing.optimize import optimize
from tetherwing.optimize.driver import run_method


class Synthetic:
    """An evaluator of f(x) = |x - c|^2 in the driver's interface."""

    def __init__(self, c):
        self.c = np.asarray(c, float)
        self.history = []

    def map(self, xs):
        out = []
        for x in xs:
            f = float(np.sum((np.asarray(x) - self.c) ** 2) + 0.3 * (x[0] - self.c[0]) ** 4)
            self.history.append({"x": list(map(float, x)), "score": f, "feasible": True, "objective": -f})
            out.append(f)
        return out

    def best(self):
        return min(self.history, key=lambda r: r["score"])


@pytest.mark.parametrize("method,tol", [("de", 1e-3), ("cmaes", 1e-3), ("nelder-mead", 1e-4)])
def test_finds_known_optimum_of_a_smooth_objective(method, tol):
    c = [0.3, -1.2, 2.0]
    ev = Synthetic(c)
    run_method(method, ev, [-3, -3, -3], [3, 3, 3], [0.0, 0.0, 0.0], 1500, 4, polish=False)
    assert np.allclose(ev.best()["x"], c, atol=tol)


def test_same_seed_same_run():
    a, b = Synthetic([1.0, 2.0]), Synthetic([1.0, 2.0])
    run_method("de", a, [-5, -5], [5, 5], [0, 0], 300, 7, polish=True)
    run_method("de", b, [-5, -5], [5, 5], [0, 0], 300, 7, polish=True)
    assert [r["x"] for r in a.history] == [r["x"] for r in b.history]


def test_boom_optimum_is_where_the_thesis_found_it():
    res = optimize(tw.load_preset("boom-fixed").with_updates({"cycles": 2}),
                   {"beta_deg": (40.0, 70.0), "generator_constant_N_m_s": (1000.0, 9000.0)}, budget=200, seed=1,
                   polish=True)
    p = res.parameters
    assert 50.0 <= p["bridle.beta_deg"] <= 55.0
    assert 3500.0 <= p["boom.generator_constant_N_m_s"] <= 6000.0
    assert res.value >= tw.run(tw.load_preset("boom-fixed").with_updates({"cycles": 2})).average_power_W


def test_constraints_are_respected_and_bind():
    base = tw.load_preset("half-cycle")
    bounds = {"beta2_deg": (80.0, 110.0), "reel_speed2_m_s": (0.5, 4.0)}
    free = optimize(base, bounds, budget=120, seed=2)
    t_free = tw.run(base.with_updates(free.parameters), record=False).phases
    reel_in_max = t_free[0].tension_max_N   # phase 1 is not varied: a cap below it would be unreachable
    cap = max(1.05 * reel_in_max, 0.9 * max(p.tension_max_N for p in t_free))
    held = optimize(base, bounds, constraints=[f"tension_max_N<={cap}"], budget=120, seed=2)
    margin = list(held.best["margins"].values())[0]
    assert held.best["feasible"] and margin >= 0
    direct = tw.run(base.with_updates(held.parameters), record=False)
    assert direct.tension.max_N <= cap
    assert held.value < free.value  # the cap binds


def test_failing_and_infeasible_points_are_not_fatal():
    res = optimize(tw.load_preset("boom-fixed").with_updates({"cycles": 1}), {"beta_deg": (30.0, 60.0)},
                   method="nelder-mead", budget=30, seed=0)
    assert res.evaluations >= 30 // 2
    assert any(not r["feasible"] for r in res.history) or res.best["feasible"]


def test_checkpoint_resume_replays_without_recomputing(tmp_path):
    out = tmp_path / "opt.yaml"
    kw = dict(budget=60, seed=3)
    base = tw.load_preset("half-cycle")
    first = optimize(base, {"beta2_deg": (85.0, 105.0)}, out=out, **kw)
    again = optimize(base, {"beta2_deg": (85.0, 105.0)}, out=out, resume=True, **kw)
    assert again.computed == 0 and again.parameters == first.parameters
    with pytest.raises(tw.InputError, match="add --resume"):
        optimize(base, {"beta2_deg": (85.0, 105.0)}, out=out, **kw)


def test_cli_writes_a_runnable_optimum(tmp_path, capsys):
    out = tmp_path / "best.yaml"
    assert main(["optimize", "half-cycle", "--vary", "beta2_deg=85:105", "--budget", "40", "--seed", "5", "--out",
                 str(out), "--quiet"]) == 0
    summary = json.loads(out.with_suffix(".json").read_text())
    capsys.readouterr()
    assert main(["run", str(out), "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["average_power_W"] == pytest.approx(summary["value"], rel=1e-12)
    assert out.with_suffix(".history.png").stat().st_size > 0
    assert len(out.with_suffix(".history.csv").read_text().splitlines()) == summary["evaluations"] + 1


@pytest.mark.parametrize("kw,needle", [({"objective": "power"}, "unknown quantity"),
                                       ({"constraints": ["tension < 3"]}, "expected QUANTITY<=VALUE"),
                                       ({"method": "pso"}, "--method")])
def test_bad_input(kw, needle):
    with pytest.raises(tw.InputError, match=needle):
        optimize(tw.load_preset("half-cycle"), {"beta2_deg": (85.0, 105.0)}, budget=10, **kw)
