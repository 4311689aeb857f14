"""``tetherwing presets``, ``show`` and ``parameters``."""

from __future__ import annotations

from ..scenario import load_preset, parameters_markdown, preset_names
from .common import EXIT_OK
from .exit_codes import epilog


def add_parsers(sub):
    p = sub.add_parser("presets", help="list the presets, one line each", epilog=epilog("presets"))
    p.set_defaults(func=presets)
    p = sub.add_parser("show", help="print a preset as a complete scenario file that can be edited and run",
                       epilog=epilog("show"))
    p.add_argument("preset", metavar="PRESET")
    p.set_defaults(func=show)
    p = sub.add_parser("parameters", help="print the reference of every scenario key (Markdown)",
                       epilog=epilog("parameters"))
    p.set_defaults(func=parameters)


def presets(args):
    names = preset_names()
    width = max(len(n) for n in names)
    for name in names:
        sc = load_preset(name)
        print(f"{name:<{width}}  {sc.data['description']}")
    return EXIT_OK


def show(args):
    print(load_preset(args.preset).to_yaml(), end="")
    return EXIT_OK


def parameters(args):
    print(parameters_markdown(), end="")
    return EXIT_OK
