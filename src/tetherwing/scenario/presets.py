"""Presets: scenario files shipped with the package, each citing its thesis table."""

from __future__ import annotations

import os
from importlib import resources
from pathlib import Path

from ..errors import InputError, named
from .scenario import load_scenario, scenario_from_text


def _files():
    root = resources.files("tetherwing.presets")
    return {Path(p.name).stem: p for p in root.iterdir() if p.name.endswith(".yaml")}


def preset_names():
    """Names of the shipped presets, sorted."""
    return sorted(_files())


def preset_text(name):
    files = _files()
    if name not in files:
        raise InputError(f"unknown preset {named(name, files)}; presets: {', '.join(sorted(files))}")
    return files[name].read_text(encoding="utf-8")


def load_preset(name):
    """The preset ``name`` as a validated Scenario."""
    return scenario_from_text(preset_text(name), origin=f"preset {name}")


def load(spec):
    """A scenario from a file path if one exists there, else from a preset name."""
    path = Path(spec)
    exists = os.path.exists(path)  # False, not an error, for a name too long for the file system
    if path.suffix in (".yaml", ".yml") or exists:
        if not exists:
            raise InputError(f"{spec}: no such scenario file (presets: {', '.join(preset_names())})")
        return load_scenario(path)
    if spec in _files():
        return load_preset(spec)
    raise InputError(f"{spec} is neither a scenario file nor a preset; presets: {', '.join(preset_names())}")
