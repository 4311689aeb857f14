"""Where the effects act in the right-hand sides: the hooks, and ``physics/terms.py`` written from the declarations.

A system's right-hand side calls a hook at each place an effect can act (the stream the wing meets,
its drag coefficient, the force on it, the taut line's loads, the boom's torque). What a hook does
is the chain of the registered effects' terms that name it (``Effect.terms``: ``(hook, "module.function")``
in ``physics``), in the registry's order: each term takes the hook's arguments and what it carries,
and returns what it carries. The mode events that end a run (``Effect.endings``: the ground) are
numbered into ``physics/layout.py`` and dispatched the same way. ``scripts/write_effects.py`` writes
``physics/terms.py`` (``terms_text``) and the layout's ``effect-events`` and ``effect-states`` regions
(``with_events``, ``with_states``: the effects' own states, ``Effect.own_states``, whose rates are terms on
the ``rates`` hook); ``tests/test_effect_slots.py`` checks them. This module imports nothing of
tetherwing's, so that the script can write a ``physics/terms.py`` without terms where a stale one stops
the package's import (its physics imports that file). Because the file is written, a new effect's term
needs no edit of a right-hand side: its declaration and its physics are the whole of it.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path


@dataclass(frozen=True)
class Hook:
    """A place in the right-hand sides where effects add terms. What it carries is either all among its arguments
    (each term then takes the arguments alone) or none of it (each term takes the arguments, then the carried
    values)."""

    name: str        # what an effect's ``terms`` names
    function: str    # the compiled function of physics/terms.py the right-hand sides call
    args: tuple      # its arguments
    carried: tuple   # what each term changes and returns, in order (among ``args`` where ``start`` is empty)
    start: tuple     # their values before the first term, where the hook starts them ("" each: taken from ``args``)
    first: str       # the line before the first term, or ""
    returns: str     # the numpydoc of what it returns
    doc: str

    def __post_init__(self):
        among = [c in self.args for c in self.carried]
        if any(among) and not all(among):  # a model error: a term's call would name some values twice
            raise RuntimeError(f"hook {self.name}: carries {self.carried}, of which only some are among its "
                               f"arguments {self.args}")

    @property
    def carried_in_args(self):
        return all(c in self.args for c in self.carried)


# -0.0 starts a sum: -0.0 + x is x for every x, the sign of a zero included, so a first term is passed on unchanged;
# w_line starts at 0.0, its value where no term adds to it
HOOKS = (
    Hook("stream", "wind_at_wing", ("t", "theta", "r", "model", "phase"), ("wind", "direction"), ("", ""),
         "wind, direction = free_stream(t, model, phase)",
         "(V [m s⁻¹], phi [rad]) of the free stream at the wing",
         "The stream the wing meets, at r [m] along the tether (boom) at the elevation theta [rad] "
         "(the ground frame's):\n"
         "    the free stream (``wind.free_stream``) as the terms change it (a profile over height). Its forces, "
         "the angle\n"
         "    of attack the engines split the polar on and the laws that measure the flow all read it."),
    Hook("drag_coefficient", "drag_coefficient", ("y", "model", "slack", "c_d"), ("c_d",), ("",), "",
         "C_D [-]",
         "The wing's drag coefficient with the drag the terms lump into it (a lumped tether while taut, a pod), from\n"
         "    the polar's ``c_d`` [-]; ``slack``: whether the tether is slack."),
    Hook("wing_force", "wing_force_terms", ("t", "y", "model", "phase", "direction", "fx", "fy"), ("fx", "fy"),
         ("", ""), "",
         "(F_x, F_y) [N]",
         "The force on the wing in the wind's frame, (``fx``, ``fy``) [N] the aerodynamic one, with what the "
         "terms add\n"
         "    (a weight); ``direction``: the wind's phi [rad] from the ground's x axis."),
    Hook("line", "line_terms", ("t", "y", "model", "phase", "sin_theta_wind", "wind", "theta_dot", "length"),
         ("f_extra", "w_line"), ("-0.0", "0.0"), "",
         "(f_extra [N], w_line [N])",
         "The taut line's own loads, beyond the wing's pull (its distributed drag, its weight): their moment "
         "about the\n"
         "    ground station over l (``f_extra``, added to F_theta in the angular-momentum equation) and their "
         "component\n"
         "    along the line towards the station (``w_line``, which the drum end carries less). ``sin_theta_wind``:\n"
         "    sin(theta - phi); ``wind``: V at the wing [m s⁻¹]; ``length``: l [m]."),
    Hook("boom", "boom_terms", ("t", "y", "model", "phase", "torque"), ("torque",), ("",), "",
         "torque [N m]",
         "The torque on the rigid boom about its pivot [N m] with the moments the terms add (its weight)."),
    Hook("rates", "state_rates", ("t", "y", "model", "phase", "wind", "dydt"), (), (), "", "",
         "Write the rates of the effects' own states (``Effect.own_states``) into ``dydt`` at (t, y), each where\n"
         "    its slot is present (``model.slots``); ``wind``: V at the wing [m s⁻¹]."),
)


@dataclass(frozen=True)
class Ending:
    """A mode event of an effect that ends the run where its residual falls through 0 (``Effect.endings``)."""

    name: str       # the outcome's name and the failure's reason (``Failure.reason``)
    residual: str   # "module.function" of physics: f(y, model) -> its residual, 0 where the run ends
    watches: str    # "module.function" of physics: f(model) -> whether the model watches it at all
    what: str       # what it is, for physics/layout.py's comment
    message: str    # the failure's message after its phase's name, with ``{goal}`` (the phase's end) in it

    def __post_init__(self):
        if not re.fullmatch(r"[a-z][a-z0-9_]*", self.name):
            raise RuntimeError(f"an ending's name is lower-case letters, digits and _ (it names M_*, OUTCOME_* and "
                               f"a failure's reason), not {self.name!r}")


@dataclass(frozen=True)
class State:
    """An optional state an effect brings (``Effect.own_states``), numbered after the built-in ones."""

    slot: str         # its ``S_*`` name in physics/layout.py
    column: str       # its name in the time series and the state's names (with its unit)
    what: str         # what it is, with its unit, for the layout's comment
    quadrature: bool  # bookkeeping left out of the error estimate (layout.QUADRATURES)

    def __post_init__(self):
        if not re.fullmatch(r"S_[A-Z][A-Z0-9_]*", self.slot):
            raise RuntimeError(f"a state's slot is named S_ and upper-case letters, digits and _, not {self.slot!r}")


def _hook(name):
    for h in HOOKS:
        if h.name == name:
            return h
    raise RuntimeError(f"no hook {name!r} (components.terms.HOOKS: {', '.join(h.name for h in HOOKS)})")


PHYSICS = Path(__file__).resolve().parents[1] / "physics"
NOT_TERMS = ("terms", "layout", "jit", "__init__")  # physics modules a term cannot live in


def _local(path):
    """(module, function, the name it is imported as) of a term's or an ending's "module.function"."""
    module, _, function = path.partition(".")
    if (not re.fullmatch(r"[a-z][a-z0-9_]*", module) or not re.fullmatch(r"[a-z][a-z0-9_]*", function)
            or module in NOT_TERMS or not (PHYSICS / f"{module}.py").is_file()):
        raise RuntimeError(f"a term or an ending's function is 'module.function' of a module of physics (not "
                           f"{', '.join(NOT_TERMS)}), not {path!r}")
    return module, function, f"{module}__{function}"


def _aliases(paths):
    """The imports of ``paths``; two paths under one name (a._b and a_.b) are a model error."""
    seen = {}
    for p in paths:
        module, function, alias = _local(p)
        if seen.setdefault(alias, (module, function)) != (module, function):
            raise RuntimeError(f"two terms import as {alias}: {'.'.join(seen[alias])} and {p}")
    return seen


def _imports(paths):
    return [f"from .{module} import {function} as {alias}" for alias, (module, function) in _aliases(paths).items()]


def _hook_text(hook, effects):
    args = ", ".join(hook.args)
    carried = ", ".join(hook.carried)
    who = ", ".join(f"``{e.name}``" for e in effects for h, _ in e.terms if h == hook.name) or "none"
    lines = ["", "", "@inlined", f"def {hook.function}({args}):", f'    """{hook.doc}', ""]
    if hook.carried:
        lines += ["    Returns", "    -------", "    tuple" if len(hook.carried) > 1 else "    float",
                  f"        {hook.returns}; the terms: {who}.", '    """']
    else:
        lines += [f"    The terms: {who}.", '    """']
    if hook.first:
        lines.append(f"    {hook.first}")
    for name, value in zip(hook.carried, hook.start):
        if value:
            lines.append(f"    {name} = {value}")
    call_args = args if hook.carried_in_args else f"{args}, {carried}"
    for e in effects:
        for h, path in e.terms:
            if h == hook.name:
                lhs = f"{carried} = " if carried else ""
                line = f"    {lhs}{_local(path)[2]}({call_args})"
                lines.append(line if len(line) <= 120 else f"    {lhs}{_local(path)[2]}(\n        {call_args})")
    lines.append(f"    return {carried}" if carried else "    return")
    return lines


