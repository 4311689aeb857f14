"""Optimisation drivers: differential evolution, CMA-ES, Nelder-Mead, and a local polish."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Dict, List

import numpy as np

from ..errors import SEED_MAX, InputError, max_workers, require_int_in, shown
from ..progress import progress_bar
from ..sweep.spec import Axis, check_axes
from ..sweep.pools import check_executor, on_compiled, pool_for
from .evaluation import Checkpoint, identity, score_problem
from .quantities import DEFAULT_OBJECTIVE

METHODS = ("de", "cmaes", "nelder-mead")
MAX_BUDGET = 1_000_000  # evaluations; every one is kept in the history


@dataclass
class Optimum:
    """What an optimisation found (see ``tetherwing.optimize``)."""

    keys: List[str]
    lower: List[float]
    upper: List[float]
    method: str
    seed: int
    objective: str
    sense: str
    constraints: List[str]
    best: Dict
    evaluations: int
    computed: int
    history: List[Dict] = field(default_factory=list)

    @property
    def parameters(self):
        return dict(zip(self.keys, self.best["x"]))

    @property
    def value(self):
        return self.best["objective"]

    @property
    def feasible(self):
        """True when the best evaluation completed and met every constraint (else no evaluation did)."""
        return bool(self.best is not None and self.best["feasible"])

    def to_dict(self):
        return {"method": self.method, "seed": self.seed, "objective": self.objective, "sense": self.sense,
                "constraints": self.constraints, "bounds": dict(zip(self.keys, zip(self.lower, self.upper))),
                "parameters": self.parameters, "value": self.value, "feasible": self.best["feasible"],
                "margins": self.best["margins"], "values": self.best.get("values", {}),
                "evaluations": self.evaluations, "computed": self.computed}


class Evaluator:
    """Scores batches of points: from the checkpoint when known, else on the worker pool.

    ``pool`` (``executor_pool``; its caller shuts it down): the processes the points are scored on, each
    problem set up in a worker at its first point there (``evaluation.score_problem``), so that a caller that
    solves many problems (a power curve's speeds) starts its workers once; None scores them in this process.
    A batch of one point (a Nelder-Mead step) is scored in this process: a worker would only add the round trip.
    """

    def __init__(self, init_args, workers, checkpoint, progress, budget, pool=None):
        self.checkpoint = checkpoint
        self.history = []
        self.computed = 0
        self.budget = budget
        self.bar = progress_bar(total=budget, desc="optimize", unit="evaluation", enabled=progress)
        self.init_args = tuple(init_args)
        self.pool = pool
        self.workers = getattr(pool, "workers", workers)  # a Dask pool's: the cluster's threads

    def close(self):
        self.bar.close()

    def _score(self, pts):
        if self.pool is None or len(pts) == 1:
            return score_problem(self.init_args, pts)
        size = max(1, math.ceil(len(pts) / (4 * self.workers)))
        chunks = [pts[k:k + size] for k in range(0, len(pts), size)]
        return [r for part in self.pool.map(score_problem, [self.init_args] * len(chunks), chunks) for r in part]

    def best(self):
        return min(self.history, key=lambda r: r["score"]) if self.history else None

    def map(self, xs):
        xs = [[float(v) for v in x] for x in xs]
        recs = [self.checkpoint.get(x) for x in xs]
        # a point asked twice in one batch (DE's trials can coincide) is computed and written once
        first = {}
        for i, r in enumerate(recs):
            if r is None:
                first.setdefault(tuple(xs[i]), i)
        todo = list(first.values())
        if todo:
            new = self._score([xs[i] for i in todo])
            for i, rec in zip(todo, new):
                self.checkpoint.put(rec)
            self.computed += len(todo)
            recs = [r if r is not None else self.checkpoint.get(x) for r, x in zip(recs, xs)]
        self.history.extend(recs)
        self._report(len(recs))
        return [r["score"] for r in recs]

    def _report(self, n):
        """Count ``n`` more evaluations on the bar, with the best objective so far beside it."""
        b = self.best()
        shown = "-" if b is None or b["objective"] is None else f"{b['objective']:.6g}"
        state = "" if b is None else (" (feasible)" if b["feasible"] else " (infeasible)")
        self.bar.set_postfix_str(f"best {shown}{state}", refresh=False)
        if self.bar.total is not None and self.bar.n + n > self.bar.total:
            self.bar.total = self.bar.n + n  # a polish, or the last generation, goes past the budget
        self.bar.update(n)


def bound_axes(scenario, bounds):
    """The validated axes of ``{key: (lo, hi)}``: finite bounds with LO < HI, keys checked by ``check_axes``."""
    for key, (lo, hi) in bounds.items():
        if not (math.isfinite(float(lo)) and math.isfinite(float(hi))):
            raise InputError(f"--vary {key}: LO and HI must be finite numbers, got {float(lo):g}:{float(hi):g}")
        if not float(lo) < float(hi):
            raise InputError(f"--vary {key}: LO must be smaller than HI (LO < HI), got {float(lo):g}:{float(hi):g}")
    return check_axes(scenario, [Axis(key, float(lo), float(hi)) for key, (lo, hi) in bounds.items()])


def run_method(method, evaluator, lower, upper, x0, budget, seed, polish, de_x0=False):
    lower, upper = np.asarray(lower, float), np.asarray(upper, float)
    d = lower.size
    span = upper - lower
    if method == "de":
        from scipy.optimize import differential_evolution  # here: scipy.optimize slows every start

        popsize = int(min(15, max(4, budget // (d * 8))))
        maxiter = max(1, budget // (popsize * d) - 1)
        # de_x0: x0 replaces one member of the initial population (a power curve's neighbouring optimum)
        differential_evolution(lambda x: evaluator.map([x])[0], list(zip(lower, upper)), seed=seed, popsize=popsize,
                               maxiter=maxiter, tol=1e-10, atol=0.0, init="latinhypercube", polish=False,
                               updating="deferred", workers=lambda _f, pop: evaluator.map(list(pop)),
                               x0=np.asarray(x0, float) if de_x0 else None)
    elif method == "cmaes":
        import cma
        if d < 2:
            raise InputError("--method cmaes needs at least two --vary keys (use de or nelder-mead for one)")
        opts = {"bounds": [0.0, 1.0], "seed": int(seed) + 1, "maxfevals": budget, "verbose": -9, "tolfun": 1e-12,
                "tolx": 1e-10}
        es = cma.CMAEvolutionStrategy(list((np.asarray(x0) - lower) / span), 0.3, opts)
        while not es.stop() and len(evaluator.history) < budget:
            us = es.ask()
            es.tell(us, evaluator.map([lower + np.clip(u, 0, 1) * span for u in us]))
    elif method == "nelder-mead":
        _nelder_mead(evaluator, lower, upper, x0, budget)
    else:
        raise InputError(f"--method: expected one of {', '.join(METHODS)}, got {shown(method, METHODS)}")
    if polish:
        best = evaluator.best()
        if best is not None and best["feasible"]:
            _nelder_mead(evaluator, lower, upper, best["x"], max(20, budget // 4))


def _nelder_mead(evaluator, lower, upper, x0, budget):
    from scipy.optimize import minimize

    span = upper - lower
    x0 = np.clip(np.asarray(x0, float), lower, upper)
    simplex = [x0] + [np.clip(x0 + 0.05 * span * np.eye(lower.size)[k], lower, upper) for k in range(lower.size)]
    for k in range(1, len(simplex)):
        if np.allclose(simplex[k], x0):  # at an upper bound: step inwards
            simplex[k] = np.clip(x0 - 0.05 * span * np.eye(lower.size)[k - 1], lower, upper)
    minimize(lambda x: evaluator.map([x])[0], x0, method="Nelder-Mead", bounds=list(zip(lower, upper)),
             options={"maxfev": budget, "initial_simplex": np.array(simplex), "xatol": 1e-9 * float(np.max(span)),
                      "fatol": 1e-12})


def check_run(method, budget, workers, seed, sense):
    """The options of an optimisation checked, each in one line naming it and its range (before any work)."""
    if method not in METHODS:
        raise InputError(f"--method: expected one of {', '.join(METHODS)}, got {shown(method, METHODS)}")
    require_int_in("--budget", budget, 4, MAX_BUDGET)
    require_int_in("--workers", workers, 1, max_workers(), " (twice the CPUs)")
    require_int_in("--seed", seed, 0, SEED_MAX)
    if sense not in ("max", "min"):
        raise InputError(f"sense: expected max or min, got {shown(sense, ('max', 'min'))}")


def optimize_scenario(scenario, keys, lower, upper, *, objective=DEFAULT_OBJECTIVE, sense="max", constraints=(),
                      method="de", budget=400, seed=0, workers=1, checkpoint=None, resume=False, polish=False,
                      engine=None, progress=False, de_x0=False, pool=None, executor="auto", scheduler=None):
    """Optimise ``objective`` of ``scenario`` over ``keys`` within [lower, upper]; returns an Optimum.

    ``de_x0`` seeds differential evolution's population with the scenario's own values of the keys;
    ``pool`` (an ``executor_pool``) is used, and left open, instead of this optimisation's own
    (``executor_pool(executor, scheduler, workers)``: ``executor="auto"`` evaluates on threads of this process for
    the compiled engine and on processes for another, ``"local"`` on processes, ``"threads"`` on threads,
    ``executor="dask"`` and ``scheduler`` on a Dask cluster).
    """
    check_run(method, budget, workers, seed, sense)
    check_executor(executor, scheduler)
    x0 = [min(max(float(scenario.get(k) if scenario.get(k) is not None else 0.5 * (lo + hi)), lo), hi)
          for k, lo, hi in zip(keys, lower, upper)]
    init_args = (*scenario.for_worker(), list(keys), objective, sense, list(constraints), engine)
    compiled = on_compiled(engine, scenario)
    with pool_for(executor, scheduler, workers, pool, compiled=compiled) as pool:  # a cluster connected before any file
        cp = Checkpoint(checkpoint, resume, identity(scenario.data, keys, objective, sense, constraints, engine),
                        keys=keys)
        ev = Evaluator(init_args, workers, cp, progress, budget, pool)
        try:
            run_method(method, ev, lower, upper, x0, budget, seed, polish, de_x0)
        finally:
            ev.close()
            cp.close()
    best = ev.best()
    return Optimum(list(keys), list(lower), list(upper), method, seed, objective, sense, [str(c) for c in constraints],
                   best, len(ev.history), ev.computed, ev.history)
