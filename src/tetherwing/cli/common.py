"""Shared pieces of the commands: loading scenarios with --set, and error handling."""

from __future__ import annotations

import sys

from ..errors import InputError, named, shown
from ..io import STDOUT, parse_value
from ..scenario import load
from ..scenario.schema import schema_names

from .exit_codes import EXIT_BAD_INPUT, EXIT_INCOMPLETE, EXIT_OK, fail  # noqa: F401 (the commands' names)


def parse_assignments(items, flag="--set"):
    """['key=value', ...] -> {key: typed value}."""
    out = {}
    for item in items or ():
        key, sep, value = item.partition("=")
        if not sep or not key.strip():
            raise InputError(f"{flag}: expected KEY=VALUE, e.g. {flag} schedule.beta1_deg=60, got {shown(item)}")
        out[key.strip()] = parse_value(value.strip(), origin=f"{flag} {named(key.strip(), schema_names())}")
    return out


def load_with_overrides(spec, assignments, engine=None, reeling_factors=False):
    """Scenario from a preset or file, ``--reeling-factors`` applied at its own wind speed, then ``--set`` values
    and ``--engine`` (so that ``--set wind.speed_m_s=8`` scales a schedule given as reeling factors)."""
    scenario = load(spec)
    updates = parse_assignments(assignments)
    if engine is not None:
        updates["solver.engine"] = engine
    if reeling_factors:
        scenario = scenario.with_reeling_factors()
    return scenario.with_updates(updates) if updates else scenario


def add_reeling_factors(parser):
    """The ``--reeling-factors`` flag of the commands that run a scenario."""
    parser.add_argument("--reeling-factors", action="store_true",
                        help="give every reel speed of the schedule as its reeling factor f = l'/V_inf at the "
                             "scenario's own wind speed, before --set: the schedule then scales with the wind "
                             "(--set wind.speed_m_s=8), the return stroke's derived speeds following "
                             "(Scenario.with_reeling_factors)")


def add_executor(parser, what="points", threads=True):
    """The ``--executor`` and ``--scheduler`` options of the commands that run many scenarios (``what``; without
    ``threads`` the threads executor is not offered: the optimal-control starts)."""
    from ..sweep.pools import EXECUTORS  # the command's own module imports the pools anyway
    choices = EXECUTORS if threads else tuple(e for e in EXECUTORS if e != "threads")
    if threads:
        local = ("on --workers threads of this process for the compiled engine, which runs them in parallel with no "
                 "start-up, and on processes for another (auto, the default), on local processes (local), on "
                 "threads (threads)")
    else:
        local = "on --workers local processes (auto, the default, or local)"
    parser.add_argument("--executor", choices=choices, default="auto", help=f"the {what} {local}, or on a Dask cluster")
    parser.add_argument("--scheduler", metavar="ADDRESS", help="Dask scheduler address for --executor dask")


def report_stream(*outputs):
    """Where the human-readable report goes: standard error when one of ``outputs`` is standard output."""
    return sys.stderr if STDOUT in outputs else sys.stdout


def output_name(path):
    """An output as the report names it."""
    return "standard output" if path == STDOUT else str(path)
