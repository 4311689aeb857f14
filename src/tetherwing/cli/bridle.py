"""``tetherwing bridle-table``: compute, export and plot the torque-maximising bridle law."""

from __future__ import annotations

import math

from ..control import TorqueMaxBridle
from ..errors import InputError
from ..io import atomic_save_figure, atomic_write_text, check_output_file
from .common import EXIT_OK, load_with_overrides, output_name, report_stream
from .exit_codes import epilog


def add_parser(sub):
    p = sub.add_parser("bridle-table", help="compute, export and plot the torque-maximising bridle table",
                       epilog=epilog("bridle-table"),
                       description="The quasi-static law of section 2.4 for a rigid-boom scenario with "
                                   "bridle.law: torque-max (grid from its bridle.table_* keys).")
    p.add_argument("scenario", metavar="PRESET|FILE")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    p.add_argument("--stroke", choices=("deploy", "return"), default="deploy",
                   help="deploy: maximise the torque; return: minimise it")
    p.add_argument("--csv", metavar="FILE", help="write theta_deg, theta_dot_rad_s, beta_deg ('-': standard output)")
    p.add_argument("--plot", metavar="PNG", help="write a contour plot")
    p.set_defaults(func=main)


def main(args):
    scenario = load_with_overrides(args.scenario, args.set)
    if args.csv is not None:
        check_output_file("--csv", args.csv, stdout_ok=True)
    if args.plot is not None:
        check_output_file("--plot", args.plot)
    built = scenario.build()
    laws = [ph.bridle for ph in built.schedule.phases if isinstance(ph.bridle, TorqueMaxBridle)]
    want = 1 if args.stroke == "deploy" else -1
    laws = [law for law in laws if law.sense == want]
    if not laws:
        raise InputError(f"{args.scenario}: bridle.law must be torque-max for a bridle table "
                         "(try: tetherwing bridle-table boom-variable)")
    table = laws[0].table(built.system)
    frame = table.to_frame()
    i0 = int(abs(table.theta_rad).argmin())
    j0 = int(abs(table.theta_dot_rad_s).argmin())
    report = report_stream(args.csv)  # standard output carries the CSV alone
    print(f"{args.stroke} table: {table.theta_rad.size} x {table.theta_dot_rad_s.size} nodes, "
          f"theta {math.degrees(table.theta_rad[0]):g}..{math.degrees(table.theta_rad[-1]):g} deg, "
          f"theta' {table.theta_dot_rad_s[0]:g}..{table.theta_dot_rad_s[-1]:g} rad/s; "
          f"beta*(0, 0) = {math.degrees(table.beta_rad[i0, j0]):.3f} deg", file=report)
    if args.csv:
        atomic_write_text(args.csv, frame.to_csv(index=False), stream_ok=True)
        print(f"table: {output_name(args.csv)}", file=report)
    if args.plot:
        from ..plotting import bridle_table_figure  # here: matplotlib slows every command's start

        atomic_save_figure(bridle_table_figure(table), args.plot, dpi=110, stream_ok=True)
        print(f"plot: {args.plot}", file=report)
    return EXIT_OK
