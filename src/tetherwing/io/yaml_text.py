"""YAML in and out for scenario files.

PyYAML follows YAML 1.1, which reads ``1e-8`` as a string; scenario files are
numeric, so the loader here also reads exponent floats without a dot as floats,
and the writer always emits floats that any YAML reader parses back exactly.
"""

from __future__ import annotations

import json
import math
import re

import yaml

from ..errors import InputError


_BASE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml parses 25 times faster where present


class _Loader(_BASE_LOADER):
    pass


# a copy of the resolvers without timestamps: a date is text here (then refused by the key's type check)
_Loader.yaml_implicit_resolvers = {ch: [(tag, rx) for tag, rx in rs if not tag.endswith(":timestamp")]
                                   for ch, rs in yaml.SafeLoader.yaml_implicit_resolvers.items()}

_FLOAT = re.compile(r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
    |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
    |\.[0-9_]+(?:[eE][-+][0-9]+)?
    |[-+]?\.(?:inf|Inf|INF)
    |\.(?:nan|NaN|NAN))$""", re.X)
_Loader.add_implicit_resolver("tag:yaml.org,2002:float", _FLOAT, list("-+0123456789."))

_SCALARS = {f"tag:yaml.org,2002:{t}" for t in ("null", "bool", "int", "float", "str")}
MAX_DEPTH = 16          # a scenario is two levels deep
MAX_NODES = 100_000     # a complete scenario has about 150 values
MAX_INT = 2**63         # larger integers would overflow the float conversion of a float key
_NO_KEY = object()


class Mapping(dict):
    """A YAML mapping as a dict that also knows where each of its keys and values is in the text.

    ``marks[key]`` is ``(line, column)`` of the value (1-based), ``key_marks[key]`` that of the
    key, so that a message about a key can name its place in the file without quoting the file.
    """

    def __init__(self):
        super().__init__()
        self.marks = {}
        self.key_marks = {}


def place(mapping, key, of_key=False):
    """``line N, column M`` of ``key`` (or its value) in the mapping it came from, or ``""`` where unknown."""
    marks = getattr(mapping, "key_marks" if of_key else "marks", None) or {}
    at = marks.get(key)
    return f"line {at[0]}, column {at[1]}" if at else ""


def _kind(value):
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true/false"
    if isinstance(value, (int, float)):
        return "a number"
    return "a section or list"


def _scalar(loader, event, refuse):
    """The value of one plain or quoted scalar: null, bool, int, float or text."""
    tag = loader.resolve(yaml.ScalarNode, event.value, event.implicit)
    if tag not in _SCALARS:  # '<<' (merge), '=' (value): plain text here
        return event.value
    try:
        value = loader.construct_object(yaml.ScalarNode(tag, event.value, event.start_mark, event.end_mark))
    except (ValueError, OverflowError):  # e.g. an integer of more than 4300 digits
        refuse("a number that cannot be read")
    if isinstance(value, int) and not isinstance(value, bool) and not -MAX_INT < value < MAX_INT:
        refuse("an integer out of range; expected |n| < 2^63")
    return value


def load_yaml(text, origin="<scenario>"):
    """Parse YAML text into plain values: mappings with text keys, lists, and scalars.

    Built from the parser's events, without recursion, so that nothing in the text can cost
    more than its length: explicit tags (``!!timestamp``, ``!!binary``, ``!!set``, ...), aliases
    of mappings or lists (the "billion laughs"), complex or non-text keys, duplicate keys,
    nesting deeper than ``MAX_DEPTH`` and more than ``MAX_NODES`` values are refused. Anchors and
    aliases of single values are kept. Every problem is one InputError line naming ``origin``
    and a line number, never quoting the text.
    """
    try:
        text.encode("utf-8")
    except UnicodeEncodeError as exc:  # undecodable bytes of the command line (surrogate escapes)
        raise InputError(f"{origin}: not UTF-8 text (character {exc.start + 1}); expected UTF-8 text") from None
    loader = _Loader(text)
    mark = [None]

    def refuse(problem):
        where = f" (line {mark[0].line + 1})" if mark[0] is not None else ""
        raise InputError(f"{origin}: {problem}{where}")

    try:
        stack = []           # [container, pending key] per open mapping or list
        scalars = {}         # anchor -> value (only single values may be aliased)
        result, documents, nodes = None, 0, 0

        def add(value, at):
            nonlocal result
            if not stack:
                result = value
                return
            frame = stack[-1]
            where = (at.line + 1, at.column + 1)
            if isinstance(frame[0], list):
                frame[0].append(value)
            elif frame[1] is _NO_KEY:
                if not isinstance(value, str):
                    refuse(f"a key must be text (quote it), got {_kind(value)}")
                if value in frame[0]:
                    refuse("a key appears twice in the same section")
                frame[1] = value
                frame[0].key_marks[value] = where
            else:
                frame[0][frame[1]] = value
                frame[0].marks[frame[1]] = where
                frame[1] = _NO_KEY

        while loader.check_event():
            event = loader.get_event()
            mark[0] = event.start_mark
            if isinstance(event, yaml.DocumentStartEvent):
                documents += 1
                if documents > 1:
                    refuse("more than one YAML document; expected one")
                continue
            if not isinstance(event, yaml.NodeEvent):
                if isinstance(event, yaml.CollectionEndEvent):
                    container, _, start = stack.pop()
                    add(container, start)
                continue
            nodes += 1
            if nodes > MAX_NODES:
                refuse(f"more than {MAX_NODES} values; expected a scenario (about 150)")
            if getattr(event, "tag", None) is not None:
                refuse("explicit YAML tags (!!timestamp, !!binary, !tag, ...) are not accepted; "
                       "write plain values")
            if isinstance(event, yaml.AliasEvent):
                if event.anchor not in scalars:
                    refuse("an alias (*name) of a section or list; only single values can be aliased")
                add(scalars[event.anchor], event.start_mark)
            elif isinstance(event, yaml.ScalarEvent):
                value = _scalar(loader, event, refuse)
                if event.anchor is not None:
                    scalars[event.anchor] = value
                add(value, event.start_mark)
            else:  # the start of a mapping or a list
                if stack and isinstance(stack[-1][0], dict) and stack[-1][1] is _NO_KEY:
                    refuse("a key must be text (quote it), got a section or list")
                if len(stack) >= MAX_DEPTH:
                    refuse(f"nested deeper than {MAX_DEPTH} levels; a scenario has two")
                stack.append([Mapping() if isinstance(event, yaml.MappingStartEvent) else [], _NO_KEY,
                              event.start_mark])
        return result
    except yaml.YAMLError as exc:
        at = getattr(exc, "problem_mark", None)
        where = f" (line {at.line + 1}, column {at.column + 1})" if at is not None else ""
        # the parser's wording, less anything it quotes from the text
        problem = re.sub(r"('[^']*'|\"[^\"]*\")", "", getattr(exc, "problem", None) or "a syntax error")
        problem = re.sub(r"\s+", " ", problem).strip()
        raise InputError(f"{origin}: not valid YAML{where}: {problem}") from None
    finally:
        loader.dispose()


def parse_scalar(text, origin="value"):
    """A command-line value like ``1e-8``, ``true`` or ``null`` as its YAML scalar.

    Raises
    ------
    InputError
        Naming ``origin`` when the text is not a single YAML scalar (a list, a mapping, a tag).
    """
    value = load_yaml(text, origin=origin)
    if isinstance(value, (dict, list)):
        raise InputError(f"{origin}: expected a single value (a number, true/false, null or text), "
                         f"got a {'section' if isinstance(value, dict) else 'list'}")
    return value


def parse_value(text, origin="value"):
    """A command-line value: a YAML scalar (``parse_scalar``) or a flow list of scalars like ``[0, 10, 20]``."""
    value = load_yaml(text, origin=origin)
    if isinstance(value, list) and not any(isinstance(x, (dict, list)) for x in value):
        return value
    if isinstance(value, (dict, list)):
        raise InputError(f"{origin}: expected a single value (a number, true/false, null or text) or a list of "
                         f"them like [0, 10], got a {'section' if isinstance(value, dict) else 'nested list'}")
    return value


def format_value(value):
    """YAML text of a scalar, or of a list of scalars as a flow list, that round-trips exactly."""
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(format_scalar(x) for x in value) + "]"
    return format_scalar(value)


def format_scalar(value):
    """YAML text of a scalar that round-trips exactly."""
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if not math.isfinite(value):
            return ".nan" if math.isnan(value) else (".inf" if value > 0 else "-.inf")
        text = repr(value)
        if "e" in text and "." not in text.split("e")[0]:
            mantissa, exp = text.split("e")
            text = f"{mantissa}.0e{exp}"
        return text
    return json.dumps(str(value), ensure_ascii=False)
