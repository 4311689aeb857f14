"""``tetherwing sweep`` and ``tetherwing plot-sweep``."""

from __future__ import annotations

import os
import sys
from pathlib import Path

from ..engines import ENGINES

from ..errors import InputError
from ..io import atomic_save_figure, check_output_file
from ..sweep import make_spec, parse_vary, read_table, run_sweep
from ..sweep.store import csv_text
from .common import EXIT_OK, add_executor, add_reeling_factors, load_with_overrides
from .commands import command_help
from .exit_codes import epilog


def add_parsers(sub):
    p = sub.add_parser("sweep", help=command_help("sweep"),
                       epilog=epilog("sweep"),
                       description="Evaluate a preset or scenario over a grid of keys (or random/LHS samples "
                                   "within bounds), in parallel; results are written incrementally.")
    p.add_argument("scenario", metavar="PRESET|FILE")
    p.add_argument("--vary", action="append", default=[], metavar="KEY=START:STOP:N",
                   help="a varied key: a grid of N points, or KEY=LO:HI bounds with --random/--lhs (repeatable)")
    p.add_argument("--random", type=int, metavar="N", help="N uniform random samples within the --vary bounds")
    p.add_argument("--lhs", type=int, metavar="N", help="N Latin-hypercube samples within the --vary bounds")
    p.add_argument("--seed", type=int, default=0, help="seed of --random/--lhs (default 0)")
    p.add_argument("--workers", type=int, default=1, help="local workers: threads or processes (--executor; default 1)")
    p.add_argument("--out", metavar="FILE", help="results file, .parquet or .csv (default: CSV on stdout)")
    p.add_argument("--resume", action="store_true", help="continue an interrupted sweep into --out")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="fixed overrides of the base")
    add_reeling_factors(p)
    p.add_argument("--engine", default=None, choices=sorted(ENGINES), help="integration engine (overrides solver.engine)")
    add_executor(p)
    p.add_argument("--chunk", type=int, default=16, help="points per task (default 16)")
    p.add_argument("--quiet", action="store_true", help="no progress display")
    p.set_defaults(func=sweep_main)

    p = sub.add_parser("plot-sweep", help=command_help("plot-sweep"),
                       epilog=epilog("plot-sweep"),
                       description="1D: a column against --x, one line per value of --y; 2D (--map): a heatmap "
                                   "over --x and --y. Failed points are marked, not hidden.")
    p.add_argument("file", metavar="FILE")
    p.add_argument("--x", required=True, metavar="KEY")
    p.add_argument("--y", metavar="KEY", help="second key: one line per value (or the map's second axis)")
    p.add_argument("--z", default="average_power_W", metavar="COLUMN", help="column to plot (default average_power_W)")
    p.add_argument("--map", action="store_true", help="draw a 2D map over --x and --y")
    p.add_argument("--out", metavar="PNG", help="figure file (default: FILE with .png)")
    p.set_defaults(func=plot_main)


def sweep_main(args):
    scenario = load_with_overrides(args.scenario, args.set, reeling_factors=args.reeling_factors)
    need_n = args.random is None and args.lhs is None
    axes = [parse_vary(v, need_count=need_n) for v in args.vary]
    spec = make_spec(scenario, axes, random=args.random, lhs=args.lhs, seed=args.seed, engine=args.engine)
    if args.resume and not args.out:
        raise InputError("--resume needs --out FILE")
    frame = run_sweep(scenario, spec, out=args.out, resume=args.resume, workers=args.workers,
                      executor=args.executor, scheduler=args.scheduler, chunk=args.chunk, progress=not args.quiet)
    ok = int(frame["completed"].sum())
    if args.out:
        print(f"{len(frame)} points ({ok} completed, {len(frame) - ok} not) in {args.out}; "
              f"{frame.attrs['computed']} computed by this run")
    else:
        sys.stdout.write(csv_text(frame))
    return EXIT_OK


def plot_main(args):
    from ..plotting import sweep_figure
    path = Path(args.file)
    out = args.out if args.out is not None else str(path.with_suffix(".png"))
    check_output_file("--out", out)
    if os.path.realpath(out) == os.path.realpath(path):
        raise InputError(f"--out {out}: is the sweep file itself; expected another file name")
    frame = read_table(path)
    if not {"point", "completed"} <= set(frame.columns):
        raise InputError(f"{args.file}: not a tetherwing sweep (no 'point' and 'completed' columns); expected a "
                         "file written by tetherwing sweep --out")
    if len(frame) == 0:
        raise InputError(f"{args.file}: the sweep has no rows; expected at least one point")
    from ..scenario.schema import schema_names
    from ..sweep import RESULT_COLUMNS
    fig = sweep_figure(frame, args.x, args.y, args.z, heatmap=args.map,
                       known=schema_names() | set(RESULT_COLUMNS) | {"point"})
    atomic_save_figure(fig, out, dpi=110, stream_ok=True)
    print(f"figure: {out}")
    return EXIT_OK
