"""``tetherwing run``: simulate a preset or scenario file."""

from __future__ import annotations

import argparse
from pathlib import Path

from ..engines import ENGINES
from ..errors import InputError
from ..io import check_output_dir, check_side_dir, check_timeseries_output, write_timeseries
from ..results import METRICS
from ..sampling import MAX_DT_S, MIN_DT_S, check_dt
from ..simulation import run_scenario
from .common import EXIT_INCOMPLETE, EXIT_OK, add_reeling_factors, load_with_overrides, output_name, report_stream
from .text_report import summary
from .commands import command_help
from .exit_codes import epilog


def add_parser(sub):
    p = sub.add_parser("run", help=command_help("run"), epilog=epilog("run"),
                       description="Simulate a preset or scenario file and print the verdict and average power.")
    p.add_argument("scenario", metavar="PRESET|FILE", help="preset name (see 'tetherwing presets') or YAML file")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override a scenario key, e.g. --set schedule.beta1_deg=60 (repeatable)")
    add_reeling_factors(p)
    p.add_argument("--metric", choices=METRICS, default="accurate",
                   help="metric of the headline average power: accurate (exact energy integral, default) or "
                        "thesis (trapezoidal rule on Appendix A's output times)")
    p.add_argument("--engine", default=None, choices=sorted(ENGINES), help="integration engine (overrides solver.engine)")
    p.add_argument("--json", action="store_true", help="print one JSON object instead of the table")
    p.add_argument("--plots", metavar="DIR", help="write PNG figures to DIR")
    p.add_argument("--timeseries", "--csv", metavar="FILE", action=_Named, dest="timeseries",
                   help="write the time series to FILE, in the format its suffix names: .csv (metadata in "
                        "FILE.meta.json), .parquet, .arrow or .feather (metadata in the schema); '-': CSV on standard "
                        "output, the summary then goes to standard error. --csv is the same option")
    p.add_argument("--dt", metavar="SECONDS", help="sample the time series (and the figures) every SECONDS from the "
                                                   "integrator's dense output, exact to its tolerance "
                                                   f"[{MIN_DT_S:g}, {MAX_DT_S:g}]; default: the solver's own instants")
    p.set_defaults(func=main, timeseries_flag="--timeseries")
    return p


class _Named(argparse.Action):
    """Store the value and which spelling gave it (``--csv`` or ``--timeseries``), for the messages."""

    def __call__(self, parser, namespace, values, option_string=None):
        setattr(namespace, self.dest, values)
        setattr(namespace, "timeseries_flag", option_string)


def main(args):
    scenario = load_with_overrides(args.scenario, args.set, args.engine, reeling_factors=args.reeling_factors)
    out = args.timeseries
    if out is not None:
        check_timeseries_output(args.timeseries_flag, out)
    if args.plots is not None:
        check_output_dir("--plots", args.plots)
        from ..plotting.figures import FIGURES, figure_name  # every figure a run may write there
        check_side_dir("--plots", args.plots, args.plots, "folder", [figure_name(scenario.name, k) for k in FIGURES])
    dt = None
    if args.dt is not None:
        dt = check_dt(args.dt, "--dt")
        if out is None and args.plots is None:
            raise InputError("--dt: samples the time series of --timeseries FILE or the figures of --plots DIR; "
                             "give one of them")
    report = report_stream(out)  # standard output carries the CSV alone
    # a law that holds alpha is recorded too: its tracking error is measured on the samples (Result.alpha_tracking)
    record = bool(args.plots or out) or _tracks_alpha(scenario)
    result = run_scenario(scenario, metric=args.metric, record=record, sample_dt=dt)
    if args.json:
        print(result.to_json(indent=2), file=report)
    else:
        print(summary(result, scenario), file=report)
    if out:
        frame = result.to_pandas()
        written = write_timeseries(frame, out, frame.attrs, flag=args.timeseries_flag)
        if not args.json:
            side = f" (metadata in {written[1]})" if len(written) > 1 else ""
            print(f"time series: {output_name(out)}, {len(frame)} rows{side}", file=report)
    if args.plots:
        paths = result.plot(Path(args.plots))
        if not args.json:
            print(f"figures: {len(paths)} PNG files in {args.plots}", file=report)
    return EXIT_OK if result.completed else EXIT_INCOMPLETE


def _tracks_alpha(scenario):
    """Whether a phase of the scenario holds its angle of attack (the alpha-tracking law, or a replay tracking it)."""
    d = scenario.data
    return (d.get("schedule", {}).get("bridle_law") == "alpha-tracking"
            or d.get("schedule", {}).get("bridle") == "alpha-tracking"
            or d.get("bridle", {}).get("law") == "alpha-tracking")
