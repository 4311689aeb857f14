"""Entry point of the ``tetherwing`` command."""

from __future__ import annotations

import argparse
import sys

from .. import __version__
from ..errors import InputError
from . import (analyze, animate, bench, bridle, catalog, optimal_control, optimize, power_curve, reproduce, robustness,
               run, schema, sweep)
from .common import fail

COMMANDS = (run.add_parser, catalog.add_parsers, bridle.add_parser, sweep.add_parsers, bench.add_parser, reproduce.add_parser,
            optimize.add_parser, optimal_control.add_parser, power_curve.add_parser, robustness.add_parser,
            analyze.add_parser, animate.add_parser, schema.add_parser)


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        # one line, like every other bad-input error; the usage is one --help away
        raise SystemExit(fail(f"{message} (see {self.prog} --help)"))


def build_parser():
    parser = _Parser(prog="tetherwing", description="Simulate 2D tethered wings for airborne wind energy "
                     "(rigid boom and reeled tether), after Ramesh (2014).")
    parser.add_argument("--version", action="version", version=f"tetherwing {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    for add in COMMANDS:
        add(sub)
    return parser


def _compile_notice(what):
    print(f"tetherwing: compiling {what} on first use (about a minute; cached for later runs)", file=sys.stderr,
          flush=True)


def main(argv=None):
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.command in ("run", "sweep", "optimize", "analyze", "reproduce", "bench", "power-curve", "robustness",
                        "animate"):
        from ..engines import compiled
        compiled.ON_COMPILE = _compile_notice
    try:
        return args.func(args)
    except InputError as exc:
        return fail(str(exc))
    except KeyboardInterrupt:
        print("tetherwing: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
