"""Scenario: a validated, complete scenario file (strict: unknown keys are errors)."""

from __future__ import annotations

import copy
import difflib
from dataclasses import replace
from pathlib import Path
from typing import Any, Mapping

from ..errors import InputError, named, shown
from ..io import format_value, load_yaml, read_user_text
from ..io.yaml_text import place
from .schema import (MAX_LIST, REQUIRED, SCHEDULES, SYSTEM_SECTIONS, TOP, Field, bare_keys, field_index, is_finite_number,
                     list_fields, schema_names, sections_for)

TOP_KEYS = {f.key: f for f in TOP}
STRUCTURAL = ("system", "schedule.kind")  # keys that change which sections and keys a scenario has
_ELEMENT = {f.key: replace(f, type="float", nullable=False) for f in list_fields()}  # one entry of a list key
MAX_SCENARIO_BYTES = 2**20  # a complete scenario is about 5 kB [bytes]


NAMES = schema_names()


def _suggest(word, options):
    """``; did you mean X?`` with X the closest of ``options`` (names the schema defines), or nothing."""
    if not isinstance(word, str) or len(word) > 200:
        return ""
    close = difflib.get_close_matches(word, list(options), n=1, cutoff=0.6)
    return f"; did you mean {close[0]!r}?" if close else ""


def _at(mapping, key, of_key=False):
    """``line N, column M: `` of a key (or its value) of a mapping read from a file, else ``""``."""
    where = place(mapping, key, of_key)
    return f"{where}: " if where else ""


def _checked(mapping, path, f, value):
    try:
        return _check_value(path, f, value)
    except InputError as exc:
        raise InputError(f"{_at(mapping, f.key)}{exc}") from None


def _bare(key):
    """A key as messages show it: a name the schema defines as itself, anything else by its length."""
    return named(key, NAMES) if isinstance(key, str) else f"({shown(key)})"


def _check_value(path, f: Field, value):
    """Type and range check of one value; returns it normalised (ints to floats for float keys)."""
    if value is None:
        if f.nullable:
            return None
        raise InputError(f"{path}: must be set ({f.range_text()}), got null")
    if f.type == "floats":
        if not isinstance(value, (list, tuple)) or not 1 <= len(value) <= MAX_LIST:
            raise InputError(f"{path}: expected {f.range_text()} [{f.unit}], got {shown(value)}")
        return [_check_value(f"{path}[{k}]", _ELEMENT[f.key], x) for k, x in enumerate(value)]
    if f.type == "float":
        if not is_finite_number(value):
            raise InputError(f"{path}: expected {f.range_text()} [{f.unit}], got {shown(value)}")
        value = float(value)
    elif f.type == "int":
        if isinstance(value, float) and value.is_integer():
            value = int(value)
        if not isinstance(value, int) or isinstance(value, bool):
            raise InputError(f"{path}: expected {f.range_text()}, got {shown(value)}")
    elif f.type == "bool":
        if not isinstance(value, bool):
            raise InputError(f"{path}: expected true or false, got {shown(value)}")
        return value
    elif f.type == "str":
        if not isinstance(value, str):
            raise InputError(f"{path}: expected text, got {shown(value)}")
        try:
            value.encode("utf-8")
        except UnicodeEncodeError:  # undecodable bytes of a command line or a caller's text
            raise InputError(f"{path}: not UTF-8 text; expected UTF-8 text") from None
        return value
    elif f.type == "choice":
        if value not in f.choices:
            raise InputError(f"{path}: expected {f.range_text()}, got {shown(value, NAMES)}"
                             f"{_suggest(value, f.choices)}")
        return value
    lo_bad = f.low is not None and (value <= f.low if f.open_low else value < f.low)
    hi_bad = f.high is not None and (value >= f.high if f.open_high else value > f.high)
    if lo_bad or hi_bad:
        unit = f" [{f.unit}]" if f.unit != "-" else ""
        raise InputError(f"{path}: {shown(value)} is out of range; expected {f.range_text()}{unit}")
    return value


