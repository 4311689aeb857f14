"""Evaluating candidate parameters: objective, constraint margins, a penalised score to minimise."""

from __future__ import annotations

import hashlib
import json
import math
import os
import threading
from pathlib import Path

from ..errors import InputError
from ..io import MAX_TABLE_BYTES, atomic_write_text, open_append, read_user_text
from ..scenario import Scenario
from ..simulation import run_many
from .quantities import QUANTITIES

# Scores, minimised, in three tiers that cannot overlap whatever the run's numbers:
#   feasible (completed, every constraint met): -objective (or +objective when minimising), clamped to
#     [-FEASIBLE_MAX, FEASIBLE_MAX];
#   infeasible (completed, a constraint violated): INFEASIBLE * (1 + v / (1 + v)) in [1e15, 2e15), v the
#     summed relative violation;
#   failed (did not complete): FAILED * (2 - fraction of phases completed) in [1e18, 2e18], an invalid
#     scenario 3e18.
FEASIBLE_MAX = 1e14
INFEASIBLE = 1e15
FAILED = 1e18

# the problems set up in this process, the latest last: (their _problem arguments, their state). A worker of a
# pool that outlives one problem (a power curve's speeds) or a Dask worker's threads (tasks of several clients at
# once) each read the state of their own problem; none is shared through a global that another one overwrites
_PROBLEMS = []
_PROBLEMS_KEPT = 4
_LOCK = threading.Lock()


def _problem(init_args):
    """The state of the problem ``init_args`` (data, base_dir, keys, objective, sense, constraints, engine): set
    up once per process, kept among the last few."""
    init_args = tuple(init_args)
    with _LOCK:
        for args, state in _PROBLEMS:
            if args == init_args:
                return state
    data, base_dir, keys, objective, sense, constraints, engine = init_args
    state = {"base": Scenario(data, base_dir=base_dir, origin="optimisation base"), "keys": keys,
             "objective": objective, "sense": sense, "constraints": constraints, "engine": engine}
    with _LOCK:
        _PROBLEMS.append((init_args, state))
        del _PROBLEMS[:-_PROBLEMS_KEPT]
    return state


def rounded_updates(scenario, keys, values):
    """{key: value} with integer keys (cycles, sets) at the nearest integer, so continuous methods can vary them."""
    return {k: (int(round(v)) if scenario.field(k).type == "int" else v) for k, v in zip(keys, values)}


def score_points(xs, st):
    """Run the base scenario of the problem ``st`` (``_problem``) at each of the parameters ``xs``; returns a
    JSON-ready record (score, objective, margins) for each. The valid points run as one batch
    (``simulation.run_many``)."""
    recs, valid = [], []
    for x in xs:
        rec = {"x": [float(v) for v in x]}
        updates = rounded_updates(st["base"], st["keys"], rec["x"])
        try:
            valid.append((rec, st["base"].with_updates(updates)))
        except InputError as exc:
            rec.update(score=3 * FAILED, objective=None, feasible=False, completed=False, margins={}, note=str(exc))
        recs.append(rec)
    for (rec, sc), res in zip(valid, run_many([sc for _, sc in valid], engine=st["engine"])):
        _scored(rec, sc, res, st)
    return recs


def _scored(rec, sc, res, st):
    """Fill ``rec`` with the score of the run ``res`` of the scenario ``sc``."""
    values = {name: QUANTITIES[name][1](res, sc) for name in
              {st["objective"], *[c.name for c in st["constraints"]], "average_power_W", "loyd_ratio"}}
    obj = values[st["objective"]]
    margins = {str(c): c.margin(values[c.name]) for c in st["constraints"]}
    done = sum(o == "completed" for o in res.phases.column("outcome")) / max(len(sc.build().schedule.phases), 1)
    score, feasible = score_of(res.completed, obj, st["sense"], st["constraints"], margins.values(), done)
    rec.update(score=score, objective=None if obj is None else float(obj), feasible=feasible,
               completed=bool(res.completed), margins=margins,
               values={k: (None if v is None else float(v)) for k, v in values.items()},
               note="" if res.failure is None else res.failure.reason)


def score_of(completed, objective, sense, constraints, margins, done):
    """The score (minimised) and feasibility of one evaluation; see the tiers above.

    Parameters
    ----------
    completed : bool
        Whether the run completed; a run that did not is never feasible, whatever it computed.
    objective : float or None
        The objective's value (None where the run gives none).
    sense : {'max', 'min'}
    constraints : sequence of Constraint
    margins : sequence of float
        Each constraint's margin (>= 0 when met).
    done : float
        Fraction of the schedule's phases completed [-], grading failed runs.

    Returns
    -------
    (float, bool)
    """
    if not completed or objective is None or not math.isfinite(objective):
        return float(FAILED * (2.0 - done)), False
    # a NaN margin is a violation (max(0.0, -nan) would be 0.0 and pass it as met)
    violation = sum((0.0 if m >= 0 else -m) / max(abs(c.bound), 1.0) for c, m in zip(constraints, margins))
    if not violation == 0.0:
        # v / (1 + v) grades the violation within the tier; an unknown (None: -inf margin) or NaN one is the worst
        grade = violation / (1.0 + violation) if math.isfinite(violation) else 1.0
        return float(INFEASIBLE * (1.0 + grade)), False
    score = -objective if sense == "max" else objective
    return float(min(max(score, -FEASIBLE_MAX), FEASIBLE_MAX)), True


