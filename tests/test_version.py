"""The package states its version once in code; pyproject.toml must say the same."""

import tomllib
from pathlib import Path

import tetherwing


def test_version_matches_pyproject():
    meta = tomllib.loads((Path(__file__).parents[1] / "pyproject.toml").read_text())
    assert meta["project"]["version"] == tetherwing.__version__
