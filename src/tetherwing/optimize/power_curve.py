"""Power curves: the best average power at each wind speed, re-optimised speed by speed.

At each speed the scenario's ``wind.speed_m_s`` is set and, where keys are varied, the controls
are optimised (differential evolution started from the neighbouring speed's optimum, then a
Nelder-Mead polish) under the constraints; otherwise the scenario is run as it is (reel speeds
given as reeling factors scale with the wind). Every speed gives a row, an infeasible one with
its reason. Speeds finished are kept in a checkpoint (``OUT.points.jsonl``), so that a curve
resumes where it stopped; the same input gives the same curve.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, List

from ..errors import InputError, max_workers, named, require_int_in
from ..io.speed_points import SpeedPoints, is_number
from ..progress import progress_bar
from ..scenario import Scenario, as_scenario
from ..simulation import run_scenario
from ..sweep.pools import check_executor, on_compiled, pool_for
from .driver import bound_axes, optimize_scenario
from .quantities import DEFAULT_OBJECTIVE, QUANTITIES, Constraint, parse_constraint

MAX_SPEEDS = 1000
REPORTED = ("average_power_W", "average_power_electrical_W", "loyd_ratio", "tension_max_N", "tension_min_N",
            "segment_duration_s", "reel_speed_max_m_s", "slack_s", "winch_limit_s")


@dataclass
class PowerCurve:
    """A power curve: one row per wind speed (see ``rows``), the scenario of each feasible speed.

    Attributes
    ----------
    rows : list of dict
        ``wind_speed_m_s`` [m s⁻¹], ``feasible``, ``reason`` (why not), ``power_W`` (the objective's
        value [W]; NaN where infeasible), ``loyd_limit_W`` [W], the ``REPORTED`` quantities and the
        varied keys at the optimum.
    keys : list of str
        The varied keys (empty: the scenario as given at each speed).
    objective : str
    scenarios : dict
        {speed: Scenario at the optimum}.
    """

    rows: List[Dict]
    keys: List[str]
    objective: str
    constraints: List[str]
    scenarios: Dict[float, Scenario] = field(default_factory=dict)

    @property
    def speeds_m_s(self):
        return [r["wind_speed_m_s"] for r in self.rows]

    @property
    def power_W(self):
        return [r["power_W"] for r in self.rows]

    def to_pandas(self):
        import pandas as pd
        return pd.DataFrame(self.rows)


def wind_speeds(text):
    """``START:STOP:N`` as N evenly spaced speeds [m s⁻¹] (an ``--wind`` value)."""
    parts = str(text).split(":")
    try:
        start, stop, n = float(parts[0]), float(parts[1]), int(parts[2])
        if len(parts) != 3:
            raise ValueError
    except (ValueError, IndexError):
        raise InputError("--wind: expected START:STOP:N, e.g. --wind 4:20:9") from None
    if not (math.isfinite(start) and math.isfinite(stop) and 0.01 <= start <= stop <= 200.0):
        raise InputError("--wind: START and STOP must satisfy 0.01 <= START <= STOP <= 200 [m s⁻¹]")
    if not 1 <= n <= MAX_SPEEDS:
        raise InputError(f"--wind: N must be an integer in [1, {MAX_SPEEDS}]")
    if n == 1 and start != stop:
        raise InputError("--wind: one speed (N = 1) needs START = STOP, e.g. --wind 10:10:1")
    if n > 1 and start == stop:
        raise InputError(f"--wind: START equals STOP with N = {n} > 1; expected START < STOP, or N = 1")
    return [start] if n == 1 else [start + (stop - start) * k / (n - 1) for k in range(n)]


def _points(path, identity, resume, speeds=(), keys=()):
    """The curve's checkpoint (``io.speed_points``): a line is a point of this curve by ``checked_point``."""
    return SpeedPoints(path, identity, resume, lambda rec: checked_point(rec, speeds, keys),
                       "was written for another power curve (scenario, speeds, keys or options differ), or is not a "
                       "power-curve checkpoint; remove it or drop --resume",
                       "not a point of this power curve (JSON with row: wind_speed_m_s one of the curve's speeds, "
                       "feasible, reason, power_W and the reported numbers; updates: the varied keys); remove the file "
                       "to compute again")


