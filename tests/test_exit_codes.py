"""Every command's exit status is documented: at the end of its --help, and in the README's table.

Truth: issue 20 ("document the exit codes of every command") and tetherwing.cli.exit_codes, the one table both
are made from; the behaviour behind each row is tested where the command is (run and animate 1: test_cli,
test_hostile_cli_table; power-curve 1: test_power_curve_summary; optimize 1: test_optimize).
"""

import argparse
import re
from pathlib import Path

from tetherwing.cli.exit_codes import EXIT_CODES, epilog, markdown_table
from tetherwing.cli.main import build_parser

README = Path(__file__).resolve().parents[1] / "README.md"


def _subparsers():
    parser = build_parser()
    return next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction)).choices


def test_every_command_has_its_exit_status_in_its_help():
    commands = _subparsers()
    assert set(commands) == set(EXIT_CODES)
    for name, sub in commands.items():
        assert sub.epilog == epilog(name)
        text = sub.format_help()
        assert "exit status: 0" in text and "2 bad input" in " ".join(text.split()), name


def test_the_readme_table_is_the_generated_one():
    block = re.search(r"<!-- exit-codes: begin -->\n(.*?)\n<!-- exit-codes: end -->", README.read_text(), re.S)
    assert block is not None and block.group(1) == markdown_table()
