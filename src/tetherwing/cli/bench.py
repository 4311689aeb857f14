"""``tetherwing bench``: engine speed at matched accuracy (see tetherwing.bench)."""

from __future__ import annotations

import math

from ..bench import run_bench, to_json
from ..errors import InputError, require_int_in, shown
from .common import EXIT_OK
from .commands import command_help
from .exit_codes import epilog


def add_parser(sub):
    p = sub.add_parser("bench", help=command_help("bench"),
                       epilog=epilog("bench"),
                       description="Time rrs (3 sets), rrs-realistic-tuned, clrs and boom-fixed (4 cycles) with "
                                   "both engines (the compiled one with each Runge-Kutta pair, scipy with DOP853), "
                                   "each at the loosest tolerance within --accuracy of scipy DOP853 at rtol 1e-12; "
                                   "where the "
                                   "ocp extra is installed, also one optimal-control solve of the ideal RRS.")
    p.add_argument("--repeats", type=int, default=7, help="timed repeats per compiled case (median)")
    p.add_argument("--accuracy", type=float, default=1e-6, help="|dP/P| each engine must reach")
    p.add_argument("--quick", action="store_true",
                   help="rrs and rrs-realistic-tuned only, a coarse tolerance ladder, a 40-point sweep, the warm start "
                        "only (no cold start)")
    p.add_argument("--json", action="store_true", help="also print the figures as JSON")
    p.set_defaults(func=main)


def main(args):
    require_int_in("--repeats", args.repeats, 1, 1000)
    if not (math.isfinite(args.accuracy) and 0.0 < args.accuracy < 1.0):
        raise InputError(f"--accuracy: expected a relative accuracy |dP/P| in (0, 1), got {shown(args.accuracy)}")
    from ..ocp.bench import ocp_timing

    figures = run_bench(repeats=args.repeats, accuracy=args.accuracy, quick=args.quick)
    figures["optimal_control"] = ocp_timing()  # beside the engines' figures (None without the ocp extra)
    if args.json:
        print(to_json(figures))
    return EXIT_OK
