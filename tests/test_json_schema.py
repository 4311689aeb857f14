"""``tetherwing schema``: the JSON Schema of scenario files agrees with tetherwing's own validation.

Truth: scenario/schema.py (the Field table) and Scenario's validation. Every shipped preset
validates; what tetherwing refuses key by key (unknown keys, wrong types, out of range, another
system's section) the schema refuses too. Only the cross-key rules (scenario/checks.py) are
tetherwing's alone.
"""

import copy
import json

import jsonschema
import pytest
import yaml

import tetherwing as tw
from tetherwing.cli.main import main
from tetherwing.errors import InputError
from tetherwing.scenario import preset_text, scenario_json_schema
from tetherwing.scenario.json_schema import field_schema
from tetherwing.scenario.scenario import _check_value
from tetherwing.scenario.schema import COMMON_SECTIONS, SCHEDULES, SYSTEM_SECTIONS, TOP

SCHEMA = scenario_json_schema()
VALIDATOR = jsonschema.Draft202012Validator(SCHEMA)


def _errors(data):
    return [e.message for e in VALIDATOR.iter_errors(data)]


def _tetherwing_accepts(data):
    try:
        tw.Scenario(data)
    except InputError:
        return False
    return True


def test_schema_is_valid_draft_2020_12():
    jsonschema.Draft202012Validator.check_schema(SCHEMA)
    assert SCHEMA["$schema"] == "https://json-schema.org/draft/2020-12/schema"


@pytest.mark.parametrize("name", tw.preset_names())
def test_every_preset_validates(name):
    assert _errors(yaml.safe_load(preset_text(name))) == []               # the file as shipped
    assert _errors(yaml.safe_load(tw.load_preset(name).to_yaml())) == []  # complete, as `tetherwing show` writes it


def _rrs():
    return yaml.safe_load(preset_text("rrs"))


def _boom():
    return yaml.safe_load(preset_text("boom-fixed"))


def _with(data, path, value):
    out = copy.deepcopy(data)
    *sections, key = path.split(".")
    node = out
    for s in sections:
        node = node.setdefault(s, {})
    node[key] = value
    return out


def _without(data, path):
    out = copy.deepcopy(data)
    *sections, key = path.split(".")
    node = out
    for s in sections:
        node = node[s]
    del node[key]
    return out


INVALID = [
    ("unknown top-level key", lambda: _with(_rrs(), "colour", "red"), "Additional properties"),
    ("misspelt key", lambda: _with(_rrs(), "wind.sped_m_s", 10.0), "Additional properties"),
    ("another system's section", lambda: _with(_boom(), "tether.initial_length_m", 10.0), "False schema"),
    ("another kind's key", lambda: _with(_rrs(), "schedule.theta_dot_target_rad_s", 1.0), "Additional properties"),
    ("out of range", lambda: _with(_rrs(), "wind.speed_m_s", 0.0), "less than the minimum"),
    ("above the range", lambda: _with(_rrs(), "solver.rtol", 0.5), "greater than the maximum"),
    ("on an open bound", lambda: _with(_boom(), "schedule.theta_end_deg", 180.0), "greater than or equal"),
    ("wrong type", lambda: _with(_rrs(), "wing.mass_kg", "heavy"), "is not of type"),
    ("a boolean for a number", lambda: _with(_rrs(), "wing.mass_kg", True), "is not of type"),
    ("a fraction for an integer", lambda: _with(_rrs(), "schedule.sets", 2.5), "is not of type"),
    ("unknown choice", lambda: _with(_rrs(), "solver.engine", "fortran"), "is not one of"),
    ("another system's schedule kind", lambda: _with(_boom(), "schedule.kind", "set"), "is not one of"),
    ("unknown system", lambda: _with(_rrs(), "system", "balloon"), "is not one of"),
    ("null for a key that is not derived", lambda: _with(_rrs(), "wind.speed_m_s", None), "is not of type"),
    ("a required key left out", lambda: _without(_rrs(), "schedule.theta_switch_deg"), "is a required property"),
    ("a required section left out", lambda: _without(_boom(), "boom"), "is a required property"),
    ("a section that is not a mapping", lambda: _with(_rrs(), "tether", [1, 2]), "is not of type"),
]


@pytest.mark.parametrize("what,make,message", INVALID, ids=[w for w, _, _ in INVALID])
def test_invalid_scenarios_are_refused_by_both(what, make, message):
    data = make()
    errors = _errors(data)
    assert errors, f"the schema accepts {what}"
    assert any(message in e for e in errors), errors
    assert not _tetherwing_accepts(data), f"tetherwing accepts {what}"


def test_null_where_derived_and_empty_optional_sections_are_accepted_by_both():
    data = _with(_with(_rrs(), "schedule.beta3_deg", None), "actuator", None)
    assert _errors(data) == []
    assert _tetherwing_accepts(data)


def _all_fields():
    yield from ((None, f) for f in TOP)
    for name, fields in COMMON_SECTIONS.items():
        yield from ((name, f) for f in fields)
    for system, sections in SYSTEM_SECTIONS.items():
        for name, fields in sections.items():
            yield from ((f"{system}.{name}", f) for f in fields)
        for kind, fields in SCHEDULES[system].items():
            yield from ((f"{system}.schedule.{kind}", f) for f in fields)


def _probes(f):
    values = [None, True, "text", 1, 2.5, [1]]
    if f.type in ("float", "int"):
        for bound in (f.low, f.high):
            values += [bound, bound - 1e-9 * max(1.0, abs(bound)), bound + 1e-9 * max(1.0, abs(bound)),
                       bound - 1, bound + 1]
        values += [0.5 * (f.low + f.high), float(int(0.5 * (f.low + f.high)))]
    if f.type == "choice":
        values += list(f.choices) + [f.choices[0].upper() + "x"]
    return values


FIELDS = list(_all_fields())


@pytest.mark.parametrize("where,f", FIELDS, ids=[f"{w}.{f.key}" if w else f.key for w, f in FIELDS])
def test_each_key_accepts_what_tetherwing_accepts(where, f):
    """Type, range, open bounds, nullability and choices of every key, at and around its bounds."""
    validator = jsonschema.Draft202012Validator(field_schema(f))
    for value in _probes(f):
        try:
            _check_value(f.key, f, value)
            ours = True
        except InputError:
            ours = False
        assert validator.is_valid(value) == ours, f"{where}.{f.key} = {value!r}: tetherwing {'accepts' if ours else 'refuses'} it"


def test_descriptions_carry_unit_range_and_derivation():
    wind = SCHEMA["$defs"]["wind"]["properties"]["speed_m_s"]
    assert "Unit: m s⁻¹" in wind["description"] and "[0.01, 200]" in wind["description"]
    beta3 = SCHEMA["$defs"]["tethered-wing.schedule.set"]["properties"]["beta3_deg"]
    assert beta3["type"] == ["number", "null"] and beta3["default"] is None and "-beta1_deg" in beta3["description"]


def test_command_prints_and_writes_the_schema(tmp_path, capsys):
    assert main(["schema"]) == 0
    assert json.loads(capsys.readouterr().out) == SCHEMA
    out = tmp_path / "scenario.schema.json"
    assert main(["schema", "--out", str(out)]) == 0
    assert f"schema: {out}" in capsys.readouterr().out
    assert json.loads(out.read_text(encoding="utf-8")) == SCHEMA


def test_command_refuses_an_output_it_cannot_write(tmp_path, capsys):
    (tmp_path / "file").write_text("x")
    assert main(["schema", "--out", str(tmp_path / "file" / "schema.json")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("tetherwing: error: --out") and err.count("\n") == 1