def _endings(effects):
    """(effect, ending) of every declared ending, in the registry's order; two of one name are a model error."""
    endings = [(e, end) for e in effects for end in e.endings]
    names = [end.name for _, end in endings]
    if len(set(names)) != len(names):
        raise RuntimeError(f"two endings declare one name: {sorted(names)}")
    return endings


def terms_text(effects):
    """The text of ``physics/terms.py`` for ``effects`` (the registry, in order)."""
    for e in effects:
        for h, path in e.terms:
            _hook(h)
            _local(path)
    endings = _endings(effects)
    paths = [p for e in effects for _, p in e.terms] + [p for _, end in endings for p in (end.residual, end.watches)]
    names = ", ".join(sorted({f"M_{end.name.upper()}" for _, end in endings}
                             | {f"OUTCOME_{end.name.upper()}" for _, end in endings} | {"OUTCOME_NOT_RUN"}))
    lines = ['"""Where the effects act: the hooks the right-hand sides call, each the chain of the effects\' terms.',
             "",
             "Written by scripts/write_effects.py from each effect's ``terms`` and ``endings`` (components.terms); "
             "do not",
             'edit. docs/architecture.md, "Add a physical effect"."""',
             "",
             *sorted(["from .jit import inlined", f"from .layout import {names}", "from .wind import free_stream",
                      *_imports(paths)])]
    for hook in HOOKS:
        lines += _hook_text(hook, effects)
    lines += ["", "", "@inlined", "def watches_endings(model):",
              '    """Whether the model watches a mode event that ends the run (the effects\' ``endings``)."""',
              "    return " + (" or ".join(f"{_local(end.watches)[2]}(model)" for _, end in endings) or "False")]
    lines += ["", "", "@inlined", "def ending_residual(k, y, model):",
              '    """The residual of the ending mode event k at state y (it ends the run where it falls through '
              '0)."""']
    for _, end in endings:  # 1 (never fires) where the model does not watch it
        lines += [f"    if k == M_{end.name.upper()}:",
                  f"        return {_local(end.residual)[2]}(y, model) if {_local(end.watches)[2]}(model) else 1.0"]
    lines += ["    return 1.0", "", "", "@inlined", "def ending_outcome(k):",
              '    """The outcome mode event k ends the run with, or ``OUTCOME_NOT_RUN`` for one after which it '
              'goes on."""']
    for _, end in endings:
        lines += [f"    if k == M_{end.name.upper()}:", f"        return OUTCOME_{end.name.upper()}"]
    lines += ["    return OUTCOME_NOT_RUN"]
    return "\n".join(lines) + "\n"


