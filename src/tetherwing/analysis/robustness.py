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

from ..errors import InputError, require_int_in, shown
from ..io import STDOUT
from ..simulation import run_scenario
from ..sweep import sweep
from ..sweep.runner import check_sweep_output

MAX_SEEDS = 100_000


@dataclass
class Robustness:
    """What turbulence does to a scenario (see ``robustness``).

    Attributes
    ----------
    steady_power_W : float or None
        Average power in the steady wind [W].
    summary : dict
        ``seeds``, ``completed_fraction``, ``stall_fraction`` (runs that stalled), ``slack_fraction``
        (runs whose tether went slack), ``mean_W``, ``std_W``, ``p5_W``, ``p95_W`` (over completed
        runs) and ``mean_over_steady`` [-].
    frame : pandas.DataFrame
        The sweep's rows, one per seed.
    """

    steady_power_W: Optional[float]
    turbulence_intensity: float
    summary: Dict = field(default_factory=dict)
    frame: object = None


def _stats(frame, steady):
    n = len(frame)
    done = frame[frame["completed"].astype(bool)]
    p = done["average_power_W"].to_numpy(float)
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
               resume=False, engine=None, progress=False, extra_files=()):
    """Fly ``scenario`` in ``seeds`` turbulent winds of the given intensity and compare with the steady wind.

    Parameters
    ----------
    scenario : Scenario
        Flown as it is (its wind, steady or not) for the reference, and with ``wind.model:
        turbulence`` at its ``wind.speed_m_s`` for the seeds.
    turbulence_intensity : float
        sigma_u / V [-], in [0, 1].
    seeds : int
        Realisations, seeds ``first_seed`` .. ``first_seed + seeds - 1``.
    out, resume, workers, engine, progress
        As for ``tetherwing.sweep``; ``resume`` needs ``out``.
    extra_files : sequence of (path, role)
        Files the caller writes beside ``out`` afterwards (the command's histogram), checked with it
        before any work.

    Returns
    -------
    Robustness
    """
    require_int_in("--seeds", seeds, 2, MAX_SEEDS)
    require_int_in("--first-seed", first_seed, 0, 2**32 - seeds)
    try:
        ti = float(turbulence_intensity)
    except (TypeError, ValueError):
        ti = math.nan
    if not (math.isfinite(ti) and 0.0 <= ti <= 1.0):
        raise InputError(f"--turbulence-intensity: expected a finite number in [0, 1], got {shown(turbulence_intensity)}")
    if resume and out is None:
        raise InputError("--resume needs --out FILE (the rows to continue)")
    if out is not None:
        if os.fspath(out) in ("", STDOUT):
            raise InputError("--out: expected a file name ending in .csv or .parquet (the rows, resumable)")
        check_sweep_output("--out", out, extra_files)
    steady = run_scenario(scenario, engine=engine, record=False).average_power()
    turbulent = scenario.with_updates({"wind.model": "turbulence", "wind.turbulence_intensity": ti,
                                       "wind.lateral": bool(lateral), "wind.times_s": None, "wind.speeds_m_s": None,
                                       "wind.directions_deg": None, "wind.file": "", "wind.gust_m_s": None,
                                       "wind.direction_change_deg": None})
    frame = sweep(turbulent, {"wind.seed": (first_seed, first_seed + seeds - 1, seeds)}, workers=workers, out=out,
                  resume=resume, engine=engine, progress=progress)
    return Robustness(steady, ti, _stats(frame, steady), frame)
