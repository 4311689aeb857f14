"""``tetherwing reproduce``: the thesis's tables and figures beside tetherwing's."""

from __future__ import annotations

from ..io import check_output_dir, check_side_dir
from .common import EXIT_OK
from .exit_codes import epilog


def add_parser(sub):
    p = sub.add_parser("reproduce", help="write the reproduction report (Markdown, HTML, figures, data)",
                       epilog=epilog("reproduce"),
                       description="Every table and figure of chapters 2-4 and Appendix B B.2, computed by "
                                   "tetherwing, side by side with what the thesis publishes.")
    p.add_argument("--out", default="report", metavar="DIR", help="report folder (default ./report)")
    p.add_argument("--quick", action="store_true", help="coarser scans, same items (about 20 s)")
    p.set_defaults(func=main)


def main(args):
    from ..reproduce import reproduce  # here: pandas and matplotlib slow every command's start

    check_output_dir("--out", args.out)
    # every figure, table and page the report writes there: none may be a link or a special file
    check_side_dir("--out", args.out, args.out, "report folder", ["report.md", "report.html"],
                   contents={".png", ".csv", ".html", ".md"})
    reproduce(args.out, quick=args.quick)
    return EXIT_OK
