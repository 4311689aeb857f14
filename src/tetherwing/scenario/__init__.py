"""Scenario files: strict validation, presets, and the build into model objects."""

from .docs import parameters_markdown
from .json_schema import scenario_json_schema
from .presets import as_scenario, load, load_preset, preset_names, preset_text
from .scenario import Scenario, load_scenario, scenario_from_text

__all__ = ["Scenario", "as_scenario", "load", "load_preset", "load_scenario", "parameters_markdown", "preset_names",
           "preset_text", "scenario_from_text", "scenario_json_schema"]
