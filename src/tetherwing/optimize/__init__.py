"""Optimisation of control and design parameters: DE, CMA-ES, Nelder-Mead, under constraints."""

from __future__ import annotations

import json
import os
import warnings
from pathlib import Path

from ..errors import InputError
from ..io import STDOUT, atomic_save_figure, atomic_write_text, check_output_file, check_outputs, exclusive, lock_path
from ..scenario import Scenario, as_scenario
from ..sweep.pools import connected
from ..sweep.store import _pandas
from .driver import METHODS, Optimum, bound_axes, check_run, optimize_scenario
from .evaluation import rounded_updates
from .quantities import DEFAULT_OBJECTIVE, QUANTITIES, Constraint, parse_constraint, quantity


def optimize(scenario, bounds, *, objective=DEFAULT_OBJECTIVE, sense="max", constraints=(), method="de", budget=400,
             seed=0, workers=1, out=None, resume=False, polish=False, engine=None, progress=False, executor="auto",
             scheduler=None):
    """Find the parameters that maximise (or minimise) ``objective`` within ``bounds``.

    Parameters
    ----------
    scenario : Scenario, str, os.PathLike or mapping
        The base scenario: a Scenario, a preset name, the path of a scenario file or a mapping of
        sections (``tetherwing.as_scenario``).
    bounds : dict
        ``{key: (lo, hi)}`` for the varied keys (``beta1_deg`` or ``schedule.beta1_deg``).
    objective : str
        A name of ``QUANTITIES``; by default ``DEFAULT_OBJECTIVE``, the electrical average power where a
        winch is modelled and the mechanical one otherwise (as for ``power_curve`` and ``robustness``).
    constraints : sequence of str or Constraint
        ``"tension_min_N>=0"``-style bounds on ``QUANTITIES``; infeasible and failing points
        are scored worse than every feasible one, never fatal.
    method : {'de', 'cmaes', 'nelder-mead'}
    budget : int
        Evaluations for the method (``polish`` adds up to a quarter more).
    seed : int
        Makes the run reproducible.
    workers, executor, scheduler
        The evaluations on ``workers`` local workers: threads of this process for the compiled engine and
        processes for another (``executor="auto"``, ``sweep.pools.local_kind``), processes (``"local"``) or threads
        (``"threads"``); or (``executor="dask"``) on the Dask cluster of
        ``scheduler`` (an address or a cluster object). The result is the same.
    out : str or Path, optional
        Scenario file of the optimum (YAML); next to it ``.json`` (summary), ``.history.csv``,
        ``.history.png`` and ``.evals.jsonl`` (every evaluation, the checkpoint ``resume`` reads).

    Returns
    -------
    Optimum
        ``Optimum.feasible`` is False when no evaluation completed and met every constraint: the
        best infeasible point is returned (and written as ``OUT`` with ``.infeasible`` before its
        suffix, see ``scenario_path``), and a RuntimeWarning says so. The scenario file written is
        self-contained (``Scenario.self_contained``): it runs from any folder.

    Examples
    --------
    >>> import tetherwing as tw
    >>> best = tw.optimize("half-cycle", {"beta2_deg": (85.0, 105.0)}, budget=20, seed=1)
    >>> best.feasible, sorted(best.parameters)
    (True, ['schedule.beta2_deg'])
    """
    sc = as_scenario(scenario)
    try:
        quantity(objective)
    except InputError as exc:
        raise InputError(f"--objective {exc}") from None
    axes = bound_axes(sc, bounds)
    keys, lower, upper = [a.key for a in axes], [a.lo for a in axes], [a.hi for a in axes]
    cons = [c if isinstance(c, Constraint) else parse_constraint(c) for c in constraints]
    if out is not None and not os.fspath(out):
        raise InputError("--out: empty path; expected a scenario file name (.yaml)")
    out = Path(out) if out is not None else None
    run = dict(objective=objective, sense=sense, constraints=cons, method=method, budget=budget, seed=seed,
               workers=workers, resume=resume, polish=polish, engine=engine, progress=progress, executor=executor,
               scheduler=scheduler)
    if out is not None:
        if os.fspath(out) == STDOUT:
            raise InputError("--out -: an optimisation writes several files; expected a file name (.yaml)")
        check_output_file("--out", out, regular_only=True)
        if out.suffix not in (".yaml", ".yml"):
            raise InputError(f"--out {out}: expected a scenario file name ending in .yaml or .yml")
        check_outputs("--out", out, side_files(out))
    check_run(method, budget, workers, seed, sense)
    with connected(executor, scheduler) as pool:  # a cluster before the lock and the folders of --out
        if out is None:
            res = optimize_scenario(sc, keys, lower, upper, checkpoint=None, pool=pool, **run)
        else:
            with exclusive(out):
                res = optimize_scenario(sc, keys, lower, upper, checkpoint=out.with_suffix(".evals.jsonl"), pool=pool,
                                        **run)
                write_outputs(sc, res, out)
    if not res.feasible:
        warnings.warn(f"optimize: no evaluation of {res.evaluations} completed and met every constraint; the "
                      "result is the best infeasible point (Optimum.feasible is False)", RuntimeWarning, stacklevel=2)
    return res


