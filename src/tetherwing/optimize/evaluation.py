"""Evaluating candidate parameters: objective, constraint margins, a penalised score to minimise."""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

from ..errors import InputError
from ..scenario import Scenario
from ..simulation import run_scenario
from .quantities import QUANTITIES

FAILED = 1e9       # scores of runs with no complete cycle or set: worse than any infeasible one
INFEASIBLE = 1e6   # scores of runs that violate a constraint: worse than any feasible one

_STATE = {}


def _init(data, base_dir, keys, objective, sense, constraints, engine):
    _STATE.update(base=Scenario(data, base_dir=base_dir, origin="optimisation base"), keys=keys,
                  objective=objective, sense=sense, constraints=constraints, engine=engine)


def rounded_updates(scenario, keys, values):
    """{key: value} with integer keys (cycles, sets) at the nearest integer, so continuous methods can vary them."""
    return {k: (int(round(v)) if scenario.field(k).type == "int" else v) for k, v in zip(keys, values)}


def score_point(x):
    """Run the base scenario at parameters x; returns a JSON-ready record (score, objective, margins)."""
    st = _STATE
    rec = {"x": [float(v) for v in x]}
    updates = rounded_updates(st["base"], st["keys"], rec["x"])
    try:
        sc = st["base"].with_updates(updates)
    except InputError as exc:
        rec.update(score=2 * FAILED, objective=None, feasible=False, completed=False, margins={}, note=str(exc))
        return rec
    res = run_scenario(sc, engine=st["engine"], record=False)
    values = {name: QUANTITIES[name][1](res, sc) for name in
              {st["objective"], *[c.name for c in st["constraints"]], "average_power_W", "loyd_ratio"}}
    obj = values[st["objective"]]
    margins = {str(c): c.margin(values[c.name]) for c in st["constraints"]}
    done = sum(p.outcome == "completed" for p in res.phases) / max(len(sc.build().schedule.phases), 1)
    if obj is None or not math.isfinite(obj):
        score = FAILED * (2.0 - done)
        feasible = False
    else:
        violation = sum(max(0.0, -m) / max(abs(c.bound), 1.0) for c, m in zip(st["constraints"], margins.values()))
        feasible = violation == 0.0
        score = (-obj if st["sense"] == "max" else obj) if feasible else INFEASIBLE * (1.0 + violation)
    rec.update(score=float(score), objective=None if obj is None else float(obj), feasible=feasible,
               completed=bool(res.completed), margins=margins,
               values={k: (None if v is None else float(v)) for k, v in values.items()},
               note="" if res.failure is None else res.failure.reason)
    return rec


def score_many(xs):
    return [score_point(x) for x in xs]


class Checkpoint:
    """Every evaluation, one JSON line each, so that an interrupted optimisation replays from the file.

    The methods are deterministic for a seed, so a rerun asks for the same points in the same
    order and gets them from here; a torn last line (a kill while writing) is ignored.
    """

    def __init__(self, path, resume):
        self.path = Path(path) if path else None
        self.cache = {}
        if self.path is None:
            return
        if self.path.exists():
            if not resume:
                raise InputError(f"{self.path}: an earlier optimisation's evaluations are here; add --resume to reuse "
                                 "them, or delete the file")
            for line in self.path.read_text().splitlines():
                try:
                    rec = json.loads(line)
                except json.JSONDecodeError:
                    continue
                self.cache[tuple(rec["x"])] = rec
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._fh = open(self.path, "a", encoding="utf-8")

    def get(self, x):
        return self.cache.get(tuple(float(v) for v in x))

    def put(self, rec):
        self.cache[tuple(rec["x"])] = rec
        if self.path is not None:
            self._fh.write(json.dumps(rec) + "\n")
            self._fh.flush()
            os.fsync(self._fh.fileno())

    def close(self):
        if self.path is not None:
            self._fh.close()