BEGIN = "# <effect-events>"
END = "# </effect-events>"


def events_text(effects, first_event, first_outcome):
    """The layout's ``effect-events`` lines: each ending's ``M_*`` (from ``first_event``, after the tether's mode
    events) and ``OUTCOME_*`` (from ``first_outcome``), ``N_MODE_EVENTS`` and ``ENDINGS`` (code -> name)."""
    lines, k, code, names = [], first_event, first_outcome, []
    _endings(effects)
    for e in effects:
        if e.endings:
            lines.append(owner_line(e))
        for end in e.endings:
            lines.append(f"M_{end.name.upper()} = {k}  # {end.what}")
            lines.append(f"OUTCOME_{end.name.upper()} = {code}")
            names.append(f"OUTCOME_{end.name.upper()}: {end.name!r}")
            k += 1
            code += 1
    lines.append(f"N_MODE_EVENTS = {k}")
    lines.append("ENDINGS = {" + ", ".join(names) + "}")
    return "\n".join(lines) + "\n"


def replaced(text, begin, end, body):
    """``text`` with the lines between the mark lines ``begin`` and ``end`` replaced by ``body`` (the marks kept)."""
    head, rest = text.split(begin, 1)
    mark_line, _, rest = rest.partition("\n")
    _, tail = rest.split(end, 1)
    return f"{head}{begin}{mark_line}\n{body}{end}{tail}"


