"""The optimal power curve: the periodic optimum at each wind speed, each solve warm-started from its neighbour's.

``ocp_power_curve`` resolves the problem's bounds once, at the scenario's own wind speed (the reel speed and
acceleration, the tether length range, the bridle rate: a machine's limits do not change with the wind), and
holds them at every speed; with ``scale_bounds`` they scale instead as the ideal model's similarity does
(``scaled_settings``). The speed nearest the scenario's own is solved first, from the scenario's simulated
cycle as ``tetherwing optimal-control`` does; then the curve marches up and down from it, each speed started
first from the neighbouring speed's optimum scaled to it (``scaled_period``: for V -> k V the ideal model's
motions map onto each other with time as 1/k, angular and reel speeds as k, accelerations, forces and
tensions as k^2, powers as k^3), then from the scenario's own cycle at that speed. A speed that fails before
any neighbour is solved (the first one, say) is tried again from the nearest optimum once there is one
(its row says ``retried``). Every speed gives a row, a failed solve with its verdict. Finished speeds are kept in a checkpoint (``OUT.points.jsonl``, one JSON
line each, with the solution), so that a curve resumes where it stopped and warm-starts from what it kept.

The scenario's own schedule is simulated at each speed as part of the solve (its guess): its average power
by the same metric is the schedule's curve beside the optimal one; the upper bound (Loyd's limit with the
tether's drag at the optimum's mean tether length) is the realistic systems' third curve.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, List

import numpy as np

from ..errors import InputError
from ..io.speed_points import SpeedPoints, is_number

FORMAT = "tetherwing-ocp-power-curve/1"
MAX_SPEEDS = 200

# how a full period's signal scales with the wind, V -> k V: the power of k (time scales as 1/k)
SCALING = {"t_s": -1, "theta_dot_rad_s": 1, "reel_speed_m_s": 1, "reel_command_m_s": 1, "beta_rate_rad_s": 1,
           "apparent_wind_m_s": 1, "theta_ddot_rad_s2": 2, "reel_accel_m_s2": 2, "tension_N": 2,
           "tension_wing_N": 2, "least_tension_N": 2, "lift_N": 2, "drag_N": 2, "machine_force_N": 2,
           "tether_drag_moment_N_m": 2, "power_W": 3, "shaft_power_W": 3, "electrical_power_W": 3,
           "winch_loss_W": 3}


def scaled_period(period, k):
    """A full period's signals (``solution.full_period``) scaled from V to k V by the ideal model's similarity."""
    return {name: np.asarray(v, dtype=float) * (k ** SCALING.get(name, 0)) for name, v in period.items()}


def scaled_settings(settings, k):
    """Settings whose bounds scale with the wind as the ideal model's similarity (reel speed and bridle rate as k,
    reel acceleration and tensions as k^2; lengths and angles as they are), so that P(k V) = k^3 P(V)."""
    updates = {}
    for name, power in (("reel_speed_max_m_s", 1), ("beta_rate_max_rad_s", 1), ("reel_accel_max_m_s2", 2),
                        ("tension_max_N", 2)):
        value = getattr(settings, name)
        if value is not None and math.isfinite(value):
            updates[name] = value * k ** power
    if not settings.tension_free and settings.tension_min_N != 0.0:
        updates["tension_min_N"] = settings.tension_min_N * k * k
    return settings.with_updates(**updates)


def fixed_settings(problem):
    """The settings of ``problem`` (``solve.prepare``) with every bound it resolved from the scenario written out, so
    that another wind speed keeps them."""
    b, s = problem.bounds, problem.settings
    updates = dict(beta_rate_max_rad_s=b.beta_rate_max_rad_s, period_guess_s=None)
    if not problem.phys.boom:
        updates.update(reel_speed_max_m_s=b.reel_speed_max_m_s, length_min_m=b.length_min_m,
                       length_max_m=b.length_max_m,
                       reel_accel_max_m_s2=b.reel_accel_max_m_s2 if math.isfinite(b.reel_accel_max_m_s2) else None)
    return s.with_updates(**updates)


@dataclass
class OcpCurve:
    """The optimal power curve: one row per wind speed (``rows``), the solutions' JSON data by speed.

    Row keys: ``wind_speed_m_s`` [m s⁻¹], ``feasible`` (a start converged), ``verdict``, ``reason``, ``power_W``
    (the optimum, NaN where none) [W], ``period_s`` [s], ``mean_length_m`` [m], ``iterations``, ``seconds``,
    ``starts_converged``, ``schedule_power_W`` (the scenario's schedule there, by the same metric; NaN where it
    completed no set) [W], ``loyd_limit_W`` [W], ``upper_bound_W`` [W] (NaN for the thesis's system).
    """

    rows: List[Dict]
    objective: str
    settings: Dict
    scale_bounds: bool
    solutions: Dict[float, dict] = field(default_factory=dict)

    @property
    def speeds_m_s(self):
        return [r["wind_speed_m_s"] for r in self.rows]

    @property
    def power_W(self):
        return [r["power_W"] for r in self.rows]

    @property
    def schedule_power_W(self):
        return [r["schedule_power_W"] for r in self.rows]


def _checkpoint(path, identity, resume, speeds=()):
    """The curve's checkpoint (``io.speed_points``; {"row", "solution"} per finished speed): a line is a point of this
    curve by ``checked_record``; no NaN is written."""
    return SpeedPoints(path, identity, resume, lambda rec: checked_record(rec, speeds),
                       "was written for another power curve (scenario, speeds, method or options differ), or is not "
                       "an optimal power-curve checkpoint; remove it or drop --resume",
                       "not a point of this optimal power curve (JSON with row: wind_speed_m_s one of the curve's "
                       "speeds, feasible, verdict, reason and the reported numbers; solution: null or a solution with "
                       "its full period); remove the file to compute again", allow_nan=False)


def checked_record(rec, speeds):
    """A checkpoint record ``{"row": ..., "solution": ...}`` of a curve at ``speeds``, or None.

    The row holds ``wind_speed_m_s`` (one of ``speeds``), ``feasible`` (true/false), ``verdict``, ``reason`` and
    ``best_start`` (text), ``iterations`` and ``starts_converged`` (integers), ``seconds`` and the ``NUMERIC``
    quantities (numbers or null); the solution is null or has a full period that ``guess.cycle_of_solution``
    accepts (it warm-starts the neighbours). Anything else is not a point.
    """
    from .guess import cycle_of_solution

    if not isinstance(rec, dict) or set(rec) != {"row", "solution"}:
        return None
    row, solution = rec["row"], rec["solution"]
    texts, counts = ("verdict", "reason", "best_start"), ("iterations", "starts_converged")
    fields = {"wind_speed_m_s", "feasible", "seconds", *texts, *counts, *NUMERIC}
    if not isinstance(row, dict) or set(row) - {"retried"} != fields or not is_number(row["wind_speed_m_s"]):
        return None
    if not isinstance(row.get("retried", False), bool):
        return None
    if float(row["wind_speed_m_s"]) not in {float(v) for v in speeds} or not isinstance(row["feasible"], bool):
        return None
    if not all(isinstance(row[k], str) for k in texts) or not all(
            isinstance(row[k], int) and not isinstance(row[k], bool) for k in counts):
        return None
    if not is_number(row["seconds"]) or not all(row[k] is None or is_number(row[k]) for k in NUMERIC):
        return None
    if solution is not None:
        if not isinstance(solution, dict):
            return None
        try:
            cycle_of_solution(solution, "checkpoint")
        except InputError:
            return None
    return rec


def _json_row(row):
    return {k: (None if isinstance(v, float) and not math.isfinite(v) else v) for k, v in row.items()}


def _float_row(row):
    return {k: (math.nan if v is None and k in NUMERIC else v) for k, v in row.items()}


NUMERIC = ("power_W", "period_s", "mean_length_m", "schedule_power_W", "loyd_limit_W", "upper_bound_W",
           "spread_relative")


def _row(speed, result):
    from .solution import mean_length_m
    from .verdicts import MEANINGS
    from .placing import optimum_upper_bound

    problem = result.problem
    metric = "electrical" if problem.form.electrical else "accurate"
    sched = problem.thesis.average_power(metric)
    lo, hi, n = result.spread()
    p = result.average_power_W
    bound = optimum_upper_bound(problem, mean_length_m(result)) if p is not None else None
    best = result.best_start
    return {"wind_speed_m_s": speed, "feasible": p is not None, "verdict": result.verdict,
            "reason": "" if p is not None else MEANINGS.get(result.verdict, result.verdict),
            "power_W": math.nan if p is None else float(p), "period_s": math.nan if p is None else float(result.period_s),
            "mean_length_m": math.nan if p is None else mean_length_m(result),
            "iterations": int(sum(s.iterations for s in result.starts)), "seconds": float(sum(s.seconds for s in
                                                                                             result.starts)),
            "best_start": "" if best is None else best.label, "starts_converged": n,
            "spread_relative": (hi - lo) / hi if n and hi else math.nan,
            "schedule_power_W": math.nan if sched is None else float(sched),
            "loyd_limit_W": float(problem.thesis.loyd_limit_W),
            "upper_bound_W": math.nan if bound is None else
            float(bound["electrical_W" if metric == "electrical" else "mechanical_W"])}


def _order(speeds, anchor):
    """Indices in solving order: the anchor, then up, then down."""
    return [anchor] + list(range(anchor + 1, len(speeds))) + list(range(anchor - 1, -1, -1))


def ocp_power_curve(scenario, speeds_m_s, settings=None, *, scale_bounds=False, checkpoint=None, resume=False,
                    progress=None, workers=1, executor="auto", scheduler=None, pool=None):
    """The optimal power curve of ``scenario`` at ``speeds_m_s`` [m s⁻¹] (see the module docstring; needs CasADi).

    Parameters
    ----------
    scenario : Scenario
    speeds_m_s : sequence of float
        Increasing wind speeds in [0.01, 200] m s⁻¹.
    settings : OcpSettings, optional
        The problem at the scenario's own wind speed (its bounds are resolved there and held).
    scale_bounds : bool
        Scale the bounds with the wind as the ideal model's similarity (``scaled_settings``): P then scales as V^3
        on the ideal model; refused for a system with an effect beyond the thesis (its limits do not scale).
    checkpoint : Path, optional
        JSON-lines file of finished speeds; ``resume`` continues from it.
    progress : callable, optional
        Called with each finished row.
    workers, executor, scheduler
        Each speed's starts on ``workers`` local processes (``"auto"`` or ``"local"``; not ``"threads"``), or
        (``executor="dask"``) on the Dask cluster of
        ``scheduler``: one pool for every speed; the curve is the same. ``pool`` (a ``sweep.pools.executor_pool``,
        left open) instead of one of the curve's own.

    Returns
    -------
    OcpCurve
    """
    from .settings import OcpSettings, check
    from .solution import full_period, ideal_model, to_data
    from .solve import prepare, solve_periodic

    speeds = [float(v) for v in speeds_m_s]
    if not speeds or len(speeds) > MAX_SPEEDS or any(not (math.isfinite(v) and 0.01 <= v <= 200.0) for v in speeds) \
            or any(b <= a for a, b in zip(speeds, speeds[1:])):
        raise InputError(f"--wind: expected 1 to {MAX_SPEEDS} increasing speeds in [0.01, 200] [m s⁻¹] for the ocp "
                         "method")
    from ..errors import max_workers, require_int_in
    from ..sweep.pools import check_executor, pool_for

    require_int_in("--workers", workers, 1, max_workers(), " (twice the CPUs)")
    check_executor(executor, scheduler, threads=False)
    settings = check(settings or OcpSettings())
    # one pool for every speed, made (a cluster connected) before any work and before the checkpoint is written, so
    # that a scheduler out of reach leaves no file
    with pool_for(executor, scheduler, workers, pool, wanted=executor == "dask" or settings.starts > 1) as pool:
        reference = prepare(scenario, settings)
        if scale_bounds and not ideal_model(reference):
            raise InputError("--scale-bounds: the bounds scale with the wind only on the thesis's system (no tether "
                             "drag or mass, added mass or winch: their limits and constants do not scale); leave it "
                             "out")
        base = fixed_settings(reference)
        v_ref = float(scenario.get("wind.speed_m_s"))
        identity = json.loads(json.dumps({"format": FORMAT, "scenario": scenario.data, "speeds": speeds,
                                          "settings": base.to_dict(), "scale_bounds": bool(scale_bounds)},
                                         default=str))
        points = _checkpoint(Path(checkpoint) if checkpoint else None, identity, resume, speeds)
        anchor = int(np.argmin([abs(v - v_ref) for v in speeds]))
        periods = {}  # speed -> full period of its optimum, for the neighbours' warm starts
        for speed, rec in points.done.items():
            if rec.get("solution") is not None:
                periods[speed] = {k: np.asarray(v, dtype=float) for k, v in rec["solution"]["full_period"].items()}

        def solve_at(i, neighbour):
            speed = speeds[i]
            at_speed = scenario.with_updates({"wind.speed_m_s": speed})
            s = scaled_settings(base, speed / v_ref) if scale_bounds else base
            init = None
            if neighbour is not None:
                init = ({"full_period": scaled_period(periods[neighbour], speed / neighbour)},
                        f"the optimum at {neighbour:g} m/s scaled to {speed:g} m/s")
            try:
                result = solve_periodic(at_speed, s, init=init, compare=False, pool=pool)
            except InputError as exc:
                row = {"wind_speed_m_s": speed, "feasible": False, "verdict": "invalid", "reason": str(exc),
                       **{k: math.nan for k in NUMERIC}, "iterations": 0, "seconds": 0.0, "best_start": "",
                       "starts_converged": 0}
                return row, None
            row = _row(speed, result)
            if result.best is None:
                return row, None
            periods[speed] = full_period(result)
            return row, json.loads(json.dumps(to_data(result), allow_nan=False))

        def nearest_solved(speed):
            return min(periods, key=lambda v: abs(v - speed)) if periods else None

        for i in _order(speeds, anchor):
            if speeds[i] in points.done:
                continue
            # the nearest speed solved so far: the neighbour the march comes from (past a failed one, the last good)
            row, solution = solve_at(i, nearest_solved(speeds[i]) if i != anchor else None)
            points.put({"row": _json_row(row), "solution": solution})
            if progress is not None:
                progress(row)
        # speeds that failed before any neighbour was solved (the anchor, say): tried again from the nearest optimum
        retried = set()
        while True:
            todo = [i for i, v in enumerate(speeds) if points.done[v].get("solution") is None and v not in retried
                    and points.done[v]["row"].get("verdict") != "invalid" and nearest_solved(v) is not None]
            if not todo:
                break
            i = min(todo, key=lambda j: abs(speeds[j] - nearest_solved(speeds[j])))
            retried.add(speeds[i])
            row, solution = solve_at(i, nearest_solved(speeds[i]))
            row["retried"] = True
            if solution is not None or not points.done[speeds[i]]["row"]["feasible"]:
                points.put({"row": _json_row(row), "solution": solution})
                if progress is not None:
                    progress(row)
    rows = [_float_row(points.done[v]["row"]) for v in speeds]
    solutions = {v: points.done[v]["solution"] for v in speeds if points.done[v].get("solution") is not None}
    objective = "electrical" if reference.form.electrical else "mechanical"
    return OcpCurve(rows=rows, objective=objective, settings=base.to_dict(), scale_bounds=bool(scale_bounds),
                    solutions=solutions)