class Scenario:
    """A complete scenario: every key present (defaults filled in), validated.

    Use ``load_scenario``/``load_preset`` to make one, ``with_updates`` to change
    parameters, ``build`` to get the model objects, and ``to_yaml`` to write it.
    """

    def __init__(self, raw: Mapping, base_dir=None, origin="<scenario>"):
        self.origin = origin
        self.base_dir = Path(base_dir) if base_dir is not None else None
        self.data = self._validate(raw)
        from .build import build  # a full build catches what only the model can check (the polar file)
        self._built = build(self)

    # -- validation --------------------------------------------------------
    @staticmethod
    def _validate(raw):
        if not isinstance(raw, Mapping):
            raise InputError("the scenario must be a mapping of sections (wind:, wing:, ...)")
        system = raw.get("system")
        if system not in SYSTEM_SECTIONS:
            raise InputError(f"{_at(raw, 'system')}system: expected one of {', '.join(SYSTEM_SECTIONS)}, got "
                             f"{shown(system, NAMES)}")
        sched = raw.get("schedule")
        if not isinstance(sched, Mapping):
            raise InputError(f"{_at(raw, 'schedule')}schedule: required section with a 'kind' key "
                             f"({', '.join(SCHEDULES[system])})")
        kind = sched.get("kind")
        if kind not in SCHEDULES[system]:
            raise InputError(f"{_at(sched, 'kind')}schedule.kind: expected one of {', '.join(SCHEDULES[system])} "
                             f"for system {system}, got {shown(kind, NAMES)}")
        sections = sections_for(system, kind)
        for key in raw:
            if key not in TOP_KEYS and key not in sections:
                raise InputError(f"{_at(raw, key, of_key=True)}{_bare(key)}: unknown section or key for a {system} "
                                 f"scenario{_suggest(key, list(TOP_KEYS) + list(sections))}")
        for name, fields in sections.items():  # strict first: any unknown key anywhere is the error
            section = raw.get(name) or {}
            if not isinstance(section, Mapping):
                raise InputError(f"{_at(raw, name)}{name}: must be a section of keys, got {shown(section)}")
            known = [f.key for f in fields]
            for key in section:
                if key not in known:
                    raise InputError(f"{_at(section, key, of_key=True)}{name}.{_bare(key)}: unknown key"
                                     f"{_suggest(key, known)}; {name} takes {', '.join(known)}")
        data = {}
        for f in TOP:
            value = raw.get(f.key, f.default)
            if value is REQUIRED:
                raise InputError(f"{f.key}: required")
            data[f.key] = _checked(raw, f.key, f, value)
        for name, fields in sections.items():
            section = raw.get(name) or {}
            out = {}
            for f in fields:
                value = section.get(f.key, f.default)
                if value is REQUIRED:
                    raise InputError(f"{name}.{f.key}: required ({f.range_text()}"
                                     f"{'' if f.unit == '-' else ' [' + f.unit + ']'})")
                out[f.key] = _checked(section, f"{name}.{f.key}", f, value)
            data[name] = out
        from .checks import check_consistency
        check_consistency(data)
        return data

    # -- access -------------------------------------------------------------
    @property
    def name(self):
        return self.data["name"]

    @property
    def system(self):
        return self.data["system"]

    @property
    def schedule_kind(self):
        return self.data["schedule"]["kind"]

    def sections(self):
        return sections_for(self.system, self.schedule_kind)

    def resolve_key(self, key):
        """Full ``section.key`` of a dotted key or a key name unique across sections."""
        sections = self.sections()
        if key in TOP_KEYS:
            return key
        if "." in key:
            sec, _, leaf = key.partition(".")
            if sec not in sections:
                raise InputError(f"{_bare(key)}: unknown section {_bare(sec)}{_suggest(sec, sections)}")
            names = [f.key for f in sections[sec]]
            if leaf not in names:
                raise InputError(f"{sec}.{_bare(leaf)}: unknown key{_suggest(leaf, names)}; {sec} takes "
                                 f"{', '.join(names)}")
            return key
        hits = bare_keys(self.system, self.schedule_kind).get(key, ())
        if len(hits) == 1:
            return hits[0]
        if len(hits) > 1:
            raise InputError(f"{key}: ambiguous; write one of {', '.join(hits)}")
        every = [f"{sec}.{f.key}" for sec, fields in sections.items() for f in fields]
        leaves = [f.key for fields in sections.values() for f in fields]
        hint = _suggest(key, leaves + every) or "; `tetherwing parameters` lists the keys"
        raise InputError(f"{_bare(key)}: unknown key for a {self.system} scenario{hint}")

    def field(self, key):
        full = self.resolve_key(key)
        if full in TOP_KEYS:
            return TOP_KEYS[full]
        sec, _, leaf = full.partition(".")
        return next(f for f in self.sections()[sec] if f.key == leaf)

    def get(self, key):
        full = self.resolve_key(key)
        if full in TOP_KEYS:
            return self.data[full]
        sec, _, leaf = full.partition(".")
        return self.data[sec][leaf]

    def with_updates(self, updates: Mapping[str, Any]) -> "Scenario":
        """A new Scenario with ``{key: value}`` applied (keys dotted or unique names) and re-validated.

        Where no update changes the system or the schedule's kind, every other value of this (validated) scenario
        is valid as it is: only the updated values are checked, then the whole's consistency, and the sections are
        copied rather than deep-copied (a scenario's values are never changed in place). The result is the one a
        full validation gives (``tests/test_schema_properties.py``), at a fraction of the cost per sweep point."""
        if all(self._structural(k) is False for k in updates):
            return self._with_values(updates)
        raw = copy.deepcopy(self.data)
        order = sorted(updates.items(), key=lambda kv: 0 if kv[0] in ("system", "schedule.kind") else 1)
        for key, value in order:
            full = self.resolve_key(key)
            if full in TOP_KEYS:
                raw[full] = value
            else:
                sec, _, leaf = full.partition(".")
                raw[sec][leaf] = value
        return Scenario(raw, base_dir=self.base_dir, origin=self.origin)

    def _structural(self, key):
        """Whether ``key`` is the system or the schedule's kind (they change which keys exist); None where it is
        no key of this scenario (the full path then says so)."""
        try:
            return self.resolve_key(key) in STRUCTURAL
        except InputError:
            return None

    def _with_values(self, updates):
        """``with_updates`` for updates that keep the scenario's sections: each value checked, then the whole."""
        data = {k: (dict(v) if isinstance(v, dict) else v) for k, v in self.data.items()}
        changed = {self.resolve_key(key): value for key, value in updates.items()}
        # checked in the schema's order, as a full validation meets them (the same first error)
        for f in TOP:
            if f.key in changed:
                data[f.key] = _checked(data, f.key, f, changed[f.key])
        index = field_index(self.system, self.schedule_kind)
        for full in sorted((k for k in changed if k in index), key=lambda k: index[k][0]):
            _, name, f = index[full]
            data[name][f.key] = _checked(data[name], full, f, changed[full])
        from .checks import check_consistency
        full = check_consistency(data)
        new = type(self).__new__(type(self))
        new.origin, new.base_dir, new.data = self.origin, self.base_dir, data
        from .build import build
        new._built = build(new, resolved_data=full)  # the checks' resolved data: computed once a point
        return new

    def with_reeling_factors(self) -> "Scenario":
        """This scenario with every reel speed its schedule gives as a reeling factor f = l' / V_inf.

        Each ``schedule.reel_speedN_m_s`` that is set becomes ``schedule.reeling_factorN`` =
        ``reel_speedN_m_s / wind.speed_m_s`` (QSM's convention), so that the schedule scales with the
        wind: the same run at the scenario's own wind speed, and under the model's similarity (no
        gravity in the plane) time k times faster and power k³ times larger at k times the wind. A
        reel speed left to be derived (phases 3 and 4 follow 1 and 2) stays derived, so it follows
        its phase's factor; factors already given are kept.

        Returns
        -------
        Scenario

        Raises
        ------
        InputError
            When the schedule has no reel speed (the rigid boom), or a factor falls outside
            [-100, 100] (the accepted range of ``schedule.reeling_factorN``).

        Examples
        --------
        >>> import tetherwing as tw
        >>> sc = tw.load_preset("rrs").with_reeling_factors()
        >>> sc.get("reeling_factor1"), sc.get("reel_speed1_m_s")
        (-1.2, None)
        """
        sched = self.data["schedule"]
        # the phases' reel speeds (reel_speedN_m_s), each with its reeling factor (a replay's table has none)
        speeds = [k for k in sched if k.startswith("reel_speed") and k.endswith("_m_s")
                  and f"reeling_factor{k[len('reel_speed'):-len('_m_s')]}" in sched]
        if not speeds:
            raise InputError(f"--reeling-factors: a {self.system} scenario with a {self.schedule_kind} schedule has "
                             "no reel speeds; expected a tethered-wing schedule (set or half-cycle)")
        v = float(self.data["wind"]["speed_m_s"])
        updates = {}
        for key in speeds:
            if sched[key] is None:
                continue  # derived: it follows the phase it mirrors (or its own factor, already given)
            n = key[len("reel_speed"):-len("_m_s")]
            updates[f"schedule.{key}"] = None
            updates[f"schedule.reeling_factor{n}"] = sched[key] / v
        return self.with_updates(updates) if updates else self

    def build(self):
        """(system, schedule, initial state, solver options, engine name) for ``simulate``."""
        return self._built

    def for_worker(self):
        """(data, base_dir) from which a worker process rebuilds this scenario, ``Scenario(data, base_dir=...)``:
        the folder absolute (a str, or None), as a worker started elsewhere (a Dask worker) resolves the files the
        scenario names (a polar table) against it."""
        return self.data, (str(Path(self.base_dir).resolve()) if self.base_dir is not None else None)

    def self_contained(self):
        """This scenario with every relative file path it names (``polar.table``, ``wind.file``) made absolute.

        A relative path is relative to the scenario file's folder (``base_dir``), or to the current
        folder for a scenario that came from no file: written out as it is, the file would resolve it
        against the folder it is written to. The copy runs from anywhere with the same result.

        Returns
        -------
        Scenario
        """
        from ..io import BUILTIN_POLARS

        data = copy.deepcopy(self.data)
        base = self.base_dir if self.base_dir is not None else Path.cwd()
        changed = False
        for section, key in (("polar", "table"), ("wind", "file")):
            value = data.get(section, {}).get(key)
            if not value or (section == "polar" and value in BUILTIN_POLARS):
                continue
            path = Path(value)
            if not path.is_absolute():
                data[section][key] = str((Path(base) / path).resolve())
                changed = True
        return Scenario(data, base_dir=self.base_dir, origin=self.origin) if changed else self

    # -- output -------------------------------------------------------------
    def to_yaml(self):
        """The complete scenario as commented YAML that ``tetherwing run`` accepts."""
        lines = [f"# tetherwing scenario: {self.name or '(unnamed)'}",
                 "# Every key with its unit and meaning; null means derived, as its comment says.",
                 "# SI units inside; degrees only in keys ending _deg."]
        for f in TOP:
            lines.append(f"{f.key}: {format_value(self.data[f.key])}")
        for sec, fields in self.sections().items():
            lines.append("")
            lines.append(f"{sec}:")
            width = max(len(f.key) + len(format_value(self.data[sec][f.key])) for f in fields) + 4
            for f in fields:
                value = format_value(self.data[sec][f.key])
                entry = f"  {f.key}: {value}"
                unit = "" if f.unit == "-" else f"[{f.unit}] "
                extra = f" null = {f.derived}." if f.derived else ""
                lines.append(f"{entry:<{width + 2}} # {unit}{f.doc}{extra}")
        return "\n".join(lines) + "\n"

    def __repr__(self):
        return f"Scenario({self.name!r}, system={self.system!r}, schedule={self.schedule_kind!r})"


def scenario_from_text(text, origin="<scenario>", base_dir=None):
    """Parse and validate YAML text; every problem is a one-line InputError naming the key."""
    raw = load_yaml(text, origin)
    if raw is None:
        raise InputError(f"{origin}: the file is empty")
    try:
        return Scenario(raw, base_dir=base_dir, origin=origin)
    except InputError as exc:  # name the file (and the line and column, where the message has them)
        message = str(exc)
        if message.startswith(f"{origin}"):
            raise
        raise InputError(f"{origin}{', ' if message.startswith('line ') else ': '}{message}") from None


def load_scenario(path):
    """Load and validate a scenario file."""
    path = Path(path)
    text = read_user_text(path, str(path), MAX_SCENARIO_BYTES)
    return scenario_from_text(text, origin=str(path), base_dir=path.parent)
