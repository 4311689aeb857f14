"""The examples in examples/ run and say what they should."""

import subprocess
import sys
from pathlib import Path

import pytest

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


@pytest.mark.slow
@pytest.mark.parametrize("name,needle", [
    ("quick_api.py", "completed: True - engine: compiled"),  # the engine its comment names
    ("custom_schedule.py", "completed: True"),
    ("bridle_table.py", "beta* at theta = 0, theta' = 0: 45.00 deg"),
    # the gallery's examples (the docs build runs them too): the README's numbers
    ("plot_run_a_preset.py", "last cycle: 5.383 W (accurate), 5.383 W (thesis metric)"),
    ("plot_compare_metrics.py", "N =   7000: accurate   717.69 W, thesis metric   923.88 W"),
    ("plot_sweep.py", "65.0       True                      706.905"),  # beta1 of Table 4.4, 1 set
])
def test_example_runs(name, needle, tmp_path):
    r = subprocess.run([sys.executable, str(EXAMPLES / name), str(tmp_path)], capture_output=True, text=True,
                       timeout=600, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert needle in r.stdout


def test_notebooks_are_stored_without_outputs():
    """The tutorial is executed in CI and by the docs build; the repository holds only its source."""
    import json

    notebooks = sorted((EXAMPLES / "notebooks").glob("*.ipynb"))
    assert notebooks, "examples/notebooks/ holds no notebook"
    for path in notebooks:
        cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
        code = [c for c in cells if c["cell_type"] == "code"]
        assert code, path.name
        stored = [i for i, c in enumerate(code) if c.get("outputs") or c.get("execution_count") is not None]
        assert not stored, f"{path.name}: code cells {stored} hold outputs; clear them before committing"
