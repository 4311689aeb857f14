"""The layering contract (pyproject.toml [tool.importlinter]) holds: the physics never imports the edge."""

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def test_import_contracts_kept():
    exe = shutil.which("lint-imports") or str(Path(sys.executable).parent / "lint-imports")
    if not Path(exe).exists():
        pytest.fail("import-linter is a test dependency; install the test extras")
    r = subprocess.run([exe, str(ROOT / "pyproject.toml")], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "broken" not in r.stdout.lower().replace("0 broken", "")


def test_physics_modules_import_no_edge_library():
    import tetherwing.physics as phys
    for name in ("matplotlib", "yaml", "pandas", "scipy"):
        for mod in ("aerodynamics", "boom", "bridle", "dynamics", "layout", "loyd", "polar", "tether"):
            src = (Path(phys.__file__).parent / f"{mod}.py").read_text()
            assert f"import {name}" not in src and f"from {name}" not in src
