"""A start that does not wait: ``import tetherwing`` and ``tetherwing --help`` load no numerical library, and a
command imports its own module only.

Truth: issue 22 ("a start that does not wait"): the subcommands are imported when called; the public names of
the package are imported at their first use and are the same objects as before.
"""

import subprocess
import sys

import pytest

HEAVY = ("numba", "numpy", "scipy", "pandas", "matplotlib")


def modules_after(code):
    out = subprocess.run([sys.executable, "-c", code + "\nimport sys\nprint(' '.join(sorted(sys.modules)))"],
                         capture_output=True, text=True, check=True)
    return set(out.stdout.split())


@pytest.mark.parametrize("code", [
    "import tetherwing",
    "from tetherwing.cli.main import main\ntry:\n    main(['--help'])\nexcept SystemExit:\n    pass",
    "from tetherwing.cli.main import main\ntry:\n    main(['nosuch'])\nexcept SystemExit:\n    pass",
])
def test_the_start_loads_no_numerical_library(code):
    loaded = modules_after(code)
    assert not [m for m in HEAVY if m in loaded]


def test_a_command_imports_its_own_module_only():
    loaded = modules_after("from tetherwing.cli.main import main\nmain(['presets'])")
    cli = {m for m in loaded if m.startswith("tetherwing.cli.")}
    assert cli == {"tetherwing.cli.main", "tetherwing.cli.commands", "tetherwing.cli.exit_codes",
                   "tetherwing.cli.catalog", "tetherwing.cli.common"}


def test_the_public_names_are_the_modules_objects():
    import tetherwing as tw
    from tetherwing.optimize.power_curve import power_curve
    from tetherwing.simulation import run_scenario
    from tetherwing.sweep import sweep

    import tetherwing.power_curve.aep  # noqa: F401  the subpackages of the entry points' names, imported
    import tetherwing.sweep.store  # noqa: F401
    assert tw.run is run_scenario and tw.power_curve is power_curve and tw.sweep is sweep
    assert set(tw.__all__) <= set(dir(tw))
    for name in tw.__all__:
        assert getattr(tw, name) is not None
    with pytest.raises(AttributeError, match="no attribute 'nosuch'"):
        tw.nosuch


def test_the_full_parser_has_every_command_and_the_table_every_commands_help():
    import argparse

    from tetherwing.cli.commands import COMMANDS
    from tetherwing.cli.main import build_parser
    sub = next(a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction))
    assert list(sub.choices) == list(COMMANDS)
    assert {a.dest: a.help for a in sub._choices_actions} == {n: h for n, (_, h) in COMMANDS.items()}
