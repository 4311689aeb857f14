"""The effects' parameter slots in ``physics/layout.py``: the region between its ``effect-slots`` marks, written
from every registered effect's ``slots`` (``Effect.slots``), numbered after the thesis's
(``layout.N_THESIS_PARAMS``) in the registry's order. ``scripts/write_effects.py`` writes it;
``tests/test_effect_slots.py`` checks that the file holds this text."""

from __future__ import annotations

from ..physics.layout import N_THESIS_PARAMS
from .terms import assigned_outside, named_twice, owner_line, replaced

BEGIN = "# <effect-slots>"
END = "# </effect-slots>"


def slots_text(effects):
    """The region's lines for ``effects`` (the registry, in order), marks excluded."""
    lines = []
    k = N_THESIS_PARAMS
    for e in effects:
        lines.append(owner_line(e))
        for name, what in e.slots:
            lines.append(f"{name} = {k}  # {what}")
            k += 1
    lines.append(f"N_PARAMS = {k}")
    return "\n".join(lines) + "\n"


def with_slots(layout_text, effects):
    """``layout_text`` with its region replaced by ``slots_text(effects)``; a slot whose name the layout already
    gives to another value (a thesis slot's, ``P_AREA``) or that two effects declare is a model error."""
    taken = assigned_outside(layout_text, BEGIN, END)
    names = [name for e in effects for name, _ in e.slots]
    clash = sorted((set(names) & taken) | named_twice(names))
    if clash:
        raise RuntimeError(f"effect slots named twice (in physics/layout.py or by two effects): {', '.join(clash)}")
    return replaced(layout_text, BEGIN, END, slots_text(effects))