def checked_point(rec, speeds, keys):
    """A checkpoint record ``{"row": ..., "updates": ...}`` of a curve at ``speeds`` over ``keys``, or None.

    The row holds ``wind_speed_m_s`` (one of ``speeds``), ``feasible`` (true/false), ``reason``
    (text), ``power_W``, ``loyd_limit_W`` and the ``REPORTED`` quantities (numbers, NaN allowed)
    and, where feasible, a number for each varied key; ``updates`` is null or a section of a
    number per varied key. Anything else (another type, a missing field) is not a point.
    """
    if not isinstance(rec, dict) or set(rec) != {"row", "updates"}:
        return None
    row, updates = rec["row"], rec["updates"]
    if not isinstance(row, dict) or not is_number(row.get("wind_speed_m_s")):
        return None
    if float(row["wind_speed_m_s"]) not in set(speeds):
        return None
    if not isinstance(row.get("feasible"), bool) or not isinstance(row.get("reason"), str):
        return None
    numbers = ("power_W", "loyd_limit_W") + REPORTED + (tuple(keys) if row["feasible"] else ())
    if not all(is_number(row.get(name)) for name in numbers):
        return None
    if set(row) - {"wind_speed_m_s", "feasible", "reason", *numbers, *keys}:
        return None
    if updates is not None and not (isinstance(updates, dict) and set(updates) <= set(keys)
                                    and all(is_number(v) for v in updates.values())):
        return None
    if row["feasible"] and keys and (updates is None or set(updates) != set(keys)):
        return None
    return rec


def _row(speed, result, scenario, keys, values, objective, feasible, reason):
    row = {"wind_speed_m_s": speed, "feasible": bool(feasible), "reason": reason}
    obj = None if result is None else QUANTITIES[objective][1](result, scenario)
    row["power_W"] = float(obj) if feasible and obj is not None else math.nan
    row["loyd_limit_W"] = math.nan if result is None else float(result.loyd_limit_W)
    for name in REPORTED:
        v = None if result is None else QUANTITIES[name][1](result, scenario)
        row[name] = math.nan if v is None else float(v)
    for k, v in zip(keys, values):
        row[k] = float(v)
    return row


def _evaluate(speed, base, keys, bounds, x_start, objective, constraints, budget, seed, workers, engine, pool):
    """(row, updates at the optimum) at one speed, optimised on ``pool`` (the curve's, or None)."""
    try:
        at_speed = base.with_updates({"wind.speed_m_s": speed})
        if keys:
            start = {k: min(max(x, lo), hi) for k, x, (lo, hi) in zip(keys, x_start, bounds)} if x_start else {}
            at_speed = at_speed.with_updates(start) if start else at_speed
    except InputError as exc:
        return _row(speed, None, None, keys, [], objective, False, f"invalid scenario: {exc}"), None
    values = []
    if keys:
        lower, upper = [b[0] for b in bounds], [b[1] for b in bounds]
        opt = optimize_scenario(at_speed, keys, lower, upper, objective=objective, constraints=constraints,
                                method="de", budget=budget, seed=seed, workers=workers, polish=True, engine=engine,
                                progress=False, de_x0=True, pool=pool)  # never worse than where it starts
        values = list(opt.best["x"])
        try:
            at_speed = at_speed.with_updates(dict(zip(keys, values)))
        except InputError as exc:
            return _row(speed, None, None, keys, values, objective, False, f"invalid scenario: {exc}"), None
    result = run_scenario(at_speed, engine=engine, record=False)
    obj = QUANTITIES[objective][1](result, at_speed)
    reason = ""
    if not result.completed:
        reason = result.failure.reason if result.failure is not None else "did not complete"
    elif obj is None:
        reason = "no complete cycle or set"
    else:
        for c in constraints:
            m = c.margin(QUANTITIES[c.name][1](result, at_speed))
            if not m >= 0:
                reason = f"constraint {c} violated by {-m:.6g}"
                break
    return _row(speed, result, at_speed, keys, values, objective, not reason, reason), dict(zip(keys, values))