def side_files(out):
    """The files an optimisation into ``out`` writes beside it: [(path, role)]."""
    out = Path(out)
    return [(lock_path(out), "lock file"), (out.with_suffix(".evals.jsonl"), "checkpoint"),
            (out.with_suffix(".json"), "summary"), (out.with_suffix(".history.csv"), "history"),
            (out.with_suffix(".history.png"), "history figure"), (scenario_path(out, False), "infeasible scenario")]


def scenario_path(out, feasible):
    """Where the optimum's scenario goes: ``OUT``, or ``OUT`` with ``.infeasible`` before its suffix."""
    out = Path(out)
    return out if feasible else out.with_name(f"{out.stem}.infeasible{out.suffix}")


def history_frame(res):
    rows = []
    best = None
    for i, rec in enumerate(res.history, start=1):
        if rec["feasible"] and (best is None or (rec["objective"] > best if res.sense == "max" else rec["objective"] < best)):
            best = rec["objective"]
        rows.append({"evaluation": i, **dict(zip(res.keys, rec["x"])), "objective": rec["objective"],
                     "feasible": rec["feasible"], "score": rec["score"], "best_feasible": best})
    return _pandas().DataFrame(rows)


def write_outputs(scenario, res, out):
    """The optimum's scenario file (see ``scenario_path``), ``OUT.json``, ``OUT.history.csv`` and ``.png``.

    No scenario file is written when even the best point is not a valid scenario.
    """
    from ..plotting import convergence_figure
    try:
        best = scenario.with_updates(rounded_updates(scenario, res.parameters.keys(), res.parameters.values()))
    except InputError:
        best = None
    if best is not None:
        data = dict(best.data)
        cons = ", ".join(res.constraints) or "none"
        data["name"] = out.stem
        what = "optimum" if res.feasible else "best INFEASIBLE point (no evaluation completed and met the constraints)"
        data["description"] = f"{what} of {res.objective} ({res.sense}) over {', '.join(res.keys)}"
        data["notes"] = (f"tetherwing optimize: method {res.method}, seed {res.seed}, {res.evaluations} evaluations; "
                         f"constraints: {cons}; value {res.value!r}; base scenario {scenario.name!r}.")
        written = Scenario(data, base_dir=scenario.base_dir).self_contained()  # runs from any folder
        atomic_write_text(scenario_path(out, res.feasible), written.to_yaml())
    atomic_write_text(out.with_suffix(".json"), json.dumps(res.to_dict(), indent=2, default=str))
    frame = history_frame(res)
    atomic_write_text(out.with_suffix(".history.csv"), frame.to_csv(index=False))
    atomic_save_figure(convergence_figure(frame, res.objective), out.with_suffix(".history.png"), dpi=100)


__all__ = ["DEFAULT_OBJECTIVE", "METHODS", "QUANTITIES", "Constraint", "Optimum", "optimize", "parse_constraint", "scenario_path"]