def owner_line(effect):
    """The comment line that heads an effect's lines in a written region: its name and its module."""
    return f"# {effect.name} (components/{type(effect).__module__.rsplit('.', 1)[-1]}.py)"


def outside(text, begin, end):
    """``text`` without its region between the marks ``begin`` and ``end`` (the marks' lines included)."""
    head, rest = text.split(begin, 1)
    return head + rest.split(end, 1)[1]


def assigned_outside(text, begin, end):
    """The names ``text`` assigns at the start of a line outside its region between the marks ``begin`` and
    ``end``."""
    return set(re.findall(r"^([A-Za-z_]\w*) =", outside(text, begin, end), re.M))


def named_twice(names):
    """The names that stand more than once in ``names``."""
    return {n for n in names if names.count(n) > 1}


def _reasons(layout_text):
    """The names and reasons of the layout's built-in outcomes (the strings of its ``OUTCOMES`` table)."""
    table = layout_text.split("\nOUTCOMES = {", 1)[1].split("\n}", 1)[0]
    return {part for name in re.findall(r'"([a-z_:]+)"', table) for part in name.split(":")}


def with_events(layout_text, effects, first_event, first_outcome):
    """``layout_text`` with its ``effect-events`` region replaced by ``events_text``; an ending whose ``M_*`` or
    ``OUTCOME_*`` the layout already names elsewhere, or whose name is a built-in outcome's or reason's, is a model
    error."""
    taken = assigned_outside(layout_text, BEGIN, END)
    reasons = _reasons(layout_text)
    for _, end in _endings(effects):
        clash = ({f"M_{end.name.upper()}", f"OUTCOME_{end.name.upper()}"} & taken) | ({end.name} & reasons)
        if clash:
            raise RuntimeError(f"ending {end.name!r}: physics/layout.py already names {', '.join(sorted(clash))}")
    return replaced(layout_text, BEGIN, END, events_text(effects, first_event, first_outcome))


STATES_BEGIN = "# <effect-states>"
STATES_END = "# </effect-states>"


def states_text(effects, first_state):
    """The layout's ``effect-states`` lines: each effect's own states' ``S_*`` (from ``first_state``, after the
    built-in ones), ``EFFECT_STATES`` (their columns) and ``EFFECT_QUADRATURES``."""
    lines, k, columns, quadratures = [], first_state, [], []
    for e in effects:
        if e.own_states:
            lines.append(owner_line(e))
        for st in e.own_states:
            lines.append(f"{st.slot} = {k}  # {st.what}")
            columns.append(repr(st.column))
            if st.quadrature:
                quadratures.append(st.slot)
            k += 1
    lines.append(f"EFFECT_STATES = {_tuple(columns)}")
    lines.append(f"EFFECT_QUADRATURES = {_tuple(quadratures)}")
    return "\n".join(lines) + "\n"


def _tuple(items):
    """Python's text of a tuple of these (already written) items."""
    return "(" + ", ".join(items) + ("," if len(items) == 1 else "") + ")"


def with_states(layout_text, effects, first_state):
    """``layout_text`` with its ``effect-states`` region replaced by ``states_text``; a state whose ``S_*`` or
    column the layout already names, or that two effects declare, is a model error."""
    taken = assigned_outside(layout_text, STATES_BEGIN, STATES_END)
    slots = [st.slot for e in effects for st in e.own_states]
    columns = [st.column for e in effects for st in e.own_states]
    built_in = outside(layout_text, STATES_BEGIN, STATES_END).split("OPTIONAL_STATES = ", 1)[1].split(")", 1)[0]
    clash = sorted((set(slots) & taken) | (set(columns) & set(re.findall(r'"(\w+)"', built_in)))
                   | named_twice(slots + columns))
    if clash:
        raise RuntimeError(f"effect states named twice (in physics/layout.py or by two effects): {', '.join(clash)}")
    return replaced(layout_text, STATES_BEGIN, STATES_END, states_text(effects, first_state))
