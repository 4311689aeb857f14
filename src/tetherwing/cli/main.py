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


_ARGV = []  # the command line being parsed, so that its own text is never quoted back (see _Parser.error)


def _vocabulary(parser, words=None):
    """Every option, command name and choice a parser (and its subparsers) defines."""
    words = set() if words is None else words
    for action in parser._actions:
        words.update(action.option_strings)
        if isinstance(action, argparse._SubParsersAction):
            for name, sub in action.choices.items():
                words.add(name)
                _vocabulary(sub, words)
        elif action.choices:
            words.update(str(c) for c in action.choices)
    return words


def unquoted(message, argv, known):
    """``message`` with every word of ``argv`` that ``known`` does not define replaced by its length.

    argparse quotes what it did not understand (``invalid choice: 'x'``, ``unrecognized arguments:
    ...``); the command line may carry anything, so its words are named by length only.
    """
    words = set(argv) | {w.partition("=")[2] for w in argv if w.startswith("-") and "=" in w}  # --opt=value
    for word in sorted({w for w in words if w not in known and len(w) >= 2}, key=len, reverse=True):
        for form in (repr(word), word):
            message = message.replace(form, f"({len(word)} characters)")
    return message


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        # one line, like every other bad-input error; the usage is one --help away
        message = unquoted(message, _ARGV, _vocabulary(self) | {self.prog, *self.prog.split()})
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


def _printable_streams():
    """Standard output and error that escape what they cannot encode (a file name of undecodable bytes)
    instead of raising UnicodeEncodeError in the middle of a report."""
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.reconfigure(errors="backslashreplace")
        except (AttributeError, ValueError, OSError):  # a replaced stream (StringIO, a notebook's) keeps its own
            pass


def main(argv=None):
    _printable_streams()
    parser = build_parser()
    _ARGV[:] = list(sys.argv[1:] if argv is None else argv)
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
