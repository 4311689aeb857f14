"""One sweep point -> one flat row of results (failed and invalid points are rows too)."""

from __future__ import annotations

import json

from ..errors import InputError
from ..scenario import Scenario
from ..simulation import run_many

# columns every row has, in order, after the point index and the varied keys
RESULT_COLUMNS = (
    "completed", "failure_reason", "failure_stall", "failure_phase", "failure_t_s", "failure_message",
    "average_power_W", "average_power_thesis_W", "loyd_ratio", "segments_completed", "segment_duration_s",
    "segment_energy_J", "segment_durations_s", "segment_powers_W", "phase_energies_J", "phase_durations_s",
    "tension_min_N", "tension_max_N", "negative_tension_s", "average_power_electrical_W", "slack_s", "snaps",
    "snap_loss_J", "winch_limit_s", "steps", "rhs_evaluations",
)
# list-valued columns (per cycle or set, per phase): Arrow lists of float64 in Parquet, JSON arrays in CSV;
# NaN where a cycle or set has no average power
LIST_COLUMNS = ("segment_durations_s", "segment_powers_W", "phase_energies_J", "phase_durations_s")
# the type of every result column, so that a table read back (CSV above all) has the types it was written with
COLUMN_TYPES = {c: "float" for c in RESULT_COLUMNS}
COLUMN_TYPES.update({"completed": "bool", "failure_reason": "str", "failure_stall": "str", "failure_message": "str",
                     "failure_phase": "int", "segments_completed": "int", "snaps": "int", "steps": "int",
                     "rhs_evaluations": "int", "point": "int", **{c: "list" for c in LIST_COLUMNS}})

_BASE = {}


def _base(data, base_dir):
    """The validated base scenario, built once per worker process (the last one kept; threads of one process that
    build it at once each get an equal one)."""
    key = (json.dumps(data, sort_keys=True, default=str), str(base_dir))
    base = _BASE.get(key)
    if base is None:
        base = Scenario(data, base_dir=base_dir, origin="sweep base")
        _BASE.clear()
        _BASE[key] = base
    return base


def _nan(x):
    return float("nan") if x is None else float(x)


def result_row(result):
    f = result.failure
    last = result.last_complete_segment()
    ten = result.tension
    col = result.phases.column  # the phases' columns: a row makes no phase record
    return {
        "completed": bool(result.completed),
        "failure_reason": "" if f is None else f.reason,
        "failure_stall": "" if f is None or f.stall is None else f.stall,
        "failure_phase": -1 if f is None else int(f.phase_index),
        "failure_t_s": float("nan") if f is None else float(f.t_s),
        "failure_message": "" if f is None else f.message,
        "average_power_W": _nan(result.average_power("accurate")),
        "average_power_thesis_W": _nan(result.average_power("thesis")),
        "loyd_ratio": _nan(result.loyd_ratio("accurate")),
        "segments_completed": sum(s.completed for s in result.segments),
        "segment_duration_s": float("nan") if last is None else last.duration_s,
        "segment_energy_J": float("nan") if last is None else last.energy_J,
        "segment_durations_s": [float(s.duration_s) for s in result.segments],
        "segment_powers_W": [_nan(s.average_power_accurate_W) for s in result.segments],
        "phase_energies_J": [float(v) for v in col("energy_J")],
        "phase_durations_s": [float(v) for v in col("duration_s")],
        "tension_min_N": float("nan") if ten is None else ten.min_N,
        "tension_max_N": float("nan") if ten is None else ten.max_N,
        "negative_tension_s": float("nan") if ten is None else ten.negative_duration_s,
        "average_power_electrical_W": _nan(result.average_power("electrical")),
        "slack_s": float(sum(col("slack_s"))),
        "snaps": int(sum(col("snaps"))),
        "snap_loss_J": float(sum(col("snap_loss_J"))),
        "winch_limit_s": float(sum(col("winch_limit_s"))),
        "steps": int(result.solver["steps"]),
        "rhs_evaluations": int(result.solver["rhs_evaluations"]),
    }


def invalid_row(message):
    row = {c: float("nan") for c in RESULT_COLUMNS}
    row.update(completed=False, failure_reason="invalid", failure_stall="", failure_phase=-1,
               failure_message=message, segments_completed=0, snaps=0, steps=0, rhs_evaluations=0,
               **{c: [] for c in LIST_COLUMNS})
    return row


def evaluate_chunk(base_data, base_dir, engine, chunk):
    """Run [(point index, {key: value}), ...] on the base scenario; returns one row per point. The points that are
    valid scenarios are run as one batch (``simulation.run_many``)."""
    base = _base(base_data, base_dir)
    rows, valid = [], []
    for index, values in chunk:
        row = {"point": int(index), **values}
        try:
            valid.append((row, base.with_updates(values)))
        except InputError as exc:
            row.update(invalid_row(str(exc)))
        rows.append(row)
    results = run_many([scenario for _, scenario in valid], engine=engine)
    for (row, _), result in zip(valid, results):
        row.update(result_row(result))
    return rows
