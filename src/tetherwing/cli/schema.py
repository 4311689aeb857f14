"""``tetherwing schema``: the JSON Schema of scenario files, for editors that complete and check keys."""

from __future__ import annotations

import json

from ..io import STDOUT, atomic_write_text, check_output_file
from ..scenario import scenario_json_schema
from .common import EXIT_OK, output_name
from .exit_codes import epilog


def add_parser(sub):
    p = sub.add_parser("schema", help="print the JSON Schema of scenario files (for editors)", epilog=epilog("schema"),
                       description="JSON Schema (draft 2020-12) of scenario files, generated from the scenario "
                                   "schema: every key with its type, unit, range, choices and default; unknown "
                                   "keys refused; the sections chosen by system and schedule.kind.")
    p.add_argument("--out", metavar="FILE", help="write it to FILE instead of standard output ('-': standard output)")
    p.set_defaults(func=main)


def schema_text():
    """The schema as the command writes it: JSON, two-space indents, UTF-8, a final newline."""
    return json.dumps(scenario_json_schema(), indent=2, ensure_ascii=False) + "\n"


def main(args):
    out = args.out if args.out is not None else STDOUT
    check_output_file("--out", out, stdout_ok=True)
    atomic_write_text(out, schema_text(), stream_ok=True)
    if out != STDOUT:
        print(f"schema: {output_name(out)}")
    return EXIT_OK
