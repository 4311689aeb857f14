"""Robustness to turbulence: one scenario flown in many seeded turbulent winds, against the steady wind.

Built on the sweep (``tetherwing.sweep``) over ``wind.seed``: the rows, the resume and the
determinism are the sweep's. Each seed is a different realisation of the same IEC turbulence
(``wind.model: turbulence`` at the scenario's mean speed and the given intensity).
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from typing import Dict, Optional

import numpy as np

from ..errors import InputError, named, require_int_in, shown
from ..results import DEFAULT_OBJECTIVE
from ..io import STDOUT
from ..scenario import as_scenario
from ..simulation import run_scenario
from ..sweep import sweep
from ..sweep.pools import check_executor, connected
from ..sweep.runner import check_sweep_output

MAX_SEEDS = 100_000


@dataclass
class Robustness:
    """What turbulence does to a scenario (see ``robustness``).

    Attributes
    ----------
    steady_power_W : float or None
        Average power (``objective``) in the steady wind [W].
    summary : dict
        ``seeds``, ``completed_fraction``, ``stall_fraction`` (runs that stalled), ``slack_fraction``
        (runs whose tether went slack), ``mean_W``, ``std_W``, ``p5_W``, ``p95_W`` (over completed
        runs) and ``mean_over_steady`` [-].
    frame : pandas.DataFrame
        The sweep's rows, one per seed.
    objective : str
        The average power summarised (a column of ``frame``).
    """

    steady_power_W: Optional[float]
    turbulence_intensity: float
    summary: Dict = field(default_factory=dict)
    frame: object = None
    objective: str = DEFAULT_OBJECTIVE


# the average powers of every sweep row, and the metric of each
POWER_COLUMNS = ("average_power_W", "average_power_thesis_W", "average_power_electrical_W")
_METRIC = dict(zip(POWER_COLUMNS, ("accurate", "thesis", "electrical")))


def _stats(frame, steady, objective):
    n = len(frame)
    done = frame[frame["completed"].astype(bool)]
    p = done[objective].to_numpy(float)
    p = p[np.isfinite(p)]
    out = {"seeds": n, "completed_fraction": len(done) / n if n else math.nan,
           "stall_fraction": float((frame["failure_stall"].fillna("").astype(str) != "").sum()) / n if n else math.nan,
           "slack_fraction": float((frame["slack_s"].fillna(0.0) > 0.0).sum()) / n if n else math.nan}
    if p.size:
        out.update(mean_W=float(p.mean()), std_W=float(p.std(ddof=1)) if p.size > 1 else 0.0,
                   p5_W=float(np.percentile(p, 5)), p95_W=float(np.percentile(p, 95)))
        out["mean_over_steady"] = out["mean_W"] / steady if steady else math.nan
    else:
        out.update(mean_W=math.nan, std_W=math.nan, p5_W=math.nan, p95_W=math.nan, mean_over_steady=math.nan)
    return out


def robustness(scenario, *, turbulence_intensity=0.1, seeds=200, first_seed=0, lateral=False, workers=1, out=None,
               resume=False, engine=None, progress=False, extra_files=(), objective=DEFAULT_OBJECTIVE,
               executor="auto", scheduler=None):
    """Fly ``scenario`` in ``seeds`` turbulent winds of the given intensity and compare with the steady wind.

    Parameters
    ----------
    scenario : Scenario, str, os.PathLike or mapping
        A Scenario, a preset name, the path of a scenario file or a mapping of sections
        (``tetherwing.as_scenario``). Flown as it is (its wind, steady or not) for the reference,
        and with ``wind.model: turbulence`` at its ``wind.speed_m_s`` for the seeds.
    turbulence_intensity : float
        sigma_u / V [-], in [0, 1].
    seeds : int
        Realisations, seeds ``first_seed`` .. ``first_seed + seeds - 1``.
    out, resume, workers, engine, progress, executor, scheduler
        As for ``tetherwing.sweep`` (``executor="auto"``: threads of this process for the compiled engine,
        processes for another; ``"local"``: processes; ``"threads"``: threads; ``executor="dask"`` and a
        scheduler: on a Dask cluster);
        ``resume`` needs ``out``.
    extra_files : sequence of (path, role)
        Files the caller writes beside ``out`` afterwards (the command's histogram), checked with it
        before any work.
    objective : str
        The average power summarised, one of ``POWER_COLUMNS``; by default ``DEFAULT_OBJECTIVE``, the
        electrical average power where a winch is modelled and the mechanical one otherwise (as for
        ``optimize`` and ``power_curve``).

    Returns
    -------
    Robustness
        The steady wind's average power, the summary over the seeds and the sweep's rows.

    Examples
    --------
    >>> import tetherwing as tw
    >>> res = tw.robustness("half-cycle", turbulence_intensity=0.05, seeds=2)
    >>> res.summary["seeds"]
    2
    """
    scenario = as_scenario(scenario)
    if objective not in POWER_COLUMNS:
        raise InputError(f"--objective {named(objective, POWER_COLUMNS)}: expected one of {', '.join(POWER_COLUMNS)}")
    require_int_in("--seeds", seeds, 2, MAX_SEEDS)
    require_int_in("--first-seed", first_seed, 0, 2**32 - seeds)
    try:
        ti = float(turbulence_intensity)
    except (TypeError, ValueError):
        ti = math.nan
    if not (math.isfinite(ti) and 0.0 <= ti <= 1.0):
        raise InputError(f"--turbulence-intensity: expected a finite number in [0, 1], got {shown(turbulence_intensity)}")
    check_executor(executor, scheduler)
    if resume and out is None:
        raise InputError("--resume needs --out FILE (the rows to continue)")
    if out is not None:
        if os.fspath(out) in ("", STDOUT):
            raise InputError("--out: expected a file name ending in .csv or .parquet (the rows, resumable)")
        check_sweep_output("--out", out, extra_files)
    with connected(executor, scheduler) as pool:  # a cluster connected before the steady run and any file
        steady_run = run_scenario(scenario, engine=engine, record=False)
        steady = steady_run.average_power(_METRIC[objective])
        turbulent = scenario.with_updates({"wind.model": "turbulence", "wind.turbulence_intensity": ti,
                                           "wind.lateral": bool(lateral), "wind.times_s": None,
                                           "wind.speeds_m_s": None, "wind.directions_deg": None, "wind.file": "",
                                           "wind.gust_m_s": None, "wind.direction_change_deg": None})
        frame = sweep(turbulent, {"wind.seed": (first_seed, first_seed + seeds - 1, seeds)}, workers=workers,
                      out=out, resume=resume, engine=engine, progress=progress, executor=executor,
                      scheduler=pool.client if pool is not None else scheduler)
    return Robustness(steady, ti, _stats(frame, steady, objective), frame, objective)