def power_curve(scenario, speeds_m_s, *, bounds=None, objective=DEFAULT_OBJECTIVE, constraints=(), budget=120,
                seed=0, workers=1, checkpoint=None, resume=False, engine=None, progress=False, executor="auto",
                scheduler=None, pool=None):
    """The power curve of ``scenario`` at ``speeds_m_s`` [m s⁻¹] (see the module docstring).

    Parameters
    ----------
    scenario : Scenario, str, os.PathLike or mapping
        A Scenario, a preset name, the path of a scenario file or a mapping of sections
        (``tetherwing.as_scenario``).
    speeds_m_s : sequence of float
        Wind speeds, increasing, in [0.01, 200] m s⁻¹.
    bounds : dict, optional
        ``{key: (lo, hi)}`` to optimise at each speed; None runs the scenario as given.
    objective : str
        A quantity of ``QUANTITIES`` (W), maximised; by default the electrical average power of the last
        complete set where a winch is modelled, else the mechanical one.
    constraints : sequence of str or Constraint
    budget : int
        Evaluations of the differential evolution per speed (the polish adds up to a quarter).
    workers, executor, scheduler
        The evaluations on ``workers`` local workers: threads of this process for the compiled engine and
        processes for another (``executor="auto"``, ``sweep.pools.local_kind``), processes (``"local"``) or threads
        (``"threads"``); or (``executor="dask"``) on the Dask cluster of
        ``scheduler`` (an address or a cluster object); one pool for every speed. The rows are the same.
        ``pool`` (a ``sweep.pools.executor_pool``, left open) instead of one of the curve's own.
    checkpoint : Path, optional
        JSON-lines file of finished speeds; ``resume`` continues from it.

    Returns
    -------
    PowerCurve
        One row per speed, an infeasible one with its reason; ``speeds_m_s`` and ``power_W`` give the
        curve (NaN where infeasible) for ``tetherwing.power_curve.annual_energy``.

    Examples
    --------
    >>> import tetherwing as tw
    >>> curve = tw.power_curve("half-cycle", [4.0, 6.0])
    >>> [r["feasible"] for r in curve.rows]
    [True, True]
    """
    scenario = as_scenario(scenario)
    speeds = [float(v) for v in speeds_m_s]
    if not speeds or any(not (math.isfinite(v) and 0.01 <= v <= 200.0) for v in speeds) or \
            any(b <= a for a, b in zip(speeds, speeds[1:])) or len(speeds) > MAX_SPEEDS:
        raise InputError(f"--wind: expected 1 to {MAX_SPEEDS} increasing speeds in [0.01, 200] [m s⁻¹]")
    if QUANTITIES.get(objective, ("",))[0] != "W":
        raise InputError(f"--objective {named(objective, QUANTITIES)}: expected a power quantity [W]: "
                         + ", ".join(k for k, v in QUANTITIES.items() if v[0] == "W"))
    require_int_in("--workers", workers, 1, max_workers(), " (twice the CPUs)")  # before the pool starts
    check_executor(executor, scheduler)
    cons = [c if isinstance(c, Constraint) else parse_constraint(c) for c in constraints]
    keys, box = [], []
    if bounds:
        axes = bound_axes(scenario, bounds)
        if any(a.key == "wind.speed_m_s" for a in axes):
            raise InputError("--vary wind.speed_m_s: the wind speed is the power curve's axis (--wind), not a control")
        keys, box = [a.key for a in axes], [(a.lo, a.hi) for a in axes]
    identity = {"scenario": scenario.data, "speeds": speeds, "keys": keys, "bounds": box, "objective": objective,
                "constraints": [str(c) for c in cons], "budget": budget, "seed": seed, "engine": engine}
    # one pool for every speed: its workers start once, not once per speed; made (a cluster connected) before the
    # checkpoint is written, so that a scheduler out of reach leaves no file (a local pool starts its workers at
    # its first task)
    compiled = on_compiled(engine, scenario)
    with pool_for(executor, scheduler, workers, pool, wanted=bool(keys), compiled=compiled) as pool:
        points = _points(Path(checkpoint) if checkpoint else None, json.loads(json.dumps(identity, default=str)),
                         resume, speeds, keys)
        rows, scenarios, x_start = [], {}, None
        with progress_bar(total=len(speeds), desc="power curve", unit="speed", enabled=progress,
                          initial=sum(v in points.done for v in speeds)) as bar:
            for speed in speeds:
                rec = points.done.get(speed)
                if rec is None:
                    row, updates = _evaluate(speed, scenario, keys, box, x_start, objective, cons, budget, seed,
                                             workers, engine, pool)
                    rec = {"row": row, "updates": updates}
                    points.put(rec)
                    bar.update(1)
                row, updates = rec["row"], rec["updates"]
                rows.append(row)
                if row["feasible"]:
                    scenarios[speed] = scenario.with_updates({"wind.speed_m_s": speed, **(updates or {})})
                    if keys:
                        x_start = [updates[k] for k in keys]  # the next speed starts from this optimum
    return PowerCurve(rows, keys, objective, [str(c) for c in cons], scenarios)
