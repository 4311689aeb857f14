"""The fast subset for development: `python -m pytest -q -m "not slow"`, documented in the README.

Truth: issue 20 (a fast subset documented in the README; test_bench_quick, 157 s, marked slow and run by CI).
"""

import ast
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _marked_slow(path, name):
    tree = ast.parse(path.read_text())
    fn = next(n for n in tree.body if isinstance(n, ast.FunctionDef) and n.name == name)
    return any(ast.unparse(d) == "pytest.mark.slow" for d in fn.decorator_list)


def test_the_fast_subset_is_documented_and_its_marker_registered():
    readme = (ROOT / "README.md").read_text()
    assert 'python -m pytest -q -m "not slow"' in readme
    pyproject = (ROOT / "pyproject.toml").read_text()
    assert re.search(r'markers = \[[^\]]*"slow: ', pyproject)  # registered (tomllib is Python 3.11+ only)
    ci = (ROOT / ".ci" / "run").read_text()
    quick = next(line for line in readme.splitlines() if line.startswith('pip install ".[test]"'))
    assert quick + "\n" in ci and " -m " not in quick.split("pytest", 1)[1]  # CI runs the Quick start's command: everything, slow included


def test_the_long_tests_are_marked_slow():
    for path, name in [("test_cli_commands.py", "test_bench_quick"), ("test_reproduce.py", "test_every_item_present"),
                       ("test_sweep.py", "test_a_second_process_resuming_at_once_is_refused"),
                       ("test_examples.py", "test_example_runs")]:
        assert _marked_slow(ROOT / "tests" / path, name), name