def score_problem(init_args, xs):
    """The records of the points ``xs`` of the problem ``init_args`` (``_problem``), set up in this process where
    it is not already: a pool that outlives one problem (a power curve's speeds) scores each of them in turn."""
    st = _problem(init_args)
    return score_points(xs, st)


class Checkpoint:
    """Every evaluation, one JSON line each, so that an interrupted optimisation replays from the file.

    The methods are deterministic for a seed, so a rerun asks for the same points in the same
    order and gets them from here; a torn last line (a kill while writing) is ignored. The first
    line is the optimisation's identity (base scenario, keys, objective, constraints, engine):
    ``resume`` with another identity is refused, so that no evaluation of one problem is reused
    for another. Each point is written once.
    """

    def __init__(self, path, resume, identity=None, keys=None):
        self.path = Path(path) if path else None
        self.cache = {}
        if self.path is None:
            return
        header = {"identity": identity}
        if os.path.lexists(self.path):
            if not resume:
                raise InputError(f"{self.path}: an earlier optimisation's evaluations are here; add --resume to reuse "
                                 "them, or delete the file")
            text = read_user_text(self.path, f"--resume: {self.path}", MAX_TABLE_BYTES, nofollow=True)
            lines = text.splitlines()
            torn = bool(text) and not text.endswith("\n")  # a kill while a line was written: that one is dropped
            if torn:
                lines = lines[:-1]
            first = _record(lines[0]) if lines else None
            if lines and (first is None or first.get("identity") != identity):
                raise InputError(f"--resume: {self.path} holds the evaluations of another optimisation (other "
                                 "scenario, keys, objective, constraints or engine); delete it or use another --out")
            for n, line in enumerate(lines[1:], start=2):
                rec = checked_record(line, len(keys or ()) if keys is not None else None)
                if rec is None:
                    raise InputError(f"--resume: {self.path}, line {n}: not an evaluation record (JSON with x, score, "
                                     "objective, feasible, completed, margins); delete the file to compute again")
                self.cache[tuple(rec["x"])] = rec
            # rewritten whole (without a torn line), so that appending goes on from whole lines
            atomic_write_text(self.path, "".join(line + "\n" for line in lines) if lines
                              else json.dumps(header) + "\n")
        else:
            atomic_write_text(self.path, json.dumps(header) + "\n")
        self._fh = open_append(self.path)

    def get(self, x):
        return self.cache.get(tuple(float(v) for v in x))

    def put(self, rec):
        self.cache[tuple(rec["x"])] = rec
        if self.path is not None:
            self._append(rec)

    def _append(self, obj):
        self._fh.write(json.dumps(obj) + "\n")
        self._fh.flush()
        os.fsync(self._fh.fileno())

    def close(self):
        if self.path is not None:
            self._fh.close()


def _record(line):
    """One checkpoint line as a dict, or None where it is torn or not a record."""
    try:
        rec = json.loads(line)
    except (ValueError, RecursionError):
        return None
    return rec if isinstance(rec, dict) else None


def _number(v, none_ok=False):
    return (v is None and none_ok) or (isinstance(v, (int, float)) and not isinstance(v, bool))


def checked_record(line, n_keys=None):
    """One evaluation line of a checkpoint as its record, or None where it is not one.

    A record has ``x`` (``n_keys`` numbers), ``score`` (a number), ``objective`` (a number or null),
    ``feasible`` and ``completed`` (true/false), ``margins`` and optionally ``values`` (sections of
    numbers or nulls) and ``note`` (text): what the optimiser reads back, every type checked.
    """
    rec = _record(line)
    if rec is None:
        return None
    x = rec.get("x")
    if not (isinstance(x, list) and x and all(_number(v) for v in x)) or (n_keys is not None and len(x) != n_keys):
        return None
    if not (_number(rec.get("score")) and _number(rec.get("objective"), none_ok=True)):
        return None
    if not (isinstance(rec.get("feasible"), bool) and isinstance(rec.get("completed"), bool)):
        return None
    for name in ("margins", "values"):
        section = rec.get(name, {})
        if not (isinstance(section, dict) and all(isinstance(k, str) and _number(v, none_ok=True)
                                                  for k, v in section.items())):
            return None
    if not isinstance(rec.get("note", ""), str):
        return None
    rec["x"] = [float(v) for v in x]
    return rec


def identity(data, keys, objective, sense, constraints, engine):
    """What makes an evaluation's record valid for an optimisation: a digest of the problem (not of the method)."""
    text = json.dumps({"base": data, "keys": list(keys), "objective": objective, "sense": sense,
                       "constraints": [str(c) for c in constraints], "engine": engine}, sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()[:16]
