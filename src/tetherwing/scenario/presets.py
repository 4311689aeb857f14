"""Presets: scenario files shipped with the package, each citing its thesis table."""

from __future__ import annotations

import os
from collections.abc import Mapping
from importlib import resources
from pathlib import Path

from ..errors import InputError, named, shown
from .scenario import Scenario, load_scenario, scenario_from_text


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


def as_scenario(spec):
    """A Scenario from anything an entry point takes: every public function that runs a scenario reads it so.

    Parameters
    ----------
    spec : Scenario, str, os.PathLike or mapping
        A Scenario (returned as it is); a preset name (``"rrs"``, see ``preset_names``) or the path of a
        scenario file (as ``load``); or a mapping of sections, as a scenario file holds them
        (``{"system": "tethered-wing", "schedule": {"kind": "set"}, ...}``), validated like a file
        (relative paths in it are relative to the current folder).

    Returns
    -------
    Scenario

    Raises
    ------
    InputError
        One line: an unknown preset, a file that cannot be read, a mapping that is not a valid
        scenario, or anything else.

    Examples
    --------
    >>> import tetherwing as tw
    >>> tw.as_scenario("rrs").name
    'rrs'
    """
    if isinstance(spec, Scenario):
        return spec
    if isinstance(spec, Mapping):
        return Scenario(dict(spec), origin="scenario mapping")
    if isinstance(spec, (str, os.PathLike)):
        return load(spec)
    raise InputError("scenario: expected a preset name, the path of a scenario file, a mapping of sections or a "
                     f"Scenario, got {shown(spec)}")
