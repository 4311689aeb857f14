"""A JSON Schema (draft 2020-12) of scenario files, generated from the schema (``tetherwing schema``).

Editors that read JSON Schema (for YAML too) complete and check keys with it. It says what
``scenario/schema.py`` says of each key: type, unit and meaning (``description``), range
(``minimum``/``maximum``, ``exclusiveMinimum``/``exclusiveMaximum``), choices (``enum``), default, and
whether null (derived) is accepted; unknown keys are refused (``additionalProperties: false``), and
the sections of each system and schedule kind are chosen by ``system`` and ``schedule.kind``
(``if``/``then``). The cross-key rules (``scenario/checks.py``: the fixed law needs ``beta_deg``, end
conditions the schedule can reach, ...) are tetherwing's own: a file the schema accepts can still be
refused by ``tetherwing run``.
"""

from __future__ import annotations

from .schema import COMMON_SECTIONS, MAX_LIST, REQUIRED, SCHEDULES, SECTION_ORDER, SYSTEM_SECTIONS, TOP

DIALECT = "https://json-schema.org/draft/2020-12/schema"

_TYPES = {"float": "number", "int": "integer", "bool": "boolean", "str": "string", "choice": "string", "floats": "array"}

SECTION_DOCS = {
    "wind": "The free stream.",
    "wing": "The wing: mass and planform.",
    "polar": "The 2D polar and its corrections.",
    "actuator": "The bridle actuator (off by default: the bridle angle follows its law at once).",
    "solver": "Integration engine, tolerances, stall detectors and the thesis metric's sampling.",
    "boom": "The rigid boom and its generator (rigid-boom scenarios).",
    "bridle": "The bridle law of the boom (rigid-boom scenarios).",
    "tether": "The tether (tethered-wing scenarios).",
    "winch": "The ground station's winch (tethered-wing scenarios; neutral by default).",
    "start": "The initial state.",
    "schedule": "The schedule template (kind) and its phases.",
}


def _description(f):
    text = f.doc
    if f.unit != "-":
        text += f" Unit: {f.unit}."
    text += f" Accepted: {f.range_text()}"
    if f.nullable:
        text += ", or null" + (f" ({f.derived})" if f.derived else "")
    return text + "."


def field_schema(f):
    """The JSON Schema of one ``schema.Field``."""
    kind = _TYPES[f.type]
    out = {"type": [kind, "null"] if f.nullable else kind, "description": _description(f)}
    if f.type == "choice":
        out["enum"] = list(f.choices) + ([None] if f.nullable else [])
    bounds = {}
    if f.type in ("float", "int", "floats"):
        if f.low is not None:
            bounds["exclusiveMinimum" if f.open_low else "minimum"] = f.low
        if f.high is not None:
            bounds["exclusiveMaximum" if f.open_high else "maximum"] = f.high
    if f.type == "floats":  # a list of numbers, each in the range
        out.update(items={"type": "number", **bounds}, minItems=1, maxItems=MAX_LIST)
    else:
        out.update(bounds)
    if f.default is not REQUIRED:
        out["default"] = f.default
    return out


def _required(fields):
    return [f.key for f in fields if f.default is REQUIRED]


def section_schema(name, fields):
    """The JSON Schema of one section: its keys, the required ones, nothing else."""
    required = _required(fields)
    out = {"type": "object" if required else ["object", "null"], "description": SECTION_DOCS.get(name, ""),
           "properties": {f.key: field_schema(f) for f in fields}, "additionalProperties": False}
    if required:
        out["required"] = required
    return out


def _kind_is(value):
    return {"properties": {"kind": {"const": value}}, "required": ["kind"]}


def scenario_json_schema():
    """The JSON Schema (draft 2020-12) of scenario files, as a dict ready for ``json.dumps``."""
    defs = {name: section_schema(name, fields) for name, fields in COMMON_SECTIONS.items()}
    branches = []
    every_section = set(COMMON_SECTIONS)
    for system, sections in SYSTEM_SECTIONS.items():
        every_section |= set(sections) | {"schedule"}
        for name, fields in sections.items():
            defs[f"{system}.{name}"] = section_schema(name, fields)
        kinds = SCHEDULES[system]
        for kind, fields in kinds.items():
            defs[f"{system}.schedule.{kind}"] = section_schema("schedule", fields)
        defs[f"{system}.schedule"] = {
            "type": "object", "description": SECTION_DOCS["schedule"], "required": ["kind"],
            "properties": {"kind": {"enum": list(kinds)}},
            "allOf": [{"if": _kind_is(kind), "then": {"$ref": f"#/$defs/{system}.schedule.{kind}"}} for kind in kinds],
        }
        own = {**sections, "schedule": None}
        then = {"properties": {name: {"$ref": f"#/$defs/{system}.{name}"} for name in own}}
        required = [name for name, fields in own.items() if fields is None or _required(fields)]
        then["required"] = required
        branches.append({"if": {"properties": {"system": {"const": system}}, "required": ["system"]},
                         "then": then})
    for branch, (system, sections) in zip(branches, SYSTEM_SECTIONS.items()):
        for name in sorted(every_section - set(COMMON_SECTIONS) - set(sections) - {"schedule"}):
            branch["then"]["properties"][name] = False  # another system's section
    properties = {f.key: field_schema(f) for f in TOP}
    common_required = []
    for name in SECTION_ORDER:
        if name in COMMON_SECTIONS:
            properties[name] = {"$ref": f"#/$defs/{name}"}
            if _required(COMMON_SECTIONS[name]):
                common_required.append(name)
        elif name in every_section:
            properties[name] = {"type": ["object", "null"] if name != "schedule" else "object",
                                "description": SECTION_DOCS.get(name, "")}
    return {
        "$schema": DIALECT,
        "title": "tetherwing scenario",
        "description": "A tetherwing scenario file: YAML, SI units, degrees only under keys ending "
                       "_deg, the unit in every key name (generated by `tetherwing schema` from "
                       "tetherwing/scenario/schema.py). Cross-key rules are checked by tetherwing itself.",
        "type": "object",
        "required": _required(TOP) + common_required + ["schedule"],
        "properties": properties,
        "additionalProperties": False,
        "allOf": branches,
        "$defs": defs,
    }
